// What `relevo export` and `relevo bake` write, as functions the editor's File > Export menu calls too,
// so the command line and the editor produce identical folders (docs/EXPORT.md describes the folder).
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/render/camera.h"
#include "app/render/export_programs.h"
#include "app/render/material_renderer.h"
#include "core/image.h"
#include "core/preset.h"
#include "core/render_settings.h"

namespace relevo {

// Writes one image file at bitsPerChannel 16 (PNG) or 32 (float, EXR); supplied by the caller so this
// library needs no image library (the CLI and editor pass the image library's writeImage).
using MapWriter = std::function<Status(const std::string& path, const ImagePixels& pixels, int bitsPerChannel)>;

// The mesh an export's mesh program is set up for (relevo export --mesh, or the preset's "mesh"
// setting): written as mesh.bin; the mesh program's uniforms then hold the displacement bounds over it
// and host values whose camera frames it. Without one they are the parametric surface's.
struct ExportMesh {
    const TriangleMesh* mesh = nullptr;
    std::string sourceName;       // the mesh file's name, recorded in uniforms.json
    DisplacementBounds bounds;    // MaterialRenderer::meshDisplacementBounds
    OrbitCamera camera;           // relevo render --mesh's framing
};

// Everything an export is made from besides the graph.
struct ExportInputs {
    std::string sourceName;          // the preset's file name, recorded in uniforms.json
    std::string baseDir;             // where the graph's relative image paths resolve
    RenderSettings settings;         // with the displacement bounds applied, and heightRange from maps
    OrbitCamera camera;              // the host uniforms' camera
    std::array<int, 2> size{800, 600};  // --size: u_viewProjection's aspect and u_viewportSize
    int maxTessLevel = 64;           // GL_MAX_TESS_GEN_LEVEL the patch grid was sized with
    bool lineDirectives = false;     // keep the #line markers (they map driver errors to nodes)
    const BakedMaps* maps = nullptr; // null: no baked maps in the export (uniforms.json and README say so)
    MapWriter writeMap;              // needed when maps is set
    ImageLoader* images = nullptr;   // for the headers of the images the graph reads (may be null without images)
    ExportTargetHook targets;        // further targets' files (--target vulkan|hlsl|msl); empty: GLSL only
    ExportMesh mesh;                 // mesh.bin and the mesh program's values (mesh null: none)
};

// The standalone export into dir (created): the programs (one entry each in kExportedPrograms),
// material.glsl, the baked maps, copies of the images, mesh.bin (with inputs.mesh), uniforms.json and
// README.md. All or nothing.
// The graph must be valid. A file-writing failure (isWriteProblem: FileIo, WriteRefused; the message
// names the file or folder) is told from a code-generation one by its code. The stages get explicit
// OpenGL layouts; inputs.targets adds the files of further targets (app/export/export_targets.h).
Status exportShaderSet(const Graph& graph, const ExportInputs& inputs, const std::string& dir);

// The export's entry for mesh, with the displacement's bounds over it, framed as relevo render --mesh
// frames it without --camera.
ExportMesh exportMeshOf(const TriangleMesh& mesh, const RenderSettings& settings, const DisplacementBounds& bounds);

// The codes of a failure to write a file or folder, whose message names it.
inline bool isWriteProblem(ErrorCode code) { return code == ErrorCode::FileIo || code == ErrorCode::WriteRefused; }

// The camera relevo export/render use without --camera: framing the surface with its relief's
// guaranteed bounds (settings.heightBounds); with mesh, a mesh fitted to the unit sphere instead.
OrbitCamera defaultExportCamera(const RenderSettings& settings, bool mesh = false);

// relevo render's default --size for one program: the aspect export's matrices use without --size.
inline constexpr std::array<int, 2> kDefaultExportSize{800, 600};

// Writes one image file (the image library's writeImage at 16 bits, supplied by the caller so this
// library needs no image library).
using ImageWriter = std::function<Status(const std::string& path, const ImagePixels& pixels)>;

// relevo bake: bakes at size² and writes the 16-bit height map (and the normal map when normalPath is
// set). The renderer must hold the graph (setGraph). Returns the maps; or, when the bake fails, an
// error with the bake's code (its diagnostics are in diagnostics), or the writer's error.
Result<BakedMaps> exportBakedMaps(MaterialRenderer& renderer, int size, const RenderSettings& settings, const std::string& heightPath,
                                  const std::string& normalPath, const ImageWriter& write, Diagnostics& diagnostics);

// The bake alone (relevo export bakes before it frames): the maps, or an error with the bake's code.
Result<BakedMaps> bakeForExport(MaterialRenderer& renderer, int size, const RenderSettings& settings, Diagnostics& diagnostics);

}  // namespace relevo
