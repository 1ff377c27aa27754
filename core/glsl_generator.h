// The GLSL code generator: lowers a validated graph to GLSL 4.50 in named passes — prune unused,
// order, name, emit — and splices it into the stage templates of shaders/. Every identifier in the
// output is made here from node ids and the node library's own names; no preset string reaches GLSL.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/graph.h"
#include "core/validate.h"

namespace relevo {

// A uniform the generated code reads, with where its value comes from.
struct UniformBinding {
    std::string name;      // e.g. u_n5_p1
    std::string glslType;  // float, int, vec2, vec3
    NodeId node = 0;
    std::string param;     // the node parameter it carries
    ParamType type = ParamType::Float;
};

struct SamplerBinding {
    std::string name;  // e.g. u_n7_image
    NodeId node = 0;
    std::string path;  // the image file (as written in the preset; resolve against the preset's folder)
    int unit = 0;      // texture unit the renderer binds it to
};

// Where a source-string number used in #line markers points back to.
struct SourceOrigin {
    enum class Kind { Template, Library, Material, Node } kind = Kind::Template;
    std::string file;  // shaders/ path for templates and libraries
    NodeId node = -1;  // for Kind::Node
};

// The source numbers: templates and library files get small numbers, generated glue kMaterialSource,
// and each node kNodeSourceBase + its id, so a driver's "N:line" names the node directly.
inline constexpr int kMaterialSource = 1000;
inline constexpr int kNodeSourceBase = 10000;

struct MaterialGlsl {
    // Includes of the node snippets, the uniforms, relevo_displacement, relevo_baseColor (and
    // relevo_probe); assembleProgram() expands the includes.
    std::string code;
    std::vector<UniformBinding> uniforms;
    std::vector<SamplerBinding> samplers;
    std::vector<NodeId> emittedNodes;  // after pruning, in emission order
};

struct GenerateOptions {
    // vec3 relevo_probe(posObject, uv, normalObject) returns this output (padded with zeros to vec3);
    // without a probe it returns the displacement. GPU cross-checks and per-node previews use it.
    std::optional<PinRef> probe;
};

// Requires validated.ok. Deterministic: the same graph gives byte-identical code.
MaterialGlsl generateMaterial(const Graph& graph, const ValidatedGraph& validated, const GenerateOptions& options = {});

enum class TessSpacing { Equal, FractionalEven, FractionalOdd };
std::string_view spacingName(TessSpacing s);  // "equal", "fractional_even", "fractional_odd"

// Where the noise library reads Perlin's permutation from: `#pragma relevo noise_lookup` in
// shaders/lib/noise.glsl becomes shaders/lib/noise_lookup_<name>.glsl. Every variant gives the same
// hashes, so noise values are identical float for float; only speed and code size differ. The texture
// variants read the renderer's noise tables (app/render/noise_tables.h) on their reserved units.
enum class NoiseLookup {
    ConstArray,  // a dynamically indexed const int[256]: the original, the reference (14 lookups)
    Texture1D,   // a 256-texel GL_R32I 1D texture, texelFetch: the same 14 lookups
    Texture2D,   // GPU Gems 2 ch. 26: one RGBA fetch of AA, AB, BA, BB, then 4 hash pairs (5 lookups)
};
// The default: fewest dependent fetches (measure with `relevo-render bench --noise-lookup NAME`).
inline constexpr NoiseLookup kDefaultNoiseLookup = NoiseLookup::Texture2D;
inline constexpr NoiseLookup kNoiseLookups[] = {NoiseLookup::ConstArray, NoiseLookup::Texture1D, NoiseLookup::Texture2D};
std::string_view noiseLookupName(NoiseLookup l);  // "const_array", "texture_1d", "texture_2d"
std::optional<NoiseLookup> parseNoiseLookup(std::string_view name);

// Per-pixel normals: the thesis's forward differences of the graph, a baked tangent-space map, or
// exact ones from the graph's jet (docs/MATH.md, "Derivatives of the node library and the exact
// displaced normal").
enum class NormalSource { FiniteDifferences = 0, NormalMap = 1, Analytic = 2 };
std::string_view normalSourceName(NormalSource n);  // "differences", "map", "analytic"
// Where POM reads the height while it marches: the baked texture, or the graph at every step.
enum class PomHeightSource { BakedTexture = 0, Graph = 1 };
std::string_view pomHeightSourceName(PomHeightSource p);  // "baked", "graph"

// What a program is specialised for besides its material. Each choice is a file the assembler splices
// in for its pragma (`#pragma relevo spacing`, `noise_lookup`, `normals`, `pom_height`), so the GLSL
// front end folds the other branches away and a stage holds only the code it runs: fewer inlined
// copies of the graph for the driver to compile.
struct ProgramVariant {
    ProgramVariant(TessSpacing s = TessSpacing::Equal) : spacing(s) {}  // NOLINT: a spacing alone is a variant
    TessSpacing spacing;
    NoiseLookup noise = kDefaultNoiseLookup;
    NormalSource normals = NormalSource::Analytic;
    PomHeightSource pomHeight = PomHeightSource::BakedTexture;
    bool bakeNormals = true;  // the bake program: heights and normals, or heights alone (shaders/bake/)
    auto operator<=>(const ProgramVariant&) const = default;
};

// A complete program's stages; empty strings are absent stages.
struct StageSources {
    std::string vertex, tessControl, tessEvaluation, fragment, compute;
};

struct ShaderProgramSource {
    StageSources stages;
    std::map<int, SourceOrigin> origins;  // source-string number → origin, for mapping errors
};

// The programs Relevo draws with, each assembled from templates in shaders/programs/.
enum class ProgramKind {
    Tessellated,  // displaced geometry, per-pixel normals, Phong
    Pom,          // base surface at the top of the relief, parallax occlusion mapping
    Bake,         // displacement over the uv domain into a float target
    Eval,         // compute: displacement (or the probe) at points from a buffer
    Mesh,         // a user's triangle mesh (core/mesh.h) as triangle patches, displaced, per-pixel normals
};
std::string_view programName(ProgramKind k);

// Splices the material into the program's templates. Fails (ErrorCode::Internal) only if a shader
// file is missing, which is a build problem, not a user one.
Result<ShaderProgramSource> assembleProgram(ProgramKind kind, const MaterialGlsl& material, const ProgramVariant& variant);

// Whether the material's code reaches the noise library with a lookup that samples a table texture
// (one more sampler per stage beside the material's images).
bool usesNoiseTable(const MaterialGlsl& material, NoiseLookup noise);

// Expands the relevo pragmas of a stage text that is not a shipped template (its first line is
// #version), e.g. a test's compute shader including "lib/noise.glsl". No material, equal spacing.
// Internal when an included file is missing.
Result<std::string> assembleStageText(const std::string& text, NoiseLookup noise);

// The material's functions alone (relevo_displacement, relevo_displacementJet, relevo_baseColor, the
// probes) with the library files they include, from the template shaders/programs/material_library.glsl:
// no #version, no main, no surface code, for an export's material.glsl. #line markers as in a program.
// Internal when a shader file is missing.
Result<std::string> assembleMaterialLibrary(const MaterialGlsl& material, NoiseLookup noise);

// A compile/link log line mapped back through the #line markers.
struct MappedShaderError {
    SourceOrigin origin;
    int line = 0;
    std::string message;  // the driver's line, unchanged
};
std::vector<MappedShaderError> mapShaderLog(const std::string& log, const std::map<int, SourceOrigin>& origins);

}  // namespace relevo
