// The editor's undoable command model: every graph edit is an EditCommand applied to a Preset through
// a CommandStack, which gives undo/redo, the History list and the "unsaved changes" marker. No UI here:
// the canvas and inspector only build commands.
#pragma once
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/preset.h"

namespace relevo {

using CanvasPoint = std::array<double, 2>;

class EditCommand {
public:
    virtual ~EditCommand() = default;
    // Applies the edit; the error (the preset unchanged) when it cannot apply.
    virtual Status apply(Preset& preset) = 0;
    // Undoes a successful apply exactly: the preset serializes to the same bytes as before it.
    virtual void revert(Preset& preset) = 0;
    virtual std::string description() const = 0;  // for Edit → History, e.g. "Set noise.frequency"
    // Consecutive commands with the same non-empty key coalesce into one step while a merge is open
    // (a slider or node drag); mergeFrom takes the later command's end state.
    virtual std::string mergeKey() const { return {}; }
    virtual void mergeFrom(const EditCommand& /*later*/) {}
};

class CommandStack {
public:
    // Applies command; on success it becomes the newest step (dropping redo steps), or merges into
    // the newest one when mergeKey matches and the merge is still open. Else the command's error.
    Status execute(Preset& preset, std::unique_ptr<EditCommand> command);
    bool undo(Preset& preset);
    bool redo(Preset& preset);
    // Ends the current merge (a drag was released): the next command starts a new step.
    void closeMerge() { mergeOpen_ = false; }
    // Undoes or redoes until position() == target.
    void jumpTo(Preset& preset, std::size_t target);

    bool canUndo() const { return position_ > 0; }
    bool canRedo() const { return position_ < steps_.size(); }
    std::size_t position() const { return position_; }  // steps applied
    std::size_t size() const { return steps_.size(); }
    std::vector<std::string> history() const;  // descriptions, oldest first
    // The newest applied step, or null.
    const EditCommand* current() const { return position_ > 0 ? steps_[position_ - 1].get() : nullptr; }

    void markClean() { clean_ = static_cast<long>(position_); }
    bool isClean() const { return clean_ == static_cast<long>(position_); }
    void clear();

private:
    std::vector<std::unique_ptr<EditCommand>> steps_;
    std::size_t position_ = 0;
    long clean_ = 0;  // position at the last save; -1 when that state is no longer reachable
    bool mergeOpen_ = false;
};

// [SECTION] Link legality
// Why linking from (an output) to (an input) is refused — unknown pins (Link), a type mismatch by the
// validator's own conversion rules (TypeMismatch), or a cycle (Cycle) — or ok when it is legal. An
// existing link into `to` does not count: the new link replaces it.
Status linkRefusal(const Graph& graph, const PinRef& from, const PinRef& to);

// [SECTION] Commands
std::unique_ptr<EditCommand> makeAddNode(std::string type, CanvasPoint at);
std::unique_ptr<EditCommand> makeRemoveNodes(std::set<NodeId> nodes);  // with their links
std::unique_ptr<EditCommand> makeMoveNodes(std::map<NodeId, CanvasPoint> positions);
std::unique_ptr<EditCommand> makeConnect(Link link);  // replaces a link into the same input
std::unique_ptr<EditCommand> makeDisconnect(PinRef input);
std::unique_ptr<EditCommand> makeSetParam(NodeId node, std::string param, ParamValue value);
// Mutes (or unmutes) the nodes: a muted node passes its first input of each output's type through.
std::unique_ptr<EditCommand> makeSetMuted(std::set<NodeId> nodes, bool muted);
// The canvas frames replaced as a whole (add, remove, rename, recolour), described for History.
std::unique_ptr<EditCommand> makeSetFrames(std::vector<CanvasFrame> frames, std::string description);
// Frame `index` moved to rect with the nodes inside it at their new positions; merged while a drag lasts.
std::unique_ptr<EditCommand> makeMoveFrame(std::size_t index, std::array<double, 4> rect, std::map<NodeId, CanvasPoint> nodes);
// The node groups replaced as a whole (group, ungroup, rename); refused when they do not fit the graph
// (groupsProblem, core/node_groups.h).
std::unique_ptr<EditCommand> makeSetNodeGroups(std::vector<NodeGroup> groups, std::string description);
// `command`, with the nodes it creates joining group `group` (the group opened on the canvas).
std::unique_ptr<EditCommand> makeIntoNodeGroup(std::unique_ptr<EditCommand> command, std::size_t group);
// `command` (a paste of `like`'s nodes), with the nodes it creates made a new group with like's name and
// the kept pins of like's nodes on their copies: a group duplicated whole.
std::unique_ptr<EditCommand> makeAsNewNodeGroup(std::unique_ptr<EditCommand> command, NodeGroup like);
// Collapses the nodes to their title bar (or expands them): the preset's editor state.
std::unique_ptr<EditCommand> makeSetCollapsed(std::set<NodeId> nodes, bool collapsed);
// what names the setting for History and merging, e.g. "height scale".
std::unique_ptr<EditCommand> makeSetSettings(MaterialSettings settings, std::string what);
// Pastes clipboard text (see copyNodes) with its nodes' top-left at `at`; ids are remapped to free ones.
// An output node is skipped when the graph has one already (a graph has exactly one).
std::unique_ptr<EditCommand> makePaste(std::string clipboard, CanvasPoint at, std::string description = "Paste");
// Several commands as one step (e.g. Add node + Connect when a link is dropped on the canvas).
std::unique_ptr<EditCommand> makeGroup(std::vector<std::unique_ptr<EditCommand>> commands, std::string description);

// The node ids the last successful apply of an add-node or paste command created (for selection).
std::vector<NodeId> createdNodes(const EditCommand& command);

// [SECTION] Clipboard
// The nodes (and the links among them, and their positions) as preset JSON, so it pastes between files.
std::string copyNodes(const Preset& preset, const std::set<NodeId>& nodes);
// Parses clipboard text; the loader's first error (its code, its line quoted) when it is not a Relevo
// node selection.
Result<Preset> parseClipboard(const std::string& text);

}  // namespace relevo
