// Scripted input: a JSON list of UI actions (add node, link, move, set parameter, undo, save…) played
// into the running editor. Gestures become synthetic mouse and keyboard input fed to ImGui, so they run
// through the same handlers as a user's; inspector edits call the inspector's own edit path.
#pragma once
#include <imgui.h>

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace relevo::editor {

class Document;
class NodeCanvas;
class InspectorPanel;

struct ScriptAction {
    std::string name;     // "add_node", ...
    std::string pointer;  // JSON pointer of the action in the script, e.g. /3
    nlohmann::json json;
};

struct Script {
    std::string file;
    std::vector<ScriptAction> actions;
};

// Parses and checks a script: every action known, its fields present and typed. On failure error is
// "FILE:/POINTER: error: message".
std::optional<Script> parseScript(const std::string& text, const std::string& file, std::string& error);
std::optional<Script> loadScript(const std::string& path, std::string& error);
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

// What the runner needs from the editor.
class ScriptHost {
public:
    virtual ~ScriptHost() = default;
    virtual Document& document() = 0;
    virtual NodeCanvas& canvas() = 0;
    virtual InspectorPanel& inspector() = 0;
    virtual SyntheticInput& input() = 0;
    virtual bool save(const std::string& path, std::string& error) = 0;
    virtual void requestScreenshot(const std::string& path) = 0;
    // The screen rectangle of a menu or menu item drawn last frame, e.g. "Edit" or "Edit/Undo".
    virtual std::optional<std::pair<ImVec2, ImVec2>> menuRect(const std::string& path) const = 0;

    // Editor-level actions (files, preview, per-node previews, recovery): called once per frame until
    // it returns Done or Failed (error set); Wait runs it again next frame (framesWaited counts them).
    enum class ActionResult { Done, Wait, Failed };
    virtual ActionResult hostAction(const std::string& name, const nlohmann::json& action, int framesWaited,
                                    std::string& error) = 0;
    // Checks the editor-level fields of an "expect" action; an error message, or empty when they hold.
    virtual std::string hostExpect(const nlohmann::json& action) = 0;
};

// Plays a script, one step per frame: call beforeFrame() after the platform backend's NewFrame and
// before ImGui::NewFrame().
class ScriptRunner {
public:
    explicit ScriptRunner(Script script) : script_(std::move(script)) {}
    void beforeFrame(ScriptHost& host);
    bool finished() const { return finished_; }
    bool failed() const { return !error_.empty(); }
    const std::string& error() const { return error_; }  // "FILE:/POINTER: error: ..."

private:
    using Step = std::function<void(ScriptHost&)>;
    void start(const ScriptAction& action, ScriptHost& host);
    void fail(const std::string& message);
    void idle(int frames = 1);
    void keys(const std::string& combo);
    void moveTo(std::function<std::optional<ImVec2>(ScriptHost&)> where, const std::string& what);
    void mouseButton(int button, bool down);
    void dragTo(std::function<std::optional<ImVec2>(ScriptHost&)> where, const std::string& what, int frames);
    void typeAndEnter(const std::string& text);
    void ensureMouseOnCanvas();
    void expectNewNode(const std::string& type);
    void clickMenu(const std::vector<std::string>& path);
    void hostStep(const std::string& name, const nlohmann::json& action, int waited, bool front);

    Script script_;
    std::size_t next_ = 0;
    std::deque<Step> steps_;
    const ScriptAction* current_ = nullptr;
    bool finished_ = false;
    std::string error_;
    // State shared between the steps of one action.
    std::size_t nodesBefore_ = 0;
    int dragNode_ = -1;
    std::string dragParam_;
    bool started_ = false;
};

}  // namespace relevo::editor
