#pragma once
// UG_SIM_KERNEL defines a stage kernel `name` whose body is `impl`, compiled once per
// KernelIsa variant and dispatched on kernelIsa() at each call (see KernelIsa.h). Each
// variant is flattened: `impl` and the functions of its own file it calls (each marked
// UG_SIM_KERNEL_HELPER) are inlined into it, so the loops are vectorised for that variant's
// instruction set (a call into another file
// stays a call to baseline code: kernels that make one per cell gain nothing and are not
// made variants).
//
//   UG_SIM_KERNEL_BODY void relaxImpl(const RelaxParams& p, float* out) { ... }
//   UG_SIM_KERNEL(void, relaxDivergenceTile, (const RelaxParams& p, float* out), relaxImpl, (p, out))
//
// ug::sim is built with -ffp-contract=off (sim/CMakeLists.txt): without it an AVX2 variant
// could fuse a multiply and an add and round differently from the baseline.
#include "../KernelIsa.h"

// GCC 12 (whose __builtin_cpu_supports knows the x86-64-v3/v4 levels) on x86-64, in a build
// for baseline x86-64: a build with -march=... gets that build's code only (GCC would not
// inline its kernels into the variants).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && __GNUC__ >= 12 && !defined(__AVX__)
#define UG_SIM_KERNEL_VARIANTS 1
#else
#define UG_SIM_KERNEL_VARIANTS 0
#endif

// The kernel body: always inlined into each variant, so that a body that cannot be inlined is a
// compile error instead of every variant silently calling the baseline code.
#if UG_SIM_KERNEL_VARIANTS
#define UG_SIM_KERNEL_BODY [[gnu::always_inline]] static inline
#else
#define UG_SIM_KERNEL_BODY static
#endif

// A function of the kernel's own file that a body calls. GCC inlines a function into a
// variant only when it is always_inline (flatten alone stops at a function compiled for
// another -march), so without this the helper stays baseline code that every variant calls.
#if UG_SIM_KERNEL_VARIANTS
#define UG_SIM_KERNEL_HELPER [[gnu::always_inline]] inline
#else
#define UG_SIM_KERNEL_HELPER inline
#endif

#if UG_SIM_KERNEL_VARIANTS
#define UG_SIM_KERNEL(ret, name, params, impl, args)                                                         \
    [[gnu::target("arch=x86-64-v4"), gnu::flatten]] static ret name##Avx512 params                           \
    {                                                                                                        \
        return impl args;                                                                                    \
    }                                                                                                        \
    [[gnu::target("arch=x86-64-v3"), gnu::flatten]] static ret name##Avx2 params                             \
    {                                                                                                        \
        return impl args;                                                                                    \
    }                                                                                                        \
    [[gnu::flatten]] static ret name##Baseline params                                                        \
    {                                                                                                        \
        return impl args;                                                                                    \
    }                                                                                                        \
    ret name params                                                                                          \
    {                                                                                                        \
        switch (::ug::sim::kernelIsa()) {                                                                    \
        case ::ug::sim::KernelIsa::Avx512:                                                                   \
            return name##Avx512 args;                                                                        \
        case ::ug::sim::KernelIsa::Avx2:                                                                     \
            return name##Avx2 args;                                                                          \
        case ::ug::sim::KernelIsa::Baseline:                                                                 \
            break;                                                                                           \
        }                                                                                                    \
        return name##Baseline args;                                                                          \
    }
#else
#define UG_SIM_KERNEL(ret, name, params, impl, args)                                                         \
    ret name params                                                                                          \
    {                                                                                                        \
        return impl args;                                                                                    \
    }
#endif
