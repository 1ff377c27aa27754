// The edit commands of the canvas's own state (the preset's EditorState beside node positions):
// collapsed nodes, frames and node groups. Like every command, each records what it changed for revert.
#include <algorithm>
#include <map>
#include <optional>

#include "core/edit_command_support.h"
#include "core/edit_commands.h"
#include "core/limits.h"
#include "core/node_groups.h"

namespace relevo {
namespace {

// Collapses nodes to their title bar, or expands them (Blender's H): editor state only.
class SetCollapsed final : public EditCommand {
public:
    SetCollapsed(std::set<NodeId> nodes, bool collapsed) : nodes_(std::move(nodes)), collapsed_(collapsed) {}
    Status apply(Preset& p) override {
        if (Status exist = nodesExist(p.graph, nodes_); !exist) return exist;
        was_ = p.editor.collapsed;
        for (NodeId id : nodes_) {
            if (collapsed_) p.editor.collapsed.insert(id);
            else p.editor.collapsed.erase(id);
        }
        return {};
    }
    void revert(Preset& p) override { p.editor.collapsed = was_; }
    std::string description() const override {
        return std::string(collapsed_ ? "Collapse " : "Expand ") + nodesNamed(nodes_);
    }

private:
    std::set<NodeId> nodes_;
    bool collapsed_;
    std::set<NodeId> was_;
};

// The canvas frames replaced as a whole: adding, removing, renaming or recolouring one.
class SetFrames final : public EditCommand {
public:
    SetFrames(std::vector<CanvasFrame> frames, std::string description) : to_(std::move(frames)), description_(std::move(description)) {}
    Status apply(Preset& p) override {
        if (to_.size() > limits::kEditorFrames) return Diagnostic::error(ErrorCode::Limit, "at most " + std::to_string(limits::kEditorFrames) + " frames");
        from_ = p.editor.frames;
        p.editor.frames = to_;
        return {};
    }
    void revert(Preset& p) override { p.editor.frames = from_; }
    std::string description() const override { return description_; }

private:
    std::vector<CanvasFrame> to_, from_;
    std::string description_;
};

// A frame dragged by its title, with the nodes inside it: one step while the drag lasts (merged).
class MoveFrame final : public EditCommand {
public:
    MoveFrame(std::size_t index, std::array<double, 4> rect, std::map<NodeId, CanvasPoint> nodes)
        : index_(index), rect_(rect), nodes_(std::move(nodes)) {}
    Status apply(Preset& p) override {
        if (index_ >= p.editor.frames.size()) return Diagnostic::error(ErrorCode::Edit, "no frame " + std::to_string(index_));
        if (!recorded_) {
            fromRect_ = p.editor.frames[index_].rect;
            for (const auto& [id, pos] : nodes_) {
                auto it = p.editor.nodePositions.find(id);
                fromNodes_[id] = it == p.editor.nodePositions.end() ? std::nullopt : std::optional<CanvasPoint>(it->second);
            }
            recorded_ = true;
        }
        p.editor.frames[index_].rect = rect_;
        for (const auto& [id, pos] : nodes_) p.editor.nodePositions[id] = pos;
        return {};
    }
    void revert(Preset& p) override {
        if (index_ < p.editor.frames.size()) p.editor.frames[index_].rect = fromRect_;
        for (const auto& [id, pos] : fromNodes_) {
            if (pos) p.editor.nodePositions[id] = *pos;
            else p.editor.nodePositions.erase(id);
        }
    }
    std::string description() const override { return "Move frame"; }
    std::string mergeKey() const override { return "frame:" + std::to_string(index_); }
    void mergeFrom(const EditCommand& later) override {
        const auto& l = static_cast<const MoveFrame&>(later);
        rect_ = l.rect_;
        nodes_ = l.nodes_;
    }

private:
    std::size_t index_;
    std::array<double, 4> rect_, fromRect_{};
    std::map<NodeId, CanvasPoint> nodes_;
    std::map<NodeId, std::optional<CanvasPoint>> fromNodes_;
    bool recorded_ = false;
};

// The node groups replaced as a whole (group, ungroup, rename), checked against the graph.
class SetNodeGroups final : public EditCommand {
public:
    SetNodeGroups(std::vector<NodeGroup> groups, std::string description) : to_(std::move(groups)), description_(std::move(description)) {}
    Status apply(Preset& p) override {
        if (auto problem = groupsProblem(p.graph, to_)) return Diagnostic::error(ErrorCode::Edit, *problem);
        from_ = p.editor.groups;
        p.editor.groups = to_;
        return {};
    }
    void revert(Preset& p) override { p.editor.groups = from_; }
    std::string description() const override { return description_; }

private:
    std::vector<NodeGroup> to_, from_;
    std::string description_;
};

// Another command whose new nodes join group `index` (what is added inside an opened group stays in
// it), or become a new group like a given one (a duplicated group: its name and its kept pins).
class IntoNodeGroup final : public EditCommand, public CreatesNodes {
public:
    IntoNodeGroup(std::unique_ptr<EditCommand> inner, std::size_t index) : inner_(std::move(inner)), index_(index) {}
    IntoNodeGroup(std::unique_ptr<EditCommand> inner, NodeGroup like) : inner_(std::move(inner)), like_(std::move(like)) {}
    Status apply(Preset& p) override {
        if (!like_ && index_ >= p.editor.groups.size()) return Diagnostic::error(ErrorCode::Edit, "no group " + std::to_string(index_));
        std::set<NodeId> before, made;
        std::vector<std::pair<NodeId, std::string>> sources;  // like's nodes (id, type) in graph order: a paste's order
        for (const Node& n : p.graph.nodes) {
            before.insert(n.id);
            if (like_ && like_->nodes.count(n.id)) sources.emplace_back(n.id, n.type);
        }
        groupsBefore_ = p.editor.groups;
        if (Status done = inner_->apply(p); !done) return done;
        for (const Node& n : p.graph.nodes)
            if (!before.count(n.id)) made.insert(n.id);
        if (!like_) {
            if (index_ < p.editor.groups.size()) p.editor.groups[index_].nodes.insert(made.begin(), made.end());
            return {};
        }
        if (made.empty()) return {};
        auto group = makeNodeGroup(p, made, like_->name);
        if (!group) {
            inner_->revert(p);
            p.editor.groups = groupsBefore_;
            return group.error();
        }
        // The copy shows the pins the original kept, where each copied node matches its original.
        const std::vector<NodeId> copies = createdNodes(*inner_);
        std::map<NodeId, NodeId> copyOf;
        for (std::size_t i = 0; i < copies.size() && copies.size() == sources.size(); ++i) {
            const Node* c = p.graph.findNode(copies[i]);
            if (c && c->type == sources[i].second) copyOf[sources[i].first] = copies[i];
        }
        for (auto [from, to] : {std::pair{&like_->inputs, &group->inputs}, std::pair{&like_->outputs, &group->outputs}})
            for (const PinRef& pin : *from)
                if (auto it = copyOf.find(pin.node); it != copyOf.end() && std::find(to->begin(), to->end(), PinRef{it->second, pin.pin}) == to->end())
                    to->push_back({it->second, pin.pin});
        p.editor.groups.push_back(std::move(*group));
        return {};
    }
    void revert(Preset& p) override {
        inner_->revert(p);
        p.editor.groups = groupsBefore_;
    }
    std::string description() const override { return inner_->description(); }
    std::string mergeKey() const override { return inner_->mergeKey(); }
    void mergeFrom(const EditCommand& later) override {
        const auto* l = dynamic_cast<const IntoNodeGroup*>(&later);
        inner_->mergeFrom(l ? *l->inner_ : later);
    }
    std::vector<NodeId> created() const override { return createdNodes(*inner_); }

private:
    std::unique_ptr<EditCommand> inner_;
    std::size_t index_ = 0;
    std::optional<NodeGroup> like_;  // a new group like this one (a copy of it) instead of joining group index_
    std::vector<NodeGroup> groupsBefore_;
};

}  // namespace

std::unique_ptr<EditCommand> makeSetNodeGroups(std::vector<NodeGroup> groups, std::string description) {
    return std::make_unique<SetNodeGroups>(std::move(groups), std::move(description));
}
std::unique_ptr<EditCommand> makeIntoNodeGroup(std::unique_ptr<EditCommand> command, std::size_t group) {
    return std::make_unique<IntoNodeGroup>(std::move(command), group);
}
std::unique_ptr<EditCommand> makeAsNewNodeGroup(std::unique_ptr<EditCommand> command, NodeGroup like) {
    return std::make_unique<IntoNodeGroup>(std::move(command), std::move(like));
}
std::unique_ptr<EditCommand> makeSetFrames(std::vector<CanvasFrame> frames, std::string description) {
    return std::make_unique<SetFrames>(std::move(frames), std::move(description));
}
std::unique_ptr<EditCommand> makeMoveFrame(std::size_t index, std::array<double, 4> rect, std::map<NodeId, CanvasPoint> nodes) {
    return std::make_unique<MoveFrame>(index, rect, std::move(nodes));
}
std::unique_ptr<EditCommand> makeSetCollapsed(std::set<NodeId> nodes, bool collapsed) {
    return std::make_unique<SetCollapsed>(std::move(nodes), collapsed);
}

}  // namespace relevo
