// Per-node previews: a small live image of each node's output over the uv plane. The pixels are
// rendered on the preview's render thread (ThumbnailRenderer through PreviewWorker), one node at a
// time while no preview request waits, so building them never stalls the frame loop; this class
// decides what is out of date and uploads what comes back, at most budgetCount images per frame. A
// thumbnail is re-rendered only when the key of its node's upstream subgraph (types, parameter
// values, links) changes; stale images stay until refreshed. Toggled globally and per node.
#pragma once
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/editor/node_canvas.h"
#include "app/editor/preview_worker.h"
#include "app/gl/objects.h"
#include "core/graph.h"

namespace relevo::editor {

class NodeThumbnails {
public:
    static constexpr int kSize = ThumbnailRenderer::kSize;  // texels per side
    // The worker must outlive this object. Needs a current GL context (textures are made here).
    explicit NodeThumbnails(PreviewWorker& worker);

    bool enabled = true;
    int budgetCount = 4;     // uploads per frame at most (renders too, where the preview renders inline)
    std::set<NodeId> hidden; // nodes whose thumbnail is toggled off

    // Asks for what is out of date and uploads what is done, within the budget. Once per frame.
    // filesVersion: the versions of the image files the graph reads; when it changes, every preview is redrawn.
    void update(const Graph& graph, const std::string& filesVersion = {});
    // The node's texture (possibly stale); nullopt when it has none or thumbnails are off for it.
    std::optional<unsigned> texture(NodeId node) const;
    // What the canvas draws for the node: nullopt when previews are off (globally or for it) or the
    // node has none; else its texture (0 before the first arrives), staleness and value range.
    std::optional<NodeCanvas::Thumbnail> forCanvas(NodeId node) const;
    bool stale(NodeId node) const;
    int uploadsLastFrame() const { return uploadsLastFrame_; }
    int maxUploadsPerFrame() const { return maxUploadsPerFrame_; }
    long totalRenders() const { return totalRenders_; }
    // Thumbnails out of date (asked for, not yet uploaded).
    std::size_t pending() const { return pending_; }

    // The upstream key of every node of a valid graph (exposed for tests).
    static std::map<NodeId, std::string> upstreamKeys(const Graph& graph);

private:
    struct Entry {
        gl::Texture texture;
        std::string key;
        std::array<double, 2> range{};
        bool colour = false, failed = false;
    };
    void upload(Entry& entry, const ThumbnailImage& image);

    PreviewWorker& worker_;
    std::optional<Graph> graph_;
    std::string filesVersion_;  // graph_'s image file versions
    std::map<NodeId, std::string> wanted_;
    bool graphValid_ = true;
    std::map<NodeId, Entry> entries_;
    std::optional<Graph> askedGraph_;  // what the last request was for
    std::set<NodeId> askedHidden_;
    std::vector<ThumbnailResult> arrived_;               // finished, waiting for an upload slot
    std::size_t pending_ = 0;
    int uploadsLastFrame_ = 0, maxUploadsPerFrame_ = 0;
    long totalRenders_ = 0;
};

}  // namespace relevo::editor
