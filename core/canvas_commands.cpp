// The edit commands of the canvas's own state (the preset's EditorState beside node positions):
// collapsed nodes and frames. Like every command, each records what it changed for revert.
#include <optional>

#include "core/edit_command_support.h"
#include "core/edit_commands.h"
#include "core/limits.h"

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

}  // namespace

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
