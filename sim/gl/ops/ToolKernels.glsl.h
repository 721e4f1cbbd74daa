#pragma once
// GL twin of ops/ToolKernels: the pointwise tool operations, on a packed work buffer that
// holds the touched tiles' channels side by side ([tile][channel][cell]; a kernel may bind
// only 16 buffers). Every amount the CPU adds to a ToolResult is written per cell, one slot
// per addition, and kToolSums adds them per tile in the CPU's cell order in double.
//
// Work channels: 0 water, 1 paper water, 2 volume, 3 wetness, 4 dry volume,
// 5 + k suspended k, 5 + slots + k deposited k. Result slots: 0..2 water taken, 3 water
// given, 4 volume taken, 5 volume given, 6 cells touched, 7 + k pigment given k,
// 7 + slots + 2k (+1) pigment taken k.
namespace ug::sim::gl::glsl {

// ops::fractionOver, in every tile program (GlStepper's prog): the tools' rates and the push's
// drag of the water film.
inline constexpr const char* kFractionOver = R"GLSL(
// ops::fractionOver, operation for operation: 1 - (1 - f)^e, the same bits as on the CPU.
float fractionOver(float f, float e)
{
    if (!(e > 0.0))
        return 0.0;
    if (e == 1.0)
        return f;
    if (!(f < 1.0))
        return 1.0;
    if (!(f > 0.0))
        return 0.0;
    const float kLn2 = 0.693147182464599609375;
    const float kInvLn2 = 1.44269502162933349609375;
    precise float t;
    precise float kl = 0.0;
    if (f <= 0.5) {
        precise float d = 2.0 - f;
        precise float q0 = f / d;
        t = -q0;
    } else {
        int k;
        precise float x = 1.0 - f;
        precise float m = frexp(x, k);
        precise float a = m - 1.0;
        precise float b = m + 1.0;
        t = a / b;
        kl = float(k) * kLn2;
    }
    precise float t2 = t * t;
    precise float series = 0.066666670143604278564453125; // 1/15
    precise float st;
    st = series * t2;
    series = st + 0.076923079788684844970703125; // 1/13
    st = series * t2;
    series = st + 0.0909090936183929443359375; // 1/11
    st = series * t2;
    series = st + 0.111111111938953399658203125; // 1/9
    st = series * t2;
    series = st + 0.14285714924335479736328125; // 1/7
    st = series * t2;
    series = st + 0.20000000298023223876953125; // 1/5
    st = series * t2;
    series = st + 0.3333333432674407958984375; // 1/3
    st = series * t2;
    series = st + 1.0;
    precise float tt = 2.0 * t;
    precise float ts = tt * series;
    precise float lnx = ts + kl;
    precise float y = e * lnx;
    precise float yq = y * kInvLn2;
    precise float yh = yq + 0.5;
    float n = floor(yh);
    if (n < -120.0)
        return 1.0;
    precise float nl = n * kLn2;
    precise float r = y - nl;
    precise float p = 1.0;
    precise float pr;
    precise float pd;
    pr = p * r;
    pd = pr * 0.125; // 1/8
    p = 1.0 + pd;
    pr = p * r;
    pd = pr * 0.14285714924335479736328125; // 1/7
    p = 1.0 + pd;
    pr = p * r;
    pd = pr * 0.16666667163372039794921875; // 1/6
    p = 1.0 + pd;
    pr = p * r;
    pd = pr * 0.20000000298023223876953125; // 1/5
    p = 1.0 + pd;
    pr = p * r;
    pd = pr * 0.25; // 1/4
    p = 1.0 + pd;
    pr = p * r;
    pd = pr * 0.3333333432674407958984375; // 1/3
    p = 1.0 + pd;
    pr = p * r;
    pd = pr * 0.5; // 1/2
    p = 1.0 + pd;
    precise float em1 = r * p;
    if (n == 0.0) {
        precise float neg = -em1;
        return neg;
    }
    precise float one = 1.0 + em1;
    precise float xe = ldexp(one, int(n));
    precise float res = 1.0 - xe;
    return res;
}
)GLSL";

inline constexpr const char* kTool = R"GLSL(
layout(std430, binding = 3) buffer B3 { float wk[]; };
layout(std430, binding = 4) readonly buffer B4 { float Hp[]; };
layout(std430, binding = 5) writeonly buffer B5 { float res[]; };
uniform int uKind;
uniform int uSlots;
uniform int uFluid;
uniform int uImpasto;
uniform float uStrength;
uniform float uPressure;
uniform float uWater;
uniform float uDrybrush;
uniform float uAmount;
uniform float uWsum;
uniform float uWeights[16];
uniform float uStaining[16];
uniform float uExposure;
uniform float uContactExposure; // contactExposure(op, cell size), in float as on the CPU
uniform float uFullWater;
uniform float uWetThreshold;
uniform float uGrainSoftness;
uniform int uFlatPaper; // no relief (glass): dry media lay by pressure, not by grain
uniform float uDryAmount;
uniform float uToothCapacity;
uniform uint uSeed;
uniform double uDx;
int gBase;  // work index of channel 0 of this cell
int gRes;   // result index of slot 0 of this cell
int gNch;
int gNv;
#define WK(ch) wk[gBase + (ch) * 4096]
#define RES(j) res[gRes + (j) * 4096]
float smoothstepF(float a, float b, float x)
{
    precise float t = clamp((x - a) / (b - a), 0.0, 1.0);
    precise float r = t * t * (3.0 - 2.0 * t);
    return r;
}
// A rate tool's fraction per kToolRateSeconds over the op's dt (ops/ToolKernels).
float overDt(float f)
{
    return fractionOver(f, uExposure);
}
// A contact tool's fraction per application over the op's applications (ToolOp.h).
float overContact(float f)
{
    return fractionOver(f, uContactExposure);
}
void settle(int i)
{
    for (int k = 0; k < uSlots; ++k) {
        precise float d = WK(5 + uSlots + k) + WK(5 + k);
        WK(5 + uSlots + k) = d;
        WK(5 + k) = 0.0;
    }
}
void main()
{
    cellOfInvocation();
    int li = listIndex();
    int i = gLocal.y * 64 + gLocal.x;
    gNch = 5 + 2 * uSlots;
    gNv = 7 + 3 * uSlots;
    gBase = li * gNch * 4096 + i;
    gRes = li * gNv * 4096 + i;
    for (int j = 0; j < gNv; ++j)
        RES(j) = 0.0;
    if (gCell.x >= uWidth || gCell.y >= uHeight)
        return;
    if (uHasMask != 0 && maskBuf[gIdx] >= 0.5)
        return;
    int x0 = (gTile % uTilesX) * 64, y0 = (gTile / uTilesX) * 64;
    precise double x0Mm = (double(x0) + 0.5LF) * uDx;
    precise double y0Mm = (double(y0) + 0.5LF) * uDx;
    precise double mx = x0Mm + double(gLocal.x) * uDx;
    precise double my = y0Mm + double(gLocal.y) * uDx;
    float f0 = fpWeight(mx, my);
    if (f0 <= 0.0)
        return;
    RES(6) = 1.0;
    float h = Hp[gIdx];
    int S = uSlots;
    if (uKind == 0) { // Deposit
        if (h < uDrybrush)
            return;
        precise float f = f0 * uPressure * uStrength;
        precise float fe = overContact(f);
        precise float fTake = overContact(f * 0.5);
        if (uImpasto != 0) {
            float target = uAmount;
            float pv = WK(2);
            if (target > pv) {
                precise float add = (target - pv) * fe;
                precise float nv = pv + add;
                WK(2) = nv;
                RES(5) = add;
                for (int k = 0; k < S; ++k) {
                    precise float g = uWsum > 0.0 ? add * uWeights[k] / uWsum : 0.0;
                    precise float ns = WK(5 + k) + g;
                    WK(5 + k) = ns;
                    RES(7 + k) = g;
                }
            } else if (pv > 0.0) {
                precise float frac = (pv - target) / pv * fTake;
                precise float taken = pv * frac;
                RES(4) = taken;
                precise float nv = pv - taken;
                WK(2) = nv;
                for (int k = 0; k < S; ++k) {
                    precise float g = WK(5 + k) * frac;
                    precise float ns = WK(5 + k) - g;
                    WK(5 + k) = ns;
                    RES(7 + S + 2 * k) = g;
                }
            }
            if (WK(2) > 0.0)
                WK(3) = 1.0;
            return;
        }
        if (uFluid != 0) {
            float ww = WK(0);
            float target = uWater;
            if (target > ww) {
                precise float add = (target - ww) * fe;
                precise float nw = ww + add;
                WK(0) = nw;
                RES(3) = add;
            } else {
                precise float take = (ww - target) * fTake;
                precise float nw = ww - take;
                WK(0) = nw;
                RES(0) = take;
            }
        }
        for (int k = 0; k < S; ++k) {
            precise float b = uWsum > 0.0 ? uAmount * uWeights[k] / uWsum : 0.0;
            float g = WK(5 + k);
            if (b > g) {
                precise float add = (b - g) * fe;
                precise float ng = g + add;
                WK(5 + k) = ng;
                RES(7 + k) = add;
            } else {
                precise float take = (g - b) * fTake;
                precise float ng = g - take;
                WK(5 + k) = ng;
                RES(7 + S + 2 * k) = take;
                float d = WK(5 + S + k);
                precise float lf = min(1.0, f * 0.05 / uStaining[k]);
                precise float lift = d * overContact(lf);
                precise float nd = d - lift;
                WK(5 + S + k) = nd;
                RES(7 + S + 2 * k + 1) = lift;
            }
        }
        if (uFluid != 0) {
            precise float wr = min(1.0, WK(0) / uFullWater);
            WK(3) = max(WK(3), wr);
        }
        return;
    }
    if (uKind == 8) { // DryDeposit
        float p = uPressure;
        float soft = uGrainSoftness;
        precise float lo = 1.0 - p - soft;
        precise float hi = 1.0 - p + soft;
        float grain = uFlatPaper != 0 ? p : smoothstepF(lo, hi, h);
        precise float f = f0 * uStrength * grain * uDryAmount * uContactExposure;
        precise float present = 0.0;
        for (int k = 0; k < S; ++k)
            present = present + WK(5 + S + k);
        precise float room = max(0.0, uToothCapacity * (0.4 + 0.6 * h) - present);
        precise float want = 0.0;
        for (int k = 0; k < S; ++k) {
            precise float wv = uWsum > 0.0 ? f * uAmount * uWeights[k] / uWsum : 0.0;
            want = want + wv;
        }
        precise float scale = want > room ? room / want : 1.0;
        for (int k = 0; k < S; ++k) {
            precise float add = uWsum > 0.0 ? scale * f * uAmount * uWeights[k] / uWsum : 0.0;
            precise float nd = WK(5 + S + k) + add;
            WK(5 + S + k) = nd;
            RES(7 + k) = add;
        }
        return;
    }
    if (uKind == 2) { // Absorb
        precise float tex = 0.4 + 0.6 * toolTexture(uSeed, mx, my, 0.3LF);
        precise float fRate = clamp(f0 * uStrength * tex, 0.0, 1.0);
        precise float f = overDt(fRate);
        if (uFluid != 0) {
            precise float take = WK(0) * f;
            precise float nw = WK(0) - take;
            WK(0) = nw;
            RES(0) = take;
            precise float take2 = WK(1) * overDt(fRate * 0.5);
            precise float ns = WK(1) - take2;
            WK(1) = ns;
            RES(1) = take2;
        }
        if (uImpasto != 0) {
            precise float takeV = WK(2) * f;
            precise float nv = WK(2) - takeV;
            WK(2) = nv;
            RES(4) = takeV;
        }
        for (int k = 0; k < S; ++k) {
            precise float take = WK(5 + k) * f;
            precise float ng = WK(5 + k) - take;
            WK(5 + k) = ng;
            RES(7 + S + 2 * k) = take;
        }
        return;
    }
    precise float f = clamp(f0 * uStrength, 0.0, 1.0);
    if (uKind == 3) { // RemovePigment
        precise float fe = overContact(f);
        for (int k = 0; k < S; ++k) {
            if (uWsum > 0.0 && uWeights[k] <= 0.0)
                continue;
            precise float tg = WK(5 + k) * fe;
            precise float td = WK(5 + S + k) * fe;
            precise float ng = WK(5 + k) - tg;
            precise float nd = WK(5 + S + k) - td;
            WK(5 + k) = ng;
            WK(5 + S + k) = nd;
            precise float t = tg + td;
            RES(7 + S + 2 * k) = t;
        }
        return;
    }
    if (uKind == 4) { // RemoveWater
        precise float fe = overDt(f);
        if (uFluid != 0) {
            precise float take = WK(0) * fe;
            precise float nw = WK(0) - take;
            WK(0) = nw;
            RES(0) = take;
            precise float take2 = WK(1) * fe;
            precise float ns = WK(1) - take2;
            WK(1) = ns;
            RES(1) = take2;
        }
        return;
    }
    if (uKind == 5) { // Dry
        precise float fe = overDt(f);
        if (uFluid != 0) {
            precise float take = WK(0) * fe;
            precise float nw = WK(0) - take;
            WK(0) = nw;
            RES(0) = take;
            if (nw < uWetThreshold) {
                RES(1) = nw;
                WK(0) = 0.0;
                settle(i);
            }
            precise float take2 = WK(1) * fe;
            precise float ns = WK(1) - take2;
            WK(1) = ns;
            RES(2) = take2;
        }
        if (uImpasto != 0) {
            precise float nwet = max(0.0, WK(3) - f * uExposure);
            WK(3) = nwet;
            if (nwet <= 0.0) {
                precise float dv = WK(4) + WK(2);
                WK(4) = dv;
                WK(2) = 0.0;
                settle(i);
            }
        }
        return;
    }
    if (uKind == 6) { // Wet
        float drop = smoothstepF(0.45, 0.65, toolTexture(uSeed, mx, my, 0.2LF));
        if (uFluid != 0) {
            precise float add = uWater * f0 * uStrength * drop * uExposure;
            precise float nw = WK(0) + add;
            WK(0) = nw;
            RES(3) = add;
        }
        return;
    }
}
)GLSL";

// One invocation per (listed tile, accumulator): adds that accumulator's per-cell slots in the
// CPU's order (cells row by row, slots in the order the CPU adds them).
inline constexpr const char* kToolSums = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float res[]; };
layout(std430, binding = 4) writeonly buffer B4 { double outSum[]; };
uniform int uCount;
uniform int uSlots;
void main()
{
    int nAcc = 5 + 2 * uSlots; // water taken, water given, volume taken, volume given, cells, given[k], taken[k]
    int gid = int(gl_GlobalInvocationID.x);
    if (gid >= uCount * nAcc)
        return;
    int li = gid / nAcc, a = gid % nAcc;
    int nv = 7 + 3 * uSlots;
    int s0 = 0, ns = 1;
    if (a == 0) { s0 = 0; ns = 3; }
    else if (a == 1) s0 = 3;
    else if (a == 2) s0 = 4;
    else if (a == 3) s0 = 5;
    else if (a == 4) s0 = 6;
    else if (a < 5 + uSlots) s0 = 7 + (a - 5);
    else { s0 = 7 + uSlots + 2 * (a - 5 - uSlots); ns = 2; }
    int base = li * nv * 4096;
    precise double acc = 0.0LF;
    for (int i = 0; i < 4096; ++i)
        for (int s = 0; s < ns; ++s)
            acc = acc + double(res[base + (s0 + s) * 4096 + i]);
    outSum[gid] = acc;
}
)GLSL";

} // namespace ug::sim::gl::glsl
