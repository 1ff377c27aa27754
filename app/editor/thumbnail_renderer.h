// What a node preview shows, without UI or thread: a node's first output evaluated on the GPU over
// the uv plane (MaterialRenderer::evaluate of relevo_probe, through the graph interpreter, so no node
// compiles a program of its own) and mapped to RGBA8 — grey for floats,
// normalised to their range; colour for vectors; a flat red image when the node cannot be evaluated.
// Runs where its GL context is current (the preview's render thread).
#pragma once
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

class ThumbnailRenderer {
public:
    static constexpr int kSize = 32;  // texels per side
    // Needs a current GL 4.5 context.
    explicit ThumbnailRenderer(std::string baseDir);
    void setBaseDir(std::string baseDir);

    // kSize × kSize RGBA8, top row first; nullopt when the graph is invalid or its images cannot be
    // read (the caller keeps the old image).
    std::optional<std::vector<std::uint8_t>> render(const Graph& graph, NodeId node);

private:
    OiioImageLoader images_;
    std::unique_ptr<MaterialRenderer> renderer_;
    std::optional<Graph> rendererGraph_;
    bool rendererOk_ = false;
    ValidatedGraph validated_;
    std::optional<MaterialRenderer::NodeValues> nodeValues_;  // every node's preview values, one pass per graph
};

}  // namespace relevo::editor
