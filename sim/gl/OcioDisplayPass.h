#pragma once
// Applies an OpenColorIO display transform on the GPU from OCIO's generated GLSL (what
// core::ColorConfig::displayShader returns: GLSL 4.0 text defining `vec4 FN(vec4)`; the
// built-in config needs no LUT textures and no uniforms, which is all this supports).
//
// sim_gl does not know OCIO or core: it takes the text. apply() runs it as a compute pass
// over RGBA float pixels (alpha kept); fragmentShader() gives the same function wrapped as a
// fragment shader over a texture, for a canvas view.
#include <memory>
#include <string>

namespace ug::sim::gl {

class OcioDisplayPass
{
public:
    // Throws std::runtime_error with the GLSL compiler's log, or when GL is unavailable.
    OcioDisplayPass(const std::string& ocioShaderText, const std::string& functionName);
    ~OcioDisplayPass();

    // In place on width*height RGBA float pixels.
    void apply(float* rgba, int width, int height);

    // "#version 410 core" fragment shader: samples `uImage` (sampler2D, scene-linear RGBA) at
    // `vUv` and writes the display-referred colour to `fragColor`.
    static std::string fragmentShader(const std::string& ocioShaderText, const std::string& functionName);

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace ug::sim::gl
