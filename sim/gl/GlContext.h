#pragma once
// The OpenGL 4.3 core context the GL backend computes in: an own QOpenGLContext on a
// QOffscreenSurface, compute programs built from the sim/gl/ops GLSL (cached by name), and
// small helpers for storage buffers and dispatches.
//
// Needs a QGuiApplication. On its thread the context makes its own surface; a worker thread
// uses one the GUI thread made for it (makeSurface, useSurface). A context is used by the
// thread that made it; steppers and compositors made on one thread share it.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

class QOpenGLContext;
class QOffscreenSurface;
class QOpenGLFunctions_4_3_Core;

namespace ug::sim::gl {

using GLuint = unsigned int;
using GLint = int;

// A compute program and its uniform locations.
class GlProgram
{
public:
    GlProgram(QOpenGLFunctions_4_3_Core* f, GLuint id) : m_f(f), m_id(id) {}
    GLuint id() const { return m_id; }
    void set(const char* name, int v);
    void set(const char* name, unsigned v);
    void set(const char* name, float v);
    void set(const char* name, double v);
    void set(const char* name, const float* v, int count);

private:
    GLint location(const char* name);
    QOpenGLFunctions_4_3_Core* m_f;
    GLuint m_id;
    std::map<std::string, GLint> m_locations;
};

class GlContext
{
public:
    ~GlContext();
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    // The context of this thread (made on first use). Throws std::runtime_error naming why
    // when there is no QGuiApplication, no GL 4.3 core context, or compute does not work.
    static std::shared_ptr<GlContext> current();
    // Whether current() would succeed; *why says why not.
    static bool available(std::string* why);
    // A worker thread computes on a surface the GUI thread made for it: makeSurface() there
    // (null and *why when it cannot), useSurface() on the worker before its first current().
    // The caller keeps the surface until the worker's steppers are gone.
    static std::shared_ptr<QOffscreenSurface> makeSurface(std::string* why);
    static void useSurface(QOffscreenSurface* surface);

    void makeCurrent();
    QOpenGLFunctions_4_3_Core* f() const { return m_f; }
    std::string renderer() const { return m_renderer; }
    std::string version() const { return m_version; }

    // Builds (once) the program `name` from `parts` concatenated after "#version 430" and
    // the local size; throws std::runtime_error with the compiler's log.
    GlProgram& program(const std::string& name, const std::vector<const char*>& parts, int localX = 16,
                       int localY = 16, const std::string& defines = {});
    // Tests: program(name) then fails as if the driver rejected that shader (empty: none).
    static void rejectProgramForTesting(const std::string& name);

    // Storage buffers. createBuffer throws std::runtime_error when the driver refuses it.
    GLuint createBuffer(std::size_t bytes, const void* data = nullptr);
    void deleteBuffer(GLuint& id);
    void clearBuffer(GLuint id, std::size_t offset, std::size_t bytes);
    void bind(int binding, GLuint id);
    // Dispatch, then a storage + update barrier so the next pass sees the writes. A z count
    // above the device's GL_MAX_COMPUTE_WORK_GROUP_COUNT (65535 guaranteed) is split into
    // several dispatches; the kernels see the whole range through listIndex() (uZBase). An x or
    // y count above the limit throws std::runtime_error.
    void dispatch(GlProgram& p, int gx, int gy, int gz);
    void barrier();
    // Throws std::runtime_error naming `operation` and the GL error when one is pending.
    void check(const std::string& operation);
    // The largest group count per dispatch in z; limitGroupCountZ lowers it (tests use it to
    // split small dispatches; 0 restores the device's limit).
    int maxGroupCountZ() const;
    void limitGroupCountZ(int n) { m_zLimit = n; }

private:
    GlContext();
    QOffscreenSurface* m_surface = nullptr;
    bool m_ownSurface = true;
    QOpenGLContext* m_context = nullptr;
    QOpenGLFunctions_4_3_Core* m_f = nullptr;
    std::string m_renderer, m_version;
    GLint m_maxGroups[3] = {65535, 65535, 65535};
    int m_zLimit = 0;
    std::map<std::string, std::unique_ptr<GlProgram>> m_programs;
};

} // namespace ug::sim::gl
