// The graph interpreter's code and parameters (core/graph_program.h) as buffer textures on reserved
// units, which shaders/interpreter/interpreter.glsl declares with layout(binding = ...).
#pragma once
#include "app/gl/objects.h"
#include "core/graph_program.h"

namespace relevo {

// Below the noise tables' units (app/render/noise_tables.h) and above every image-node unit.
inline constexpr int kInterpreterCodeUnit = 30;    // isamplerBuffer, GL_RGBA32I
inline constexpr int kInterpreterParamsUnit = 31;  // samplerBuffer, GL_RGBA32F

class InterpreterBuffers {
public:
    // Needs a current context; the buffers belong to its share group.
    void upload(const GraphProgram& program);
    // Binds both on their units of the current context.
    void bind() const;
    bool empty() const { return !code_; }

private:
    gl::Buffer codeBuffer_, paramsBuffer_;
    gl::Texture code_, params_;
};

}  // namespace relevo
