#pragma once
// The GL twin of sim::Compositor: Kubelka-Munk compositing of a layer stack and impasto
// lighting as compute passes, giving sim::Compositor's image within the tolerance the GL
// conformance suite states (the GPU's exp, sqrt and pow differ by a few ulps).
//
// Layer planes are uploaded only when they changed since the last composite (plane pointer
// identity, as in GlStepper), so redrawing an unchanged stack moves nothing. GUI thread only.
#include <sim/Compositor.h>

#include <memory>

namespace ug::sim::gl {

class GlCompositor
{
public:
    // Throws std::runtime_error when GL 4.3 compute is unavailable.
    GlCompositor();
    ~GlCompositor();

    // Same contract (and exceptions) as sim::Compositor::composite.
    Image composite(const std::vector<CompositeLayer>& layers, const Paper& paper,
                    const CompositeSettings& settings = {});
    // Plane bytes uploaded by the composites so far.
    double bytesUploaded() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace ug::sim::gl
