#include "KernelIsa.h"

#include "ops/KernelDispatch.h"

#include <atomic>
#include <stdexcept>

namespace ug::sim {

namespace {
std::atomic<int> g_isa{-1};
}

const char* kernelIsaName(KernelIsa isa)
{
    switch (isa) {
    case KernelIsa::Baseline:
        return "baseline";
    case KernelIsa::Avx2:
        return "avx2";
    case KernelIsa::Avx512:
        return "avx512";
    }
    return "unknown";
}

bool parseKernelIsa(const std::string& name, KernelIsa& out)
{
    for (KernelIsa i : {KernelIsa::Baseline, KernelIsa::Avx2, KernelIsa::Avx512})
        if (name == kernelIsaName(i)) {
            out = i;
            return true;
        }
    return false;
}

bool kernelIsaSupported(KernelIsa isa)
{
    switch (isa) {
    case KernelIsa::Baseline:
        return true;
#if UG_SIM_KERNEL_VARIANTS
    case KernelIsa::Avx2:
        return __builtin_cpu_supports("x86-64-v3");
    case KernelIsa::Avx512:
        return __builtin_cpu_supports("x86-64-v4");
#else
    case KernelIsa::Avx2:
    case KernelIsa::Avx512:
        return false;
#endif
    }
    return false;
}

KernelIsa bestKernelIsa()
{
    for (KernelIsa i : {KernelIsa::Avx512, KernelIsa::Avx2})
        if (kernelIsaSupported(i))
            return i;
    return KernelIsa::Baseline;
}

KernelIsa kernelIsa()
{
    int v = g_isa.load(std::memory_order_relaxed);
    if (v < 0) {
        v = int(bestKernelIsa());
        int expected = -1;
        if (!g_isa.compare_exchange_strong(expected, v, std::memory_order_relaxed))
            v = expected;
    }
    return KernelIsa(v);
}

void setKernelIsa(KernelIsa isa)
{
    if (!kernelIsaSupported(isa))
        throw std::invalid_argument(std::string("CPU kernel variant ") + kernelIsaName(isa) +
                                    " is not available on this machine or in this build");
    g_isa.store(int(isa), std::memory_order_relaxed);
}

} // namespace ug::sim
