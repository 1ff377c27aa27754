// One material's images: headers and budgets first, then one decode per distinct file.
#include "core/material_images.h"

#include <optional>

#include "core/eval.h"
#include "core/node_def.h"

namespace relevo {
namespace {

std::string mib(std::size_t bytes) { return std::to_string((bytes + (std::size_t(1) << 20) - 1) >> 20) + " MiB"; }

std::string sizeText(const ImageHeader& h) { return std::to_string(h.width) + "×" + std::to_string(h.height); }

// One image node on its way through loadMaterialImages.
struct Request {
    NodeId node = 0;
    std::string pointer;
    std::string path;  // resolved
    std::optional<ImageHeader> header;
};

// The header of each request's file, or a diagnostic; false when any failed.
bool inspectAll(std::vector<Request>& requests, ImageLoader* loader, Diagnostics& diagnostics, const MaterialImageLimits& limits) {
    bool ok = true;
    for (Request& r : requests) {
        Status status;
        if (r.path.empty()) status = Diagnostic::error(ErrorCode::Image, "no image file chosen");
        else if (!loader) status = Diagnostic::error(ErrorCode::Image, "cannot read image '" + r.path + "': no image loader available");
        else if (Result<ImageHeader> header = loader->inspect(r.path)) r.header = std::move(*header);
        else status = std::move(header).error();
        // A texture larger than the driver allows would sample as 0 on the GPU, silently: refused here.
        if (r.header && limits.maxSide > 0 && (r.header->width > limits.maxSide || r.header->height > limits.maxSide)) {
            status = Diagnostic::error(ErrorCode::Image, "image '" + r.path + "' is " + sizeText(*r.header) + "; the limit is " +
                                                             std::to_string(limits.maxSide) + " on a side (" + limits.sideLimit + ")");
            r.header.reset();
        }
        if (!status) {
            diagnostics.push_back(std::move(status).error().at(r.pointer, r.node));
            ok = false;
        }
    }
    return ok;
}

// The sum of the distinct files' decoded bytes, or a diagnostic at the node whose file takes the sum
// past the limit (the message says what it came to in all).
bool withinBudget(const std::vector<Request>& requests, Diagnostics& diagnostics, const MaterialImageLimits& limits,
                  std::size_t& total) {
    std::map<std::string, std::size_t> bytesOf;  // by file identity
    std::size_t all = 0;
    const Request* first = nullptr;  // the one that crossed the limit
    for (const Request& r : requests) {
        if (!bytesOf.emplace(r.header->identity, r.header->decodedBytes()).second) continue;  // counted already
        all += r.header->decodedBytes();
        if (!first && all > limits.totalBytes) first = &r;
    }
    total = all;
    if (!first) return true;
    diagnostics.push_back(Diagnostic::error(ErrorCode::Image, "the images of this material decode to " + mib(all) + " in all (" +
                                                              std::to_string(bytesOf.size()) + " distinct files); the limit is " +
                                                              mib(limits.totalBytes) + "; image '" + first->path + "' (" +
                                                              sizeText(*first->header) + ", " + std::to_string(first->header->channels) +
                                                              (first->header->channels == 1 ? " channel, " : " channels, ") +
                                                              mib(first->header->decodedBytes()) + ") takes it past the limit")
                              .at(first->pointer, first->node));
    return false;
}

}  // namespace

std::string imagePathPointer(const Graph& graph, NodeId node) {
    for (std::size_t i = 0; i < graph.nodes.size(); ++i)
        if (graph.nodes[i].id == node) return "/nodes/" + std::to_string(i) + "/params/path";
    return {};
}

std::vector<NodeId> imageNodes(const Graph& graph) {
    std::vector<NodeId> ids;
    for (const Node& n : graph.nodes)
        if (const NodeDef* def = findNodeDef(n.type); def && def->readsImage) ids.push_back(n.id);
    return ids;
}

MaterialImages loadMaterialImages(const Graph& graph, const std::vector<NodeId>& nodes, ImageLoader* loader,
                                  const std::string& baseDir, Diagnostics& diagnostics, const MaterialImageLimits& limits) {
    MaterialImages result;
    std::vector<Request> requests;
    for (NodeId id : nodes) {
        const Node* node = graph.findNode(id);
        if (!node) continue;
        const std::string path = graph.param(*node, "path").text;
        requests.push_back({id, imagePathPointer(graph, id), path.empty() ? std::string() : resolvePath(baseDir, path), {}});
    }
    // Nothing is decoded unless every header passed and the distinct files fit the budget together.
    if (!inspectAll(requests, loader, diagnostics, limits) || !withinBudget(requests, diagnostics, limits, result.decodedBytes)) {
        result.ok = false;
        return result;
    }
    // One decode per distinct file; a file that fails gives its message at every node that names it.
    struct Loaded {
        std::shared_ptr<const ImageSampler> image;
        Status error;      // why image is null
        std::string path;  // the one it was loaded through
    };
    std::map<std::string, Loaded> byIdentity;
    for (const Request& r : requests) {
        auto [it, fresh] = byIdentity.emplace(r.header->identity, Loaded{});
        Loaded& loaded = it->second;
        if (fresh) {
            loaded.path = r.path;
            if (auto image = loader->load(r.path)) loaded.image = std::move(*image);
            else loaded.error = std::move(image).error();
            // The budget held for the headers seen; a file swapped in between is refused, not counted twice.
            if (const auto& image = loaded.image;
                image && (image->pixels().width != r.header->width || image->pixels().height != r.header->height ||
                          image->pixels().channels != r.header->channels)) {
                loaded.error = Diagnostic::error(ErrorCode::Image, "image '" + r.path + "' changed while it was being read");
                loaded.image.reset();
            }
        }
        if (!loaded.image) {
            Diagnostic error = loaded.error ? Diagnostic::error(ErrorCode::Internal, "image '" + loaded.path + "': the loader gave no image")
                                            : loaded.error.error();
            if (r.path != loaded.path) error.message = "image '" + r.path + "' is the same file as '" + loaded.path + "': " + error.message;
            diagnostics.push_back(std::move(error).at(r.pointer, r.node));
            result.ok = false;
            continue;
        }
        result.byNode[r.node] = loaded.image;
    }
    return result;
}

}  // namespace relevo
