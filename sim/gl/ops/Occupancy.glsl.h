#pragma once
// GL twin of the per-tile bookkeeping of CpuStepper: which tiles hold anything in a channel
// (CPU: non-empty planes) and the per-tile maxima the substep count is computed from.
// One work group of 256 per listed tile; max and "or" are order-free, so deterministic.
namespace ug::sim::gl::glsl {

inline constexpr const char* kOccupancy = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float A[]; };
layout(std430, binding = 4) readonly buffer B4 { float B[]; };
layout(std430, binding = 5) writeonly buffer B5 { float outMax[]; };
layout(std430, binding = 6) writeonly buffer B6 { uint outNonZero[]; };
uniform int uMode;   // 0: max A, A != 0; 1: max |A| + |B|, A or B != 0; 2: A or B != 0
uniform int uOffset; // into the output arrays
shared float sMax[256];
shared uint sNz[256];
void main()
{
    int li = listIndex();
    int tile = tileList[li];
    uint lid = gl_LocalInvocationID.x;
    int base = tile * 4096;
    float m = 0.0;
    uint nz = 0u;
    for (int i = int(lid); i < 4096; i += 256) {
        float a = A[base + i];
        if (uMode == 0) {
            m = max(m, a);
            nz |= a != 0.0 ? 1u : 0u;
        } else {
            float b = B[base + i];
            if (uMode == 1) {
                precise float s = abs(a) + abs(b);
                m = max(m, s);
            }
            nz |= (a != 0.0 || b != 0.0) ? 1u : 0u;
        }
    }
    sMax[lid] = m;
    sNz[lid] = nz;
    barrier();
    for (uint s = 128u; s > 0u; s >>= 1) {
        if (lid < s) {
            sMax[lid] = max(sMax[lid], sMax[lid + s]);
            sNz[lid] |= sNz[lid + s];
        }
        barrier();
    }
    if (lid == 0u) {
        outMax[uOffset + li] = sMax[0];
        outNonZero[uOffset + li] = sNz[0];
    }
}
)GLSL";

// Sums of one plane per listed tile, in cell order in double (CpuStepper::dryNow's order).
inline constexpr const char* kPlaneSum = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float A[]; };
layout(std430, binding = 4) writeonly buffer B4 { double outSum[]; };
uniform int uCount;
void main()
{
    int li = int(gl_GlobalInvocationID.x);
    if (li >= uCount)
        return;
    int base = tileList[li] * 4096;
    precise double s = 0.0LF;
    for (int i = 0; i < 4096; ++i)
        s = s + double(A[base + i]);
    outSum[li] = s;
}
)GLSL";

} // namespace ug::sim::gl::glsl
