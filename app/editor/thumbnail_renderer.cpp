// Node previews' pixels: GPU evaluation over the uv plane, grey/colour mapping.
#include "app/editor/thumbnail_renderer.h"

#include <algorithm>
#include <cmath>

#include "core/node_def.h"
#include "core/surface.h"

namespace relevo::editor {

namespace {
// The uv plane, kSize² points, top row first.
std::vector<SurfacePoint> previewPoints() {
    constexpr int n = ThumbnailRenderer::kSize;
    std::vector<SurfacePoint> points(static_cast<std::size_t>(n) * n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const double u = (x + 0.5) / n, v = 1.0 - (y + 0.5) / n;
            const SurfaceFrame f = evaluateSurface(SurfaceKind::Plane, u, v);
            points[static_cast<std::size_t>(y) * n + x] = {f.position, {u, v}, f.normal};
        }
    return points;
}
}  // namespace

ThumbnailRenderer::ThumbnailRenderer(std::string baseDir)
    : renderer_(std::make_unique<MaterialRenderer>(&images_, std::move(baseDir), 64)) {
    renderer_->setEvaluationPath(EvaluationPath::Interpreted);
}

void ThumbnailRenderer::setBaseDir(std::string baseDir) {
    renderer_->setBaseDir(std::move(baseDir));
    rendererGraph_.reset();
}

std::optional<ThumbnailImage> ThumbnailRenderer::render(const Graph& graph, NodeId id) {
    const std::vector<SurfacePoint> points = previewPoints();
    if (!(rendererGraph_ && *rendererGraph_ == graph)) {
        Diagnostics ignored;
        rendererOk_ = renderer_->setGraph(graph, ignored);
        rendererGraph_ = graph;
        validated_ = validate(graph);
        nodeValues_.reset();
        if (rendererOk_) nodeValues_ = renderer_->evaluateNodes(points, ignored);
    }
    if (!rendererOk_) return std::nullopt;
    const Node* n = graph.findNode(id);
    const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
    if (!def) return std::nullopt;
    std::optional<PinRef> probe;
    if (!def->outputs.empty()) probe = PinRef{id, def->outputs.front().name};
    Diagnostics diagnostics;
    // Every node's values come from the graph's one traced pass; the output node (and a graph that
    // cannot be traced) takes a pass of its own.
    std::optional<std::vector<std::array<double, 3>>> values;
    if (nodeValues_ && probe)
        if (auto it = nodeValues_->find(id); it != nodeValues_->end()) values = it->second;
    if (!values) values = renderer_->evaluate(points, probe, diagnostics);
    ThumbnailImage image;
    image.rgba.assign(points.size() * 4, 0);
    if (!values) {
        image.failed = true;
        for (std::size_t i = 0; i < points.size(); ++i) {
            image.rgba[4 * i] = 160;
            image.rgba[4 * i + 3] = 255;
        }
        return image;
    }
    const bool scalar = def->outputs.empty() || validated_.pinType(*n, def->outputs.front()) == PinType::Float;
    image.colour = !scalar && !def->outputs.empty() && def->outputs.front().color;
    double lo = 1e300, hi = -1e300;
    for (const auto& v : *values)
        for (int c = 0; c < (scalar ? 1 : 3); ++c)
            if (std::isfinite(v[static_cast<std::size_t>(c)])) {
                lo = std::min(lo, v[static_cast<std::size_t>(c)]);
                hi = std::max(hi, v[static_cast<std::size_t>(c)]);
            }
    image.range = lo <= hi ? std::array<double, 2>{lo, hi} : std::array<double, 2>{0.0, 0.0};
    const double range = hi - lo;
    auto map = [&](double x) {
        if (!std::isfinite(x)) return std::uint8_t(255);
        if (image.colour) {  // linear RGB as the display shows it: sRGB-encoded
            const double c = std::clamp(x, 0.0, 1.0);
            const double srgb = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
            return static_cast<std::uint8_t>(std::lround(srgb * 255));
        }
        const double t = range > 1e-12 ? (x - lo) / range : 0.5;
        return static_cast<std::uint8_t>(std::lround(std::clamp(t, 0.0, 1.0) * 255));
    };
    for (std::size_t i = 0; i < values->size(); ++i) {
        for (int c = 0; c < 3; ++c) image.rgba[4 * i + static_cast<std::size_t>(c)] = map((*values)[i][scalar ? 0 : static_cast<std::size_t>(c)]);
        image.rgba[4 * i + 3] = 255;
    }
    return image;
}

}  // namespace relevo::editor
