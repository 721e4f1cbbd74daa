#pragma once
// The deformable tuft of a virtual brush (the paper's §3.1: constrained energy optimisation
// with an anisotropic friction model).
//
// The tuft is a spine of N segments hanging from the ferrule, which the handle pose places.
// Each input sample moves the handle and then minimises
//     bending + stretch energy  +  friction dissipation  +  a small proximal damping
// over the free spine nodes, subject to z >= 0 (the tuft cannot enter the glass), by a
// projected Newton method with a fixed iteration cap and an accept-only-if-lower line search.
// Friction is a regularised Coulomb term on the nodes touching the glass, relative to their
// positions at the previous sample, stronger across the bristles than along them: the tuft
// lags behind a moving handle, bends and splays when pressed, and springs back (the tip
// flicks across the glass) when lifted. The bundle's width follows the taper and grows with
// compression; the contact region of the deformed tuft, rasterised, is the stroke's
// footprint for that sample. Everything is a pure function of the preset and the sequence of
// (pose, dt): the same samples give the same tuft motion and footprints, bit for bit.
#include "BrushPreset.h"
#include "HandlePose.h"
#include "Vec3.h"

#include "../ToolOp.h"

#include <vector>

namespace ug::sim::brush {

class Tuft
{
public:
    // `scale` multiplies the preset's sizes (the tool size / 4 mm). Throws
    // std::invalid_argument for an invalid preset or scale.
    explicit Tuft(const BrushPreset& preset, double scale = 1.0);

    // The preset with its sizes scaled.
    const BrushPreset& preset() const { return m_preset; }

    // A pose for a pressure 0..1: at 0 the tip just reaches the glass along the handle's
    // axis, at 1 the ferrule has sunk pressDepth of the tuft's length towards it. Pressure
    // outside [0, 1] is clamped; a NaN or infinite one throws std::invalid_argument.
    HandlePose poseFor(double x, double y, double pressure, double tiltX, double tiltY, double rotation) const;

    // Starts a stroke: the tuft at rest under `pose`, then relaxed against the glass.
    void reset(const HandlePose& pose);
    // Moves the handle to `pose` over dt seconds (dt <= 0 counts as 1e-4 s) and relaxes: in
    // substeps, each moving the handle at most half a segment (at most 64 of them), the pose
    // interpolated (the rotation the shorter way round) and dt shared out.
    void update(const HandlePose& pose, double dt);
    // Substeps of the last update (1 after reset).
    int substeps() const { return int(m_steps.size()); }

    const HandlePose& pose() const { return m_pose; }
    // Spine nodes, ferrule first (N + 1 of them).
    const std::vector<Vec3>& nodes() const { return m_nodes; }
    // Elastic (bending + stretch) energy of the current shape under the current pose.
    double energy() const;
    // How far the ferrule is pressed: 0 tip just touching .. 1 pressed pressDepth.
    double compression() const;
    // 0..1 per node: how much it touches the glass.
    double contactWeight(int node) const;
    bool inContact() const;
    // Newton iterations of the last update, all its substeps (diagnostics, benchmarks).
    int lastIterations() const { return m_lastIterations; }

    // The contact region of the last update, all its substeps, each with what the contact swept
    // since the one before (so fast strokes leave no gaps), sampled every `cellMm` on a grid
    // centred on (centreX, centreY) mm, as a ToolOp footprint. Empty when nothing touches the
    // glass. Values 0..1. A contact thinner than a sample is drawn a sample wide at the weight
    // that keeps its area.
    Footprint footprint(double cellMm, double centreX, double centreY) const;
    // The same for one substep (0 .. substeps() - 1; else std::out_of_range): what the tool
    // lays over that substep's share of the sample.
    Footprint substepFootprint(int substep, double cellMm, double centreX, double centreY) const;
    // Contact bounding box (mm) of the last update, or of one substep: false when nothing touches.
    bool contactBounds(double& x0, double& y0, double& x1, double& y1) const;
    bool substepBounds(int substep, double& x0, double& y0, double& x1, double& y1) const;

private:
    // A straight piece of contact on the glass: from (ax, ay) along unit (ux, uy) for `length`
    // mm, half widths across ha..hb, half extents beyond the ends ea, eb, weights ca..cb.
    struct Piece
    {
        double ax = 0.0, ay = 0.0, ux = 1.0, uy = 0.0, length = 0.0;
        double ha = 0.0, hb = 0.0, ea = 0.0, eb = 0.0, ca = 0.0, cb = 0.0;
    };
    void frame(const HandlePose& pose, Vec3& root, Vec3& axis, Vec3& wide) const;
    void restShape(const HandlePose& pose, std::vector<Vec3>& out) const;
    void prepare(const HandlePose& pose, double dt, double dampingDt);
    double elastic(const std::vector<Vec3>& x) const;
    double objective(const std::vector<Vec3>& x) const;
    void solve();
    double profile(double s) const;     // width along the length, 0 root .. 1 tip
    double thinProfile(double s) const; // thickness along the length
    double contactWeightAt(int node, double z) const;
    void extents(int node, const Vec3& across, double& halfAcross, double& halfAlong) const;
    std::vector<Piece> pieces() const; // the current contact and what it swept since m_prev
    std::vector<Piece> samplePieces() const;
    const std::vector<Piece>& substepPieces(int substep) const;
    static bool boundsOf(const std::vector<Piece>& ps, double& x0, double& y0, double& x1, double& y1);
    Footprint rasterise(const std::vector<Piece>& ps, double cellMm, double centreX, double centreY) const;

    BrushPreset m_preset;
    int m_n = 10;
    double m_seg = 1.0;       // rest segment length
    double m_bendK = 1.0, m_stretchK = 1.0, m_damping = 0.0, m_squashK = 1.0;
    double m_dampingNow = 0.0;               // m_damping for this solve's dt (viscous)
    std::vector<std::vector<Piece>> m_steps; // contact pieces of each substep of the last update
    std::vector<double> m_radius; // half thickness of the bundle per node: what squashes on the glass
    HandlePose m_pose;
    std::vector<Vec3> m_nodes; // current
    std::vector<Vec3> m_prev;  // at the previous sample
    bool m_started = false;

    // Per update, from the pose and the previous sample.
    Vec3 m_root, m_axis, m_wide, m_ghost;
    std::vector<Vec3> m_restKappa;   // rest second differences, j = 0..N-1
    std::vector<double> m_bendW;     // bending weight per j
    std::vector<double> m_contactPrev; // contact weight per node at the previous sample
    std::vector<double> m_frictionPrev; // Coulomb friction force per node (normal force there x mu)
    std::vector<double> m_tx, m_ty;  // canvas direction of the bristles per node (previous sample)
    double m_eps = 1e-3;             // friction regularisation displacement
    int m_lastIterations = 0;
    mutable std::vector<double> m_h; // scratch: Hessian (banded, dense storage)
};

} // namespace ug::sim::brush
