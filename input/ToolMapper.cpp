#include "ToolMapper.h"

namespace ug::input {

namespace {
// Hints that come from a camera-like shape rather than from the device itself.
bool isShapeHint(ToolHint t)
{
    return t == ToolHint::Finger || t == ToolHint::Palm || t == ToolHint::Tissue || t == ToolHint::Brush
        || t == ToolHint::Unknown;
}
} // namespace

ToolHint ToolMapper::resolve(const Contact& c) const
{
    if (m_eraserEndErases && c.tool == ToolHint::Eraser)
        return ToolHint::Eraser;
    if (m_footprintMapping && c.has(Contact::HasFootprint) && isShapeHint(c.tool)) {
        // The tracker already classified the camera blob (with its true outline); for other
        // footprints (touch ellipse, replay without a hint) measure the footprint itself.
        if (c.tool != ToolHint::Unknown && c.tool != ToolHint::Finger)
            return c.tool;
        const ToolHint measured = m_classifier.classify(FootprintFeatures::fromFootprint(c.footprint));
        if (measured != ToolHint::Unknown)
            return measured;
    }
    return m_activeTool;
}

} // namespace ug::input
