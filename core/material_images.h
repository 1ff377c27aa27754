// The images of one material, loaded together: every image node's file checked on its header against
// the material's budget before any pixel is decoded, each file decoded once however many nodes (or
// hard links) name it, and every problem a diagnostic at the node's path parameter,
// /nodes/<position in the preset's nodes array>/params/path (docs/LIMITS.md, "Images").
#pragma once
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/graph.h"
#include "core/image.h"
#include "core/limits.h"

namespace relevo {

// What one material's images may take beyond each loader's per-image limits.
struct MaterialImageLimits {
    std::size_t totalBytes = limits::kMaterialImageBytes;  // the sum of ImageHeader::decodedBytes over distinct files
    int maxSide = 0;        // 0: none; the renderer gives its context's GL_MAX_TEXTURE_SIZE
    std::string sideLimit;  // what maxSide is, for the message, e.g. "GL_MAX_TEXTURE_SIZE"
};

// The decoded image of each node that was loaded, by node id; ok is false when any failed, each
// failure a diagnostic of its own.
struct MaterialImages {
    std::map<NodeId, std::shared_ptr<const ImageSampler>> byNode;
    std::size_t decodedBytes = 0;  // over distinct files
    bool ok = true;
};

// The JSON pointer of a node's image file, /nodes/N/params/path with N the first position of the id in
// graph.nodes (as validation locates nodes); empty when no node has the id.
std::string imagePathPointer(const Graph& graph, NodeId node);

// The ids of the graph's nodes that read an image, in the nodes array's order.
std::vector<NodeId> imageNodes(const Graph& graph);

// Loads the images of `nodes` (image-reading nodes of graph) through loader, their relative paths
// resolved against baseDir. First every header (ImageLoader::inspect), the side and total limits, and
// only when all pass the pixels, once per distinct file. Messages name the file; diagnostics carry
// the node and its imagePathPointer.
MaterialImages loadMaterialImages(const Graph& graph, const std::vector<NodeId>& nodes, ImageLoader* loader,
                                  const std::string& baseDir, Diagnostics& diagnostics, const MaterialImageLimits& limits = {});

}  // namespace relevo
