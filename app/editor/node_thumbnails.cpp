// Per-node thumbnails: upstream keys, budgeted GPU evaluation, grey/colour mapping.
#include "app/editor/node_thumbnails.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>

#include "core/node_def.h"
#include "core/surface.h"
#include "core/validate.h"

namespace relevo::editor {

NodeThumbnails::NodeThumbnails(std::string baseDir) {
    renderer_ = std::make_unique<MaterialRenderer>(&images_, std::move(baseDir), 64);
}

std::map<NodeId, std::string> NodeThumbnails::upstreamKeys(const Graph& graph) {
    std::map<NodeId, std::vector<const Link*>> into;
    for (const Link& l : graph.links) into[l.to.node].push_back(&l);
    std::map<NodeId, std::string> keys;
    std::set<NodeId> visiting;
    std::function<const std::string&(NodeId)> key = [&](NodeId id) -> const std::string& {
        if (auto it = keys.find(id); it != keys.end()) return it->second;
        static const std::string cycle = "cycle";
        if (!visiting.insert(id).second) return cycle;
        std::ostringstream out;
        out.precision(17);
        const Node* n = graph.findNode(id);
        if (!n) return keys[id] = "missing";
        out << n->type << '{';
        for (const auto& [name, v] : n->params) out << name << '=' << v.number[0] << ',' << v.number[1] << ',' << v.number[2] << ',' << v.text << ';';
        std::vector<std::string> inputs;
        for (const Link* l : into[id]) inputs.push_back(l->to.pin + "<-" + l->from.pin + ":" + key(l->from.node));
        std::sort(inputs.begin(), inputs.end());
        for (const std::string& s : inputs) out << '[' << s << ']';
        out << '}';
        visiting.erase(id);
        // Long keys are hashed to keep memory bounded on deep graphs.
        std::string k = out.str();
        if (k.size() > 256) k = n->type + "#" + std::to_string(std::hash<std::string>{}(k)) + "#" + std::to_string(k.size());
        return keys[id] = std::move(k);
    };
    for (const Node& n : graph.nodes) key(n.id);
    return keys;
}

void NodeThumbnails::update(const Graph& graph) {
    rendersLastFrame_ = 0;
    lastFrameMs_ = 0;
    if (!enabled) return;
    if (!(rendererGraph_ && *rendererGraph_ == graph)) {
        Diagnostics ignored;
        // Settings do not change what a node outputs over the uv plane, so they are not in the keys.
        rendererOk_ = renderer_->setGraph(graph, ignored);
        rendererGraph_ = graph;
        validated_ = validate(graph);
        wanted_ = rendererOk_ ? upstreamKeys(graph) : std::map<NodeId, std::string>{};
        for (auto it = entries_.begin(); it != entries_.end();)
            it = graph.findNode(it->first) ? std::next(it) : entries_.erase(it);
    }
    if (!rendererOk_) return;  // an invalid graph keeps the stale images
    const auto start = std::chrono::steady_clock::now();
    pending_ = 0;
    for (const auto& [id, k] : wanted_) {
        if (hidden.count(id)) continue;
        auto it = entries_.find(id);
        if (it != entries_.end() && it->second.key == k) continue;
        const double elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (rendersLastFrame_ >= budgetCount || (rendersLastFrame_ > 0 && elapsed >= budgetMs)) {
            ++pending_;
            continue;
        }
        render(id, graph);
        ++rendersLastFrame_;
        ++totalRenders_;
    }
    lastFrameMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    maxRendersPerFrame_ = std::max(maxRendersPerFrame_, rendersLastFrame_);
}

bool NodeThumbnails::render(NodeId id, const Graph& graph) {
    const Node* n = graph.findNode(id);
    const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
    Entry& e = entries_[id];
    e.key = wanted_[id];  // a failure is not retried until the upstream changes
    if (!def) return false;
    std::optional<PinRef> probe;
    if (!def->outputs.empty()) probe = PinRef{id, def->outputs.front().name};
    std::vector<SurfacePoint> points(static_cast<std::size_t>(kSize) * kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const double u = (x + 0.5) / kSize, v = 1.0 - (y + 0.5) / kSize;  // top row first
            const SurfaceFrame f = evaluateSurface(SurfaceKind::Plane, u, v);
            points[static_cast<std::size_t>(y) * kSize + x] = {f.position, {u, v}, f.normal};
        }
    Diagnostics diagnostics;
    auto values = renderer_->evaluate(points, probe, diagnostics);
    std::vector<std::uint8_t> rgba(points.size() * 4, 0);
    if (values) {
        const bool scalar = def->outputs.empty() || validated_.pinType(*n, def->outputs.front()) == PinType::Float;
        double lo = 1e300, hi = -1e300;
        for (const auto& v : *values)
            for (int c = 0; c < (scalar ? 1 : 3); ++c)
                if (std::isfinite(v[static_cast<std::size_t>(c)])) {
                    lo = std::min(lo, v[static_cast<std::size_t>(c)]);
                    hi = std::max(hi, v[static_cast<std::size_t>(c)]);
                }
        const double range = hi - lo;
        auto map = [&](double x) {
            if (!std::isfinite(x)) return std::uint8_t(255);
            const double t = range > 1e-12 ? (x - lo) / range : 0.5;
            return static_cast<std::uint8_t>(std::lround(std::clamp(t, 0.0, 1.0) * 255));
        };
        for (std::size_t i = 0; i < values->size(); ++i)
            for (int c = 0; c < 3; ++c) rgba[4 * i + static_cast<std::size_t>(c)] = map((*values)[i][scalar ? 0 : static_cast<std::size_t>(c)]);
        for (std::size_t i = 0; i < values->size(); ++i) rgba[4 * i + 3] = 255;
    } else {
        for (std::size_t i = 0; i < points.size(); ++i) {
            rgba[4 * i] = 160;
            rgba[4 * i + 3] = 255;
        }
    }
    if (!e.texture.id()) {
        e.texture = gl::Texture::create(GL_TEXTURE_2D);
        glTextureStorage2D(e.texture.id(), 1, GL_RGBA8, kSize, kSize);
        glTextureParameteri(e.texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(e.texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(e.texture.id(), 0, 0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    return values.has_value();
}

std::optional<unsigned> NodeThumbnails::texture(NodeId node) const {
    if (!enabled || hidden.count(node)) return std::nullopt;
    auto it = entries_.find(node);
    if (it == entries_.end() || !it->second.texture.id()) return std::nullopt;
    return it->second.texture.id();
}

bool NodeThumbnails::stale(NodeId node) const {
    auto it = entries_.find(node);
    auto w = wanted_.find(node);
    return it == entries_.end() || w == wanted_.end() || it->second.key != w->second;
}

}  // namespace relevo::editor
