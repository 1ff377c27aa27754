// The user's work session: the open document and its file — open, save, new, the unsaved-changes
// prompt, the recent-files list, autosave and the recovery of work a crashed session left. No GL; the
// only UI is the session's two modal prompts (session_prompts.cpp).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "app/editor/document.h"
#include "app/editor/editor_log.h"
#include "core/autosave.h"
#include "core/recent_files.h"

namespace relevo::editor {

class WorkSession {
public:
    explicit WorkSession(EditorLog& log);

    // The same object for the whole session (panels keep a reference); replaced in place on open/new.
    Document& document() { return doc_; }
    const Document& document() const { return doc_; }

    // Set by the editor. documentReplaced: after open, new or recover, with the new document's folder
    // ("" for unsaved work). beforeSave: store editor state in the document (the canvas view).
    // askSavePath: Save was asked for a document without a file (the editor shows Save as).
    std::function<void(const std::string& folder)> documentReplaced;
    std::function<void()> beforeSave;
    std::function<void()> askSavePath;

    // Reads the recent-files list; a list that cannot be read is ignored with a log line.
    void loadRecentFiles();
    const RecentFiles& recent() const { return recent_; }

    // Loads a preset as the document now (the diagnostics go to stderr and the log); false when it
    // cannot be loaded, the document unchanged.
    bool open(const std::string& path);
    // Starts with an unsaved new material.
    void openNew();
    // The failure is in the log too.
    Status save(const std::string& path);
    // Ctrl+S: to the document's file, or through askSavePath when it has none.
    void saveOrAsk();

    // New / Open / Quit: runs action now, or once the unsaved-changes prompt is answered when the
    // document has unsaved changes. what ends the prompt's question ("open marble.json").
    void guarded(const std::string& what, std::function<void()> action);
    void requestOpen(const std::string& path);
    void requestNew();
    bool promptPending() const { return static_cast<bool>(afterPrompt_); }
    // "save", "discard" or "cancel". Save of a document without a file asks for a path and keeps the
    // action pending until savedAs() reports the save.
    void resolvePrompt(const std::string& choice);
    // A Save as finished (the file browser's): a pending prompt's action runs.
    void savedAs();

    // Autosave every interval while there are unsaved changes; now in seconds.
    void autosaveTick(double now);
    // At once (before a GPU reset tears the contexts down).
    void autosaveNow();
    // Offers recovery files left for this document (and, when includeUnsavedWork, earlier sessions'
    // unsaved work); refused ones are logged.
    void offerRecoveries(bool includeUnsavedWork);
    const std::vector<Autosave::Recovery>& recoveries() const { return recoveries_; }
    // Answers the recovery prompt: the first offered file's work becomes the document (accept) or is
    // dropped; its file is removed either way. False when nothing was offered.
    bool answerRecovery(bool accept);
    std::string recoveryFile() const { return autosave_.recoveryPath(doc_.path()); }
    // A clean exit leaves no recovery file.
    void endCleanly() { autosave_.discard(doc_.path()); }

    // The unsaved-changes and recovery prompts (modal popups), once per frame.
    void drawPrompts();

private:
    void replace(Document doc);
    void remember(const std::string& path);
    void logIgnored(const std::string& line);
    void drawUnsavedPrompt();
    void drawRecoveryPrompt();

    EditorLog& log_;
    Document doc_;
    RecentFiles recent_;
    Autosave autosave_;
    std::vector<Autosave::Recovery> recoveries_;
    double autosaveInterval_;
    double lastAutosave_ = -1;
    unsigned autosavedRevision_ = 0;
    std::string autosavedPath_;
    // The unsaved-changes prompt and what runs once it is answered.
    std::string promptWhat_;
    std::function<void()> afterPrompt_;
    bool openPrompt_ = false, openRecovery_ = false, awaitingSaveAs_ = false;
};

}  // namespace relevo::editor
