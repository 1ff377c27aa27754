// Everything that decides how a material is drawn, and the values of the stage templates' uniforms —
// one table the renderer sets and the GLSL export lists, so the two can never disagree.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "core/glsl_generator.h"
#include "core/graph.h"
#include "core/spherical_harmonics.h"
#include "core/surface.h"

namespace relevo {

// Lit; the object-space normal as colour (n·½ + ½); or the uv of the surface point each pixel
// shaded (after refinement or POM's march), for checking normals at the very point they belong to.
enum class Shading { Lit = 0, Normals = 1, SurfaceUv = 2 };

// Newton steps onto the true surface per pixel in adaptive mode (lib/true_surface.glsl).
inline constexpr int kDefaultRefineSteps = 2;

// Image-based light from an environment map (core/environment_map.h), added to the directional Phong
// light by shaders/lib/lighting.glsl: the diffuse part from the map's spherical harmonics, the
// specular part sampled from the map's texture (kEnvironmentMapUnit). Off by default: relevo render,
// export and the benchmark draw exactly what they drew without it.
struct EnvironmentLighting {
    bool enabled = false;
    double strength = 1.0;   // scales both parts; 0 adds nothing
    double rotationDegrees = 0.0;  // the map turned about z, counter-clockwise seen from above
    ShCoefficients diffuse{};  // diffuseCoefficients of the map's projection
};

struct RenderSettings {
    SurfaceKind surface = SurfaceKind::Sphere;
    SurfaceShape shape;
    double heightScale = 1.0;
    // The thesis's mode by default: one patch at uniform levels. Materials default to adaptive.
    TessMode tessMode = TessMode::Uniform;
    std::array<int, 2> patches{0, 0};  // U × V patches per surface; {0, 0}: core/patch_grid.h chooses
    double pixelsPerEdge = 6.0;        // adaptive: target triangle edge on screen
    bool cullPatches = true;           // adaptive: level 0 for patches outside the view or facing away
    bool detailCap = true;             // adaptive: no finer than the graph's highest frequency needs
    int tessInner = 64;
    int tessOuter = 64;
    int pomTessLevel = 16;  // the POM variant's level in uniform mode (the thesis: 16)
    TessSpacing spacing = TessSpacing::Equal;
    int maxTessLevel = 64;  // GL_MAX_TESS_GEN_LEVEL of the context
    int pomMinSamples = 8;
    int pomMaxSamples = 50;
    bool pomSoftShadows = false;
    PomHeightSource pomHeightSource = PomHeightSource::BakedTexture;
    std::array<double, 2> heightRange{0.0, 0.0};  // (hmin, hmax) of h over the surface, from the bake
    // From the graph's interval analysis (core/bounds.h) over the drawn surface; the renderer fills
    // them (applyGraphBounds). They size and cull patches, and bound POM's march when it samples the graph.
    std::array<double, 2> heightBounds{0.0, 0.0};  // guaranteed [lo, hi] of h
    double detailFrequency = 0.0;  // highest spatial frequency of h, cycles per object unit; 0: no detail cap
    double heightRate = -1.0;      // bound on |grad h| per object unit; < 0: unknown
    NormalSource normalSource = NormalSource::Analytic;
    double normalEpsilon = 1e-4;  // the thesis's ε, for finite differences
    // Tessellated variant: Newton steps that move each pixel onto the true surface (lib/true_surface.glsl);
    // 0 in the thesis's mode. With the normal map they do nothing.
    int refineSteps = 0;
    std::array<double, 3> lightDirection{0.4, 0.5, 0.77};
    double ambient = 0.15;
    double specular = 0.4;
    double shininess = 75.0;
    Shading shading = Shading::Lit;
    EnvironmentLighting environment;
    int instanceCount = 1;
    // Instances per draw call; 0: all in one instanced draw. Splitting keeps each GPU submission
    // short (the NVIDIA driver resets a context whose single draw runs for about a second).
    int instancesPerDraw = 0;
    double instanceSpacing = 3.0;
};

// The material's own settings carried over (surface, height scale, levels, patches, POM, light).
// Adaptive materials get fractional-even spacing, so levels change without popping.
RenderSettings renderSettingsFor(const MaterialSettings& material);

// Switches the tessellation mode with what goes with it: adaptive gets fractional-even spacing and
// kDefaultRefineSteps Newton steps per pixel; uniform (the thesis's) equal spacing and none.
void useTessMode(RenderSettings& settings, TessMode mode);

// The settings the mesh program draws a mesh with: these, with its own exact normals where they ask
// for the baked normal map (that map is over a parametric surface's uvs, not the mesh's).
RenderSettings meshDrawSettings(const RenderSettings& settings);

// The program variant (core/glsl_generator.h) these settings draw with.
ProgramVariant programVariant(const RenderSettings& settings, NoiseLookup noise = kDefaultNoiseLookup);

// What the tessellator needs to know of a graph's displacement over the drawn surface: guaranteed
// bounds of h, its highest spatial frequency (cycles per object unit; 0: none known) and a bound on
// |grad h| (< 0: none). Non-finite bounds turn culling off and size edges on the baked range.
struct DisplacementBounds {
    std::array<double, 2> height{0.0, 0.0};
    double maxFrequency = 0.0;
    double rate = -1.0;
};
DisplacementBounds displacementBoundsOf(const GraphBounds& bounds);
void applyDisplacementBounds(RenderSettings& settings, const DisplacementBounds& bounds);

struct UniformValue {
    std::string name;
    std::string glslType;       // float, int, ivec2, vec2, vec3, vec4, sampler2D
    std::vector<double> value;  // components; samplers: the texture unit
};

// Texture units of the templates' samplers; image nodes take the units from kFirstImageUnit on.
inline constexpr int kHeightTextureUnit = 0;
inline constexpr int kNormalMapUnit = 1;
inline constexpr int kFirstImageUnit = 2;
// The environment map (u_environmentMap): above the interpreter's and the noise tables' reserved
// units (app/render/interpreter_buffers.h: 30, 31; app/render/noise_tables.h: 32, 33).
inline constexpr int kEnvironmentMapUnit = 34;

// The stage templates' uniforms for a program kind (camera and model matrices excepted: they are
// the renderer's per-frame state).
std::vector<UniformValue> templateUniforms(ProgramKind kind, const RenderSettings& settings);

// The generated material's uniforms with the graph's current values, and its samplers' units.
std::vector<UniformValue> materialUniforms(const Graph& graph, const MaterialGlsl& material);

}  // namespace relevo
