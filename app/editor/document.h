// The document the editor works on: the preset, its command stack and file. Every graph edit of the
// canvas, inspector and scripts goes through execute(); nothing else writes to the preset's graph.
#pragma once
#include <memory>
#include <string>

#include "core/edit_commands.h"
#include "core/preset.h"
#include "core/validate.h"

namespace relevo::editor {

class Document {
public:
    Document() = default;
    Document(Preset preset, std::string path) : preset_(std::move(preset)), path_(std::move(path)) {}

    const Preset& preset() const { return preset_; }
    const Graph& graph() const { return preset_.graph; }
    const std::string& path() const { return path_; }

    // Applies a command as one undo step; the refusal when refused (the preset is unchanged).
    Status execute(std::unique_ptr<EditCommand> command);
    const std::vector<NodeId>& lastCreated() const { return lastCreated_; }
    void closeMerge() { stack_.closeMerge(); }
    bool undo() { return stack_.undo(preset_) && changed(); }
    bool redo() { return stack_.redo(preset_) && changed(); }
    void jumpTo(std::size_t position) {
        stack_.jumpTo(preset_, position);
        changed();
    }
    const CommandStack& stack() const { return stack_; }
    bool dirty() const { return modified_ || !stack_.isClean(); }
    // Marks work that no command produced as unsaved (a recovered autosave).
    void markModified() {
        modified_ = true;
        changed();
    }

    // The view (pan, zoom) is editor state that is not undoable; it is written with the file.
    void setView(std::array<double, 2> pan, double zoom) {
        preset_.editor.pan = pan;
        preset_.editor.zoom = zoom;
    }
    Status save(const std::string& path);

    // Validation of the current graph, recomputed when the graph changes.
    const ValidatedGraph& validated();
    // Bumped on every change of the graph or positions, so panels know when to refresh.
    unsigned revision() const { return revision_; }

private:
    bool changed() {
        ++revision_;
        return true;
    }
    Preset preset_;
    std::string path_;
    CommandStack stack_;
    std::vector<NodeId> lastCreated_;
    unsigned revision_ = 1;
    bool modified_ = false;
    unsigned validatedRevision_ = 0;
    ValidatedGraph validated_;
};

}  // namespace relevo::editor
