#include "OcioDisplayPass.h"

#include "GlContext.h"

#include <QOpenGLFunctions_4_3_Core>

#include <stdexcept>

namespace ug::sim::gl {

struct OcioDisplayPass::Impl
{
    std::shared_ptr<GlContext> ctx;
    GlProgram* program = nullptr;
    GLuint buffer = 0;
    std::size_t cap = 0;
};

namespace {
int g_serial = 0;
}

OcioDisplayPass::OcioDisplayPass(const std::string& text, const std::string& fn) : d(std::make_unique<Impl>())
{
    if (fn.empty() || fn.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") !=
                          std::string::npos)
        throw std::runtime_error("OCIO display pass: bad shader function name '" + fn + "'");
    d->ctx = GlContext::current();
    const std::string body = text + "\nlayout(std430, binding = 0) buffer Px { vec4 px[]; };\nuniform int uCount;\n"
                                    "void main()\n{\n    int i = int(gl_GlobalInvocationID.x);\n"
                                    "    if (i >= uCount)\n        return;\n    vec4 c = px[i];\n    vec4 o = " +
                             fn + "(c);\n    px[i] = vec4(o.rgb, c.a);\n}\n";
    // The program cache keys by name: each pass gets its own.
    d->program = &d->ctx->program("ocioDisplay" + std::to_string(++g_serial), {body.c_str()}, 256, 1);
}

OcioDisplayPass::~OcioDisplayPass()
{
    if (d && d->ctx)
        d->ctx->deleteBuffer(d->buffer);
}

void OcioDisplayPass::apply(float* rgba, int width, int height)
{
    if (width <= 0 || height <= 0)
        return;
    const std::size_t n = std::size_t(width) * std::size_t(height);
    const std::size_t bytes = n * 4 * sizeof(float);
    d->ctx->makeCurrent();
    if (d->cap < bytes) {
        d->ctx->deleteBuffer(d->buffer);
        d->buffer = d->ctx->createBuffer(bytes);
        d->cap = bytes;
    }
    auto* f = d->ctx->f();
    f->glBindBuffer(0x90D2, d->buffer);
    f->glBufferSubData(0x90D2, 0, GLsizeiptr(bytes), rgba);
    d->program->set("uCount", int(n));
    d->ctx->bind(0, d->buffer);
    d->ctx->dispatch(*d->program, int((n + 255) / 256), 1, 1);
    f->glBindBuffer(0x90D2, d->buffer);
    f->glGetBufferSubData(0x90D2, 0, GLsizeiptr(bytes), rgba);
    f->glBindBuffer(0x90D2, 0);
}

std::string OcioDisplayPass::fragmentShader(const std::string& text, const std::string& fn)
{
    return "#version 410 core\n" + text +
           "\nuniform sampler2D uImage;\nin vec2 vUv;\nout vec4 fragColor;\nvoid main()\n{\n"
           "    vec4 c = texture(uImage, vUv);\n    vec4 o = " +
           fn + "(c);\n    fragColor = vec4(o.rgb, c.a);\n}\n";
}

} // namespace ug::sim::gl
