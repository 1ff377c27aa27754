// The material renderer: generated programs, uniforms, bake, draw and GPU evaluation. Baked maps
// and image textures (pixels, uploads, non-finite texels) are material_maps.cpp.
#include "app/render/material_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <glm/gtc/type_ptr.hpp>

#include "app/gl/render_target.h"
#include "core/bounds.h"
#include "core/eval.h"
#include "core/material_images.h"
#include "core/mesh_domain.h"
#include "core/patch_grid.h"

namespace relevo {

// [SECTION] Programs
MaterialRenderer::MaterialRenderer(ImageLoader* images, std::string baseDir, int maxTessLevel)
    : images_(images), baseDir_(std::move(baseDir)), maxTessLevel_(maxTessLevel), emptyVao_(gl::VertexArray::create()),
      noiseTables_(NoiseTables::create()) {
    // A flat height map and a straight-up normal map until a bake or setMaps provides real ones.
    setMaps(ImagePixels{1, 1, 1, {0.0f}}, ImagePixels{1, 1, 3, {0.5f, 0.5f, 1.0f}});
    // Image nodes are sampled in the TES, the fragment and the compute stage: the smallest of their
    // unit counts bounds them (GL 4.5 guarantees 16 each).
    GLint units = 0;
    for (GLenum limit : {GL_MAX_TEXTURE_IMAGE_UNITS, GL_MAX_TESS_EVALUATION_TEXTURE_IMAGE_UNITS, GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS}) {
        GLint n = 0;
        glGetIntegerv(limit, &n);
        if (n > 0) units = units > 0 ? std::min(units, n) : n;
    }
    if (units <= 0) units = 16;
    // A texture larger than this is incomplete and samples as 0: such images are refused instead.
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &driverMaxTextureSize_);
    if (driverMaxTextureSize_ <= 0) driverMaxTextureSize_ = 16384;  // GL 4.5 guarantees at least 16384
    maxTextureSize_ = driverMaxTextureSize_;
    // The generated programs keep every parameter in a uniform; the smallest stage limit bounds them.
    GLint components = 0;
    for (GLenum limit : {GL_MAX_TESS_EVALUATION_UNIFORM_COMPONENTS, GL_MAX_FRAGMENT_UNIFORM_COMPONENTS, GL_MAX_COMPUTE_UNIFORM_COMPONENTS}) {
        GLint n = 0;
        glGetIntegerv(limit, &n);
        if (n > 0) components = components > 0 ? std::min(components, n) : n;
    }
    if (components > 0) uniformComponentLimit_ = components;
    maxImageNodes_ = std::clamp(units - kFirstImageUnit, 0, kNoisePermutationUnit - kFirstImageUnit);  // below the noise tables' units
    // Mesa 22's llvmpipe rasterises only the first ~65 536 tessellated vertices of a draw and
    // silently drops the rest (seen with 16 × 16 patches at level 32); 15 patches at level 64 stay
    // under that, so there a draw covers at most 15 patches; a triangle patch at level 64 has about
    // 3 200 vertices, so a mesh draw covers at most 20 triangles.
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (renderer && std::string_view(renderer).find("llvmpipe") != std::string_view::npos) {
        maxPatchesPerDraw_ = 15;
        maxTrianglesPerDraw_ = 20;
    }
}

bool MaterialRenderer::checkTextureUnits(const MaterialGlsl& material, Diagnostics& diagnostics) const {
    // A texture noise lookup takes one of the units per stage too, and the fragment stages' environment map one.
    const int maxImageNodes = maxImageNodes_ - (usesNoiseTable(material, noiseLookup_) ? 1 : 0) - 1;
    if (material.samplers.size() <= static_cast<std::size_t>(maxImageNodes)) return true;
    const SamplerBinding& first = material.samplers[static_cast<std::size_t>(maxImageNodes)];
    diagnostics.push_back(Diagnostic::error(ErrorCode::Gpu, std::to_string(material.samplers.size()) +
                                                                " image nodes reach the output, but this GPU samples at most " +
                                                                std::to_string(maxImageNodes_ + kFirstImageUnit) + " textures per shader stage, " +
                                                                std::to_string(kFirstImageUnit) + " of them the height and normal maps, one the environment map" +
                                                                (maxImageNodes + 1 < maxImageNodes_ ? ", one the noise table" : "") + ": at most " +
                                                                std::to_string(maxImageNodes) + " image nodes (this one is number " +
                                                                std::to_string(maxImageNodes + 1) + ")")
                              .onNode(first.node));
    return false;
}

void MaterialRenderer::setBaseDir(std::string baseDir) {
    if (baseDir == baseDir_) return;
    baseDir_ = std::move(baseDir);
    nodeImages_.clear();
    imageTextures_.clear();
    bounds_.clear();
    meshBounds_.reset();
}

namespace {

// Uniform components the template's own uniforms take in one stage, at most (matrices, camera,
// tessellation and POM settings: about 150 today), kept free for them.
constexpr int kTemplateUniformComponents = 256;

// Why the generated programs' uniforms do not fit a stage ("" when they do). Components are counted
// as the default uniform block may lay them out: a vec3 takes a whole vec4, and so does an element
// of an array (a Perlin batch's u_perlin_frequency[3]: drivers may pad array elements to vec4).
std::string uniformOverflow(const MaterialGlsl& material, int limit) {
    int components = kTemplateUniformComponents;
    for (const UniformBinding& u : material.uniforms)
        components += u.name.back() == ']' || u.glslType == "vec3" || u.glslType == "vec4" ? 4 : u.glslType == "vec2" ? 2 : 1;
    if (components <= limit) return {};
    return "the generated programs would need " + std::to_string(components) + " uniform components in a stage (the driver allows " +
           std::to_string(limit) + ")";
}

}  // namespace

bool MaterialRenderer::setGraph(const Graph& graph, Diagnostics& diagnostics) {
    ValidatedGraph validated = validate(graph);
    diagnostics.insert(diagnostics.end(), validated.diagnostics.begin(), validated.diagnostics.end());
    if (!validated.ok) return false;
    graph_ = graph;
    bounds_.clear();  // bounds depend on parameter values too
    meshBounds_.reset();
    validated_ = std::move(validated);
    material_ = generateMaterial(graph_, validated_);
    Result<GraphProgram> lowered = lowerGraph(graph_, validated_, {});
    interpreted_.reset();
    if (lowered) {
        interpreted_ = std::move(*lowered);
        notInterpretable_.clear();
        interpreterMaterial_ = interpreterMaterial(*interpreted_);
        interpreterBuffers_.upload(*interpreted_);
    } else {
        notInterpretable_ = lowered.error().message;
    }
    notSpecialisable_ = uniformOverflow(material_, uniformComponentLimit_);
    if (!notSpecialisable_.empty()) {
        if (!interpreted_) {
            diagnostics.push_back(Diagnostic::error(ErrorCode::Gpu, notSpecialisable_ + ", and the graph interpreter cannot run it: " + notInterpretable_));
            return false;
        }
        diagnostics.push_back(Diagnostic::warning(ErrorCode::Gpu, notSpecialisable_ + ": drawn through the graph interpreter"));
    }
    nodeImages_.clear();
    const bool ok = checkTextureUnits(material_, diagnostics) && loadImages(material_, diagnostics);
    dropUnusedTextures();
    return ok;
}

void MaterialRenderer::dropUnusedTextures() {
    std::set<const ImageSampler*> used;
    for (const auto& [node, image] : nodeImages_) used.insert(image.get());
    std::erase_if(imageTextures_, [&](const auto& entry) { return !used.count(entry.first); });
}

bool MaterialRenderer::loadImages(const MaterialGlsl& material, Diagnostics& diagnostics) {
    // The nodes loaded already go in again (the loader has them decoded), so that the budget covers
    // everything this renderer holds for the graph, a probe's extra images included.
    std::vector<NodeId> nodes;
    bool fresh = false;
    for (const auto& [node, image] : nodeImages_) nodes.push_back(node);
    for (const SamplerBinding& s : material.samplers)
        if (std::find(nodes.begin(), nodes.end(), s.node) == nodes.end()) {
            nodes.push_back(s.node);
            fresh = true;
        }
    if (!fresh) return true;
    MaterialImageLimits limits;
    limits.maxSide = maxTextureSize_;
    limits.sideLimit = "GL_MAX_TEXTURE_SIZE of this GPU";
    const MaterialImages loaded = loadMaterialImages(graph_, nodes, images_, baseDir_, diagnostics, limits);
    bool ok = loaded.ok;
    std::map<const ImageSampler*, Diagnostic> refused;  // by the GPU: reported at each node, tried once
    for (const auto& [node, image] : loaded.byNode) {
        if (!imageTextures_.count(image.get()) && !refused.count(image.get())) {
            if (Result<gl::Texture> texture = uploadImageTexture(image->pixels()))
                imageTextures_.emplace(image.get(), ImageTexture{image, std::move(*texture)});
            else
                refused.emplace(image.get(), std::move(texture).error());
        }
        if (auto it = refused.find(image.get()); it != refused.end()) {
            const Node* n = graph_.findNode(node);
            const std::string path = n ? resolvePath(baseDir_, graph_.param(*n, "path").text) : std::string();
            diagnostics.push_back(Diagnostic::error(it->second.code, "cannot use image '" + path + "': " + it->second.message)
                                      .at(imagePathPointer(graph_, node), node));
            ok = false;
            continue;
        }
        nodeImages_[node] = image;
    }
    return ok;
}

std::string_view evaluationPathName(EvaluationPath p) { return p == EvaluationPath::Interpreted ? "interpreted" : "specialised"; }

EvaluationPath MaterialRenderer::drawnPath() const {
    const bool interpret = path_ == EvaluationPath::Interpreted || !notSpecialisable_.empty();
    return interpret && interpreted_ ? EvaluationPath::Interpreted : EvaluationPath::Specialised;
}

const MaterialGlsl& MaterialRenderer::materialFor(EvaluationPath path) const {
    return path == EvaluationPath::Interpreted && interpreted_ ? interpreterMaterial_ : material_;
}

Result<ShaderProgramSource> MaterialRenderer::source(ProgramKind kind, const ProgramVariant& variant, EvaluationPath path) const {
    ProgramVariant v = variant;
    v.noise = noiseLookup_;  // the renderer's choice (the bench compares them)
    return assembleProgram(kind, materialFor(path), v);
}

bool MaterialRenderer::programCached(ProgramKind kind, const ProgramVariant& variant, EvaluationPath path) const {
    auto src = source(kind, variant, path);
    return !src || cache_.find(toGl(src->stages)) != nullptr;
}

gl::ProgramSources MaterialRenderer::toGl(const StageSources& s) const {
    gl::ProgramSources g;
    g.vertex = s.vertex;
    g.tessControl = s.tessControl;
    g.tessEvaluation = s.tessEvaluation;
    g.fragment = s.fragment;
    g.compute = s.compute;
    return g;
}

gl::LinkedProgram* MaterialRenderer::compile(const ShaderProgramSource& source, Diagnostics& diagnostics) {
    const gl::ProgramResult& result = cache_.get(toGl(source.stages));
    if (result.ok()) return result.program.get();
    // Every log line goes to the node (or shader file) it came from, through the #line markers. A line
    // in a node type's snippet (nodes/<type>.glsl) also names the graph's first node of that type.
    auto nodeOf = [&](const SourceOrigin& o) -> NodeId {
        if (o.kind == SourceOrigin::Kind::Node) return o.node;
        const std::string prefix = "nodes/", suffix = ".glsl";
        if (o.kind != SourceOrigin::Kind::Library || o.file.size() <= prefix.size() + suffix.size() ||
            o.file.compare(0, prefix.size(), prefix) != 0 || o.file.compare(o.file.size() - suffix.size(), suffix.size(), suffix) != 0)
            return -1;
        const std::string type = o.file.substr(prefix.size(), o.file.size() - prefix.size() - suffix.size());
        for (NodeId id : validated_.order)
            if (const Node* n = graph_.findNode(id); n && n->type == type) return id;
        return -1;
    };
    for (const gl::ProgramError& e : result.errors)
        for (const MappedShaderError& m : mapShaderLog(e.log, source.origins)) {
            diagnostics.push_back(Diagnostic::error(ErrorCode::Shader, std::string(e.stage ? gl::stageName(*e.stage) : "link") + " shader: " + m.message)
                                      .inFile(m.origin.kind == SourceOrigin::Kind::Node ? std::string() : m.origin.file)
                                      .onNode(nodeOf(m.origin))
                                      .atLine(m.line));
        }
    return nullptr;
}

gl::LinkedProgram* MaterialRenderer::program(ProgramKind kind, const ProgramVariant& variant, Diagnostics& diagnostics,
                                             EvaluationPath path) {
    auto src = source(kind, variant, path);
    if (!src) {
        diagnostics.push_back(std::move(src).error());
        return nullptr;
    }
    return compile(*src, diagnostics);
}

void MaterialRenderer::applyUniforms(gl::LinkedProgram& program, ProgramKind kind, const RenderSettings& settings,
                                     const MaterialGlsl& generated) const {
    const std::vector<UniformValue> material = materialUniforms(graph_, generated);
    auto apply = [&](const UniformValue& u) {
        const std::vector<double>& v = u.value;
        if (u.glslType == "int" || u.glslType == "sampler2D") program.set(u.name, static_cast<int>(v[0]));
        else if (u.glslType == "ivec2") program.set(u.name, glm::ivec2(static_cast<int>(v[0]), static_cast<int>(v[1])));
        else if (u.glslType == "float") program.set(u.name, static_cast<float>(v[0]));
        else if (u.glslType == "vec2") program.set(u.name, glm::vec2(v[0], v[1]));
        else if (u.glslType == "vec3") program.set(u.name, glm::vec3(v[0], v[1], v[2]));
        else if (u.glslType == "vec4") program.set(u.name, glm::vec4(v[0], v[1], v[2], v[3]));
        else if (u.glslType == "mat3") {
            glm::mat3 m;
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r) m[c][r] = static_cast<float>(v[static_cast<std::size_t>(3 * c + r)]);
            program.set(u.name, m);
        }
    };
    for (const UniformValue& u : templateUniforms(kind, settings)) apply(u);
    for (const UniformValue& u : material) apply(u);
    glBindTextureUnit(kHeightTextureUnit, heightTexture_.id());
    glBindTextureUnit(kNormalMapUnit, normalTexture_.id());
    noiseTables_.bind();
    glBindTextureUnit(kEnvironmentMapUnit, environmentTexture_ ? environmentTexture_.id() : 0);
    if (!interpreterBuffers_.empty()) interpreterBuffers_.bind();
    // The samplers of the program's own material: a probe's can differ from the drawn material's.
    for (const SamplerBinding& s : generated.samplers) {
        auto image = nodeImages_.find(s.node);
        if (image == nodeImages_.end()) continue;
        if (auto it = imageTextures_.find(image->second.get()); it != imageTextures_.end())
            glBindTextureUnit(static_cast<GLuint>(kFirstImageUnit + s.unit), it->second.texture.id());
    }
}

Status MaterialRenderer::setEnvironment(std::shared_ptr<const EnvironmentMap> map) {
    if (map == environment_) return {};
    environment_.reset();
    environmentTexture_ = gl::Texture();
    if (!map) return {};
    Result<gl::Texture> texture = uploadImageTexture(map->pixels, {.mipmapped = true, .clampRows = true});
    if (!texture) return std::move(texture).error();
    environmentTexture_ = std::move(*texture);
    environment_ = std::move(map);
    return {};
}

// [SECTION] Bake
void MaterialRenderer::setMaps(const ImagePixels& height, const ImagePixels& normal) {
    heightTexture_ = uploadTexture(height, false);
    normalTexture_ = uploadTexture(normal, false);
}

std::optional<BakedMaps> MaterialRenderer::bake(int size, const RenderSettings& settings, Diagnostics& diagnostics, bool normals) {
    ProgramVariant variant = programVariant(settings);
    variant.bakeNormals = normals;
    gl::LinkedProgram* p = program(ProgramKind::Bake, variant, diagnostics, drawnPath());
    if (!p) return std::nullopt;
    auto target = gl::RenderTarget::create({size, size, {gl::ColorFormat::RGBA32F}, gl::DepthFormat::None});
    if (!target) {
        diagnostics.push_back(Diagnostic::error(ErrorCode::Gpu, "cannot bake at " + std::to_string(size) + "²: " + target.error().message));
        return std::nullopt;
    }
    GLint previous = 0, viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    glGetIntegerv(GL_VIEWPORT, viewport);
    target->bind();
    applyUniforms(*p, ProgramKind::Bake, settings, materialFor(drawnPath()));
    p->set("u_bakeSize", glm::vec2(size, size));
    p->use();
    glDisable(GL_DEPTH_TEST);
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    BakedMaps maps;
    maps.size = size;
    maps.heightNormal = target->readPixelsFloat(0);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);  // the caller's, not the bake's
    if (!repairNonFiniteTexels(maps, diagnostics)) return std::nullopt;
    setMaps(maps.heightPixels(), maps.normalPixels());
    return maps;
}

// [SECTION] Draw
gl::LinkedProgram* MaterialRenderer::prepareDraw(ProgramKind kind, RenderSettings& s, const DisplacementBounds& bounds,
                                                 const OrbitCamera& camera, double aspect, Diagnostics& diagnostics) {
    gl::LinkedProgram* p = program(kind, programVariant(s), diagnostics, drawnPath());
    if (!p) return nullptr;
    s.maxTessLevel = maxTessLevel_;
    applyDisplacementBounds(s, bounds);
    applyUniforms(*p, kind, s, materialFor(drawnPath()));
    GLint viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, viewport);
    p->set("u_viewportSize", glm::vec2(viewport[2], viewport[3]));
    const glm::mat4 identity(1.0f);
    p->set("u_model", identity);
    p->set("u_modelInverse", identity);
    p->set("u_normalMatrix", glm::mat3(1.0f));
    p->set("u_viewProjection", camera.viewProjection(aspect));
    p->set("u_cameraWorld", camera.eye());
    return p;
}

bool MaterialRenderer::draw(ProgramKind variant, const RenderSettings& settings, const OrbitCamera& camera, double aspect,
                            Diagnostics& diagnostics) {
    if (variant == ProgramKind::Mesh) return drawMesh(settings, camera, aspect, diagnostics);
    RenderSettings s = settings;
    gl::LinkedProgram* p = prepareDraw(variant, s, displacementBounds(s.surface, s.shape), camera, aspect, diagnostics);
    if (!p) return false;
    GLint viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, viewport);
    const std::array<int, 2> grid =
        drawPatchGrid(s, {camera.eye(), 0.5 * viewport[3] * camera.projection(aspect)[1][1], maxTessLevel_});
    p->set("u_patchCount", glm::ivec2(grid[0], grid[1]));
    p->use();
    glEnable(GL_DEPTH_TEST);
    glBindVertexArray(emptyVao_.id());
    glPatchParameteri(GL_PATCH_VERTICES, 4);
    const int instances = std::max(settings.instanceCount, 1);
    const int perDraw = settings.instancesPerDraw > 0 ? settings.instancesPerDraw : instances;
    const int patches = grid[0] * grid[1];
    const int patchesPerDraw = maxPatchesPerDraw_ > 0 ? std::min(maxPatchesPerDraw_, patches) : patches;
    for (int base = 0; base < instances; base += perDraw) {
        p->set("u_instanceBase", base);
        // gl_VertexID counts from the draw's first vertex, so a range of patches keeps its uvs.
        for (int first = 0; first < patches; first += patchesPerDraw)
            glDrawArraysInstanced(GL_PATCHES, 4 * first, 4 * std::min(patchesPerDraw, patches - first),
                                  std::min(perDraw, instances - base));
        if (base + perDraw < instances) glFlush();  // each chunk its own submission
    }
    return true;
}

// [SECTION] Mesh
Status MaterialRenderer::setMesh(std::shared_ptr<const TriangleMesh> mesh) {
    meshBounds_.reset();
    meshBuffers_.reset();
    mesh_ = std::move(mesh);
    if (!mesh_) return {};
    Result<MeshBuffers> uploaded = MeshBuffers::upload(*mesh_);
    if (!uploaded) {
        mesh_.reset();
        return std::move(uploaded).error();
    }
    meshBuffers_ = std::move(*uploaded);
    return {};
}

const DisplacementBounds& MaterialRenderer::meshDisplacementBounds() {
    if (!meshBounds_) {
        const BoundsDomain domain = mesh_ ? meshDomain(*mesh_) : BoundsDomain{};
        meshBounds_ = displacementBoundsOf(relevo::graphBounds(graph_, validated_, domain, images_, baseDir_));
    }
    return *meshBounds_;
}

bool MaterialRenderer::drawMesh(const RenderSettings& settings, const OrbitCamera& camera, double aspect, Diagnostics& diagnostics) {
    if (!meshBuffers_) {
        diagnostics.push_back(Diagnostic::error(ErrorCode::Internal, "no mesh to draw"));
        return false;
    }
    RenderSettings s = meshDrawSettings(settings);
    gl::LinkedProgram* p = prepareDraw(ProgramKind::Mesh, s, meshDisplacementBounds(), camera, aspect, diagnostics);
    if (!p) return false;
    p->use();
    glEnable(GL_DEPTH_TEST);
    meshBuffers_->drawPatches(maxTrianglesPerDraw_);
    return true;
}

// [SECTION] Bounds
const DisplacementBounds& MaterialRenderer::displacementBounds(SurfaceKind surface, const SurfaceShape& shape) {
    const auto key = std::make_pair(static_cast<int>(surface), surfaceShapeUniform(surface, shape));
    auto it = bounds_.find(key);
    if (it == bounds_.end()) {
        const GraphBounds g = relevo::graphBounds(graph_, validated_, surfaceDomain(surface, shape), images_, baseDir_);
        it = bounds_.emplace(key, displacementBoundsOf(g)).first;
    }
    return it->second;
}

// [SECTION] GPU evaluation
std::optional<std::vector<std::array<double, 3>>> MaterialRenderer::evaluate(const std::vector<SurfacePoint>& points,
                                                                             const std::optional<PinRef>& probe,
                                                                             Diagnostics& diagnostics) {
    auto jets = runEval(points, nullptr, probe, diagnostics);
    if (!jets) return std::nullopt;
    std::vector<std::array<double, 3>> values(jets->size());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = (*jets)[i].value;
    return values;
}

std::optional<std::vector<MaterialRenderer::GpuJet>> MaterialRenderer::evaluateJets(
    const std::vector<SurfacePoint>& points, const std::array<SurfaceTangent, 2>& tangents,
    const std::optional<PinRef>& probe, Diagnostics& diagnostics) {
    return runEval(points, &tangents, probe, diagnostics);
}

std::optional<MaterialRenderer::NodeValues> MaterialRenderer::evaluateNodes(const std::vector<SurfacePoint>& points,
                                                                          Diagnostics& diagnostics) {
    const Result<GraphProgram> traced = lowerGraphForTrace(graph_, validated_);
    if (!traced) return std::nullopt;
    std::vector<float> values;
    if (!runEval(points, nullptr, std::nullopt, diagnostics, &*traced, &values)) return std::nullopt;
    NodeValues out;
    const std::size_t n = points.size();
    for (std::size_t slot = 0; slot < traced->traced.size(); ++slot) {
        const Node& node = *graph_.findNode(traced->traced[slot]);
        // Registers hold garbage past a value's dimension; a probe pads it with zeros.
        const std::size_t dims = static_cast<std::size_t>(dimension(validated_.pinType(node, findNodeDef(node.type)->outputs.front())));
        std::vector<std::array<double, 3>>& v = out[node.id];
        v.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t c = 0; c < dims; ++c) v[i][c] = values[4 * (slot * n + i) + c];
    }
    // The surface-point nodes take no instruction: their values are the points'.
    for (const Node& node : graph_.nodes) {
        if (node.type != "position" && node.type != "uv" && node.type != "normal") continue;
        std::vector<std::array<double, 3>>& v = out[node.id];
        v.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            v[i] = node.type == "position" ? points[i].position
                   : node.type == "normal" ? points[i].normal
                                           : std::array<double, 3>{points[i].uv[0], points[i].uv[1], 0.0};
    }
    return out;
}

std::optional<std::vector<MaterialRenderer::GpuJet>> MaterialRenderer::runEval(
    const std::vector<SurfacePoint>& points, const std::array<SurfaceTangent, 2>* tangents,
    const std::optional<PinRef>& probe, Diagnostics& diagnostics, const GraphProgram* traced, std::vector<float>* traceValues) {
    GenerateOptions options;
    options.probe = probe;
    // The interpreter runs the probe from buffers of its own; the generated code is generated for it.
    InterpreterBuffers probeBuffers;
    std::optional<GraphProgram> lowered;
    if (traced) lowered = *traced;
    else if (drawnPath() == EvaluationPath::Interpreted) lowered = lowerGraph(graph_, validated_, options).toOptional();
    if (lowered) probeBuffers.upload(*lowered);
    const MaterialGlsl probed = lowered ? interpreterMaterial(*lowered, traced != nullptr) : generateMaterial(graph_, validated_, options);
    ProgramVariant evalVariant;
    evalVariant.noise = noiseLookup_;
    auto src = assembleProgram(ProgramKind::Eval, probed, evalVariant);
    if (!src) {
        diagnostics.push_back(std::move(src).error());
        return std::nullopt;
    }
    gl::LinkedProgram* p = compile(*src, diagnostics);
    if (!p) return std::nullopt;
    if (!checkTextureUnits(probed, diagnostics) || !loadImages(probed, diagnostics)) return std::nullopt;  // a probe may reach images the material does not use
    const std::size_t n = points.size();
    std::vector<float> position(4 * std::max<std::size_t>(n, 1)), uv(position.size()), normal(position.size());
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t c = 0; c < 3; ++c) {
            position[4 * i + c] = static_cast<float>(points[i].position[c]);
            normal[4 * i + c] = static_cast<float>(points[i].normal[c]);
            if (c < 2) uv[4 * i + c] = static_cast<float>(points[i].uv[c]);
        }
    gl::Buffer buffers[5] = {gl::Buffer::create(), gl::Buffer::create(), gl::Buffer::create(), gl::Buffer::create(),
                             gl::Buffer::create()};
    const std::vector<float>* data[3] = {&position, &uv, &normal};
    for (GLuint b = 0; b < 3; ++b) {
        glNamedBufferStorage(buffers[b].id(), static_cast<GLsizeiptr>(data[b]->size() * sizeof(float)), data[b]->data(), 0);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b, buffers[b].id());
    }
    const GLsizeiptr resultBytes = static_cast<GLsizeiptr>(position.size() * sizeof(float));
    glNamedBufferStorage(buffers[3].id(), resultBytes, nullptr, GL_MAP_READ_BIT);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, buffers[3].id());
    glNamedBufferStorage(buffers[4].id(), tangents ? 2 * resultBytes : 16, nullptr, GL_MAP_READ_BIT);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, buffers[4].id());
    applyUniforms(*p, ProgramKind::Eval, RenderSettings{}, probed);
    if (lowered) probeBuffers.bind();
    gl::Buffer traceBuffer = gl::Buffer::create();
    const GLsizeiptr traceBytes =
        static_cast<GLsizeiptr>(std::max<std::size_t>(traced ? traced->traced.size() * n : 0, 1) * 4 * sizeof(float));
    if (traced) {
        glNamedBufferStorage(traceBuffer.id(), traceBytes, nullptr, GL_MAP_READ_BIT);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, traceBuffer.id());
        p->set("u_tracePoints", static_cast<int>(n));
    }
    p->set("u_pointCount", static_cast<int>(n));
    p->set("u_jets", tangents ? 1 : 0);
    if (tangents)
        for (int k = 0; k < 2; ++k) {
            const SurfaceTangent& t = (*tangents)[static_cast<std::size_t>(k)];
            std::string index = "[";
            index += static_cast<char>('0' + k);
            index += ']';
            p->set("u_seedPosition" + index, glm::vec3(t.position[0], t.position[1], t.position[2]));
            p->set("u_seedUv" + index, glm::vec2(t.uv[0], t.uv[1]));
            p->set("u_seedNormal" + index, glm::vec3(t.normal[0], t.normal[1], t.normal[2]));
        }
    p->use();
    glDispatchCompute(static_cast<GLuint>((n + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<float> out(position.size()), derivatives(tangents ? 2 * position.size() : 0);
    glGetNamedBufferSubData(buffers[3].id(), 0, resultBytes, out.data());
    if (tangents) glGetNamedBufferSubData(buffers[4].id(), 0, 2 * resultBytes, derivatives.data());
    if (traced && traceValues) {
        traceValues->resize(static_cast<std::size_t>(traceBytes) / sizeof(float));
        glGetNamedBufferSubData(traceBuffer.id(), 0, traceBytes, traceValues->data());
    }
    std::vector<GpuJet> jets(n);
    for (std::size_t i = 0; i < n; ++i) {
        jets[i].value = {out[4 * i], out[4 * i + 1], out[4 * i + 2]};
        if (!tangents) continue;
        for (std::size_t k = 0; k < 2; ++k) {
            const float* d = &derivatives[4 * (2 * i + k)];
            jets[i].derivatives[k] = {d[0], d[1], d[2]};
        }
    }
    return jets;
}

}  // namespace relevo
