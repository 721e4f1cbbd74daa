#pragma once
// UG_SIM_KERNEL defines a stage kernel `name` whose body is `impl`, compiled once per
// KernelIsa variant and dispatched on kernelIsa() at each call (see KernelIsa.h). Each
// variant is flattened: `impl` and everything it calls are inlined into it, so the loops
// are vectorised for that variant's instruction set.
//
//   UG_SIM_KERNEL(void, relaxDivergenceTile, (const RelaxParams& p, float* out), relaxImpl, (p, out))
//
// Files using it are built with -ffp-contract=off (sim/CMakeLists.txt): without it an AVX2
// variant could fuse a multiply and an add and round differently from the baseline.
#include "../KernelIsa.h"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && __GNUC__ >= 11
#define UG_SIM_KERNEL_VARIANTS 1
#else
#define UG_SIM_KERNEL_VARIANTS 0
#endif

#if UG_SIM_KERNEL_VARIANTS
#define UG_SIM_KERNEL(ret, name, params, impl, args)                                                                   \
    [[gnu::target("arch=x86-64-v4"), gnu::flatten]] static ret name##Avx512 params { return impl args; }               \
    [[gnu::target("arch=x86-64-v3"), gnu::flatten]] static ret name##Avx2 params { return impl args; }                 \
    [[gnu::flatten]] static ret name##Baseline params { return impl args; }                                            \
    ret name params                                                                                                    \
    {                                                                                                                  \
        switch (::ug::sim::kernelIsa()) {                                                                              \
        case ::ug::sim::KernelIsa::Avx512: return name##Avx512 args;                                                   \
        case ::ug::sim::KernelIsa::Avx2: return name##Avx2 args;                                                       \
        case ::ug::sim::KernelIsa::Baseline: break;                                                                    \
        }                                                                                                              \
        return name##Baseline args;                                                                                    \
    }
#else
#define UG_SIM_KERNEL(ret, name, params, impl, args)                                                                   \
    ret name params { return impl args; }
#endif
