// Shared pieces of the renderer tests: one headless context per process, a fixture, graphs that
// exercise every node type, a fake image loader, offscreen drawing and image comparison.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/gl/headless_context.h"
#include "app/render/camera.h"
#include "app/render/material_renderer.h"
#include "core/graph.h"
#include "core/image.h"
#include "core/node_def.h"
#include "core/render_settings.h"
#include "tests/support/gl_context.h"

namespace relevo::render_test {

// The shared context's fixture (tests/support/gl_context.h), with the tessellation limit at hand.
class RenderTest : public relevo::test::GlContextTest {
protected:
    int maxTessLevel() const { return ctx ? ctx->maxTessGenLevel() : 64; }
};

// Paths of the source tree and of this folder.
std::filesystem::path sourceDir();
std::filesystem::path testDir();
// materials/*.json, sorted.
std::vector<std::filesystem::path> shippedPresets();
// Loads a preset's graph; adds a failure and returns an empty graph when it does not load.
Graph loadPresetGraph(const std::filesystem::path& path);

// An in-memory ImageLoader: the images it knows by path, and an error naming the file otherwise.
class FakeImageLoader : public ImageLoader {
public:
    void add(const std::string& path, ImagePixels pixels);
    Result<std::shared_ptr<const ImageSampler>> load(const std::string& path) override;

private:
    std::map<std::string, std::shared_ptr<const ImageSampler>> images_;
};

// A small deterministic, non-separable test image with values in [0, 1].
ImagePixels testImage(int width, int height, int channels, int seed);
// The base folder and image path the node-type graphs' image nodes use with a FakeImageLoader.
inline constexpr const char* kFakeBaseDir = "/fake-presets";
inline constexpr const char* kFakeImage = "textures/test.png";
// Registers kFakeImage (resolved against kFakeBaseDir) with the loader.
void addFakeImages(FakeImageLoader& loader);

// A graph exercising one node type: the instances under test ("subjects": one per generic type
// float/vec2/vec3 for generic nodes, else one) with their inputs fed by varying sources
// (position, uv, split components) and by constants, every output reaching the material output
// (vec2 through an image node's uv, vec3 through a split), so no subject is pruned.
struct NodeTypeGraph {
    Graph graph;
    std::vector<NodeId> subjects;
};
NodeTypeGraph graphForNodeType(const NodeDef& def);
// Random valid parameters for node id, in ranges where float32 still resolves every octave at
// |p| ≤ 4 (the precision warning's domain is tested elsewhere).
void randomiseParams(Graph& graph, NodeId id, std::mt19937& rng);

// Random surface points with |position| ≤ maxRadius, uv in [-1.5, 2.5]², unit normals; each
// component rounded to float so the CPU evaluates exactly what the GPU receives.
std::vector<SurfacePoint> randomPoints(int count, double maxRadius, unsigned seed);

// RGBA8, top row first.
struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
    std::uint8_t at(int x, int y, int c) const { return rgba[(static_cast<std::size_t>(y) * width + x) * 4 + c]; }
};

// An orbit camera at these angles (degrees) and distance about the origin.
OrbitCamera cameraAt(double azimuth, double elevation, double distance);

// Draws one variant into a fresh width × height target cleared to clearColor; adds a failure (and
// returns an empty image) when drawing fails.
Image drawVariant(MaterialRenderer& renderer, ProgramKind variant, const RenderSettings& settings,
                  const OrbitCamera& camera, int width, int height,
                  const std::array<float, 4>& clearColor = {0.0f, 0.0f, 0.0f, 0.0f});

// Per-pixel coverage: alpha > 0 (the surface programs write alpha 1 over a clear alpha of 0).
std::vector<bool> coverageMask(const Image& image);
int countDifferent(const std::vector<bool>& a, const std::vector<bool>& b);
// Pixels the surface does not cover that no path of uncovered pixels joins to the image's border:
// background seen through the surface, i.e. a crack. (A displaced closed surface seen from
// outside encloses no background of its own.)
int enclosedBackgroundPixels(const Image& image);

struct ImageDifference {
    double meanAbs = 0.0;         // mean |a − b| over the compared pixels and RGB channels, in 1/255 units
    double fractionOver = 0.0;    // fraction of compared pixels with some RGB channel differing by > threshold
    int compared = 0;             // pixels compared
};
// Compares RGB; with a mask, only where mask is true.
ImageDifference compareImages(const Image& a, const Image& b, int threshold, const std::vector<bool>* mask = nullptr);

// Writes / reads 8-bit RGBA PNGs through OpenImageIO.
bool writePng(const std::filesystem::path& path, const Image& image, std::string& error);
std::optional<Image> readPng(const std::filesystem::path& path, std::string& error);

// A fresh empty folder under the system temp dir.
std::filesystem::path freshTempDir(const std::string& name);

// Runs a shell command, returning its exit status and its stdout + stderr.
int runCommand(const std::string& command, std::string& output);
// Quotes a path for the shell.
std::string shellQuote(const std::string& s);

}  // namespace relevo::render_test
