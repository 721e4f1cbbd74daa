#pragma once
// GL twin of ops/PaintDrying (the impasto drying clock) and of CpuStepper::dryNow, in place.
// The clock runs per pigment slot first (reading the old wetness), then on the volume.
namespace ug::sim::gl::glsl {

inline constexpr const char* kPaintDryPigment = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float Wet[]; };
layout(std430, binding = 4) buffer B4 { float G[]; };
layout(std430, binding = 5) buffer B5 { float D[]; };
uniform float uDecrement;
void main()
{
    cellOfInvocation();
    float w = Wet[gIdx];
    if (w <= 0.0)
        return;
    precise float wn = max(0.0, w - uDecrement);
    if (wn > 0.0)
        return;
    precise float d = D[gIdx] + G[gIdx];
    D[gIdx] = d;
    G[gIdx] = 0.0;
}
)GLSL";

inline constexpr const char* kPaintDryVolume = R"GLSL(
layout(std430, binding = 3) buffer B3 { float Wet[]; };
layout(std430, binding = 4) buffer B4 { float PV[]; };
layout(std430, binding = 5) buffer B5 { float DV[]; };
uniform float uDecrement;
void main()
{
    cellOfInvocation();
    float w = Wet[gIdx];
    if (w <= 0.0)
        return;
    precise float wn = max(0.0, w - uDecrement);
    Wet[gIdx] = wn;
    if (wn > 0.0)
        return;
    precise float d = DV[gIdx] + PV[gIdx];
    DV[gIdx] = d;
    PV[gIdx] = 0.0;
}
)GLSL";

// dryNow: deposited += suspended (or dry volume += volume), source cleared.
inline constexpr const char* kSettleAll = R"GLSL(
layout(std430, binding = 3) buffer B3 { float Src[]; };
layout(std430, binding = 4) buffer B4 { float Dst[]; };
void main()
{
    cellOfInvocation();
    precise float d = Dst[gIdx] + Src[gIdx];
    Dst[gIdx] = d;
    Src[gIdx] = 0.0;
}
)GLSL";

} // namespace ug::sim::gl::glsl
