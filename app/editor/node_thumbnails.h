// Per-node previews: a small live image of each node's output over the uv plane, evaluated on the GPU
// (relevo_probe of that node's first output, through MaterialRenderer::evaluate) and mapped to grey
// (float outputs, normalised to their range) or colour (vectors). A thumbnail is re-rendered only when
// the key of its node's upstream subgraph (types, parameter values, links, settings) changes, and at
// most budgetCount renders (or budgetMs of work, at least one render) happen per frame; stale images
// stay until refreshed. Toggled globally and per node.
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "app/gl/objects.h"
#include "app/image/oiio_image_loader.h"
#include "app/render/material_renderer.h"
#include "core/graph.h"
#include "core/validate.h"

namespace relevo::editor {

class NodeThumbnails {
public:
    static constexpr int kSize = 32;  // texels per side
    explicit NodeThumbnails(std::string baseDir);

    bool enabled = true;
    int budgetCount = 4;     // renders per frame at most
    double budgetMs = 4.0;   // stop starting renders once a frame's renders took this long
    std::set<NodeId> hidden; // nodes whose thumbnail is toggled off

    // Renders what is out of date, within the budget. Call once per frame with a current GL context.
    void update(const Graph& graph);
    // The node's texture (possibly stale); nullopt when it has none or thumbnails are off for it.
    std::optional<unsigned> texture(NodeId node) const;
    bool stale(NodeId node) const;
    int rendersLastFrame() const { return rendersLastFrame_; }
    int maxRendersPerFrame() const { return maxRendersPerFrame_; }
    long totalRenders() const { return totalRenders_; }
    std::size_t pending() const { return pending_; }
    double lastFrameMs() const { return lastFrameMs_; }

    // The upstream key of every node of a valid graph (exposed for tests).
    static std::map<NodeId, std::string> upstreamKeys(const Graph& graph);

private:
    struct Entry {
        gl::Texture texture;
        std::string key;
    };
    bool render(NodeId node, const Graph& graph);

    OiioImageLoader images_;
    std::unique_ptr<MaterialRenderer> renderer_;
    std::optional<Graph> rendererGraph_;
    bool rendererOk_ = false;
    ValidatedGraph validated_;
    std::map<NodeId, Entry> entries_;
    std::map<NodeId, std::string> wanted_;
    std::size_t pending_ = 0;
    int rendersLastFrame_ = 0, maxRendersPerFrame_ = 0;
    long totalRenders_ = 0;
    double lastFrameMs_ = 0;
};

}  // namespace relevo::editor
