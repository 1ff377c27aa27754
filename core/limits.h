// Limits on everything that comes from outside, checked before use (docs/LIMITS.md lists them).
#pragma once
#include <cstddef>

namespace relevo::limits {

inline constexpr std::size_t kPresetFileBytes = 4 * 1024 * 1024;
inline constexpr int kJsonDepth = 32;
inline constexpr std::size_t kNodes = 2048;
inline constexpr std::size_t kLinks = 8192;
inline constexpr std::size_t kStringBytes = 1024;  // any string in a preset; node definitions may set less
inline constexpr int kMaxNodeId = 1'000'000;
inline constexpr std::size_t kEditorGroups = 256;  // node groups (editor state; more are dropped with a warning)
inline constexpr std::size_t kEditorFrames = 256;  // frames on the canvas (editor state; more are dropped with a warning)
inline constexpr int kTessLevel = 64;  // also clamped to GL_MAX_TESS_GEN_LEVEL at draw time
inline constexpr int kPatchesPerSide = 128;  // patch grid U and V
inline constexpr double kMinPixelsPerEdge = 0.5, kMaxPixelsPerEdge = 256.0;
inline constexpr int kPomSamples = 256;
inline constexpr double kHeightScale = 100.0;
inline constexpr double kLightDirection = 1000.0;  // each component of lightDirection, in [-this, this]
// Images (app/image/oiio_image_loader.cpp; the side and channel limits are kMaxImageDimension and
// kMaxImageChannels there): at most this many bytes once decoded to float, e.g. 16384² × 1 channel
// or 8192² × 4. Also given to OpenImageIO as limits:imagesize_MB.
inline constexpr std::size_t kImageDecodedBytes = std::size_t(1) << 30;
// All images of one material together (core/material_images.cpp): the sum over distinct files (a file
// read by several nodes, through hard links too, counts once) of their decoded bytes, checked on the
// headers before any pixel is decoded. Rendering keeps a GL texture of the same size per file.
inline constexpr std::size_t kMaterialImageBytes = std::size_t(1) << 30;
// An environment map (core/environment_map.cpp): at most this many bytes decoded to float, checked on
// the header first (8192 × 4096 × 4 channels), and halved (2 × 2 box filter) until it is at most this
// wide before its projection and its texture, so a preview pays for 2048 × 1024 texels at most.
inline constexpr std::size_t kEnvironmentDecodedBytes = std::size_t(512) << 20;
inline constexpr int kEnvironmentTextureWidth = 2048;
// `relevo eval --points FILE` (app/cli/cmd_eval.cpp): the file's size and its number of points.
inline constexpr std::size_t kPointsFileBytes = std::size_t(64) << 20;
inline constexpr std::size_t kEvalPoints = std::size_t(1) << 20;
// Bakes (`relevo bake --size`, `render --bake-size`, the editor's map export): the side in texels. A
// bake holds about 81 bytes per texel at its peak (the float target, its read-back, the height and
// normal images and their upload to the POM textures; measured with /usr/bin/time on llvmpipe), so
// 4096² stays under 1.4 GB.
inline constexpr int kBakeSize = 4096;
// Graph cost (core/graph_cost.h), checked by validate(): what one sample of the graph evaluates. Every
// program evaluates the graph per TES vertex, fragment, bake texel and Newton step, so these bound
// the compile and frame time of any valid graph (docs/LIMITS.md, "Graph cost", has the measured times).
inline constexpr int kNodesPerSample = 1024;          // nodes the output depends on
inline constexpr int kNoiseEvaluationsPerSample = 512;  // Perlin evaluations, fractal octaves counted
// Meshes (app/mesh/, core/mesh_geometry.cpp; docs/LIMITS.md, "Meshes"): the file (an OBJ, a .gltf
// with its external buffers each, a .glb), the vertices and triangles of the loaded mesh, all checked
// before the arrays are allocated. A loaded vertex takes 60 bytes (TriangleMesh's five arrays), a
// triangle 12, so the caps bound a mesh at about 0.8 GB; the renderer's buffers are smaller.
inline constexpr std::size_t kMeshFileBytes = std::size_t(256) << 20;
inline constexpr std::size_t kMeshVertices = 12'000'000;
inline constexpr std::size_t kMeshTriangles = 4'000'000;
inline constexpr std::size_t kObjPolygonVertices = 256;  // corners of one OBJ face before triangulation
inline constexpr int kMeshJsonDepth = 64;                // nesting of a glTF's JSON, checked before the parse
inline constexpr int kGltfNodeDepth = 64;                // depth of a glTF scene's node hierarchy

}  // namespace relevo::limits
