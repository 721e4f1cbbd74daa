#pragma once
// GL twin of ops/PaperTransfer, split in two passes because a tile's water and each pigment
// slot are independent given the new water: kPaperWater (absorption, evaporation, capillary
// flow; per-cell amounts for the drying accounts) then kPaperPigment per slot (diffusion,
// granulation drift, deposition and lifting, settling). kPaperSums adds the per-cell amounts
// per tile in the CPU's order (eight lanes of doubles), so the accounts are deterministic.
namespace ug::sim::gl::glsl {

inline constexpr const char* kPaperWater = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float W[]; };
layout(std430, binding = 4) readonly buffer B4 { float S[]; };
layout(std430, binding = 5) readonly buffer B5 { float Hp[]; };
layout(std430, binding = 6) readonly buffer B6 { float Ab[]; };
layout(std430, binding = 7) readonly buffer B7 { float M[]; };
layout(std430, binding = 8) writeonly buffer B8 { float Wout[]; };
layout(std430, binding = 9) writeonly buffer B9 { float Sout[]; };
layout(std430, binding = 10) writeonly buffer B10 { float WetOut[]; };
layout(std430, binding = 11) writeonly buffer B11 { float Eout[]; };
layout(std430, binding = 12) writeonly buffer B12 { float CEout[]; };
layout(std430, binding = 13) writeonly buffer B13 { float Aout[]; };
uniform float uDt;
uniform float uSpeed;
uniform float uAbsorption;
uniform float uEvaporation;
uniform float uEdgeEvaporation;
uniform float uCapEvaporation;
uniform float uCapRate;
uniform float uCapSource;
uniform float uCapMin;
uniform float uCapMax;
uniform float uCapScale;
uniform float uWetThreshold;
uniform float uFullWater;
float capOf(float h)
{
    precise float r = uCapScale * (uCapMin + h * (uCapMax - uCapMin));
    return r;
}
float capFlux(float sa, float ca, float oa, float sb, float cb, float ob)
{
    precise float src = uCapSource * ca;
    if (oa <= 0.0 || ob <= 0.0 || ca <= 0.0 || sa <= src || sa <= sb)
        return 0.0;
    precise float r = uCapRate * max(0.0, min(sa - sb, cb - sb));
    return r;
}
void main()
{
    cellOfInvocation();
    ivec2 c = gCell;
    float w = W[gIdx];
    float s = S[gIdx];
    float o = openAt(c);
    if (o <= 0.0) {
        Wout[gIdx] = w;
        Sout[gIdx] = s;
        WetOut[gIdx] = 0.0;
        Eout[gIdx] = 0.0;
        CEout[gIdx] = 0.0;
        Aout[gIdx] = 0.0;
        return;
    }
    precise float wn = w;
    float h = Hp[gIdx];
    precise float cc = capOf(h);
    precise float a0 = min(uAbsorption * Ab[gIdx] * uSpeed * uDt, cc - s);
    precise float a = min(max(a0, 0.0), wn);
    wn = wn - a;
    float m = M[gIdx];
    precise float edge = m > 0.0 ? 1.0 - m : 0.0;
    precise float e = min(wn, uEvaporation * uSpeed * uDt * (1.0 + uEdgeEvaporation * edge));
    wn = wn - e;
    if (wn < uWetThreshold && uSpeed > 0.0) {
        e = e + wn;
        wn = 0.0;
    }
    float sl = RD(S, c - DX), sr = RD(S, c + DX), su = RD(S, c - DY), sd = RD(S, c + DY);
    float ol = openAt(c - DX), orr = openAt(c + DX), ou = openAt(c - DY), od = openAt(c + DY);
    precise float cl = capOf(RD(Hp, c - DX));
    precise float cr = capOf(RD(Hp, c + DX));
    precise float cu = capOf(RD(Hp, c - DY));
    precise float cd = capOf(RD(Hp, c + DY));
    precise float in4 = ((capFlux(sl, cl, ol, s, cc, 1.0) + capFlux(sr, cr, orr, s, cc, 1.0)) +
                         capFlux(su, cu, ou, s, cc, 1.0)) + capFlux(sd, cd, od, s, cc, 1.0);
    precise float out4 = ((capFlux(s, cc, 1.0, sl, cl, ol) + capFlux(s, cc, 1.0, sr, cr, orr)) +
                          capFlux(s, cc, 1.0, su, cu, ou)) + capFlux(s, cc, 1.0, sd, cd, od);
    precise float sn = max(0.0, ((s + a) + in4) - out4);
    precise float ce = 0.0;
    if (wn <= 0.0) {
        ce = min(sn, uCapEvaporation * uSpeed * uDt);
        sn = sn - ce;
    }
    precise float wet = min(1.0, (wn + 0.5 * sn) / uFullWater);
    Wout[gIdx] = wn;
    Sout[gIdx] = sn;
    WetOut[gIdx] = wet;
    Eout[gIdx] = e;
    CEout[gIdx] = ce;
    Aout[gIdx] = a;
}
)GLSL";

inline constexpr const char* kPaperPigment = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float G[]; };
layout(std430, binding = 4) readonly buffer B4 { float D[]; };
layout(std430, binding = 5) readonly buffer B5 { float M[]; };
layout(std430, binding = 6) readonly buffer B6 { float Hp[]; };
layout(std430, binding = 7) readonly buffer B7 { float Wnew[]; };
layout(std430, binding = 8) writeonly buffer B8 { float Gout[]; };
layout(std430, binding = 9) writeonly buffer B9 { float Dout[]; };
layout(std430, binding = 10) readonly buffer B10 { float Wold[]; }; // water at the pass's start
uniform float uDt;
uniform float uFullWater;
uniform float uDepositRate;
uniform float uLiftRate;
uniform float uPigmentDiffusion;
uniform float uGranulationDrift;
uniform float uDriftCap; // (1/2) / (uGranulationDrift * uGranulation), in float as on the CPU
uniform int uSettleWhenDry;
uniform float uDensity;
uniform float uStaining;
uniform float uGranulation;
// The surface water pigment is mixed into (the paper's holds none), and its inverse (0 where
// there is none).
float waterAt(ivec2 c)
{
    return RD(Wold, c);
}
float inverseOf(float t)
{
    precise float r = 1.0 / t;
    return t > 0.0 ? r : 0.0;
}
float face(float ga, float ta, float gb, float tb, float ma)
{
    if (!(ma > 0.0))
        return 0.0;
    precise float q = uPigmentDiffusion * min(ta, tb);
    precise float d = ga * inverseOf(ta) - gb * inverseOf(tb);
    precise float r = q * d;
    return r;
}
// 1 / (the height cell c stands above its open neighbours, summed), +inf with none (the CPU's
// downhill sums, in their order).
float downInverse(ivec2 c)
{
    float hc = RD(Hp, c);
    precise float l = openAt(c - DX) > 0.0 ? max(0.0, hc - RD(Hp, c - DX)) : 0.0;
    precise float r = openAt(c + DX) > 0.0 ? max(0.0, hc - RD(Hp, c + DX)) : 0.0;
    precise float u = openAt(c - DY) > 0.0 ? max(0.0, hc - RD(Hp, c - DY)) : 0.0;
    precise float d = openAt(c + DY) > 0.0 ? max(0.0, hc - RD(Hp, c + DY)) : 0.0;
    precise float s = ((l + r) + u) + d;
    precise float inv = 1.0 / s;
    return inv;
}
// The drift through the face between a neighbour a and this cell b: (drift dh) times the higher
// cell's pigment that may drift, min(1, uDriftCap / S) g (a donor's downhill faces together
// move at most half its pigment), through the surface water only (the CPU's order).
float downhill(float drift, float ga, float ha, float la, float ta, float gb, float hb, float lb, float tb,
               float ma)
{
    if (ma <= 0.0 || !(min(ta, tb) > 0.0))
        return 0.0;
    precise float dh = ha - hb;
    precise float ca = uDriftCap * la;
    precise float ka = min(1.0, ca) * ga;
    precise float cb = uDriftCap * lb;
    precise float kb = min(1.0, cb) * gb;
    precise float k = dh > 0.0 ? ka : kb;
    precise float t = drift * dh;
    precise float r = t * k;
    return r;
}
void main()
{
    cellOfInvocation();
    ivec2 c = gCell;
    float g0 = G[gIdx];
    float d0 = D[gIdx];
    if (openAt(c) <= 0.0) {
        Gout[gIdx] = g0;
        Dout[gIdx] = d0;
        return;
    }
    float wn = Wnew[gIdx];
    float m = M[gIdx];
    float h = Hp[gIdx];
    precise float wf = clamp(wn / uFullWater, 0.0, 1.0);
    bool wet = m > 0.0 || wn > 0.0;
    precise float g = g0;
    if (m > 0.0 && (uPigmentDiffusion > 0.0 || uGranulationDrift > 0.0)) {
        float ml = RD(M, c - DX), mr = RD(M, c + DX), mu = RD(M, c - DY), md = RD(M, c + DY);
        float gl = RD(G, c - DX), gr = RD(G, c + DX), gu = RD(G, c - DY), gd = RD(G, c + DY);
        float t0 = waterAt(c);
        float tl = waterAt(c - DX), tr = waterAt(c + DX), tu = waterAt(c - DY), td = waterAt(c + DY);
        precise float fs = ((face(gl, tl, g0, t0, ml) + face(gr, tr, g0, t0, mr)) + face(gu, tu, g0, t0, mu)) +
                           face(gd, td, g0, t0, md);
        g = g + fs;
        precise float drift = uGranulationDrift * uGranulation;
        if (drift > 0.0) {
            float l0 = downInverse(c);
            float ll = downInverse(c - DX), lr = downInverse(c + DX), lu = downInverse(c - DY),
                  ld = downInverse(c + DY);
            precise float ds = ((downhill(drift, gl, RD(Hp, c - DX), ll, tl, g0, h, l0, t0, ml) +
                                 downhill(drift, gr, RD(Hp, c + DX), lr, tr, g0, h, l0, t0, mr)) +
                                downhill(drift, gu, RD(Hp, c - DY), lu, tu, g0, h, l0, t0, mu)) +
                               downhill(drift, gd, RD(Hp, c + DY), ld, td, g0, h, l0, t0, md);
            g = g + ds;
        }
    }
    precise float d = d0;
    if (wet) {
        float gam = uGranulation;
        precise float kd = uDepositRate * uDensity * uDt * (1.0 - wf) * (1.0 - h * gam);
        precise float dn = g * clamp(kd, 0.0, 1.0);
        precise float ku = uLiftRate * uDensity / uStaining * uDt * wf * (1.0 - (1.0 - h) * gam);
        precise float up = d * clamp(ku, 0.0, 1.0);
        g = (g - dn) + up;
        d = (d + dn) - up;
    }
    if (wn <= 0.0 && uSettleWhenDry != 0) {
        d = d + g;
        g = 0.0;
    }
    Gout[gIdx] = max(0.0, g);
    Dout[gIdx] = max(0.0, d);
}
)GLSL";

inline constexpr const char* kPaperSums = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float E[]; };
layout(std430, binding = 4) readonly buffer B4 { float CE[]; };
layout(std430, binding = 5) readonly buffer B5 { float A[]; };
layout(std430, binding = 6) writeonly buffer B6 { double outSum[]; };
uniform int uCount;
uniform int uOffset; // this pass's first sum: a step of several paper passes keeps them all
void main()
{
    int gid = int(gl_GlobalInvocationID.x);
    if (gid >= uCount * 3)
        return;
    int li = gid / 3, q = gid % 3;
    int base = tileList[li] * 4096;
    // Eight running sums, cell x into lane x % 8, rows in order, then the lanes in order.
    precise double lane[8];
    for (int l = 0; l < 8; ++l)
        lane[l] = 0.0LF;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            int i = base + y * 64 + x;
            float v = q == 0 ? E[i] : (q == 1 ? CE[i] : A[i]);
            lane[x & 7] = lane[x & 7] + double(v);
        }
    precise double total = 0.0LF;
    for (int l = 0; l < 8; ++l)
        total = total + lane[l];
    outSum[uOffset + gid] = total;
}
)GLSL";

} // namespace ug::sim::gl::glsl
