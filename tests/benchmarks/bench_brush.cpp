// Virtual brush benchmark: tuft update (energy minimisation) and footprint rasterisation per
// input sample, for 1, 4 and 10 brushes moving at once (a mix of the presets, a stroke at
// 100 mm/s with varying pressure and tilt, 200 Hz samples, 0.2 mm cells as on a 1024-cell,
// 200 mm canvas). Goal: below 0.5 ms per brush per sample, so 200 Hz tablet input never waits.
// Prints `BENCH <name> <value> <unit>`; single-threaded (the tuft work runs on the input thread).
#include <sim/brush/BrushPreset.h>
#include <sim/brush/Tuft.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace ug::sim;
using namespace ug::sim::brush;
using Clock = std::chrono::steady_clock;

namespace {
void bench(const std::string& name, double value, const char* unit)
{
    std::printf("BENCH %s %.4g %s\n", name.c_str(), value, unit);
}

struct Figures
{
    double updateUs = 0.0, rasterUs = 0.0, worstSampleUs = 0.0, iterations = 0.0;
};

// Mean microseconds per brush per sample over `samples` samples (after a warm-up stroke).
Figures run(const std::vector<BrushPreset>& presets, int brushes, int samples, double cellMm, bool onlyPreset = false)
{
    std::vector<Tuft> tufts;
    for (int b = 0; b < brushes; ++b)
        tufts.emplace_back(presets[std::size_t(onlyPreset ? 0 : b % int(presets.size()))], 1.0);
    auto pose = [&](int b, int k) {
        const double p = 0.55 + 0.35 * std::sin(0.05 * k + b);
        return tufts[std::size_t(b)].poseFor(0.5 * k, 15.0 * b + 3.0 * std::sin(0.02 * k), p, 0.4 * std::cos(0.01 * k + b),
                                             0.2, 0.3 * b);
    };
    for (int b = 0; b < brushes; ++b)
        tufts[std::size_t(b)].reset(pose(b, 0));
    Figures f;
    double checksum = 0.0;
    const int warm = 50;
    for (int k = 1; k <= warm + samples; ++k) {
        const bool timed = k > warm;
        const auto t0 = Clock::now();
        double upd = 0.0;
        for (int b = 0; b < brushes; ++b) {
            const auto a = Clock::now();
            tufts[std::size_t(b)].update(pose(b, k), 0.005);
            upd += std::chrono::duration<double, std::micro>(Clock::now() - a).count();
            if (timed)
                f.iterations += tufts[std::size_t(b)].lastIterations();
        }
        const auto t1 = Clock::now();
        for (int b = 0; b < brushes; ++b) {
            const Footprint fp = tufts[std::size_t(b)].footprint(cellMm, 0.5 * k, 15.0 * b);
            checksum += fp.values.empty() ? 0.0 : double(fp.values[fp.values.size() / 2]);
        }
        const auto t2 = Clock::now();
        if (timed) {
            f.updateUs += upd;
            f.rasterUs += std::chrono::duration<double, std::micro>(t2 - t1).count();
            f.worstSampleUs = std::max(f.worstSampleUs, std::chrono::duration<double, std::micro>(t2 - t0).count() / brushes);
        }
    }
    std::printf("# checksum %g\n", checksum);
    f.updateUs /= double(samples) * brushes;
    f.rasterUs /= double(samples) * brushes;
    f.iterations /= double(samples) * brushes;
    return f;
}
} // namespace

int main()
{
    const std::vector<BrushPreset> all = BrushPreset::defaults();
    // Deformable presets (the knife is rigid: no solve, a cheaper case).
    const std::vector<BrushPreset> mix(all.begin(), all.begin() + 6);
    const double cell = 0.2;
    for (int n : {1, 4, 10}) {
        const Figures f = run(mix, n, 2000, cell);
        const std::string p = "brush.n" + std::to_string(n);
        bench(p + ".tuft_update", f.updateUs, "us/brush/sample");
        bench(p + ".footprint", f.rasterUs, "us/brush/sample");
        bench(p + ".per_sample", f.updateUs + f.rasterUs, "us/brush/sample");
        bench(p + ".worst_sample", f.worstSampleUs, "us/brush");
        bench(p + ".newton_iterations", f.iterations, "1/brush/sample");
    }
    for (const BrushPreset& p : all) {
        const Figures f = run({p}, 1, 1000, cell, true);
        bench("brush.preset." + p.name + ".per_sample", f.updateUs + f.rasterUs, "us/sample");
    }
    // The same stroke rasterised for a fine canvas (0.05 mm cells): the cost grows with the area.
    const Figures fine = run(mix, 1, 600, 0.05);
    bench("brush.fine005.footprint", fine.rasterUs, "us/brush/sample");
    return 0;
}
