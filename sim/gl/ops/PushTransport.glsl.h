#pragma once
// GL twin of ops/PushTransport (paper section 3.3). The push field of a tile is computed in
// the tile's own frame (cell positions as x0Mm + x * dx in float, like the CPU windows), so
// each tile gets its window of footprint weights (kPushWeights, cells [-3, 67)), face
// velocities (kPushVelocity, [-2, 66)) and limited fractions (kPushFractions); the channels
// then move with FluxTransport's kTransport (PUSH_FACES). kPushMomentum drags the water film
// towards part of the velocity; kFlatten is the spatula's flattening of impasto.
namespace ug::sim::gl::glsl {

inline constexpr const char* kPushWeights = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { vec2 origin[]; }; // per list entry: mm of cell (0, 0)
layout(std430, binding = 4) writeonly buffer B4 { float PW[]; };
uniform float uPressure;
uniform float uDxF;
void main()
{
    int li = listIndex();
    ivec2 w = ivec2(gl_WorkGroupID.xy * 16u + gl_LocalInvocationID.xy);
    if (w.x >= 70 || w.y >= 70)
        return;
    int tile = tileList[li];
    ivec2 l = w - ivec2(3);
    ivec2 g = ivec2((tile % uTilesX) * 64, (tile / uTilesX) * 64) + l;
    precise float px = origin[li].x + float(l.x) * uDxF;
    precise float py = origin[li].y + float(l.y) * uDxF;
    precise float r = openAt(g) > 0.0 ? uPressure * fpWeight(double(px), double(py)) : 0.0;
    PW[li * 4900 + w.y * 70 + w.x] = r;
}
)GLSL";

inline constexpr const char* kPushVelocity = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float PW[]; };
layout(std430, binding = 4) writeonly buffer B4 { float PU[]; };
layout(std430, binding = 5) writeonly buffer B5 { float PV[]; };
uniform float uVx;
uniform float uVy;
float Wt(int li, ivec2 l) { return PW[li * 4900 + (l.y + 3) * 70 + (l.x + 3)]; }
void main()
{
    int li = listIndex();
    ivec2 w = ivec2(gl_WorkGroupID.xy * 16u + gl_LocalInvocationID.xy);
    if (w.x >= 68 || w.y >= 68)
        return;
    int tile = tileList[li];
    ivec2 l = w - ivec2(2);
    ivec2 g = ivec2((tile % uTilesX) * 64, (tile / uTilesX) * 64) + l;
    float o = openAt(g);
    bool ou = o > 0.0 && openAt(g - DX) > 0.0;
    bool ov = o > 0.0 && openAt(g - DY) > 0.0;
    precise float u = ou ? uVx * 0.5 * (Wt(li, l - DX) + Wt(li, l)) : 0.0;
    precise float v = ov ? uVy * 0.5 * (Wt(li, l - DY) + Wt(li, l)) : 0.0;
    PU[li * 4624 + w.y * 68 + w.x] = u;
    PV[li * 4624 + w.y * 68 + w.x] = v;
}
)GLSL";

inline constexpr const char* kPushFractions = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float PU[]; };
layout(std430, binding = 4) readonly buffer B4 { float PV[]; };
layout(std430, binding = 5) writeonly buffer B5 { float FU[]; }; // [li][64 rows][65 faces]
layout(std430, binding = 6) writeonly buffer B6 { float FV[]; }; // [li][65 faces][64 columns]
uniform float uDtDx;
float Uw(int li, ivec2 l) { return PU[li * 4624 + (l.y + 2) * 68 + (l.x + 2)]; }
float Vw(int li, ivec2 l) { return PV[li * 4624 + (l.y + 2) * 68 + (l.x + 2)]; }
float limiter(int li, ivec2 l)
{
    precise float o = (((max(0.0, -Uw(li, l)) + max(0.0, Uw(li, l + DX))) + max(0.0, -Vw(li, l))) +
                       max(0.0, Vw(li, l + DY))) * uDtDx;
    if (o > 1.0) {
        precise float r = 1.0 / o;
        return r;
    }
    return 1.0;
}
void main()
{
    int li = listIndex();
    ivec2 l = ivec2(gl_WorkGroupID.xy * 16u + gl_LocalInvocationID.xy);
    if (l.x > 64 || l.y > 64)
        return;
    int tile = tileList[li];
    ivec2 g = ivec2((tile % uTilesX) * 64, (tile / uTilesX) * 64) + l;
    float o = openAt(g);
    if (l.y < 64) {
        precise float c = (o > 0.0 && openAt(g - DX) > 0.0) ? Uw(li, l) * uDtDx : 0.0;
        precise float f = c > 0.0 ? c * limiter(li, l - DX) : c * limiter(li, l);
        FU[(li * 64 + l.y) * 65 + l.x] = f;
    }
    if (l.x < 64) {
        precise float c = (o > 0.0 && openAt(g - DY) > 0.0) ? Vw(li, l) * uDtDx : 0.0;
        precise float f = c > 0.0 ? c * limiter(li, l - DY) : c * limiter(li, l);
        FV[(li * 65 + l.y) * 64 + l.x] = f;
    }
}
)GLSL";

inline constexpr const char* kPushMomentum = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { vec2 origin[]; };
layout(std430, binding = 4) readonly buffer B4 { float W[]; };
layout(std430, binding = 5) readonly buffer B5 { float U[]; };
layout(std430, binding = 6) readonly buffer B6 { float V[]; };
layout(std430, binding = 7) writeonly buffer B7 { float Uout[]; };
layout(std430, binding = 8) writeonly buffer B8 { float Vout[]; };
uniform float uPressure;
uniform float uDxF;
uniform float uTargetU; // momentumTransfer * vx, in float as on the CPU
uniform float uTargetV;
uniform float uExposure; // dt / kToolRateSeconds
uniform float uWetThreshold;
uniform float uMaxSpeed;
float weightAt(int li, ivec2 l)
{
    precise float px = origin[li].x + float(l.x) * uDxF;
    precise float py = origin[li].y + float(l.y) * uDxF;
    precise float r = openAt(gCell + (l - gLocal)) > 0.0 ? uPressure * fpWeight(double(px), double(py)) : 0.0;
    return r;
}
void main()
{
    cellOfInvocation();
    int li = listIndex();
    ivec2 c = gCell;
    float w0 = weightAt(li, gLocal);
    float o = openAt(c);
    // Each face's weight (the push field of a unit velocity), and the film dragged towards the
    // target by fractionOver(weight, exposure).
    precise float uw = (o > 0.0 && openAt(c - DX) > 0.0) ? 0.5 * (weightAt(li, gLocal - DX) + w0) : 0.0;
    precise float vw = (o > 0.0 && openAt(c - DY) > 0.0) ? 0.5 * (weightAt(li, gLocal - DY) + w0) : 0.0;
    float wc = W[gIdx];
    bool wu = wc > uWetThreshold && RD(W, c - DX) > uWetThreshold;
    bool wv = wc > uWetThreshold && RD(W, c - DY) > uWetThreshold;
    float u = U[gIdx], v = V[gIdx];
    precise float au = fractionOver(uw, uExposure);
    precise float av = fractionOver(vw, uExposure);
    precise float du = uTargetU - u;
    precise float dv = uTargetV - v;
    precise float nu = u + du * au;
    precise float nv = v + dv * av;
    Uout[gIdx] = wu ? clamp(nu, -uMaxSpeed, uMaxSpeed) : u;
    Vout[gIdx] = wv ? clamp(nv, -uMaxSpeed, uMaxSpeed) : v;
}
)GLSL";

inline constexpr const char* kFlatten = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { vec2 origin[]; };
layout(std430, binding = 4) readonly buffer B4 { float Vol[]; };
layout(std430, binding = 5) readonly buffer B5 { float Pig[]; };
layout(std430, binding = 6) writeonly buffer B6 { float Out[]; };
uniform float uDxF;
uniform float uStrength;
uniform float uRate; // ops::flattenRate, in float as on the CPU
uniform float uVolMob;
uniform int uPigment; // 0: output the volume, 1: output the pigment of Pig
float weightAt(int li, ivec2 l)
{
    precise float px = origin[li].x + float(l.x) * uDxF;
    precise float py = origin[li].y + float(l.y) * uDxF;
    return fpWeight(double(px), double(py));
}
float flux(ivec2 a, float wa, ivec2 b, float wb)
{
    if (openAt(a) <= 0.0 || openAt(b) <= 0.0)
        return 0.0;
    float va = RD(Vol, a), vb = RD(Vol, b);
    if (va <= vb)
        return 0.0;
    precise float k = clamp(uStrength * 0.5 * (wa + wb), 0.0, 1.0);
    precise float r = k * (va - vb) * uVolMob * uRate;
    return r;
}
void main()
{
    cellOfInvocation();
    int li = listIndex();
    ivec2 c = gCell;
    const ivec2 off[4] = ivec2[4](-DX, DX, -DY, DY);
    float wc = weightAt(li, gLocal);
    float vc = Vol[gIdx];
    float pc = uPigment != 0 ? Pig[gIdx] : 0.0;
    precise float dv = 0.0;
    precise float dg = 0.0;
    for (int n = 0; n < 4; ++n) {
        ivec2 nb = c + off[n];
        float wn = weightAt(li, gLocal + off[n]);
        precise float fin = flux(nb, wn, c, wc);
        precise float fout = flux(c, wc, nb, wn);
        dv = dv + (fin - fout);
        if (uPigment != 0) {
            if (fin > 0.0) {
                precise float frac = fin / RD(Vol, nb);
                dg = dg + frac * RD(Pig, nb);
            }
            if (fout > 0.0) {
                precise float frac = fout / vc;
                dg = dg - frac * pc;
            }
        }
    }
    precise float rv = max(0.0, vc + dv);
    precise float rg = max(0.0, pc + dg);
    Out[gIdx] = uPigment != 0 ? rg : rv;
}
)GLSL";

} // namespace ug::sim::gl::glsl
