#pragma once
// GLSL shared by every sim/gl compute kernel: the tile-major channel layout, the grid and
// "open" rules of ops/Window (inside the grid, stepped tile, not masked) and the footprint
// and tool texture of ops/FootprintSampler in double, as on the CPU.
//
// Every kernel is float32 like its CPU twin, in the same order of operations; results that
// feed later arithmetic are held in `precise` variables so the compiler neither reorders nor
// fuses them (no FMA contraction), which keeps the GPU within a few ulps of the CPU.
namespace ug::sim::gl::glsl {

// Prepended by GlContext: "#version 430", LOCAL_X / LOCAL_Y defines.
inline constexpr const char* kPrelude = R"GLSL(
layout(local_size_x = LOCAL_X, local_size_y = LOCAL_Y, local_size_z = 1) in;
uniform int uTilesX;
uniform int uTilesY;
uniform int uWidth;
uniform int uHeight;
uniform int uHasMask;
uniform int uZBase; // first list entry of this dispatch (GlContext::dispatch splits long lists)
layout(std430, binding = 0) readonly buffer ListB { int tileList[]; };
layout(std430, binding = 1) readonly buffer FlagsB { uint tileFlags[]; };
layout(std430, binding = 2) readonly buffer MaskB { float maskBuf[]; };
const ivec2 DX = ivec2(1, 0);
const ivec2 DY = ivec2(0, 1);
const uint kStepped = 1u;
const uint kRing = 2u; // stepped tiles and their neighbours (scratch fields valid there)
int tileAt(ivec2 g) { return (g.y >> 6) * uTilesX + (g.x >> 6); }
int idxOf(ivec2 g) { return tileAt(g) * 4096 + (g.y & 63) * 64 + (g.x & 63); }
bool inPadded(ivec2 g) { return g.x >= 0 && g.y >= 0 && g.x < uTilesX * 64 && g.y < uTilesY * 64; }
bool flagAt(ivec2 g, uint bit) { return inPadded(g) && (tileFlags[tileAt(g)] & bit) != 0u; }
float openAt(ivec2 g)
{
    if (!inPadded(g) || g.x >= uWidth || g.y >= uHeight)
        return 0.0;
    if ((tileFlags[tileAt(g)] & kStepped) == 0u)
        return 0.0;
    if (uHasMask != 0 && maskBuf[idxOf(g)] >= 0.5)
        return 0.0;
    return 1.0;
}
#define RD(buf, g) (inPadded(g) ? buf[idxOf(g)] : 0.0)
// The list entry of this work group in a tile-list dispatch.
int listIndex() { return uZBase + int(gl_WorkGroupID.z); }
// The cell of this invocation in a tile-list dispatch: (4, 4, tiles) groups of 16 x 16.
int gTile;
ivec2 gLocal;
ivec2 gCell;
int gIdx;
void cellOfInvocation()
{
    gTile = tileList[listIndex()];
    gLocal = ivec2(gl_WorkGroupID.xy * 16u + gl_LocalInvocationID.xy);
    gCell = ivec2((gTile % uTilesX) * 64, (gTile / uTilesX) * 64) + gLocal;
    gIdx = gTile * 4096 + gLocal.y * 64 + gLocal.x;
}
)GLSL";

// FootprintSampler::weight and toolTexture. Needs FP_BINDING defined.
inline constexpr const char* kFootprint = R"GLSL(
layout(std430, binding = FP_BINDING) readonly buffer FootprintB { float fpValues[]; };
uniform int uFpSampled;
uniform double uFpCx;
uniform double uFpCy;
uniform double uFpRadius;
uniform double uFpHard; // min(hardness, 0.999)
uniform double uFpCos;
uniform double uFpSin;
uniform double uFpStretch;
uniform double uFpCell;
uniform int uFpW;
uniform int uFpH;
double fpSample(int a, int b)
{
    if (a < 0 || b < 0 || a >= uFpW || b >= uFpH)
        return 0.0LF;
    return double(fpValues[b * uFpW + a]);
}
float fpWeight(double xMm, double yMm)
{
    precise double dx = xMm - uFpCx;
    precise double dy = yMm - uFpCy;
    if (uFpSampled != 0) {
        precise double u = (dx / uFpCell + 0.5LF * double(uFpW)) - 0.5LF;
        precise double v = (dy / uFpCell + 0.5LF * double(uFpH)) - 0.5LF;
        double fu = floor(u), fv = floor(v);
        int i = int(fu), j = int(fv);
        precise double tu = u - fu;
        precise double tv = v - fv;
        precise double top = fpSample(i, j) + (fpSample(i + 1, j) - fpSample(i, j)) * tu;
        precise double bot = fpSample(i, j + 1) + (fpSample(i + 1, j + 1) - fpSample(i, j + 1)) * tu;
        precise double r = top + (bot - top) * tv;
        return float(clamp(r, 0.0LF, 1.0LF));
    }
    precise double along = (dx * uFpCos + dy * uFpSin) / uFpStretch;
    precise double across = (-dx) * uFpSin + dy * uFpCos;
    precise double r = sqrt(along * along + across * across) / uFpRadius;
    if (r >= 1.0LF)
        return 0.0;
    if (r <= uFpHard)
        return 1.0;
    precise double t = (r - uFpHard) / (1.0LF - uFpHard);
    precise double w = 1.0LF - t * t * (3.0LF - 2.0LF * t);
    return float(w);
}
double texHash(int x, int y, uint s)
{
    uint h = (s * 0x9E3779B9u) ^ (uint(x) * 0x85EBCA6Bu) ^ (uint(y) * 0xC2B2AE35u);
    h ^= h >> 16;
    h *= 0x7FEB352Du;
    h ^= h >> 15;
    h *= 0x846CA68Bu;
    h ^= h >> 16;
    return double(h >> 8) * (1.0LF / 16777216.0LF);
}
float toolTexture(uint seed, double xMm, double yMm, double featureMm)
{
    precise double u = xMm / featureMm;
    precise double v = yMm / featureMm;
    double fu = floor(u), fv = floor(v);
    int i = int(fu), j = int(fv);
    precise double tu = u - fu;
    precise double tv = v - fv;
    tu = tu * tu * (3.0LF - 2.0LF * tu);
    tv = tv * tv * (3.0LF - 2.0LF * tv);
    double a = texHash(i, j, seed), b = texHash(i + 1, j, seed), c = texHash(i, j + 1, seed),
           d = texHash(i + 1, j + 1, seed);
    precise double top = a + (b - a) * tu;
    precise double r = top + ((c + (d - c) * tu) - top) * tv;
    return float(r);
}
)GLSL";

} // namespace ug::sim::gl::glsl
