// GL backend benchmark, next to the CPU reference in the same run: steps per second of a
// fully wet watercolour canvas (1024^2, 2048^2) and the time of a single-finger push step
// in impasto (one finger in wet oil paint on an otherwise dry 2048^2 canvas), plus what a
// frame switch uploads. Prints the GL device, then `BENCH <name> <value> <unit>` lines.
//
// Usage: bench_gl [seconds per figure (default 3)] [sizes...]; run under xvfb-run -a.
#include <sim/CpuStepper.h>
#include <sim/CurtisPalette.h>
#include <sim/LayerSetup.h>
#include <sim/ThreadPool.h>
#include <sim/gl/GlBackend.h>
#include <sim/gl/GlStepper.h>

#include <QGuiApplication>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

using namespace ug::sim;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
void bench(const std::string& name, double value, const char* unit)
{
    std::printf("BENCH %s %.4g %s\n", name.c_str(), value, unit);
    std::fflush(stdout);
}

LayerSetup makeSetup(int n, Medium m, Substrate s)
{
    const double cell = 0.2;
    const CanvasGeometry g{n, n, n * cell, n * cell};
    return LayerSetup::make(g, m, s, 1, {*CurtisPalette::find("Indian Red"), *CurtisPalette::find("Cerulean Blue")});
}

CanvasState wetState(int n)
{
    CanvasState s(n, n, 2);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            s.set(Channel::Water, x, y, 0.2f + 0.02f * float(std::sin(x * 0.05) * std::cos(y * 0.07)));
            s.grid().set(CanvasState::suspendedChannel(0), x, y, 0.3f + 0.1f * float(std::sin(y * 0.03)));
            s.grid().set(CanvasState::suspendedChannel(1), x, y, 0.2f);
        }
    return s;
}

// Runs `one` at least once and until `budget` seconds have passed (at most maxIter); returns
// seconds per iteration. `sync` waits for the device before the clock stops.
double timeIt(double budget, int maxIter, const std::function<void(int)>& one, const std::function<void()>& sync)
{
    one(0); // warm-up (programs compiled, buffers allocated)
    sync();
    const auto t0 = Clock::now();
    int i = 0;
    while (i < maxIter) {
        one(i + 1);
        ++i;
        if (seconds(t0, Clock::now()) >= budget)
            break;
    }
    sync();
    return seconds(t0, Clock::now()) / i;
}

} // namespace

int main(int argc, char** argv)
{
    QGuiApplication app(argc, argv);
    const double budget = argc > 1 ? std::atof(argv[1]) : 3.0;
    std::vector<int> sizes;
    for (int i = 2; i < argc; ++i)
        sizes.push_back(std::atoi(argv[i]));
    if (sizes.empty())
        sizes = {1024, 2048};
    std::string why;
    if (!gl::glBackendAvailable(&why)) {
        std::fprintf(stderr, "bench_gl: GL backend unavailable: %s\n", why.c_str());
        return 1;
    }
    std::printf("# GL_RENDERER %s\n# GL_VERSION %s\n", gl::glRenderer().c_str(), gl::glVersion().c_str());
    std::printf("# CPU reference threads %d\n", ThreadPool(0).threadCount());

    for (int n : sizes) {
        const std::string tag = std::to_string(n);
        LayerSetup l = makeSetup(n, Medium::Watercolour, Substrate::ColdPress);
        l.drying.paused = true;
        const CanvasState s0 = wetState(n);
        const double dt = 1.0 / 30;
        {
            CpuStepper cpu(l, 0);
            cpu.setState(s0);
            const double sec = timeIt(budget, 50, [&](int) { cpu.step(dt); }, [] {});
            bench("sim.cpu.wet" + tag + ".steps_per_s", 1.0 / sec, "1/s");
            bench("sim.cpu.wet" + tag + ".substeps", cpu.lastStats().substeps, "1");
        }
        {
            gl::GlStepper st(l);
            st.resetTransferStats();
            const auto u0 = Clock::now();
            st.setState(s0);
            st.finish();
            const double up = seconds(u0, Clock::now());
            bench("sim.gl.wet" + tag + ".upload_ms", up * 1e3, "ms");
            bench("sim.gl.wet" + tag + ".upload_bytes", st.transferStats().bytesUploaded, "B");
            const double sec = timeIt(budget, 500, [&](int) { st.step(dt); }, [&] { st.finish(); });
            bench("sim.gl.wet" + tag + ".steps_per_s", 1.0 / sec, "1/s");
            bench("sim.gl.wet" + tag + ".substeps", st.lastStats().substeps, "1");
            // Frame switch after stepping: download the changed planes, re-upload the old frame.
            st.resetTransferStats();
            const auto d0 = Clock::now();
            const CanvasState after = st.state();
            const double down = seconds(d0, Clock::now());
            bench("sim.gl.wet" + tag + ".download_ms", down * 1e3, "ms");
            bench("sim.gl.wet" + tag + ".download_bytes", st.transferStats().bytesDownloaded, "B");
            st.resetTransferStats();
            st.setState(after); // unchanged: nothing moves
            bench("sim.gl.wet" + tag + ".same_state_upload_bytes", st.transferStats().bytesUploaded, "B");
        }

        // One finger circling in wet oil paint on a canvas that is dry everywhere else.
        LayerSetup lo = makeSetup(n, Medium::Impasto, Substrate::Glass);
        CanvasState so(n, n, 2);
        so.grid().fill(CanvasState::depositedChannel(0), 0.3f);
        so.grid().fill(CanvasState::depositedChannel(1), 0.1f);
        so.grid().fill(int(Channel::DryVolume), 0.2f);
        const double c = n * 0.2 / 2;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const double dx = (x + 0.5) * 0.2 - c, dy = (y + 0.5) * 0.2 - c;
                if (dx * dx + dy * dy >= 64.0)
                    continue;
                so.set(Channel::PaintVolume, x, y, 0.5f);
                so.set(Channel::Wetness, x, y, 1.0f);
                so.grid().set(CanvasState::suspendedChannel(0), x, y, 0.5f);
            }
        const double pdt = 1.0 / 60, speed = 60.0, r = 5.0;
        auto finger = [&](int i) {
            const double a = i * speed * pdt / r;
            ToolOp op;
            op.kind = ToolKind::Push;
            op.x = c + r * std::cos(a);
            op.y = c + r * std::sin(a);
            op.vx = -speed * std::sin(a);
            op.vy = speed * std::cos(a);
            op.radius = 4.0;
            op.hardness = 0.6;
            op.dt = pdt;
            return op;
        };
        {
            CpuStepper cpu(lo, 0);
            cpu.setState(so);
            const double sec = timeIt(budget, 200, [&](int i) {
                cpu.apply(finger(i));
                cpu.step(pdt);
            }, [] {});
            bench("sim.cpu.push" + tag + ".ms_per_step", sec * 1e3, "ms");
        }
        {
            gl::GlStepper st(lo);
            st.setState(so);
            const double sec = timeIt(budget, 1000, [&](int i) {
                st.apply(finger(i));
                st.step(pdt);
            }, [&] { st.finish(); });
            bench("sim.gl.push" + tag + ".ms_per_step", sec * 1e3, "ms");
            bench("sim.gl.push" + tag + ".stepped_tiles", st.lastStats().steppedTiles, "1");
        }
    }
    return 0;
}
