// Values of every uniform the stage templates and the generated material declare.
#include "core/render_settings.h"

#include <cmath>

#include "core/patch_grid.h"

namespace relevo {

RenderSettings renderSettingsFor(const MaterialSettings& m) {
    RenderSettings s;
    s.surface = m.surface;
    s.heightScale = m.heightScale;
    s.tessInner = m.tessInner;
    s.tessOuter = m.tessOuter;
    s.patches = m.patches;
    s.pixelsPerEdge = m.pixelsPerEdge;
    useTessMode(s, m.tessellation);
    s.pomMinSamples = m.pomMinSamples;
    s.pomMaxSamples = m.pomMaxSamples;
    s.pomSoftShadows = m.pomSoftShadows;
    s.lightDirection = m.lightDirection;
    return s;
}

void useTessMode(RenderSettings& s, TessMode mode) {
    const bool adaptive = mode == TessMode::Adaptive;
    s.tessMode = mode;
    s.spacing = adaptive ? TessSpacing::FractionalEven : TessSpacing::Equal;
    s.refineSteps = adaptive ? kDefaultRefineSteps : 0;
}

DisplacementBounds displacementBoundsOf(const GraphBounds& g) { return {{g.height.lo, g.height.hi}, g.maxFrequency, g.rate}; }

void applyDisplacementBounds(RenderSettings& s, const DisplacementBounds& b) {
    const bool finite = std::isfinite(b.height[0]) && std::isfinite(b.height[1]);
    s.heightBounds = finite ? b.height : s.heightRange;
    if (!finite) s.cullPatches = false;
    s.detailFrequency = s.detailCap && std::isfinite(b.maxFrequency) && b.maxFrequency > 0 ? b.maxFrequency : 0.0;
    s.heightRate = std::isfinite(b.rate) ? b.rate : -1.0;
}

namespace {
UniformValue f(const char* name, double v) { return {name, "float", {v}}; }
UniformValue i(const char* name, int v) { return {name, "int", {double(v)}}; }
UniformValue iv2(const char* name, const std::array<int, 2>& v) { return {name, "ivec2", {double(v[0]), double(v[1])}}; }
UniformValue v2(const char* name, const std::array<double, 2>& v) { return {name, "vec2", {v[0], v[1]}}; }
UniformValue v3(const char* name, const std::array<double, 3>& v) { return {name, "vec3", {v[0], v[1], v[2]}}; }
UniformValue sampler(const char* name, int unit) { return {name, "sampler2D", {double(unit)}}; }

std::array<double, 3> normalised(const std::array<double, 3>& v) {
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return len > 0 ? std::array<double, 3>{v[0] / len, v[1] / len, v[2] / len} : std::array<double, 3>{0, 0, 1};
}
}  // namespace

std::vector<UniformValue> templateUniforms(ProgramKind kind, const RenderSettings& s) {
    const std::array<float, 4> shape = surfaceShapeUniform(s.surface, s.shape);
    std::vector<UniformValue> u{
        i("u_surface", static_cast<int>(s.surface)),
        {"u_surfaceShape", "vec4", {shape[0], shape[1], shape[2], shape[3]}},
        f("u_heightScale", s.heightScale),
    };
    const bool mesh = kind == ProgramKind::Mesh;  // one draw of the mesh's triangles: no patch grid, no instances
    const bool surfaceProgram = kind == ProgramKind::Tessellated || kind == ProgramKind::Pom || mesh;
    if (surfaceProgram) {
        const int level = kind == ProgramKind::Pom ? s.pomTessLevel : 0;
        u.push_back(f("u_tessInner", level ? level : s.tessInner));
        u.push_back(f("u_tessOuter", level ? level : s.tessOuter));
        u.push_back(f("u_maxTessLevel", s.maxTessLevel));
        u.push_back(i("u_tessMode", static_cast<int>(s.tessMode)));
        if (!mesh) u.push_back(iv2("u_patchCount", requestedPatchGrid(s)));  // per draw: drawPatchGrid
        u.push_back(f("u_pixelsPerEdge", s.pixelsPerEdge));
        u.push_back(v2("u_viewportSize", {800.0, 600.0}));  // per draw (the viewport); MaterialRenderer::draw sets it
        u.push_back(i("u_cullPatches", s.cullPatches ? 1 : 0));
        // The POM variant's geometry is the smooth shell at the top of the relief: no detail to
        // cap, no slope; the tessellated variant's spans the guaranteed bounds.
        const bool pom = kind == ProgramKind::Pom;
        const std::array<double, 2> shell = pom ? std::array<double, 2>{s.heightBounds[1], s.heightBounds[1]} : s.heightBounds;
        u.push_back(v2("u_heightBounds", shell));
        u.push_back(f("u_detailFrequency", pom ? 0.0 : s.detailFrequency));
        u.push_back(f("u_heightRate", pom ? 0.0 : s.heightRate));
        if (!mesh) {
            u.push_back(i("u_instanceCount", s.instanceCount));
            u.push_back(i("u_instanceBase", 0));  // per draw; MaterialRenderer::draw sets it
            u.push_back(f("u_instanceSpacing", s.instanceSpacing));
        }
        u.push_back(v3("u_lightDirection", normalised(s.lightDirection)));
        u.push_back(f("u_ambient", s.ambient));
        u.push_back(f("u_specular", s.specular));
        u.push_back(f("u_shininess", s.shininess));
        u.push_back(f("u_normalEpsilon", s.normalEpsilon));
        if (kind == ProgramKind::Tessellated) u.push_back(i("u_refineSteps", s.refineSteps));
        if (!mesh) u.push_back(sampler("u_normalMap", kNormalMapUnit));
        u.push_back(i("u_shading", static_cast<int>(s.shading)));
        // The environment light (lib/lighting.glsl); each mat3 holds one channel's nine coefficients.
        const EnvironmentLighting& e = s.environment;
        u.push_back(i("u_environment", e.enabled ? 1 : 0));
        u.push_back(f("u_environmentStrength", e.enabled ? e.strength : 0.0));
        const double turn = e.enabled ? e.rotationDegrees * 3.14159265358979323846 / 180.0 : 0.0;
        u.push_back(v2("u_environmentRotation", {std::cos(turn), std::sin(turn)}));
        for (std::size_t c = 0; c < 3; ++c) {
            UniformValue m{std::string("u_environmentSh") + "RGB"[c], "mat3", {}};
            for (std::size_t k = 0; k < 9; ++k) m.value.push_back(e.enabled ? e.diffuse[k][c] : 0.0);
            u.push_back(std::move(m));
        }
        u.push_back(sampler("u_environmentMap", kEnvironmentMapUnit));
    }
    if (kind == ProgramKind::Pom) {
        u.push_back(v2("u_heightRange", s.heightRange));
        u.push_back(v2("u_shellRange", s.heightBounds));
        u.push_back(sampler("u_heightTexture", kHeightTextureUnit));
        u.push_back(i("u_pomMinSamples", s.pomMinSamples));
        u.push_back(i("u_pomMaxSamples", s.pomMaxSamples));
        u.push_back(i("u_pomSoftShadows", s.pomSoftShadows ? 1 : 0));
    }
    return u;
}

std::vector<UniformValue> materialUniforms(const Graph& graph, const MaterialGlsl& material) {
    std::vector<UniformValue> out;
    for (const UniformBinding& b : material.uniforms) {
        const Node* node = graph.findNode(b.node);
        if (!node) continue;
        const ParamValue v = graph.param(*node, b.param);
        UniformValue u{b.name, b.glslType, {}};
        for (int c = 0; c < componentCount(b.type); ++c) u.value.push_back(v.number[static_cast<std::size_t>(c)]);
        out.push_back(std::move(u));
    }
    for (const SamplerBinding& s : material.samplers) out.push_back({s.name, "sampler2D", {double(kFirstImageUnit + s.unit)}});
    return out;
}

RenderSettings meshDrawSettings(const RenderSettings& settings) {
    RenderSettings s = settings;
    if (s.normalSource == NormalSource::NormalMap) s.normalSource = NormalSource::Analytic;
    return s;
}

ProgramVariant programVariant(const RenderSettings& s, NoiseLookup noise) {
    ProgramVariant v(s.spacing);
    v.noise = noise;
    v.normals = s.normalSource;
    v.pomHeight = s.pomHeightSource;
    return v;
}

}  // namespace relevo
