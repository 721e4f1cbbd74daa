#pragma once
// Selection of the GL backend: availability with the reason, and registration with
// sim::createStepper (ug::sim itself knows nothing of Qt or GL).
#include <memory>
#include <string>

class QOffscreenSurface;

namespace ug::sim::gl {

// True when a GL 4.3 core context with working compute shaders can be made here (needs a
// QGuiApplication, on its thread). Otherwise false and *why says why, so a caller can fall
// back to the CPU backend and tell the user.
bool glBackendAvailable(std::string* why = nullptr);
// Registers Backend::Gl with sim::registerBackend (idempotent); returns glBackendAvailable.
bool registerGlBackend(std::string* why = nullptr);
// GL_RENDERER and GL_VERSION of the context ("" when unavailable).
std::string glRenderer();
std::string glVersion();
// Mesa's llvmpipe, softpipe, swrast and the like: correct, but no faster than the CPU backend.
bool isSoftwareRenderer(const std::string& renderer);

// The backend on a worker thread (the application simulates off its GUI thread): the GUI
// thread makes the surface (null and *why when it cannot), the worker calls
// useWorkerSurface() before its first stepper or availability check. Keep the surface until
// the worker's steppers are gone.
std::shared_ptr<QOffscreenSurface> makeWorkerSurface(std::string* why = nullptr);
void useWorkerSurface(QOffscreenSurface* surface);

} // namespace ug::sim::gl
