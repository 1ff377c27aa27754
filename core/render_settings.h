// Everything that decides how a material is drawn, and the values of the stage templates' uniforms —
// one table the renderer sets and the GLSL export lists, so the two can never disagree.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/glsl_generator.h"
#include "core/graph.h"
#include "core/surface.h"

namespace relevo {

enum class NormalSource { FiniteDifferences = 0, NormalMap = 1 };
enum class PomHeightSource { BakedTexture = 0, Graph = 1 };
enum class Shading { Lit = 0, Normals = 1 };

struct RenderSettings {
    SurfaceKind surface = SurfaceKind::Sphere;
    SurfaceShape shape;
    double heightScale = 1.0;
    int tessInner = 64;
    int tessOuter = 64;
    int pomTessLevel = 16;  // the POM variant's level (the thesis: 16)
    TessSpacing spacing = TessSpacing::Equal;
    int maxTessLevel = 64;  // GL_MAX_TESS_GEN_LEVEL of the context
    int pomMinSamples = 8;
    int pomMaxSamples = 50;
    bool pomSoftShadows = false;
    PomHeightSource pomHeightSource = PomHeightSource::BakedTexture;
    std::array<double, 2> heightRange{0.0, 0.0};  // (hmin, hmax) of h over the surface, from the bake
    NormalSource normalSource = NormalSource::FiniteDifferences;
    double normalEpsilon = 1e-4;  // the thesis's ε
    std::array<double, 3> lightDirection{0.4, 0.5, 0.77};
    double ambient = 0.15;
    double specular = 0.4;
    double shininess = 75.0;
    Shading shading = Shading::Lit;
    int instanceCount = 1;
    // Instances per draw call; 0: all in one instanced draw. Splitting keeps each GPU submission
    // short (the NVIDIA driver resets a context whose single draw runs for about a second).
    int instancesPerDraw = 0;
    double instanceSpacing = 3.0;
};

// The material's own settings carried over (surface, height scale, levels, POM, light).
RenderSettings renderSettingsFor(const MaterialSettings& material);

struct UniformValue {
    std::string name;
    std::string glslType;       // float, int, vec2, vec3, vec4, sampler2D
    std::vector<double> value;  // components; samplers: the texture unit
};

// Texture units of the templates' samplers; image nodes take the units from kFirstImageUnit on.
inline constexpr int kHeightTextureUnit = 0;
inline constexpr int kNormalMapUnit = 1;
inline constexpr int kFirstImageUnit = 2;

// The stage templates' uniforms for a program kind (camera and model matrices excepted: they are
// the renderer's per-frame state).
std::vector<UniformValue> templateUniforms(ProgramKind kind, const RenderSettings& settings);

// The generated material's uniforms with the graph's current values, and its samplers' units.
std::vector<UniformValue> materialUniforms(const Graph& graph, const MaterialGlsl& material);

}  // namespace relevo
