#include "GlBackend.h"

#include "GlContext.h"
#include "GlStepper.h"

namespace ug::sim::gl {

bool glBackendAvailable(std::string* why) { return GlContext::available(why); }

bool registerGlBackend(std::string* why)
{
    registerBackend(Backend::Gl, [](const LayerSetup& setup, int threads) -> std::unique_ptr<Stepper> {
        return std::make_unique<GlStepper>(setup, threads);
    });
    return glBackendAvailable(why);
}

std::string glRenderer()
{
    std::string why;
    return GlContext::available(&why) ? GlContext::current()->renderer() : std::string();
}

std::string glVersion()
{
    std::string why;
    return GlContext::available(&why) ? GlContext::current()->version() : std::string();
}

bool isSoftwareRenderer(const std::string& renderer)
{
    for (const char* soft : {"llvmpipe", "softpipe", "swrast", "Software Rasterizer", "lavapipe"})
        if (renderer.find(soft) != std::string::npos)
            return true;
    return false;
}

std::shared_ptr<QOffscreenSurface> makeWorkerSurface(std::string* why)
{
    return GlContext::makeSurface(why);
}

void useWorkerSurface(QOffscreenSurface* surface)
{
    GlContext::useSurface(surface);
}

} // namespace ug::sim::gl
