// Draws a material graph with OpenGL: compiles its generated programs (cached by source hash), sets
// uniforms from the graph and the render settings, bakes it over the uv domain, draws the tessellated
// and POM variants, and evaluates it on the GPU. Needs a current GL 4.5 context; no image library,
// no window: images arrive through core's ImageLoader.
#pragma once
#include <algorithm>
#include <array>
#include <memory>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/gl/objects.h"
#include "app/gl/program.h"
#include "app/render/camera.h"
#include "app/render/interpreter_buffers.h"
#include "app/render/mesh_buffers.h"
#include "app/render/noise_tables.h"
#include "core/diagnostic.h"
#include "core/environment_map.h"
#include "core/eval.h"
#include "core/glsl_generator.h"
#include "core/graph_program.h"
#include "core/image.h"
#include "core/mesh.h"
#include "core/render_settings.h"

namespace relevo {

// The material baked over the surface's uv domain: h and the tangent-space normal per texel.
struct BakedMaps {
    int size = 0;
    std::vector<float> heightNormal;  // RGBA per texel, top row first: (h, n.x, n.y, n.z)
    double hmin = 0.0, hmax = 0.0;
    ImagePixels heightPixels() const;  // (h − hmin) / (hmax − hmin), one channel
    ImagePixels normalPixels() const;  // n · ½ + ½, three channels
};

// Which code evaluates the graph in draws, bakes and GPU evaluation: the programs generated for it
// (specialised: compiled per graph, the fastest to run), or the graph interpreter (compiled once
// per driver; a graph is buffer contents, so a structural edit draws in the next frame). Both give
// the same values (docs/ARCHITECTURE.md, "The graph interpreter").
enum class EvaluationPath { Specialised, Interpreted };

// Texels of a bake whose height or normal is NaN or ±inf (e.g. the graph divides by a value that
// reaches 0) can be neither stored nor drawn: hmin/hmax become the range of the finite heights, an
// infinite height the range's end on its side, a NaN height 0 clamped into the range, and such a
// texel's normal flat (0, 0, 1); one warning counts them and gives the first one's uv. False, with an
// error, when no height is finite. MaterialRenderer::bake applies it to every bake.
bool repairNonFiniteTexels(BakedMaps& maps, Diagnostics& diagnostics);
std::string_view evaluationPathName(EvaluationPath p);  // "specialised", "interpreted"

class MaterialRenderer {
public:
    // images may be null when no graph reads images; relative paths resolve against baseDir.
    MaterialRenderer(ImageLoader* images, std::string baseDir, int maxTessLevel);

    // Where relative image paths resolve from now on (a newly opened preset's folder); forgets the
    // images and bounds loaded so far, keeps the compiled programs.
    void setBaseDir(std::string baseDir);

    // Validates and generates code; false (with diagnostics) when the graph is invalid or an image
    // cannot be loaded. A value-only edit keeps the same source, so programs stay cached.
    bool setGraph(const Graph& graph, Diagnostics& diagnostics);
    const MaterialGlsl& material() const { return material_; }

    // The path draw(), bake() and evaluate() take (Specialised by default). A graph the interpreter
    // cannot run (interpretable() false, notInterpretable() says why) always takes its generated programs.
    void setEvaluationPath(EvaluationPath path) { path_ = path; }
    EvaluationPath drawnPath() const;
    bool interpretable() const { return interpreted_.has_value(); }
    const std::string& notInterpretable() const { return notInterpretable_; }
    const GraphProgram* interpreterProgram() const { return interpreted_ ? &*interpreted_ : nullptr; }
    // Why the generated programs cannot run the graph ("" when they can): more uniform components
    // than a stage of the driver takes. Then every draw takes the interpreter (its parameters are
    // buffer contents), or setGraph refuses the graph when the interpreter cannot run it either.
    const std::string& notSpecialisable() const { return notSpecialisable_; }
    // The uniform components a stage may use: the smallest of the driver's per-stage limits, queried
    // at construction; tests lower it to reach the fallback with a small graph.
    void setUniformComponentLimit(int components) { uniformComponentLimit_ = components; }

    // The compiled program of a kind; null with diagnostics mapped to nodes when it fails to compile.
    gl::LinkedProgram* program(ProgramKind kind, const ProgramVariant& variant, Diagnostics& diagnostics,
                               EvaluationPath path = EvaluationPath::Specialised);
    // Whether program(kind) would return at once: its result (success or failure) is in the cache.
    // The editor compiles at most one program per frame and keeps drawing the last good one meanwhile.
    bool programCached(ProgramKind kind, const ProgramVariant& variant, EvaluationPath path = EvaluationPath::Specialised) const;
    // How many programs this renderer has compiled (cache misses), for tests and the benchmark.
    std::size_t programsCompiled() const { return cache_.compileCount() + cache_.diskHits(); }
    // Where the noise library reads Perlin's permutation from (the same values either way); programs
    // assembled afterwards use it. For measurement and tests; the default is kDefaultNoiseLookup.
    void setNoiseLookup(NoiseLookup noise) { noiseLookup_ = noise; }
    NoiseLookup noiseLookup() const { return noiseLookup_; }
    // The assembled source of a kind (for export and tests); assembleProgram's error.
    Result<ShaderProgramSource> source(ProgramKind kind, const ProgramVariant& variant, EvaluationPath path = EvaluationPath::Specialised) const;

    // Bakes the current graph at size × size on the GPU, uploads the result as the POM height texture
    // and the normal map, and returns it. Heights alone (the undisplaced normal beside them) when
    // `normals` is false: a value evaluation per texel instead of a jet, for draws whose normals do
    // not come from the map (heightsSuffice).
    std::optional<BakedMaps> bake(int size, const RenderSettings& settings, Diagnostics& diagnostics, bool normals = true);
    // Whether draws with these settings read only the baked heights, not the baked normals.
    static bool heightsSuffice(const RenderSettings& settings) { return settings.normalSource != NormalSource::NormalMap; }
    // Uses these maps (e.g. loaded from files) as the POM height texture and the normal map instead.
    void setMaps(const ImagePixels& height, const ImagePixels& normal);

    // Draws one variant into the bound framebuffer's current viewport (ProgramKind::Mesh: drawMesh).
    bool draw(ProgramKind variant, const RenderSettings& settings, const OrbitCamera& camera, double aspect,
              Diagnostics& diagnostics);

    // The user's mesh that ProgramKind::Mesh draws (null: none), uploaded now; a Gpu error when the
    // driver cannot hold it (then there is no mesh). Kept across setGraph.
    Status setMesh(std::shared_ptr<const TriangleMesh> mesh);
    const TriangleMesh* mesh() const { return mesh_.get(); }
    // Draws the mesh displaced by the graph into the bound framebuffer's viewport: triangle patches
    // at the settings' levels, exact normals (or the thesis's differences; never the parametric
    // surface's baked normal map), one instance. An error when there is no mesh.
    bool drawMesh(const RenderSettings& settings, const OrbitCamera& camera, double aspect, Diagnostics& diagnostics);
    // The guaranteed bounds of the displacement over the mesh (core/mesh_domain.h), cached until
    // the graph or the mesh changes.
    const DisplacementBounds& meshDisplacementBounds();

    // The environment map that lights draws whose settings enable it (null: none, and its unit holds
    // no texture); uploaded now, once per map, and kept across setGraph. An Image error when the
    // driver refuses the texture (then there is none). The settings carry its coefficients and
    // strength (environmentLighting in core/environment_map.h); this is its texture.
    Status setEnvironment(std::shared_ptr<const EnvironmentMap> map);
    const EnvironmentMap* environment() const { return environment_.get(); }
    unsigned environmentTexture() const { return environmentTexture_.id(); }  // 0: none

    // The largest image side this renderer makes a texture of: the context's GL_MAX_TEXTURE_SIZE, or
    // less when set (tests fake a small limit instead of a huge image). Takes effect at the next setGraph.
    int maxTextureSize() const { return maxTextureSize_; }
    void setMaxTextureSize(int size) { maxTextureSize_ = std::clamp(size, 1, driverMaxTextureSize_); }
    // How many image textures are alive: one per distinct file the current graph samples.
    std::size_t imageTextureCount() const { return imageTextures_.size(); }

    // The guaranteed bounds of the current graph's displacement over a surface (interval analysis),
    // cached until the graph changes. draw() applies them (applyDisplacementBounds); cameras frame with them.
    const DisplacementBounds& displacementBounds(SurfaceKind surface, const SurfaceShape& shape);

    // Evaluates relevo_probe (the displacement, or probe's output) at points on the GPU.
    std::optional<std::vector<std::array<double, 3>>> evaluate(const std::vector<SurfacePoint>& points,
                                                               const std::optional<PinRef>& probe,
                                                               Diagnostics& diagnostics);
    // The same with the probe's derivatives along two tangents (relevo_probeJet), the GPU twin of
    // Evaluator::evaluateNodeJet: every point moves along the same two tangents.
    struct GpuJet {
        std::array<double, 3> value{};
        std::array<std::array<double, 3>, 2> derivatives{};
    };
    std::optional<std::vector<GpuJet>> evaluateJets(const std::vector<SurfacePoint>& points,
                                                    const std::array<SurfaceTangent, 2>& tangents,
                                                    const std::optional<PinRef>& probe, Diagnostics& diagnostics);

    // The first output of every node (the output node's displacement, reroutes and muted nodes
    // excepted: none has a preview) at points, in one pass of the graph interpreter: node previews of
    // a whole graph without a program or a pass per node.
    // nullopt (nothing reported) when the graph cannot be traced (e.g. too many live values).
    using NodeValues = std::map<NodeId, std::vector<std::array<double, 3>>>;
    std::optional<NodeValues> evaluateNodes(const std::vector<SurfacePoint>& points, Diagnostics& diagnostics);

private:
    // The material a path's programs are assembled from.
    const MaterialGlsl& materialFor(EvaluationPath path) const;
    // The program of a draw with its uniforms, the bounds applied to s, and the camera's matrices set.
    gl::LinkedProgram* prepareDraw(ProgramKind kind, RenderSettings& s, const DisplacementBounds& bounds, const OrbitCamera& camera,
                                   double aspect, Diagnostics& diagnostics);
    void applyUniforms(gl::LinkedProgram& program, ProgramKind kind, const RenderSettings& settings,
                       const MaterialGlsl& generated) const;
    // The images material samples, through loadMaterialImages (headers, budget and texture size before
    // any decode; errors at /nodes/N/params/path), and one texture per distinct file.
    bool loadImages(const MaterialGlsl& material, Diagnostics& diagnostics);
    // Forgets the textures of files the current graph no longer samples.
    void dropUnusedTextures();
    // The material's image nodes fit the driver's texture units (an error on the first that does not).
    bool checkTextureUnits(const MaterialGlsl& material, Diagnostics& diagnostics) const;
    gl::ProgramSources toGl(const StageSources& s) const;
    gl::LinkedProgram* compile(const ShaderProgramSource& source, Diagnostics& diagnostics);
    // Runs the eval program; with tangents, the jets too (else GpuJet::derivatives stay zero).
    // With traced (a lowerGraphForTrace program), the trace's values go to traceValues too: slot s of
    // point i at 4 · (s · points + i).
    std::optional<std::vector<GpuJet>> runEval(const std::vector<SurfacePoint>& points,
                                               const std::array<SurfaceTangent, 2>* tangents,
                                               const std::optional<PinRef>& probe, Diagnostics& diagnostics,
                                               const GraphProgram* traced = nullptr, std::vector<float>* traceValues = nullptr);

    ImageLoader* images_;
    std::string baseDir_;
    int maxTessLevel_;
    int maxImageNodes_ = 14;  // texture units per stage beyond the height and normal maps
    int maxPatchesPerDraw_ = 0;  // 0: a draw covers the whole patch grid
    int maxTrianglesPerDraw_ = 0;  // 0: a draw covers the whole mesh
    Graph graph_;
    ValidatedGraph validated_;
    MaterialGlsl material_;
    EvaluationPath path_ = EvaluationPath::Specialised;
    std::optional<GraphProgram> interpreted_;  // the graph lowered for the interpreter, when it fits
    std::string notInterpretable_;
    std::string notSpecialisable_;
    int uniformComponentLimit_ = 1024;  // GL 4.5's guaranteed minimum until the constructor asks the driver
    MaterialGlsl interpreterMaterial_;
    InterpreterBuffers interpreterBuffers_;
    gl::ProgramCache cache_;
    gl::VertexArray emptyVao_;
    gl::Texture heightTexture_, normalTexture_;
    NoiseLookup noiseLookup_ = kDefaultNoiseLookup;
    NoiseTables noiseTables_;  // bound with every program's uniforms, in whichever context draws
    int driverMaxTextureSize_ = 0, maxTextureSize_ = 0;  // GL_MAX_TEXTURE_SIZE, and the limit applied
    // The decoded image of each image node loaded for the current graph, and one texture per decoded
    // image (the loader gives paths of one file, hard links included, the same image).
    std::map<NodeId, std::shared_ptr<const ImageSampler>> nodeImages_;
    struct ImageTexture {
        std::shared_ptr<const ImageSampler> image;
        gl::Texture texture;
    };
    std::map<const ImageSampler*, ImageTexture> imageTextures_;
    std::map<std::pair<int, std::array<float, 4>>, DisplacementBounds> bounds_;  // by surface and shape
    std::shared_ptr<const TriangleMesh> mesh_;
    std::optional<MeshBuffers> meshBuffers_;
    std::shared_ptr<const EnvironmentMap> environment_;
    gl::Texture environmentTexture_;
    std::optional<DisplacementBounds> meshBounds_;
};

// Uploads pixels as a GL_RGBA32F texture (precise: image nodes, compared against the CPU evaluator)
// or GL_RGBA16 (baked maps, the size the thesis's maps had). Channels past the image's repeat its last one, like
// ImageSampler), rows flipped so uv (0, 0) is the image's bottom-left; linear filtering, repeat.
gl::Texture uploadTexture(const ImagePixels& pixels, bool precise);
// An image node's texture: float32 with the image's own channel count (GL_R32F … GL_RGBA32F, so it
// takes what the decoded image takes), the channels past it swizzled to repeat the last one, rows
// flipped; linear filtering, repeat. An Image error when the driver refuses it (GL_OUT_OF_MEMORY),
// which would otherwise leave a texture that samples as 0, or there are no pixels. The environment
// map's texture is one too, with a mip chain (its reflections blur by level) and clamped rows (the
// poles do not wrap into each other).
struct ImageTextureOptions {
    bool mipmapped = false;
    bool clampRows = false;
};
Result<gl::Texture> uploadImageTexture(const ImagePixels& pixels, const ImageTextureOptions& options = {});

}  // namespace relevo
