// What a node preview shows, without UI or thread: a node's first output evaluated on the GPU over
// the uv plane (MaterialRenderer::evaluate of relevo_probe, through the graph interpreter, so no node
// compiles a program of its own) and mapped to RGBA8 — a float as grey over its range (the range
// goes with the image, for the tooltip), a colour as the colour it is (sRGB-encoded, clamped to
// [0, 1]), another vector per component over its range; a flat red image when the node cannot be
// evaluated.
// Runs where its GL context is current (the preview's render thread).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/image/oiio_image_loader.h"
#include "app/render/material_renderer.h"
#include "core/graph.h"
#include "core/validate.h"

namespace relevo::editor {

// One node preview: the pixels and what they show.
struct ThumbnailImage {
    std::vector<std::uint8_t> rgba;    // kSize × kSize RGBA8, top row first
    std::array<double, 2> range{};     // the values' range (a float's, or over a vector's components)
    bool colour = false;               // the output is a colour, shown as it is
    bool failed = false;               // the node could not be evaluated (a flat red image)
};

class ThumbnailRenderer {
public:
    static constexpr int kSize = 64;  // texels per side: the size a node shows it at zoom 1
    // Needs a current GL 4.5 context.
    explicit ThumbnailRenderer(std::string baseDir);
    void setBaseDir(std::string baseDir);

    // The node's preview; nullopt when the graph is invalid or its images cannot be read (the caller
    // keeps the old image).
    std::optional<ThumbnailImage> render(const Graph& graph, NodeId node);

private:
    OiioImageLoader images_;
    std::unique_ptr<MaterialRenderer> renderer_;
    std::optional<Graph> rendererGraph_;
    bool rendererOk_ = false;
    ValidatedGraph validated_;
    std::optional<MaterialRenderer::NodeValues> nodeValues_;  // every node's preview values, one pass per graph
};

}  // namespace relevo::editor
