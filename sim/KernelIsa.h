#pragma once
// Which instruction set the CPU stage kernels run with.
//
// Built with GCC 12 or later for baseline x86-64, the shallow-water kernels (water velocity,
// divergence relaxation, face fractions and flux transport, paper transfer) are compiled
// three times: for baseline x86-64 (SSE2), for x86-64-v3 (AVX2) and for x86-64-v4 (AVX-512),
// and each call runs the variant kernelIsa() names, by default the widest this CPU has. Every
// variant evaluates the same IEEE single-precision operations in the same order (no
// contraction into fused multiply-adds, no reassociation), so the simulation is bit-identical
// whichever runs; test_sim_transport checks it on every variant the machine can run. Other
// compilers, other CPUs and builds with -march=... have the baseline (their build's) only.
#include <string>

namespace ug::sim {

enum class KernelIsa { Baseline, Avx2, Avx512 };

const char* kernelIsaName(KernelIsa isa);                     // "baseline", "avx2", "avx512"
bool parseKernelIsa(const std::string& name, KernelIsa& out); // the names above
// Built into this program and runnable on this CPU (Baseline always is).
bool kernelIsaSupported(KernelIsa isa);
// The widest supported variant: what kernelIsa() starts as.
KernelIsa bestKernelIsa();
// The variant every kernel call uses now (thread-safe).
KernelIsa kernelIsa();
// Chooses the variant for every later kernel call, in every thread; for tests and
// benchmarks comparing variants. Throws std::invalid_argument naming the variant when it
// is not supported here.
void setKernelIsa(KernelIsa isa);

} // namespace ug::sim
