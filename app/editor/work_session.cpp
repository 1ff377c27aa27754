// The user's work session: files, the unsaved-changes rule, recent files, autosave and recovery.
#include "app/editor/work_session.h"

#include <filesystem>
#include <iostream>
#include <utility>

#include "core/node_def.h"

namespace relevo::editor {
namespace fs = std::filesystem;
namespace {

Preset newMaterial() {
    Preset p;
    p.description = "New material";
    const NodeId out = p.graph.addNode(std::string(kOutputNodeType));
    p.editor.nodePositions[out] = {600, 260};
    return p;
}

std::string folderOf(const std::string& path) { return path.empty() ? std::string() : fs::absolute(path).parent_path().string(); }

}  // namespace

WorkSession::WorkSession(EditorLog& log) : log_(log), autosaveInterval_(autosaveIntervalSeconds()) {}

void WorkSession::loadRecentFiles() {
    // A recent-files list that cannot be read (a FIFO, a link, garbage) is ignored, never waited on.
    if (const std::string ignored = recent_.load(); !ignored.empty()) logIgnored(ignored);
}

void WorkSession::logIgnored(const std::string& line) {
    // The log for the user, stderr for whoever started the editor (and for tests).
    log_.error(line);
    std::cerr << "relevo edit: " << line << "\n";
}

void WorkSession::remember(const std::string& path) {
    if (Status added = recent_.add(path); !added) log_.error(locatedMessage(added.error()));
}

void WorkSession::replace(Document doc) {
    doc_ = std::move(doc);
    if (documentReplaced) documentReplaced(folderOf(doc_.path()));
}

bool WorkSession::open(const std::string& path) {
    PresetLoad load = loadPresetFile(path);
    for (const Diagnostic& d : load.diagnostics) {
        Diagnostic shown = d;
        if (shown.file.empty()) shown.file = path;
        std::cerr << formatDiagnostic(shown) << "\n";
        if (d.severity == Severity::Error) log_.error(formatDiagnostic(shown));
        else log_.info(formatDiagnostic(shown));
    }
    if (!load.preset) return false;
    if (!autosavedPath_.empty() || doc_.path() != path) autosave_.discard(doc_.path());
    replace(Document(std::move(*load.preset), path));
    log_.info("opened " + path);
    remember(path);
    return true;
}

void WorkSession::openNew() {
    autosave_.discard(doc_.path());
    replace(Document(newMaterial(), ""));
    log_.info("new material");
}

Status WorkSession::save(const std::string& path) {
    if (beforeSave) beforeSave();
    const std::string before = doc_.path();
    if (Status saved = doc_.save(path); !saved) {
        log_.error(locatedMessage(saved.error()));
        return saved;
    }
    // Saved work needs no recovery file (the old name's neither, after Save as).
    autosave_.discard(before);
    autosave_.discard(path);
    log_.info("saved " + path);
    remember(path);
    return {};
}

void WorkSession::saveOrAsk() {
    if (doc_.path().empty()) {
        if (askSavePath) askSavePath();
    } else static_cast<void>(save(doc_.path()));  // a failure is in the log
}

void WorkSession::guarded(const std::string& what, std::function<void()> action) {
    if (!doc_.dirty()) {
        action();
        return;
    }
    promptWhat_ = what;
    afterPrompt_ = std::move(action);
    awaitingSaveAs_ = false;
    openPrompt_ = true;
}

void WorkSession::requestOpen(const std::string& path) {
    guarded("opening " + path, [this, path] { open(path); });
}

void WorkSession::requestNew() {
    guarded("starting a new material", [this] { openNew(); });
}

void WorkSession::resolvePrompt(const std::string& choice) {
    if (choice == "cancel" || !afterPrompt_) {
        afterPrompt_ = {};
        return;
    }
    if (choice == "save") {
        if (doc_.path().empty()) {
            // The action waits for the Save as it asks for (savedAs); cancelling that drops it.
            awaitingSaveAs_ = true;
            if (askSavePath) askSavePath();
            return;
        }
        if (!save(doc_.path())) {
            afterPrompt_ = {};
            return;
        }
    }
    if (choice == "discard") autosave_.discard(doc_.path());
    std::exchange(afterPrompt_, {})();
}

void WorkSession::savedAs() {
    if (!awaitingSaveAs_ || !afterPrompt_) return;
    awaitingSaveAs_ = false;
    std::exchange(afterPrompt_, {})();
}

void WorkSession::autosaveTick(double now) {
    if (lastAutosave_ < 0) lastAutosave_ = now;
    if (now - lastAutosave_ < autosaveInterval_) return;
    lastAutosave_ = now;
    if (!doc_.dirty() || (doc_.revision() == autosavedRevision_ && autosavedPath_ == doc_.path())) return;
    autosaveNow();
}

void WorkSession::autosaveNow() {
    if (Status written = autosave_.write(doc_.preset(), doc_.path())) {
        autosavedRevision_ = doc_.revision();
        autosavedPath_ = doc_.path();
    } else log_.error("autosave: " + locatedMessage(written.error()));
}

void WorkSession::offerRecoveries(bool includeUnsavedWork) {
    // Work autosaved by a process that did not exit cleanly: only this document's (core/autosave.h).
    std::vector<std::string> ignored;
    recoveries_ = autosave_.pending(doc_.path(), &ignored);
    if (includeUnsavedWork && !doc_.path().empty())
        for (Autosave::Recovery& r : autosave_.pending("", &ignored)) recoveries_.push_back(std::move(r));
    for (const std::string& line : ignored) logIgnored("recovery file ignored: " + line);
    openRecovery_ = !recoveries_.empty();
}

bool WorkSession::answerRecovery(bool accept) {
    if (recoveries_.empty()) return false;
    const Autosave::Recovery r = recoveries_.front();
    recoveries_.clear();
    if (accept) {
        // A document's recovery (offered only when it records the open document) stays that
        // document's: Save writes the file the user opened. Unsaved work stays unsaved: Save asks.
        // The path inside the recovery file is never a save target.
        const std::string path = r.documentPath.empty() ? std::string() : doc_.path();
        Document recovered(r.preset, path);
        recovered.markModified();
        replace(std::move(recovered));
        log_.info("recovered autosaved work" + (path.empty() ? std::string() : " of " + path));
    }
    // Recovered work is autosaved again under its own name at the next tick.
    std::error_code ec;
    fs::remove(r.recoveryFile, ec);
    return true;
}

}  // namespace relevo::editor
