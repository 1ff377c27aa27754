// Per-node thumbnails: upstream keys, requests to the render thread, uploads within a budget.
#include "app/editor/node_thumbnails.h"

#include <cstdio>

#include <algorithm>
#include <functional>
#include <sstream>

#include "core/validate.h"

namespace relevo::editor {

NodeThumbnails::NodeThumbnails(PreviewWorker& worker) : worker_(worker) {}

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
        out << n->type << (n->muted ? "(muted)" : "") << '{';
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

void NodeThumbnails::update(const Graph& graph, const std::string& filesVersion) {
    uploadsLastFrame_ = 0;
    if (!enabled) return;
    const bool filesChanged = filesVersion != filesVersion_;
    if (!(graph_ && *graph_ == graph) || filesChanged) {
        graph_ = graph;
        filesVersion_ = filesVersion;
        // An invalid graph keeps the stale images and asks for nothing. A changed image file changes
        // every key (a node's upstream may read it).
        graphValid_ = validate(graph).ok;
        wanted_ = graphValid_ ? upstreamKeys(graph) : std::map<NodeId, std::string>{};
        // No preview for a reroute (a bend in a link, its value is its input's) or a muted node (not evaluated).
        for (const Node& n : graph.nodes)
            if (n.muted || n.type == "reroute") wanted_.erase(n.id);
        if (!filesVersion.empty())
            for (auto& [id, key] : wanted_) key += "|files:" + filesVersion;
        for (auto it = entries_.begin(); it != entries_.end();)
            it = graph.findNode(it->first) ? std::next(it) : entries_.erase(it);
    }
    // One request per graph and visibility: the render thread works down its list meanwhile.
    if (askedHidden_ != hidden || !askedGraph_ || !(*askedGraph_ == graph) || filesChanged) {
        std::vector<std::pair<NodeId, std::string>> ask;
        for (const auto& [id, key] : wanted_)
            if (!hidden.count(id) && stale(id)) ask.emplace_back(id, key);
        worker_.submitThumbnails({std::make_shared<const Graph>(graph), std::move(ask)});
        askedGraph_ = graph;
        askedHidden_ = hidden;
    }
    for (ThumbnailResult& r : worker_.takeThumbnails(budgetCount)) arrived_.push_back(std::move(r));
    // Uploads are cheap, but a 200-node graph's worth at once would still be a long frame.
    std::size_t used = 0;
    for (; used < arrived_.size() && uploadsLastFrame_ < budgetCount; ++used) {
        ThumbnailResult& r = arrived_[used];
        auto w = wanted_.find(r.node);
        if (w == wanted_.end() || w->second != r.key) continue;  // out of date meanwhile
        Entry& e = entries_[r.node];
        e.key = r.key;  // a failure is not retried until the upstream changes
        if (r.image) upload(e, *r.image);
        ++uploadsLastFrame_;
        ++totalRenders_;
    }
    arrived_.erase(arrived_.begin(), arrived_.begin() + static_cast<std::ptrdiff_t>(used));
    maxUploadsPerFrame_ = std::max(maxUploadsPerFrame_, uploadsLastFrame_);
    pending_ = 0;
    for (const auto& [id, key] : wanted_) pending_ += !hidden.count(id) && stale(id);
}

void NodeThumbnails::upload(Entry& e, const ThumbnailImage& image) {
    e.range = image.range;
    e.colour = image.colour;
    e.failed = image.failed;
    if (!e.texture.id()) {
        e.texture = gl::Texture::create(GL_TEXTURE_2D);
        glTextureStorage2D(e.texture.id(), 1, GL_RGBA8, kSize, kSize);
        glTextureParameteri(e.texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(e.texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(e.texture.id(), 0, 0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
}

std::optional<NodeCanvas::Thumbnail> NodeThumbnails::forCanvas(NodeId node) const {
    if (!enabled || hidden.count(node)) return std::nullopt;
    auto it = entries_.find(node);
    const bool has = it != entries_.end() && it->second.texture.id();
    if (!has && !wanted_.count(node)) return std::nullopt;
    NodeCanvas::Thumbnail t;
    t.stale = !graphValid_ || stale(node);
    if (!has) {
        t.tooltip = "being computed";
        return t;
    }
    const Entry& e = it->second;
    t.texture = e.texture.id();
    auto number = [](double x) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.4g", x);
        return std::string(buf);
    };
    t.tooltip = e.failed ? "cannot be evaluated"
                : e.colour ? "colour, as shown (linear " + number(e.range[0]) + " to " + number(e.range[1]) + " over the channels)"
                           : "values " + number(e.range[0]) + " to " + number(e.range[1]) + " shown black to white";
    if (t.stale) t.tooltip += graphValid_ ? " — being recomputed" : " — out of date: the graph is invalid";
    return t;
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
