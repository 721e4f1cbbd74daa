#pragma once
// Weight 0..1 of a tool contact at a point: a sampled footprint mask when the contact has
// one, else a soft disc of the contact's radius and hardness, stretched along its tilt.
#include "ToolOp.h"

namespace ug::sim::ops {

class FootprintSampler
{
public:
    FootprintSampler(const ToolOp& op, double centreX, double centreY);
    // Weight at a point in canvas mm.
    float weight(double xMm, double yMm) const;
    // Extent from the centre (mm) beyond which the weight is zero.
    double extentMm() const { return m_extent; }
    // A distance from the centre (mm) beyond which weight() returns exactly +0, with room for
    // rounding and for a footprint's bilinear edge: along either axis, points farther than this
    // need not be evaluated.
    double supportMm() const { return m_support; }
    // The disc's frame, for backends that evaluate weight() themselves (sim/gl).
    double centreX() const { return m_cx; }
    double centreY() const { return m_cy; }
    double tiltCos() const { return m_tiltCos; }
    double tiltSin() const { return m_tiltSin; }
    double stretch() const { return m_stretch; }

private:
    const ToolOp& m_op;
    double m_cx, m_cy;
    double m_extent;
    double m_support;
    double m_tiltCos = 1.0, m_tiltSin = 0.0, m_stretch = 1.0;
};

// Deterministic texture in [0, 1] for tissue, sponge and spray, a function of mm position.
float toolTexture(std::uint32_t seed, double xMm, double yMm, double featureMm);

} // namespace ug::sim::ops
