#include "GlContext.h"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions_4_3_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QSurfaceFormat>
#include <QThread>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace ug::sim::gl {

void GlProgram::set(const char* name, int v)
{
    if (const GLint l = location(name); l >= 0)
        m_f->glProgramUniform1i(m_id, l, v);
}
void GlProgram::set(const char* name, unsigned v)
{
    if (const GLint l = location(name); l >= 0)
        m_f->glProgramUniform1ui(m_id, l, v);
}
void GlProgram::set(const char* name, float v)
{
    if (const GLint l = location(name); l >= 0)
        m_f->glProgramUniform1f(m_id, l, v);
}
void GlProgram::set(const char* name, double v)
{
    if (const GLint l = location(name); l >= 0)
        m_f->glProgramUniform1d(m_id, l, v);
}
void GlProgram::set(const char* name, const float* v, int count)
{
    if (const GLint l = location(name); l >= 0)
        m_f->glProgramUniform1fv(m_id, l, count, v);
}
GLint GlProgram::location(const char* name)
{
    const auto it = m_locations.find(name);
    if (it != m_locations.end())
        return it->second;
    const GLint l = m_f->glGetUniformLocation(m_id, name);
    m_locations.emplace(name, l);
    return l;
}

namespace {
thread_local std::weak_ptr<GlContext> t_context;
thread_local QOffscreenSurface* t_surface = nullptr; // lent by the GUI thread (useSurface)
thread_local std::string t_rejected;                 // rejectProgramForTesting

QSurfaceFormat computeFormat()
{
    QSurfaceFormat fmt;
    fmt.setRenderableType(QSurfaceFormat::OpenGL);
    fmt.setVersion(4, 3);
    fmt.setProfile(QSurfaceFormat::CoreProfile);
    return fmt;
}
}

std::shared_ptr<QOffscreenSurface> GlContext::makeSurface(std::string* why)
{
    if (!QGuiApplication::instance() || QThread::currentThread() != QGuiApplication::instance()->thread()) {
        if (why)
            *why = "GL surfaces are made on the GUI thread";
        return nullptr;
    }
    auto surface = std::make_shared<QOffscreenSurface>();
    surface->setFormat(computeFormat());
    surface->create();
    if (!surface->isValid()) {
        if (why)
            *why = "GL backend: cannot create an offscreen surface";
        return nullptr;
    }
    return surface;
}

void GlContext::rejectProgramForTesting(const std::string& name)
{
    t_rejected = name;
}

void GlContext::useSurface(QOffscreenSurface* surface)
{
    t_surface = surface;
}

GlContext::GlContext()
{
    if (!QGuiApplication::instance())
        throw std::runtime_error("GL backend needs a QGuiApplication (none exists)");
    const bool guiThread = QThread::currentThread() == QGuiApplication::instance()->thread();
    if (!guiThread && !t_surface)
        throw std::runtime_error("GL backend on a worker thread needs a surface made on the GUI thread (GlContext::useSurface)");
    const QSurfaceFormat fmt = computeFormat();
    m_context = new QOpenGLContext;
    m_context->setFormat(fmt);
    if (!m_context->create()) {
        delete m_context;
        m_context = nullptr;
        throw std::runtime_error("GL backend: cannot create an OpenGL 4.3 core context");
    }
    const QSurfaceFormat got = m_context->format();
    if (got.majorVersion() < 4 || (got.majorVersion() == 4 && got.minorVersion() < 3)) {
        const std::string v = std::to_string(got.majorVersion()) + "." + std::to_string(got.minorVersion());
        delete m_context;
        m_context = nullptr;
        throw std::runtime_error("GL backend needs OpenGL 4.3 (compute shaders); the context is " + v);
    }
    if (guiThread) {
        m_surface = new QOffscreenSurface;
        m_surface->setFormat(got);
        m_surface->create();
    } else {
        m_surface = t_surface;
        m_ownSurface = false;
    }
    if (!m_surface->isValid() || !m_context->makeCurrent(m_surface)) {
        if (m_ownSurface)
            delete m_surface;
        delete m_context;
        m_surface = nullptr;
        m_context = nullptr;
        throw std::runtime_error("GL backend: cannot make the offscreen OpenGL context current");
    }
    m_f = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_3_Core>(m_context);
    if (!m_f || !m_f->initializeOpenGLFunctions()) {
        m_context->doneCurrent();
        if (m_ownSurface)
            delete m_surface;
        delete m_context;
        m_surface = nullptr;
        m_context = nullptr;
        throw std::runtime_error("GL backend: the driver lacks the OpenGL 4.3 core functions");
    }
    auto str = [&](unsigned e) {
        const auto* s = reinterpret_cast<const char*>(m_f->glGetString(e));
        return std::string(s ? s : "?");
    };
    m_renderer = str(0x1F01 /*GL_RENDERER*/);
    m_version = str(0x1F02 /*GL_VERSION*/);
    // A device short of what the kernels bind: nothing of it is kept.
    auto refuse = [this](const std::string& why) {
        m_context->doneCurrent();
        if (m_ownSurface)
            delete m_surface;
        delete m_context;
        m_surface = nullptr;
        m_context = nullptr;
        throw std::runtime_error(why);
    };
    GLint blocks = 0;
    m_f->glGetIntegerv(0x90DB /*GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS*/, &blocks);
    if (blocks < 14)
        refuse("GL backend needs 14 storage buffers per compute shader; " + m_renderer + " offers " +
               std::to_string(blocks));
    // The kernels bind up to binding 15 (the footprint): 16 binding points.
    GLint bindings = 0;
    m_f->glGetIntegerv(0x90DD /*GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS*/, &bindings);
    if (bindings < 16)
        refuse("GL backend needs 16 storage buffer bindings (the footprint is at binding 15); " + m_renderer +
               " offers " + std::to_string(bindings));
    for (unsigned i = 0; i < 3; ++i) {
        GLint n = 0;
        m_f->glGetIntegeri_v(0x91BE /*GL_MAX_COMPUTE_WORK_GROUP_COUNT*/, i, &n);
        if (n > 0)
            m_maxGroups[i] = n;
    }
    while (m_f->glGetError() != 0) {
    } // queries a driver does not know are not the kernels' errors
}

GlContext::~GlContext()
{
    if (m_context) {
        m_context->makeCurrent(m_surface);
        for (auto& p : m_programs)
            m_f->glDeleteProgram(p.second->id());
        m_context->doneCurrent();
    }
    delete m_context;
    if (m_ownSurface)
        delete m_surface;
}

std::shared_ptr<GlContext> GlContext::current()
{
    if (auto c = t_context.lock())
        return c;
    std::shared_ptr<GlContext> c(new GlContext);
    // A trivial compute program proves that compute works here.
    c->program("probe", {"layout(std430, binding = 0) buffer P { float p[]; }; void main() { p[0] = 1.0; }"}, 1, 1);
    t_context = c;
    return c;
}

bool GlContext::available(std::string* why)
{
    try {
        current();
        return true;
    } catch (const std::exception& e) {
        if (why)
            *why = e.what();
        return false;
    }
}

void GlContext::makeCurrent()
{
    if (QOpenGLContext::currentContext() != m_context)
        m_context->makeCurrent(m_surface);
}

GlProgram& GlContext::program(const std::string& name, const std::vector<const char*>& parts, int localX, int localY,
                              const std::string& defines)
{
    if (!t_rejected.empty() && name == t_rejected)
        throw std::runtime_error("GL backend: compute shader " + name +
                                 " does not compile: rejected for testing");
    const auto it = m_programs.find(name);
    if (it != m_programs.end())
        return *it->second;
    makeCurrent();
    std::string src = "#version 430 core\n#define LOCAL_X " + std::to_string(localX) + "\n#define LOCAL_Y " +
                      std::to_string(localY) + "\n" + defines + "\n";
    bool prelude = false;
    for (const char* p : parts)
        prelude = prelude || std::string(p).find("local_size_x") != std::string::npos;
    if (!prelude)
        src += "layout(local_size_x = LOCAL_X, local_size_y = LOCAL_Y) in;\n";
    for (const char* p : parts)
        src += p;
    const GLuint sh = m_f->glCreateShader(0x91B9 /*GL_COMPUTE_SHADER*/);
    const char* s = src.c_str();
    m_f->glShaderSource(sh, 1, &s, nullptr);
    m_f->glCompileShader(sh);
    GLint ok = 0;
    m_f->glGetShaderiv(sh, 0x8B81 /*GL_COMPILE_STATUS*/, &ok);
    if (!ok) {
        char log[8192] = {};
        m_f->glGetShaderInfoLog(sh, sizeof log, nullptr, log);
        m_f->glDeleteShader(sh);
        throw std::runtime_error("GL backend: compute shader " + name + " does not compile: " + log);
    }
    const GLuint prog = m_f->glCreateProgram();
    m_f->glAttachShader(prog, sh);
    m_f->glLinkProgram(prog);
    m_f->glDeleteShader(sh);
    m_f->glGetProgramiv(prog, 0x8B82 /*GL_LINK_STATUS*/, &ok);
    if (!ok) {
        char log[8192] = {};
        m_f->glGetProgramInfoLog(prog, sizeof log, nullptr, log);
        m_f->glDeleteProgram(prog);
        throw std::runtime_error("GL backend: compute program " + name + " does not link: " + log);
    }
    auto p = std::make_unique<GlProgram>(m_f, prog);
    GlProgram& ref = *p;
    m_programs.emplace(name, std::move(p));
    return ref;
}

GLuint GlContext::createBuffer(std::size_t bytes, const void* data)
{
    makeCurrent();
    GLuint id = 0;
    m_f->glGenBuffers(1, &id);
    m_f->glBindBuffer(0x90D2 /*GL_SHADER_STORAGE_BUFFER*/, id);
    m_f->glBufferData(0x90D2, GLsizeiptr(std::max<std::size_t>(bytes, 16)), data, 0x88EA /*GL_DYNAMIC_COPY*/);
    if (!data) {
        const float zero = 0.0f;
        m_f->glClearBufferData(0x90D2, 0x822E /*GL_R32F*/, 0x1903 /*GL_RED*/, 0x1406 /*GL_FLOAT*/, &zero);
    }
    m_f->glBindBuffer(0x90D2, 0);
    try {
        check("allocating a storage buffer of " + std::to_string(bytes) + " bytes");
    } catch (...) {
        m_f->glDeleteBuffers(1, &id);
        throw;
    }
    return id;
}

void GlContext::deleteBuffer(GLuint& id)
{
    if (id) {
        makeCurrent();
        m_f->glDeleteBuffers(1, &id);
    }
    id = 0;
}

void GlContext::clearBuffer(GLuint id, std::size_t offset, std::size_t bytes)
{
    const float zero = 0.0f;
    m_f->glBindBuffer(0x90D2, id);
    m_f->glClearBufferSubData(0x90D2, 0x822E, GLintptr(offset), GLsizeiptr(bytes), 0x1903, 0x1406, &zero);
    m_f->glBindBuffer(0x90D2, 0);
}

void GlContext::bind(int binding, GLuint id)
{
    m_f->glBindBufferBase(0x90D2, GLuint(binding), id);
}

int GlContext::maxGroupCountZ() const
{
    return m_zLimit > 0 ? std::min<int>(m_zLimit, m_maxGroups[2]) : m_maxGroups[2];
}

void GlContext::dispatch(GlProgram& p, int gx, int gy, int gz)
{
    if (gx <= 0 || gy <= 0 || gz <= 0)
        return;
    if (gx > m_maxGroups[0] || gy > m_maxGroups[1])
        throw std::runtime_error("GL backend: a dispatch of " + std::to_string(gx) + " x " +
                                 std::to_string(gy) + " work groups exceeds " + m_renderer + "'s limit of " +
                                 std::to_string(m_maxGroups[0]) + " x " + std::to_string(m_maxGroups[1]));
    m_f->glUseProgram(p.id());
    const int chunk = maxGroupCountZ();
    for (int z0 = 0; z0 < gz; z0 += chunk) {
        p.set("uZBase", z0);
        m_f->glDispatchCompute(GLuint(gx), GLuint(gy), GLuint(std::min(chunk, gz - z0)));
    }
    barrier();
}

namespace {
std::string glErrorName(unsigned e)
{
    switch (e) {
    case 0x0500:
        return "GL_INVALID_ENUM";
    case 0x0501:
        return "GL_INVALID_VALUE";
    case 0x0502:
        return "GL_INVALID_OPERATION";
    case 0x0505:
        return "GL_OUT_OF_MEMORY";
    case 0x0506:
        return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case 0x0507:
        return "GL_CONTEXT_LOST";
    default:
        break;
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", e);
    return std::string("GL error ") + hex;
}
} // namespace

void GlContext::check(const std::string& operation)
{
    const unsigned e = m_f->glGetError();
    if (e == 0)
        return;
    std::string all = glErrorName(e);
    // Errors queue up (one flag per kind); report and clear them all.
    for (int i = 0; i < 8; ++i) {
        const unsigned more = m_f->glGetError();
        if (more == 0 || more == 0x0507)
            break;
        all += ", " + glErrorName(more);
    }
    throw std::runtime_error("GL backend: " + operation + " failed: " + all);
}

void GlContext::barrier()
{
    m_f->glMemoryBarrier(0x00002000 /*GL_SHADER_STORAGE_BARRIER_BIT*/ | 0x00000200 /*GL_BUFFER_UPDATE_BARRIER_BIT*/);
}

} // namespace ug::sim::gl
