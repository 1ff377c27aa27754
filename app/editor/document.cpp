// The editor's document: a preset, its command stack and the file it came from.
#include "app/editor/document.h"

namespace relevo::editor {

Status Document::execute(std::unique_ptr<EditCommand> command) {
    EditCommand* raw = command.get();
    if (Status done = stack_.execute(preset_, std::move(command)); !done) return done;
    // After a merge the command was folded into the previous step and destroyed; nothing new was created.
    lastCreated_ = stack_.current() == raw ? createdNodes(*raw) : std::vector<NodeId>{};
    changed();
    return {};
}

Status Document::save(const std::string& path) {
    if (Status saved = savePresetFile(preset_, path); !saved) return saved;
    path_ = path;
    stack_.markClean();
    modified_ = false;
    return {};
}

const ValidatedGraph& Document::validated() {
    if (validatedRevision_ != revision_) {
        validated_ = validate(preset_.graph);
        validatedRevision_ = revision_;
    }
    return validated_;
}

}  // namespace relevo::editor
