#include "ToolKernels.h"

#include <algorithm>
#include <cmath>

namespace ug::sim::ops {

namespace {

float smoothstep(float a, float b, float x)
{
    const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// Total weight of the load, to turn slot weights into fractions of the load.
float weightSum(const PigmentLoad& load, int slots)
{
    float s = 0.0f;
    for (int k = 0; k < slots; ++k)
        s += load.weights[std::size_t(k)];
    return s;
}

void settle(const ToolTile& t, int i)
{
    for (int k = 0; k < t.slots; ++k) {
        t.deposited[k][i] += t.suspended[k][i];
        t.suspended[k][i] = 0.0f;
    }
}

void dryPaint(const ToolTile& t, int i)
{
    if (t.volume && t.dryVolume) {
        t.dryVolume[i] += t.volume[i];
        t.volume[i] = 0.0f;
    }
    settle(t, i);
}

} // namespace

float fractionOver(float f, float e)
{
    if (!(e > 0.0f))
        return 0.0f;
    if (e == 1.0f)
        return f;
    if (!(f < 1.0f))
        return 1.0f;
    if (!(f > 0.0f))
        return 0.0f;
    // ln(1 - f) = 2 atanh t, t = -f / (2 - f) (from f itself, not from the rounded 1 - f); above
    // f = 1/2, where 1 - f is exact, from (1 - f) = m 2^k, m in [0.5, 1), t = (m - 1) / (m + 1).
    // Either way t is in [-1/3, 0], summed by the series to t^15 (the next term below 1e-8).
    // Constants are floats written out exactly, and the only divisions are the two by data (a
    // shader compiler may turn a division by a constant into a multiplication by its inverse).
    constexpr float kLn2 = 0.693147182464599609375f;      // ln 2 rounded to float
    constexpr float kInvLn2 = 1.44269502162933349609375f; // 1 / ln 2 rounded to float
    float t = 0.0f, kl = 0.0f;
    if (f <= 0.5f) {
        t = -f / (2.0f - f);
    } else {
        int k = 0;
        const float m = std::frexp(1.0f - f, &k);
        t = (m - 1.0f) / (m + 1.0f);
        kl = float(k) * kLn2;
    }
    const float t2 = t * t;
    float series = 0.066666670143604278564453125f;         // 1/15
    series = series * t2 + 0.076923079788684844970703125f; // 1/13
    series = series * t2 + 0.0909090936183929443359375f;   // 1/11
    series = series * t2 + 0.111111111938953399658203125f; // 1/9
    series = series * t2 + 0.14285714924335479736328125f;  // 1/7
    series = series * t2 + 0.20000000298023223876953125f;  // 1/5
    series = series * t2 + 0.3333333432674407958984375f;   // 1/3
    series = series * t2 + 1.0f;
    const float y = e * (2.0f * t * series + kl);
    // (1 - f)^e = exp(y) = 2^n exp(r), y = n ln 2 + r with |r| <= ln 2 / 2, exp(r) - 1 by its
    // series to r^8 (the next term below 1e-9; kept apart from the 1, so that a small result keeps
    // its digits).
    const float n = std::floor(y * kInvLn2 + 0.5f);
    if (n < -120.0f)
        return 1.0f; // below the smallest normal float: nothing is left (no denormals, as on a GPU)
    const float r = y - n * kLn2;
    float p = 1.0f;
    p = 1.0f + p * r * 0.125f;                        // 1/8
    p = 1.0f + p * r * 0.14285714924335479736328125f; // 1/7
    p = 1.0f + p * r * 0.16666667163372039794921875f; // 1/6
    p = 1.0f + p * r * 0.20000000298023223876953125f; // 1/5
    p = 1.0f + p * r * 0.25f;                         // 1/4
    p = 1.0f + p * r * 0.3333333432674407958984375f;  // 1/3
    p = 1.0f + p * r * 0.5f;                          // 1/2
    const float em1 = r * p;
    return n == 0.0f ? -em1 : 1.0f - std::ldexp(1.0f + em1, int(n));
}

void applyToolTile(const ToolOp& op, const SimParams& params, const FootprintSampler& fp, const ToolTile& t,
                   ToolResult& r)
{
    const float strength = float(op.strength);
    const float wsum = weightSum(op.pigment, t.slots);
    // The rate tools' fractions per kToolRateSeconds, over the op's dt: 1 - (1 - f)^(dt / T),
    // which n ops of dt / n compound to the same as one op of dt (exactly f at dt = T).
    const float exposure = float(op.dt / kToolRateSeconds);
    const auto overDt = [exposure](float f) { return fractionOver(f, exposure); };
    // The contact tools' applications of their strength over the op (contactExposure): a
    // fraction f becomes 1 - (1 - f)^e, so that n ops of dt / n give what one op of dt gives.
    const float contact = float(contactExposure(op, t.dx));
    const auto overContact = [contact](float f) { return fractionOver(f, contact); };
    const bool impasto = !params.fluid && !params.dryMedium;
    // Rows and columns beyond the footprint's support weigh 0, so they are skipped unevaluated.
    const double support = fp.supportMm();
    for (int y = 0; y < t.h; ++y) {
        if (std::abs(t.y0Mm + y * t.dx - fp.centreY()) > support)
            continue;
        for (int x = 0; x < t.w; ++x) {
            const int i = y * kTileSize + x;
            if (t.mask && t.mask[i] >= 0.5f)
                continue;
            const double mx = t.x0Mm + x * t.dx, my = t.y0Mm + y * t.dx;
            if (std::abs(mx - fp.centreX()) > support)
                continue;
            const float f0 = fp.weight(mx, my);
            if (f0 <= 0.0f)
                continue;
            ++r.cellsTouched;
            const float h = t.height ? t.height[i] : 0.5f;
            switch (op.kind) {
            case ToolKind::Deposit: {
                if (h < float(op.drybrush))
                    break; // drybrush: the valleys stay out of reach
                const float f = f0 * float(op.pressure) * strength;
                // Towards the load, and a drier brush's pickup at half that: each worked out
                // once per cell, where it is needed (fractionOver costs some 50 operations).
                float feCached = -1.0f, fTakeCached = -1.0f;
                const auto give = [&] { return feCached >= 0.0f ? feCached : (feCached = overContact(f)); };
                const auto pick = [&] {
                    return fTakeCached >= 0.0f ? fTakeCached : (fTakeCached = overContact(f * 0.5f));
                };
                if (impasto) {
                    // Paint volume towards the brush's load, pigment at the load's mix.
                    const float target = op.pigment.amount;
                    const float pv = t.volume[i];
                    if (target > pv) {
                        const float add = (target - pv) * give();
                        t.volume[i] += add;
                        r.volumeGiven += add;
                        for (int k = 0; k < t.slots; ++k) {
                            const float g = wsum > 0.0f ? add * op.pigment.weights[std::size_t(k)] / wsum : 0.0f;
                            t.suspended[k][i] += g;
                            r.pigmentGiven[std::size_t(k)] += g;
                        }
                    } else if (pv > 0.0f) {
                        // A drier or emptier brush picks wet paint back up, pigment and all.
                        const float frac = (pv - target) / pv * pick();
                        r.volumeTaken += pv * frac;
                        t.volume[i] -= pv * frac;
                        for (int k = 0; k < t.slots; ++k) {
                            const float g = t.suspended[k][i] * frac;
                            t.suspended[k][i] -= g;
                            r.pigmentTaken[std::size_t(k)] += g;
                        }
                    }
                    if (t.wetness && t.volume[i] > 0.0f)
                        t.wetness[i] = 1.0f;
                    break;
                }
                // Water towards the brush's load: a wet brush gives, a thirsty one takes.
                if (t.water) {
                    const float ww = t.water[i];
                    const float target = float(op.water);
                    if (target > ww) {
                        const float add = (target - ww) * give();
                        t.water[i] += add;
                        r.waterGiven += add;
                    } else {
                        const float take = (ww - target) * pick();
                        t.water[i] -= take;
                        r.waterTaken += take;
                    }
                }
                // Pigment per slot towards the brush's concentration (one way per cell).
                for (int k = 0; k < t.slots; ++k) {
                    const float b = wsum > 0.0f ? op.pigment.amount * op.pigment.weights[std::size_t(k)] / wsum : 0.0f;
                    float& g = t.suspended[k][i];
                    if (b > g) {
                        const float add = (b - g) * give();
                        g += add;
                        r.pigmentGiven[std::size_t(k)] += add;
                    } else {
                        // (Nothing to pick up where the cell holds the brush's concentration,
                        // and nothing to lift where nothing settled: the same numbers without
                        // working out their fractions.)
                        const float take = g > b ? (g - b) * pick() : 0.0f;
                        g -= take;
                        r.pigmentTaken[std::size_t(k)] += take;
                        // Scrubbing lifts a little settled pigment, less for staining ones
                        // (as the paper transfer's lifting: in inverse proportion).
                        float& d = t.deposited[k][i];
                        // At most all of it: a pigment of staining below 0.05 (down to 0.01 is
                        // valid) gave a fraction above 1 and a negative deposit.
                        const float lift =
                            d > 0.0f ? d * overContact(std::min(1.0f, f * 0.05f / t.staining[k])) : 0.0f;
                        d -= lift;
                        r.pigmentTaken[std::size_t(k)] += lift;
                    }
                }
                if (t.wetness)
                    t.wetness[i] = std::max(t.wetness[i], std::min(1.0f, t.water ? t.water[i] / float(params.fullWater) : 0.0f));
                break;
            }
            case ToolKind::DryDeposit: {
                // Pressure decides how deep into the grain the stick reaches; a surface without
                // grain (glass, every height alike) takes in proportion to the pressure (the
                // grain's step at 1 - p would switch the stick on and off at half pressure).
                const float p = float(op.pressure);
                const float soft = float(params.grainSoftness);
                const float grain = t.flatPaper ? p : smoothstep(1.0f - p - soft, 1.0f - p + soft, h);
                // An amount, not a fraction: contact applications of it (the tooth's room caps it).
                const float f = f0 * strength * grain * float(params.dryAmount) * contact;
                float present = 0.0f;
                for (int k = 0; k < t.slots; ++k)
                    present += t.deposited[k][i];
                const float room = std::max(0.0f, float(params.toothCapacity) * (0.4f + 0.6f * h) - present);
                float want = 0.0f;
                for (int k = 0; k < t.slots; ++k)
                    want += wsum > 0.0f ? f * op.pigment.amount * op.pigment.weights[std::size_t(k)] / wsum : 0.0f;
                const float scale = want > room ? room / want : 1.0f;
                for (int k = 0; k < t.slots; ++k) {
                    const float add =
                        wsum > 0.0f ? scale * f * op.pigment.amount * op.pigment.weights[std::size_t(k)] / wsum : 0.0f;
                    t.deposited[k][i] += add;
                    r.pigmentGiven[std::size_t(k)] += add;
                }
                break;
            }
            case ToolKind::Absorb: {
                // Tissue and sponge: fibres make the footprint uneven.
                const float tex = 0.4f + 0.6f * toolTexture(op.seed, mx, my, 0.3);
                const float fRate = std::clamp(f0 * strength * tex, 0.0f, 1.0f);
                const float f = overDt(fRate);
                if (t.water) {
                    const float take = t.water[i] * f;
                    t.water[i] -= take;
                    r.waterTaken += take;
                }
                if (t.paperWater) {
                    const float take = t.paperWater[i] * overDt(fRate * 0.5f);
                    t.paperWater[i] -= take;
                    r.waterTaken += take;
                }
                // Wet oil paint comes away with its pigment: the same fraction of the volume
                // as of the suspended pigment, so the paint left keeps its concentration.
                if (impasto && t.volume) {
                    const float take = t.volume[i] * f;
                    t.volume[i] -= take;
                    r.volumeTaken += take;
                }
                for (int k = 0; k < t.slots; ++k) {
                    const float take = t.suspended[k][i] * f;
                    t.suspended[k][i] -= take;
                    r.pigmentTaken[std::size_t(k)] += take;
                }
                break;
            }
            case ToolKind::RemovePigment: {
                const float f = overContact(std::clamp(f0 * strength, 0.0f, 1.0f));
                for (int k = 0; k < t.slots; ++k) {
                    if (wsum > 0.0f && op.pigment.weights[std::size_t(k)] <= 0.0f)
                        continue;
                    const float tg = t.suspended[k][i] * f, td = t.deposited[k][i] * f;
                    t.suspended[k][i] -= tg;
                    t.deposited[k][i] -= td;
                    r.pigmentTaken[std::size_t(k)] += tg + td;
                }
                break;
            }
            case ToolKind::RemoveWater: {
                const float f = overDt(std::clamp(f0 * strength, 0.0f, 1.0f));
                if (t.water) {
                    const float take = t.water[i] * f;
                    t.water[i] -= take;
                    r.waterTaken += take;
                }
                if (t.paperWater) {
                    const float take = t.paperWater[i] * f;
                    t.paperWater[i] -= take;
                    r.waterTaken += take;
                }
                break;
            }
            case ToolKind::Dry: {
                const float fRate = std::clamp(f0 * strength, 0.0f, 1.0f);
                const float f = overDt(fRate);
                if (t.water) {
                    const float take = t.water[i] * f;
                    t.water[i] -= take;
                    r.waterTaken += take;
                    if (t.water[i] < float(params.wetThreshold)) {
                        r.waterTaken += t.water[i];
                        t.water[i] = 0.0f;
                        settle(t, i);
                    }
                }
                if (t.paperWater) {
                    const float take = t.paperWater[i] * f;
                    t.paperWater[i] -= take;
                    r.waterTaken += take;
                }
                if (impasto && t.wetness) {
                    // The paint's drying clock runs down in proportion to the time.
                    t.wetness[i] = std::max(0.0f, t.wetness[i] - fRate * exposure);
                    if (t.wetness[i] <= 0.0f)
                        dryPaint(t, i);
                }
                break;
            }
            case ToolKind::Wet: {
                // Spray: droplets about 0.2 mm across.
                const float drop = smoothstep(0.45f, 0.65f, toolTexture(op.seed, mx, my, 0.2));
                if (t.water) {
                    const float add = float(op.water) * f0 * strength * drop * exposure;
                    t.water[i] += add;
                    r.waterGiven += add;
                }
                break;
            }
            case ToolKind::Push:
            case ToolKind::Spatula:
                break; // transport, not pointwise: see PushTransport
            }
        }
    }
}

} // namespace ug::sim::ops
