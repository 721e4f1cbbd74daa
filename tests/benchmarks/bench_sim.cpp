// CPU simulator benchmark: steps per second of a fully wet watercolour canvas and of a
// single-finger push on an otherwise dry canvas, bytes moved per step, and the machine's
// memory bandwidth measured here with a copy kernel. Prints `BENCH <name> <value> <unit>`.
//
//   bench_sim [THREADS [ONLY [KERNELS]]]
// THREADS 0 = one per core; ONLY runs just the cases whose name contains it ("wet1024",
// "pushwc512"; the wet cases then run four times as many steps); KERNELS picks the variant
// (baseline, avx2, avx512).
#include <sim/CpuStepper.h>
#include <sim/CurtisPalette.h>
#include <sim/KernelIsa.h>
#include <sim/LayerSetup.h>
#include <sim/ThreadPool.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace ug::sim;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double>(b - a).count();
}

void bench(const char* name, double value, const char* unit)
{
    std::printf("BENCH %s %.4g %s\n", name, value, unit);
}

// Bytes read + written per second by a multi-threaded memcpy of 256 MiB.
double copyBandwidth(ThreadPool& pool)
{
    const std::size_t n = std::size_t(64) << 20; // floats
    std::vector<float> a(n, 1.0f), b(n, 0.0f);
    const int parts = pool.threadCount() * 4;
    double best = 0.0;
    for (int rep = 0; rep < 5; ++rep) {
        const auto t0 = Clock::now();
        pool.parallelFor(parts, [&](int i) {
            const std::size_t lo = n * std::size_t(i) / std::size_t(parts),
                              hi = n * std::size_t(i + 1) / std::size_t(parts);
            std::memcpy(b.data() + lo, a.data() + lo, (hi - lo) * sizeof(float));
        });
        const double s = seconds(t0, Clock::now());
        best = std::max(best, 2.0 * double(n) * sizeof(float) / s);
    }
    std::printf("# copy check %f\n", double(b[n / 2]));
    return best;
}

LayerSetup makeSetup(int n, Medium m, Substrate s)
{
    const double cell = 0.2; // mm: a 2048^2 canvas is 41 cm across
    const CanvasGeometry g{n, n, n * cell, n * cell};
    LayerSetup l = LayerSetup::make(
        g, m, s, 1, {*CurtisPalette::find("Indian Red"), *CurtisPalette::find("Cerulean Blue")});
    return l;
}

} // namespace

int main(int argc, char** argv)
{
    const int threads = argc > 1 ? std::atoi(argv[1]) : 0;
    // Optional second argument: run only the cases whose name contains it ("wet1024").
    const std::string only = argc > 2 ? argv[2] : "";
    auto wanted = [&](const char* tag, int n) {
        return only.empty() || (tag + std::to_string(n)).find(only) != std::string::npos;
    };
    ThreadPool pool(threads);
    std::printf("# threads %d\n", pool.threadCount());
    // Optional third argument: the kernel variant (baseline, avx2, avx512; default the widest
    // this CPU runs).
    if (argc > 3) {
        KernelIsa isa;
        if (!parseKernelIsa(argv[3], isa) || !kernelIsaSupported(isa)) {
            std::fprintf(stderr, "bench_sim: kernel variant '%s' is unknown or not supported here\n",
                         argv[3]);
            return 2;
        }
        setKernelIsa(isa);
    }
    std::printf("# kernels %s\n", kernelIsaName(kernelIsa()));
    const double bw = copyBandwidth(pool);
    bench("sim.cpu.memory.copy_bandwidth", bw / 1e9, "GB/s");

    double perCellWet[4] = {}, perCellPush[4] = {};
    const int sizes[4] = {256, 512, 1024, 2048};
    for (int si = 0; si < 4; ++si) {
        const int n = sizes[si];
        // Fully wet watercolour wash on cold-press paper, with gently varying water and pigment.
        if (wanted("wet", n)) {
            LayerSetup l = makeSetup(n, Medium::Watercolour, Substrate::ColdPress);
            l.drying.paused = true; // keep it fully wet for the whole run
            CpuStepper st(l, threads);
            CanvasState s(n, n, 2);
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) {
                    s.set(Channel::Water, x, y,
                          0.2f + 0.02f * float(std::sin(x * 0.05) * std::cos(y * 0.07)));
                    s.grid().set(CanvasState::suspendedChannel(0), x, y,
                                 0.3f + 0.1f * float(std::sin(y * 0.03)));
                    s.grid().set(CanvasState::suspendedChannel(1), x, y, 0.2f);
                }
            st.setState(s);
            const double dt = 1.0 / 30;
            st.step(dt);
            const int steps = (n <= 512 ? 40 : n == 1024 ? 12 : 6) * (only.empty() ? 1 : 4);
            double bytes = 0.0;
            int substeps = 0;
            const auto t0 = Clock::now();
            for (int i = 0; i < steps; ++i) {
                st.step(dt);
                bytes += st.lastStats().bytesMoved;
                substeps = st.lastStats().substeps;
            }
            const double sec = seconds(t0, Clock::now());
            const double sps = steps / sec, bps = bytes / steps;
            const int active = st.lastStats().steppedTiles * kTileCells;
            char name[128];
            std::snprintf(name, sizeof name, "sim.cpu.wet%d.steps_per_s", n);
            bench(name, sps, "1/s");
            std::snprintf(name, sizeof name, "sim.cpu.wet%d.substeps", n);
            bench(name, substeps, "1");
            std::snprintf(name, sizeof name, "sim.cpu.wet%d.bytes_per_step", n);
            bench(name, bps, "B");
            std::snprintf(name, sizeof name, "sim.cpu.wet%d.bandwidth_ratio", n);
            bench(name, bps * sps / bw, "1");
            perCellWet[si] = sec / steps / active * 1e9;
            std::snprintf(name, sizeof name, "sim.cpu.wet%d.ns_per_active_cell", n);
            bench(name, perCellWet[si], "ns");
        }
        // One finger circling in wet oil paint (impasto) on a canvas whose paint is dry
        // everywhere else: only the finger's tiles are stepped. `pushwc` does the same in a
        // wet watercolour patch (finger push plus the wet patch's shallow-water step).
        for (int variant = 0; variant < 2; ++variant) {
            const bool oil = variant == 0;
            if (!wanted(oil ? "push" : "pushwc", n))
                continue;
            LayerSetup l = makeSetup(n, oil ? Medium::Impasto : Medium::Watercolour, Substrate::Glass);
            CpuStepper st(l, threads);
            CanvasState s(n, n, 2);
            s.grid().fill(CanvasState::depositedChannel(0), 0.3f);
            s.grid().fill(CanvasState::depositedChannel(1), 0.1f);
            if (oil)
                s.grid().fill(int(Channel::DryVolume), 0.2f);
            // A wet patch in the middle, where the finger works.
            const double c = n * 0.2 / 2;
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) {
                    const double dx = (x + 0.5) * 0.2 - c, dy = (y + 0.5) * 0.2 - c;
                    if (dx * dx + dy * dy >= 64.0)
                        continue;
                    if (oil) {
                        s.set(Channel::PaintVolume, x, y, 0.5f);
                        s.set(Channel::Wetness, x, y, 1.0f);
                        s.grid().set(CanvasState::suspendedChannel(0), x, y, 0.5f);
                    } else {
                        s.set(Channel::Water, x, y, 0.2f);
                    }
                }
            st.setState(s); // (was missing: the pushes ran on an empty canvas)
            const double dt = 1.0 / 60, speed = 60.0, r = 5.0;
            auto finger = [&](int i) {
                const double a = i * speed * dt / r;
                ToolOp op;
                op.kind = ToolKind::Push;
                op.x = c + r * std::cos(a);
                op.y = c + r * std::sin(a);
                op.vx = -speed * std::sin(a);
                op.vy = speed * std::cos(a);
                op.radius = 4.0;
                op.hardness = 0.6;
                op.dt = dt;
                return op;
            };
            for (int i = 0; i < 5; ++i) {
                st.apply(finger(i));
                st.step(dt);
            }
            const int steps = 60;
            double tiles = 0.0;
            const auto t0 = Clock::now();
            for (int i = 5; i < 5 + steps; ++i) {
                st.apply(finger(i));
                st.step(dt);
                tiles += st.lastStats().steppedTiles;
            }
            const double sec = seconds(t0, Clock::now());
            char name[128];
            const char* tag = oil ? "push" : "pushwc";
            std::snprintf(name, sizeof name, "sim.cpu.%s%d.steps_per_s", tag, n);
            bench(name, steps / sec, "1/s");
            std::snprintf(name, sizeof name, "sim.cpu.%s%d.stepped_tiles", tag, n);
            bench(name, tiles / steps, "1");
            const double perCell = sec / steps / (std::max(1.0, tiles / steps) * kTileCells) * 1e9;
            if (oil)
                perCellPush[si] = perCell;
            std::snprintf(name, sizeof name, "sim.cpu.%s%d.ns_per_stepped_cell", tag, n);
            bench(name, perCell, "ns");
        }
    }
    auto flatness = [](const double* v) { return *std::max_element(v, v + 4) / *std::min_element(v, v + 4); };
    if (only.empty()) {
        bench("sim.cpu.wet.cost_per_cell_max_over_min", flatness(perCellWet), "1");
        bench("sim.cpu.push.cost_per_cell_max_over_min", flatness(perCellPush), "1");
    }
    return 0;
}
