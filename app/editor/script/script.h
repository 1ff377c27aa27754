// Scripted input: a JSON list of UI actions (add node, link, move, set parameter, undo, save…) played
// into the running editor. Gestures become synthetic mouse and keyboard input fed to ImGui, so they run
// through the same handlers as a user's; inspector edits call the inspector's own edit path. The
// actions are one table (script_actions.h): a new action is one row there.
#pragma once
#include <imgui.h>

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/result.h"

#include "app/editor/node_canvas.h"

namespace relevo::editor {

class Document;
class EditorLog;
class InspectorPanel;
class NodeThumbnails;
class PreviewPanel;
class ScriptSteps;
class WorkSession;

struct ScriptAction {
    std::string name;     // "add_node", ...
    std::string pointer;  // JSON pointer of the action in the script, e.g. /3
    nlohmann::json json;
};

struct Script {
    std::string file;
    std::vector<ScriptAction> actions;
};

// Parses and checks a script: every action known, its fields present and typed. A failure is located
// at the file and the action's JSON pointer (formatDiagnostic prints "FILE:/POINTER: error: message").
Result<Script> parseScript(const std::string& text, const std::string& file);
// The script file read as a regular file of at most 16 MiB, then parsed.
Result<Script> loadScript(const std::string& path);
// The action names and one line each, for --help.
std::string scriptActionSummary();

// Mouse and keyboard state the script sets; the editor writes it into ImGuiIO every frame.
struct SyntheticInput {
    ImVec2 mouse{10, 10};
    bool buttons[3] = {false, false, false};
    std::vector<int> keys;  // GLFW key codes held down
    bool ctrl = false, shift = false, alt = false;
    std::string chars;  // typed this frame
    float wheel = 0;
    void apply(ImGuiIO& io);
};

// The parts of the editor a script reaches.
class ScriptHost {
public:
    virtual ~ScriptHost() = default;
    virtual WorkSession& session() = 0;
    virtual NodeCanvas& canvas() = 0;
    virtual InspectorPanel& inspector() = 0;
    virtual PreviewPanel& preview() = 0;
    virtual NodeThumbnails& thumbnails() = 0;
    virtual EditorLog& log() = 0;
    virtual SyntheticInput& input() = 0;
    // The screen rectangle of a menu or menu item drawn last frame, e.g. "Edit" or "Edit/Undo".
    virtual std::optional<std::pair<ImVec2, ImVec2>> menuRect(const std::string& path) const = 0;
    virtual void requestScreenshot(const std::string& path) = 0;
    // Files dropped onto the window.
    virtual void drop(const std::vector<std::string>& paths) = 0;
    // As the window's close button (through the unsaved-changes prompt).
    virtual void close() = 0;
    virtual void showPresetBrowser(bool visible) = 0;
    // View → UI scale.
    virtual float uiScale() const = 0;
    // Thumbnails the preset browser shows so far.
    virtual int presetThumbnails() const = 0;
    // Makes the next frame see a GPU reset of the OpenGL context.
    virtual void simulateContextLoss() = 0;
    virtual int contextResets() const = 0;
    // Frames the editor drew while the preview's last update was on its render thread.
    virtual int framesDuringLastUpdate() const = 0;
    // The badges the canvas draws on nodes (validation and shader errors).
    virtual NodeBadges badges() = 0;

    Document& document();
};

// Plays a script, one step per frame: call beforeFrame() after the platform backend's NewFrame and
// before ImGui::NewFrame().
class ScriptRunner {
public:
    explicit ScriptRunner(Script script);
    ~ScriptRunner();
    void beforeFrame(ScriptHost& host);
    bool finished() const { return finished_; }
    bool failed() const { return !error_.empty(); }
    const std::string& error() const { return error_; }  // "FILE:/POINTER: error: ..."

private:
    friend class ScriptSteps;
    void fail(const std::string& message);

    Script script_;
    std::unique_ptr<ScriptSteps> steps_;
    std::size_t next_ = 0;
    const ScriptAction* current_ = nullptr;
    bool started_ = false, finished_ = false;
    std::string error_;
};

}  // namespace relevo::editor
