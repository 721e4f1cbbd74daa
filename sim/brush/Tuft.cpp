#include "Tuft.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ug::sim::brush {

namespace {
constexpr double kMaxTilt = 1.3;       // rad: steeper handles are treated as this steep
constexpr double kStretchRatio = 400.0; // stretch vs bending stiffness: bristles barely extend
constexpr double kDampingRatio = 0.02;  // proximal damping vs the tip stiffness
constexpr double kSquashRatio = 3.0;  // bundle squash stiffness per node vs the tip stiffness
constexpr double kRegularSpeed = 3.0;   // mm/s below which friction is viscous, not Coulomb
constexpr double kLightTouch = 0.02;    // the tip sinks this fraction of the length at pressure 0
constexpr int kMaxNewton = 16;
// The handle moves at most this many segments per solve: a fast sample is solved in as many
// substeps (at most kMaxSubsteps), each from the shape the one before left, so that the tuft
// follows a quick stroke instead of losing the glass when one solve cannot catch up with it.
constexpr double kSubstepSegments = 0.5;
constexpr int kMaxSubsteps = 64;
// The proximal damping is viscous: its weight per solve is m_damping x kDampingSeconds / dt, so
// a tuft trails as far at any sample rate (and as it did at 60 Hz, when it was per sample).
constexpr double kDampingSeconds = 1.0 / 60.0;
constexpr double kTolerance = 1e-4; // stop when no node moved more than this x the length
constexpr int kMaxHalvings = 20;
constexpr double kJointOverlap = 0.35; // end extent of a contact piece where the next one goes on, x its width
constexpr int kBand = 8; // dof coupling of the spine: nodes i +- 2, 3 dof each

double clamp01(double v)
{
    return std::clamp(v, 0.0, 1.0);
}

// Dense symmetric storage, band-limited Cholesky: solves H x = b in place (x = b on entry).
bool solveBanded(std::vector<double>& h, int n, std::vector<double>& x)
{
    auto at = [&](int i, int j) -> double& { return h[std::size_t(i) * std::size_t(n) + std::size_t(j)]; };
    for (int j = 0; j < n; ++j) {
        double d = at(j, j);
        for (int k = std::max(0, j - kBand); k < j; ++k)
            d -= at(j, k) * at(j, k);
        if (!(d > 0.0))
            return false;
        const double l = std::sqrt(d);
        at(j, j) = l;
        for (int i = j + 1; i <= std::min(n - 1, j + kBand); ++i) {
            double s = at(i, j);
            for (int k = std::max(0, i - kBand); k < j; ++k)
                s -= at(i, k) * at(j, k);
            at(i, j) = s / l;
        }
    }
    for (int i = 0; i < n; ++i) {
        double s = x[std::size_t(i)];
        for (int k = std::max(0, i - kBand); k < i; ++k)
            s -= at(i, k) * x[std::size_t(k)];
        x[std::size_t(i)] = s / at(i, i);
    }
    for (int i = n - 1; i >= 0; --i) {
        double s = x[std::size_t(i)];
        for (int k = i + 1; k <= std::min(n - 1, i + kBand); ++k)
            s -= at(k, i) * x[std::size_t(k)];
        x[std::size_t(i)] = s / at(i, i);
    }
    return true;
}

double comp(const Vec3& v, int c)
{
    return c == 0 ? v.x : (c == 1 ? v.y : v.z);
}
} // namespace

Tuft::Tuft(const BrushPreset& preset, double scale) : m_preset(preset)
{
    m_preset.validate();
    if (!std::isfinite(scale) || scale <= 0.0 || scale > 100.0) {
        std::ostringstream s;
        s << "brush scale must be in (0, 100], got " << scale;
        throw std::invalid_argument(s.str());
    }
    m_preset.lengthMm *= scale;
    m_preset.widthMm *= scale;
    m_preset.thicknessMm *= scale;
    m_n = m_preset.segments;
    const double L = m_preset.lengthMm;
    m_seg = L / m_n;
    const double B = m_preset.stiffness;
    m_bendK = B / (m_seg * m_seg * m_seg);
    m_stretchK = kStretchRatio * m_bendK;
    m_damping = kDampingRatio * 3.0 * B / (L * L * L);
    m_squashK = kSquashRatio * 3.0 * B / (L * L * L);
    m_nodes.assign(std::size_t(m_n + 1), Vec3{});
    m_prev = m_nodes;
    m_contactPrev.assign(std::size_t(m_n + 1), 0.0);
    m_frictionPrev.assign(std::size_t(m_n + 1), 0.0);
    m_radius.assign(std::size_t(m_n + 1), 0.0);
    for (int i = 0; i <= m_n; ++i)
        m_radius[std::size_t(i)] = std::max(0.01, 0.5 * m_preset.thicknessMm * thinProfile(double(i) / m_n));
    m_tx.assign(std::size_t(m_n + 1), 1.0);
    m_ty.assign(std::size_t(m_n + 1), 0.0);
    m_restKappa.assign(std::size_t(m_n), Vec3{});
    m_bendW.assign(std::size_t(m_n), 0.0);
    for (int j = 0; j < m_n; ++j) {
        // A bundle is as stiff as it has bristles: its cross-section, width x thickness.
        const double s = double(j) / m_n;
        m_bendW[std::size_t(j)] = m_bendK * std::clamp(std::min(1.0, profile(s)) * thinProfile(s), 0.02, 1.0);
    }
}

double Tuft::profile(double s) const
{
    return std::max(0.05, 1.0 - m_preset.taper * std::pow(clamp01(s), m_preset.tipShape));
}

double Tuft::thinProfile(double s) const
{
    return std::min(1.0, profile(s)) * (1.0 - m_preset.chisel * clamp01(s));
}

void Tuft::frame(const HandlePose& pose, Vec3& root, Vec3& axis, Vec3& wide) const
{
    const double tx = std::clamp(pose.tiltX, -kMaxTilt, kMaxTilt);
    const double ty = std::clamp(pose.tiltY, -kMaxTilt, kMaxTilt);
    // The top of the handle leans towards +tilt, so the tuft points the other way, down.
    axis = Vec3{-std::tan(tx), -std::tan(ty), -1.0}.normalized();
    double lx = -axis.x, ly = -axis.y;
    const double lean = std::hypot(lx, ly);
    // Steeper than kMaxTilt overall: lean direction kept, angle clamped.
    if (std::atan2(lean, -axis.z) > kMaxTilt) {
        lx /= lean;
        ly /= lean;
        axis = Vec3{-lx * std::sin(kMaxTilt), -ly * std::sin(kMaxTilt), -std::cos(kMaxTilt)};
    }
    const double reach = std::max(0.0, pose.height) / -axis.z;
    root = Vec3{pose.x, pose.y, 0.0} - axis * reach;
    const Vec3 w0{std::cos(pose.rotation), std::sin(pose.rotation), 0.0};
    wide = (w0 - axis * w0.dot(axis)).normalized(Vec3{1.0, 0.0, 0.0});
}

void Tuft::restShape(const HandlePose& pose, std::vector<Vec3>& out) const
{
    Vec3 root, axis, wide;
    frame(pose, root, axis, wide);
    const Vec3 thin = axis.cross(wide);
    out.resize(std::size_t(m_n + 1));
    out[0] = root;
    for (int k = 1; k <= m_n; ++k) {
        const double th = m_preset.restCurve * (k - 0.5) / m_n;
        out[std::size_t(k)] = out[std::size_t(k - 1)] + (axis * std::cos(th) + thin * std::sin(th)) * m_seg;
    }
}

HandlePose Tuft::poseFor(double x, double y, double pressure, double tiltX, double tiltY, double rotation) const
{
    // Out of [0, 1] is clamped; NaN is refused like a bad pose field (it used to press fully).
    if (!std::isfinite(pressure)) {
        std::ostringstream s;
        s << "brush pose pressure must be finite, got " << pressure;
        throw std::invalid_argument(s.str());
    }
    HandlePose p;
    p.x = x;
    p.y = y;
    p.tiltX = tiltX;
    p.tiltY = tiltY;
    p.rotation = rotation;
    p.height = 1.0; // frame() needs some height; only the axis is used below
    Vec3 root, axis, wide;
    frame(p, root, axis, wide);
    // Reach of the rest shape along the axis (its set bends it a little off the axis).
    double reach = 0.0;
    for (int k = 1; k <= m_n; ++k)
        reach += m_seg * std::cos(m_preset.restCurve * (k - 0.5) / m_n);
    const double along = reach - m_preset.lengthMm * (kLightTouch + m_preset.pressDepth * clamp01(pressure));
    p.height = std::max(0.0, along) * -axis.z;
    return p;
}

double Tuft::compression() const
{
    Vec3 root, axis, wide;
    frame(m_pose, root, axis, wide);
    double reach = 0.0;
    for (int k = 1; k <= m_n; ++k)
        reach += m_seg * std::cos(m_preset.restCurve * (k - 0.5) / m_n);
    const double along = std::max(0.0, m_pose.height) / -axis.z;
    const double depth = reach - along - kLightTouch * m_preset.lengthMm;
    if (m_preset.pressDepth <= 0.0)
        return 0.0;
    return clamp01(depth / (m_preset.pressDepth * m_preset.lengthMm));
}

double Tuft::contactWeightAt(int node, double z) const
{
    const double r = m_radius[std::size_t(node)];
    return clamp01(4.0 * (r - z) / r);
}

double Tuft::contactWeight(int node) const
{
    return contactWeightAt(node, m_nodes[std::size_t(node)].z);
}

bool Tuft::inContact() const
{
    for (int i = 0; i <= m_n; ++i)
        if (contactWeight(i) > 0.0)
            return true;
    return false;
}

namespace {
// Positions within 1e6 mm, heights within [0, 1e5] mm (the longest preset, 200 mm, at the
// largest scale, 100, reaches 2e4), angles within +-1e3 rad: anything else is a caller's bad
// sample, refused before it reaches the solver (a NaN pose used to give a contact with an empty
// footprint).
void checkPose(const HandlePose& pose)
{
    const auto bad = [](const char* field, double v, const char* want) {
        std::ostringstream s;
        s << "brush pose " << field << " must be " << want << ", got " << v;
        throw std::invalid_argument(s.str());
    };
    for (const auto& [field, v] : {std::pair{"x", pose.x}, std::pair{"y", pose.y}})
        if (!(std::abs(v) <= 1e6))
            bad(field, v, "finite, within 1e6 mm");
    if (!(pose.height >= 0.0 && pose.height <= 1e5))
        bad("height", pose.height, "in [0, 1e5] mm");
    for (const auto& [field, v] : {std::pair{"tiltX", pose.tiltX}, std::pair{"tiltY", pose.tiltY},
                                   std::pair{"rotation", pose.rotation}})
        if (!(std::abs(v) <= 1e3))
            bad(field, v, "finite, within 1e3 rad");
}
} // namespace

void Tuft::reset(const HandlePose& pose)
{
    checkPose(pose);
    restShape(pose, m_nodes);
    if (!m_preset.rigid)
        for (Vec3& p : m_nodes)
            p.z = std::max(0.0, p.z);
    m_prev = m_nodes;
    m_started = true;
    prepare(pose, 1e-4, kDampingSeconds);
    // Settling into a fresh contact: no friction yet, the tuft finds its shape.
    if (!m_preset.rigid)
        for (int k = 0; k < 4; ++k) {
            std::fill(m_frictionPrev.begin(), m_frictionPrev.end(), 0.0);
            solve();
            m_prev = m_nodes;
        }
    m_prev = m_nodes;
    std::fill(m_contactPrev.begin(), m_contactPrev.end(), 0.0);
    m_steps.assign(1, pieces());
    m_lastIterations = 0;
}

void Tuft::prepare(const HandlePose& pose, double dt, double dampingDt)
{
    m_pose = pose;
    m_dampingNow = m_damping * kDampingSeconds / std::max(dampingDt, 1e-4);
    frame(pose, m_root, m_axis, m_wide);
    std::vector<Vec3> rest;
    restShape(pose, rest);
    m_ghost = m_root - m_axis * m_seg;
    for (int j = 0; j < m_n; ++j) {
        const Vec3 before = j == 0 ? m_ghost : rest[std::size_t(j - 1)];
        m_restKappa[std::size_t(j)] = rest[std::size_t(j + 1)] - rest[std::size_t(j)] * 2.0 + before;
    }
    for (int i = 0; i <= m_n; ++i) {
        const double zp = m_prev[std::size_t(i)].z;
        m_contactPrev[std::size_t(i)] = contactWeightAt(i, zp);
        // Coulomb: the squashed bundle's push on the glass times the friction coefficient.
        m_frictionPrev[std::size_t(i)] = m_preset.friction * m_squashK * std::max(0.0, m_radius[std::size_t(i)] - zp);
        const Vec3 seg = i == 0 ? m_prev[1] - m_prev[0] : m_prev[std::size_t(i)] - m_prev[std::size_t(i - 1)];
        double tx = seg.x, ty = seg.y;
        double l = std::hypot(tx, ty);
        if (l < 1e-9) {
            tx = m_axis.x;
            ty = m_axis.y;
            l = std::hypot(tx, ty);
        }
        if (l < 1e-9) {
            tx = 1.0;
            ty = 0.0;
            l = 1.0;
        }
        m_tx[std::size_t(i)] = tx / l;
        m_ty[std::size_t(i)] = ty / l;
    }
    m_eps = std::max(1e-6, kRegularSpeed * std::max(dt, 1e-4));
    m_nodes[0] = m_root;
}

void Tuft::update(const HandlePose& pose, double dt)
{
    checkPose(pose);
    if (!(dt >= 0.0 && dt <= 1e4)) {
        std::ostringstream s;
        s << "brush update dt must be in [0, 1e4] s, got " << dt;
        throw std::invalid_argument(s.str());
    }
    if (!m_started) {
        reset(pose);
        return;
    }
    // How far the handle goes: its point on the glass and its root (which a change of tilt,
    // height or rotation moves too).
    const HandlePose from = m_pose;
    Vec3 r0, a0, w0, r1, a1, w1;
    frame(from, r0, a0, w0);
    frame(pose, r1, a1, w1);
    const double travel = std::max(std::hypot(pose.x - from.x, pose.y - from.y), (r1 - r0).length());
    const int k = int(std::clamp(std::ceil(travel / (kSubstepSegments * m_seg)), 1.0, double(kMaxSubsteps)));
    // The shortest way round for the rotation (a tablet's barrel angle wraps at 360 degrees).
    const double twoPi = 2.0 * 3.14159265358979323846;
    const double turn = std::remainder(pose.rotation - from.rotation, twoPi);
    m_steps.clear();
    m_lastIterations = 0;
    int iterations = 0;
    for (int i = 1; i <= k; ++i) {
        HandlePose sub = pose;
        if (i < k) {
            const double f = double(i) / k;
            sub.x = from.x + (pose.x - from.x) * f;
            sub.y = from.y + (pose.y - from.y) * f;
            sub.height = from.height + (pose.height - from.height) * f;
            sub.tiltX = from.tiltX + (pose.tiltX - from.tiltX) * f;
            sub.tiltY = from.tiltY + (pose.tiltY - from.tiltY) * f;
            sub.rotation = from.rotation + turn * f;
        }
        m_prev = m_nodes;
        prepare(sub, dt / k, dt / k);
        if (m_preset.rigid)
            restShape(sub, m_nodes);
        else {
            solve();
            iterations += m_lastIterations;
        }
        m_steps.push_back(pieces());
    }
    m_lastIterations = iterations;
}

double Tuft::elastic(const std::vector<Vec3>& x) const
{
    double e = 0.0;
    for (int s = 1; s <= m_n; ++s) {
        const double d = (x[std::size_t(s)] - x[std::size_t(s - 1)]).length() - m_seg;
        e += 0.5 * m_stretchK * d * d;
    }
    const double an = m_preset.flatStiffness - 1.0;
    for (int j = 0; j < m_n; ++j) {
        const Vec3 before = j == 0 ? m_ghost : x[std::size_t(j - 1)];
        const Vec3 r = x[std::size_t(j + 1)] - x[std::size_t(j)] * 2.0 + before - m_restKappa[std::size_t(j)];
        const double ra = r.dot(m_wide);
        e += 0.5 * m_bendW[std::size_t(j)] * (r.dot(r) + an * ra * ra);
    }
    for (int i = 1; i <= m_n; ++i) {
        const double sq = std::max(0.0, m_radius[std::size_t(i)] - x[std::size_t(i)].z);
        e += 0.5 * m_squashK * sq * sq;
    }
    return e;
}

double Tuft::objective(const std::vector<Vec3>& x) const
{
    const double e = elastic(x);
    double d = 0.0;
    const double beta = m_preset.frictionAnisotropy;
    for (int i = 1; i <= m_n; ++i) {
        const Vec3 dv = x[std::size_t(i)] - m_prev[std::size_t(i)];
        d += 0.5 * m_dampingNow * dv.dot(dv);
        const double cf = m_frictionPrev[std::size_t(i)];
        if (cf > 0.0) {
            const double a = dv.x * m_tx[std::size_t(i)] + dv.y * m_ty[std::size_t(i)];
            const double b = -dv.x * m_ty[std::size_t(i)] + dv.y * m_tx[std::size_t(i)];
            d += cf * (std::sqrt(a * a + beta * b * b + m_eps * m_eps) - m_eps);
        }
    }
    return e + d; // d >= 0: e(x) <= objective(x), exactly, in floating point
}

void Tuft::solve()
{
    const int n = 3 * m_n;
    m_h.assign(std::size_t(n) * std::size_t(n), 0.0);
    std::vector<double> g(static_cast<std::size_t>(n)), step(static_cast<std::size_t>(n));
    std::vector<Vec3> cand(m_nodes.size());
    const double an = m_preset.flatStiffness - 1.0;
    const double beta = m_preset.frictionAnisotropy;
    const Vec3 w = m_wide;
    double f0 = objective(m_nodes);
    m_lastIterations = 0;
    auto H = [&](int i, int j) -> double& { return m_h[std::size_t(i) * std::size_t(n) + std::size_t(j)]; };
    // Adds a 3x3 block to node pair (p, q), nodes >= 1 only (the ferrule is fixed).
    auto block = [&](int p, int q, const double m[3][3]) {
        if (p < 1 || q < 1)
            return;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                H(3 * (p - 1) + a, 3 * (q - 1) + b) += m[a][b];
    };
    auto grad = [&](int p, const Vec3& v, double s) {
        if (p < 1)
            return;
        g[std::size_t(3 * (p - 1))] += s * v.x;
        g[std::size_t(3 * (p - 1) + 1)] += s * v.y;
        g[std::size_t(3 * (p - 1) + 2)] += s * v.z;
    };
    for (int it = 0; it < kMaxNewton; ++it) {
        std::fill(m_h.begin(), m_h.end(), 0.0);
        std::fill(g.begin(), g.end(), 0.0);
        const std::vector<Vec3>& x = m_nodes;
        // Stretch.
        for (int s = 1; s <= m_n; ++s) {
            const Vec3 e = x[std::size_t(s)] - x[std::size_t(s - 1)];
            const double len = e.length();
            const Vec3 u = e.normalized(m_axis);
            grad(s, u, m_stretchK * (len - m_seg));
            grad(s - 1, u, -m_stretchK * (len - m_seg));
            const double lat = len > 1e-12 ? std::max(0.0, 1.0 - m_seg / len) : 0.0;
            double k[3][3], mk[3][3];
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) {
                    const double uu = comp(u, a) * comp(u, b);
                    k[a][b] = m_stretchK * (uu + lat * ((a == b ? 1.0 : 0.0) - uu));
                    mk[a][b] = -k[a][b];
                }
            block(s, s, k);
            block(s - 1, s - 1, k);
            block(s, s - 1, mk);
            block(s - 1, s, mk);
        }
        // Bending, anisotropic for flats.
        for (int j = 0; j < m_n; ++j) {
            const Vec3 before = j == 0 ? m_ghost : x[std::size_t(j - 1)];
            const Vec3 r = x[std::size_t(j + 1)] - x[std::size_t(j)] * 2.0 + before - m_restKappa[std::size_t(j)];
            const double kb = m_bendW[std::size_t(j)];
            const Vec3 mr = r + w * (an * r.dot(w));
            const int nodes[3] = {j - 1, j, j + 1};
            const double c[3] = {1.0, -2.0, 1.0};
            for (int p = 0; p < 3; ++p) {
                grad(nodes[p], mr, c[p] * kb);
                for (int q = 0; q < 3; ++q) {
                    double m[3][3];
                    for (int a = 0; a < 3; ++a)
                        for (int b = 0; b < 3; ++b)
                            m[a][b] = c[p] * c[q] * kb * ((a == b ? 1.0 : 0.0) + an * comp(w, a) * comp(w, b));
                    block(nodes[p], nodes[q], m);
                }
            }
        }
        // Friction (regularised Coulomb, anisotropic) and damping.
        for (int i = 1; i <= m_n; ++i) {
            const Vec3 dv = x[std::size_t(i)] - m_prev[std::size_t(i)];
            grad(i, dv, m_dampingNow);
            const int o = 3 * (i - 1);
            for (int a = 0; a < 3; ++a)
                H(o + a, o + a) += m_dampingNow;
            // The bundle squashed against the glass pushes the spine up.
            const double sq = m_radius[std::size_t(i)] - x[std::size_t(i)].z;
            if (sq > 0.0) {
                g[std::size_t(o + 2)] -= m_squashK * sq;
                H(o + 2, o + 2) += m_squashK;
            }
            const double cf = m_frictionPrev[std::size_t(i)];
            if (cf > 0.0) {
                const double tx = m_tx[std::size_t(i)], ty = m_ty[std::size_t(i)];
                // A = t t^T + beta n n^T, n = (-ty, tx).
                const double A[2][2] = {{tx * tx + beta * ty * ty, tx * ty - beta * tx * ty},
                                        {tx * ty - beta * tx * ty, ty * ty + beta * tx * tx}};
                const double ad[2] = {A[0][0] * dv.x + A[0][1] * dv.y, A[1][0] * dv.x + A[1][1] * dv.y};
                const double q = dv.x * ad[0] + dv.y * ad[1] + m_eps * m_eps;
                const double sq = std::sqrt(q);
                g[std::size_t(o)] += cf * ad[0] / sq;
                g[std::size_t(o + 1)] += cf * ad[1] / sq;
                for (int a = 0; a < 2; ++a)
                    for (int b = 0; b < 2; ++b)
                        H(o + a, o + b) += cf * (A[a][b] / sq - ad[a] * ad[b] / (sq * q));
            }
        }
        // Projected Newton: nodes on the glass that the energy pushes further down are held.
        for (int i = 1; i <= m_n; ++i) {
            const int z = 3 * (i - 1) + 2;
            if (x[std::size_t(i)].z <= 1e-12 && g[std::size_t(z)] > 0.0) {
                for (int k = 0; k < n; ++k) {
                    H(z, k) = 0.0;
                    H(k, z) = 0.0;
                }
                H(z, z) = 1.0;
                g[std::size_t(z)] = 0.0;
            }
        }
        for (int k = 0; k < n; ++k)
            step[std::size_t(k)] = -g[std::size_t(k)];
        const std::vector<double> hKeep = m_h;
        if (!solveBanded(m_h, n, step)) {
            // Not positive definite (cannot happen in exact arithmetic): a gradient step instead.
            m_h = hKeep;
            double diag = 0.0;
            for (int k = 0; k < n; ++k)
                diag = std::max(diag, H(k, k));
            for (int k = 0; k < n; ++k)
                step[std::size_t(k)] = -g[std::size_t(k)] / std::max(diag, 1e-30);
        }
        double full = 0.0;
        for (int k = 0; k < n; ++k)
            full = std::max(full, std::abs(step[std::size_t(k)]));
        bool accepted = false;
        double alpha = 1.0, moved = 0.0;
        for (int h = 0; h < kMaxHalvings && !accepted; ++h, alpha *= 0.5) {
            cand[0] = m_nodes[0];
            moved = 0.0;
            for (int i = 1; i <= m_n; ++i) {
                const int o = 3 * (i - 1);
                Vec3 p = m_nodes[std::size_t(i)] +
                         Vec3{step[std::size_t(o)], step[std::size_t(o + 1)], step[std::size_t(o + 2)]} * alpha;
                p.z = std::max(0.0, p.z);
                moved = std::max(moved, (p - m_nodes[std::size_t(i)]).length());
                cand[std::size_t(i)] = p;
            }
            const double f1 = objective(cand);
            if (f1 < f0) {
                m_nodes.swap(cand);
                f0 = f1;
                accepted = true;
            }
        }
        ++m_lastIterations;
        if (!accepted || full < kTolerance * m_preset.lengthMm)
            break;
    }
}

double Tuft::energy() const
{
    return elastic(m_nodes);
}

void Tuft::extents(int node, const Vec3& across, double& halfAcross, double& halfAlong) const
{
    const double s = double(node) / m_n;
    // Pressed bristles spread; the glass cuts the bundle's cross-section at the spine's height.
    const double r = m_radius[std::size_t(node)];
    const double z = std::clamp(m_nodes[std::size_t(node)].z, 0.0, r);
    const double spread = (1.0 + m_preset.splay * clamp01((r - z) / r)) * std::sqrt(1.0 - (z / r) * (z / r));
    const double w = 0.5 * m_preset.widthMm * profile(s) * spread;
    const double t = 0.5 * m_preset.thicknessMm * thinProfile(s) * spread;
    const Vec3 seg = node == 0 ? m_nodes[1] - m_nodes[0] : m_nodes[std::size_t(node)] - m_nodes[std::size_t(node - 1)];
    const Vec3 tan = seg.normalized(m_axis);
    const Vec3 wide = (m_wide - tan * m_wide.dot(tan)).normalized(m_wide);
    const Vec3 thin = tan.cross(wide);
    const double a = w * wide.dot(across), b = t * thin.dot(across);
    halfAcross = std::sqrt(a * a + b * b);
    // Along the bristles the bundle ends where they end; a round tip is as long as it is wide.
    halfAlong = std::min(halfAcross, t);
}

std::vector<Tuft::Piece> Tuft::pieces() const
{
    std::vector<Piece> out;
    std::vector<double> c(std::size_t(m_n + 1)), d(std::size_t(m_n + 1));
    for (int i = 0; i <= m_n; ++i) {
        c[std::size_t(i)] = contactWeight(i);
        d[std::size_t(i)] = m_radius[std::size_t(i)] - m_nodes[std::size_t(i)].z; // > 0: touching
    }
    auto direction = [&](double dx, double dy, double& ux, double& uy) {
        double l = std::hypot(dx, dy);
        if (l < 1e-9) {
            dx = m_axis.x;
            dy = m_axis.y;
            l = std::hypot(dx, dy);
        }
        if (l < 1e-9) {
            dx = m_wide.y;
            dy = -m_wide.x;
            l = std::hypot(dx, dy);
        }
        ux = dx / l;
        uy = dy / l;
    };
    for (int i = 0; i < m_n; ++i) {
        const double da = d[std::size_t(i)], db = d[std::size_t(i + 1)];
        if (da <= 0.0 && db <= 0.0)
            continue;
        Vec3 a = m_nodes[std::size_t(i)], b = m_nodes[std::size_t(i + 1)];
        Piece p;
        direction(b.x - a.x, b.y - a.y, p.ux, p.uy);
        const Vec3 across{-p.uy, p.ux, 0.0};
        extents(i, across, p.ha, p.ea);
        extents(i + 1, across, p.hb, p.eb);
        p.ca = c[std::size_t(i)];
        p.cb = c[std::size_t(i + 1)];
        // Only the part of the segment whose bundle reaches the glass touches it.
        if (da <= 0.0) {
            a = a + (b - a) * (da / (da - db));
            p.ha = p.ea = p.ca = 0.0;
        } else if (db <= 0.0) {
            b = a + (b - a) * (da / (da - db));
            p.hb = p.eb = p.cb = 0.0;
        }
        // Where the contact goes on into the next piece, a short overlap closes the joint; the
        // full end cap only at the two ends of the contact.
        if (i > 0 && da > 0.0 && d[std::size_t(i - 1)] > 0.0)
            p.ea = std::min(p.ea, kJointOverlap * p.ha);
        if (i + 1 < m_n && db > 0.0 && d[std::size_t(i + 2)] > 0.0)
            p.eb = std::min(p.eb, kJointOverlap * p.hb);
        p.ax = a.x;
        p.ay = a.y;
        p.length = std::max(0.0, (b.x - a.x) * p.ux + (b.y - a.y) * p.uy);
        // A segment standing upright (an upright knife's blade) meets the glass at one spot: its
        // contact there is that of the end that touches (the other end, cut at the glass, has
        // none, and a piece of no length would draw only that end).
        if (p.length <= 1e-9) {
            p.ha = p.hb = std::max(p.ha, p.hb);
            p.ea = p.eb = std::max(p.ea, p.eb);
            p.ca = p.cb = std::max(p.ca, p.cb);
        }
        out.push_back(p);
    }
    // What a touching node swept since the previous sample, so fast strokes leave no gaps: its
    // cross line moved along the displacement, a box as wide as the line's extent across it.
    for (int i = 1; i <= m_n; ++i) {
        const double cp = m_contactPrev[std::size_t(i)], cn = c[std::size_t(i)];
        if (cp <= 0.0 || cn <= 0.0)
            continue;
        const Vec3& a = m_prev[std::size_t(i)];
        const Vec3& b = m_nodes[std::size_t(i)];
        const double mx = b.x - a.x, my = b.y - a.y, ml = std::hypot(mx, my);
        const Vec3 seg = m_nodes[std::size_t(i)] - m_nodes[std::size_t(i - 1)];
        double sx, sy;
        direction(seg.x, seg.y, sx, sy);
        double h, e;
        extents(i, Vec3{-sy, sx, 0.0}, h, e);
        if (ml < 0.25 * std::max(h, e))
            continue; // covered by this sample's own pieces
        Piece p;
        p.ux = mx / ml;
        p.uy = my / ml;
        // The node's cross line: half length h along (-sy, sx), half thickness e along (sx, sy).
        const double across = std::abs(-sy * -p.uy + sx * p.ux), along = std::abs(-sy * p.ux + sx * p.uy);
        p.ha = p.hb = std::max(h * across, e * along);
        p.ea = p.eb = std::max(h * along, e * across);
        // A cell the box covers was under the contact for the share of the interval its depth
        // along the motion (2 ea) takes of the way (ml): a thin edge moving across itself lays
        // what it touched, not a band as dense as if it had rested on all of it.
        const double dwell = std::min(1.0, 2.0 * p.ea / ml);
        p.ca = std::min(cp, cn) * dwell;
        p.cb = cn * dwell;
        p.ax = a.x;
        p.ay = a.y;
        p.length = ml;
        out.push_back(p);
    }
    return out;
}

std::vector<Tuft::Piece> Tuft::samplePieces() const
{
    std::vector<Piece> all;
    for (const std::vector<Piece>& step : m_steps)
        all.insert(all.end(), step.begin(), step.end());
    return all;
}

const std::vector<Tuft::Piece>& Tuft::substepPieces(int substep) const
{
    if (substep < 0 || substep >= int(m_steps.size())) {
        std::ostringstream s;
        s << "brush substep must be in [0, " << m_steps.size() << "), got " << substep;
        throw std::out_of_range(s.str());
    }
    return m_steps[std::size_t(substep)];
}

bool Tuft::contactBounds(double& x0, double& y0, double& x1, double& y1) const
{
    return boundsOf(samplePieces(), x0, y0, x1, y1);
}

bool Tuft::substepBounds(int substep, double& x0, double& y0, double& x1, double& y1) const
{
    return boundsOf(substepPieces(substep), x0, y0, x1, y1);
}

Footprint Tuft::footprint(double cellMm, double centreX, double centreY) const
{
    return rasterise(samplePieces(), cellMm, centreX, centreY);
}

Footprint Tuft::substepFootprint(int substep, double cellMm, double centreX, double centreY) const
{
    return rasterise(substepPieces(substep), cellMm, centreX, centreY);
}

bool Tuft::boundsOf(const std::vector<Piece>& ps, double& x0, double& y0, double& x1, double& y1)
{
    if (ps.empty())
        return false;
    x0 = y0 = 1e300;
    x1 = y1 = -1e300;
    for (const Piece& p : ps) {
        const double h = std::max(p.ha, p.hb), e = std::max(p.ea, p.eb);
        const double ex = std::abs(p.ux) * e + std::abs(p.uy) * h, ey = std::abs(p.uy) * e + std::abs(p.ux) * h;
        const double bx = p.ax + p.ux * p.length, by = p.ay + p.uy * p.length;
        x0 = std::min({x0, p.ax - ex, bx - ex});
        y0 = std::min({y0, p.ay - ey, by - ey});
        x1 = std::max({x1, p.ax + ex, bx + ex});
        y1 = std::max({y1, p.ay + ey, by + ey});
    }
    return true;
}

Footprint Tuft::rasterise(const std::vector<Piece>& ps, double cellMm, double centreX, double centreY) const
{
    Footprint f;
    if (!(cellMm > 0.0) || !std::isfinite(cellMm))
        throw std::invalid_argument("brush footprint cell size must be positive and finite");
    if (!(std::abs(centreX) <= 1e6 && std::abs(centreY) <= 1e6)) {
        std::ostringstream s;
        s << "brush footprint centre must be finite, within 1e6 mm, got (" << centreX << ", " << centreY
          << ")";
        throw std::invalid_argument(s.str());
    }
    if (ps.empty())
        return f;
    double x0, y0, x1, y1;
    boundsOf(ps, x0, y0, x1, y1);
    const double ex = std::max(centreX - x0, x1 - centreX) + cellMm;
    const double ey = std::max(centreY - y0, y1 - centreY) + cellMm;
    if (ex / cellMm > 2000.0 || ey / cellMm > 2000.0)
        throw std::invalid_argument("brush footprint needs more than 4e6 samples: use a coarser cell size");
    f.cellMm = cellMm;
    f.width = 2 * int(std::ceil(ex / cellMm));
    f.height = 2 * int(std::ceil(ey / cellMm));
    f.values.assign(std::size_t(f.width) * std::size_t(f.height), 0.0f);
    const double ox = centreX - 0.5 * f.width * cellMm; // left edge of sample 0
    const double oy = centreY - 0.5 * f.height * cellMm;
    const double streaks = m_preset.bristles > 0 ? m_preset.streaks : 0.0;
    const double pi = 3.14159265358979323846;
    // A contact thinner than a sample across or along (a knife's edge, a rigger's tip) is
    // sampled at points inside each sample and their mean kept: its coverage, so that it lays
    // its area wherever it falls between the samples and at any sample size (drawn at the sample
    // centres, an edge a tenth of a sample thick fell between two and laid nothing). A wider one
    // is drawn at the sample centres, its ends at least half a sample deep.
    for (const Piece& p : ps) {
        // Its real size: across, twice the larger half width; along, its length and both ends
        // (inside a contact an end is a short joint overlap, not the piece's depth).
        const double across = 2.0 * std::max(p.ha, p.hb), along = p.length + p.ea + p.eb;
        const bool thin = across < cellMm || along < cellMm;
        const double minH = thin ? 1e-9 : 0.5 * cellMm;
        const int sub =
            thin ? int(std::clamp(std::ceil(4.0 * cellMm / std::max(std::min(across, along), 1e-6)), 2.0,
                                  16.0))
                 : 1;
        // Every sample the piece may reach: with the points inside the samples, those whose
        // centre lies up to a sample outside it.
        const double pad = thin ? cellMm : 0.0;
        const double hmax = std::max({p.ha, p.hb, minH}) + pad, emax = std::max({p.ea, p.eb, minH}) + pad;
        // The weight at a point (qx, qy) relative to the piece's start.
        auto weight = [&](double qx, double qy) {
            const double along = qx * p.ux + qy * p.uy;
            const double acr = -qx * p.uy + qy * p.ux;
            const double t = p.length > 1e-12 ? std::clamp(along / p.length, 0.0, 1.0) : 0.0;
            const double h = std::max(p.ha + (p.hb - p.ha) * t, minH);
            double r2 = (acr / h) * (acr / h);
            if (along < 0.0) {
                const double e = std::max(p.ea, minH);
                r2 += (along / e) * (along / e);
            } else if (along > p.length) {
                const double e = std::max(p.eb, minH);
                r2 += ((along - p.length) / e) * ((along - p.length) / e);
            }
            if (r2 >= 1.0)
                return 0.0;
            const double r = std::sqrt(r2);
            double v = 1.0;
            if (r > 0.5) {
                const double e = (r - 0.5) / 0.5;
                v = 1.0 - e * e * (3.0 - 2.0 * e);
            }
            v *= p.ca + (p.cb - p.ca) * t;
            if (streaks > 0.0)
                v *= 1.0 - streaks * (0.5 - 0.5 * std::cos(pi * m_preset.bristles * (acr / h + 1.0)));
            return v;
        };
        // The piece lies inside the box [-emax, length + emax] x [-hmax, hmax] of its own axes.
        const double cx[4] = {-emax, p.length + emax, p.length + emax, -emax};
        const double cy[4] = {-hmax, -hmax, hmax, hmax};
        double px[4], py[4];
        for (int k = 0; k < 4; ++k) {
            px[k] = p.ax + p.ux * cx[k] - p.uy * cy[k];
            py[k] = p.ay + p.uy * cx[k] + p.ux * cy[k];
        }
        const double ylo = std::min({py[0], py[1], py[2], py[3]}), yhi = std::max({py[0], py[1], py[2], py[3]});
        const int j0 = std::max(0, int(std::floor((ylo - oy) / cellMm)));
        const int j1 = std::min(f.height - 1, int(std::floor((yhi - oy) / cellMm)));
        for (int j = j0; j <= j1; ++j) {
            const double y = oy + (j + 0.5) * cellMm;
            // Row section of the box (convex): where the row crosses its edges.
            double xlo = 1e300, xhi = -1e300;
            for (int k = 0; k < 4; ++k) {
                const double yA = py[k], yB = py[(k + 1) % 4];
                if ((y < std::min(yA, yB)) || (y > std::max(yA, yB)))
                    continue;
                const double xA = px[k], xB = px[(k + 1) % 4];
                const double x = yB != yA ? xA + (xB - xA) * (y - yA) / (yB - yA) : std::min(xA, xB);
                xlo = std::min({xlo, x, yB == yA ? std::max(xA, xB) : x});
                xhi = std::max({xhi, x, yB == yA ? std::max(xA, xB) : x});
            }
            if (xlo > xhi)
                continue;
            const int i0 = std::max(0, int(std::floor((xlo - ox) / cellMm)));
            const int i1 = std::min(f.width - 1, int(std::floor((xhi - ox) / cellMm)));
            float* row = f.values.data() + std::size_t(j) * std::size_t(f.width);
            for (int i = i0; i <= i1; ++i) {
                double v = 0.0;
                if (sub == 1)
                    v = weight(ox + (i + 0.5) * cellMm - p.ax, y - p.ay);
                else {
                    for (int b = 0; b < sub; ++b)
                        for (int a = 0; a < sub; ++a)
                            v += weight(ox + (i + (a + 0.5) / sub) * cellMm - p.ax,
                                        oy + (j + (b + 0.5) / sub) * cellMm - p.ay);
                    v /= double(sub) * double(sub);
                }
                if (v <= 0.0)
                    continue;
                float& out = row[i];
                out = std::max(out, float(std::clamp(v, 0.0, 1.0)));
            }
        }
    }
    return f;
}

} // namespace ug::sim::brush
