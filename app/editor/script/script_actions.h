// The script actions: one table of rows (name, fields, help, what it does), and the steps an action is
// made of (synthetic input over frames, checks, polls of the editor). A new action is one row in one of
// the groups below; `relevo edit --help` and the parser read the same table.
#pragma once
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/editor/script/script.h"

namespace relevo::editor {

enum class Field { String, Number, Int, Point, Pin, Ids, Strings, Bool, Any };
struct FieldSpec {
    const char* name;
    Field kind;
    bool required;
};

class ScriptSteps;

struct ScriptActionDef {
    const char* name;
    std::vector<FieldSpec> fields;
    std::string help;
    // Queues the action's steps.
    void (*start)(ScriptSteps& steps, const nlohmann::json& action);
    // Optional checks beyond the fields' types, at parse time: a problem as (JSON pointer below the
    // action, message), nullopt when there is none.
    std::optional<std::pair<std::string, std::string>> (*check)(const nlohmann::json& action) = nullptr;
};

// One field of the "expect" action: checks the editor's state against value; a message when it does
// not hold, "" when it does.
struct Expectation {
    const char* field;
    Field kind;
    std::string (*check)(ScriptHost& host, const nlohmann::json& value);
};

// The groups of the table, each in its own file.
std::vector<ScriptActionDef> canvasActions();   // gestures on the canvas, keys, menus (canvas_actions.cpp)
std::vector<ScriptActionDef> editActions();     // parameters, settings, save (edit_actions.cpp)
std::vector<ScriptActionDef> sessionActions();  // files, prompts, exports, GPU reset (session_actions.cpp)
std::vector<ScriptActionDef> previewActions();  // the preview and node previews (preview_actions.cpp)
const std::vector<Expectation>& expectations(); // expectations.cpp
// Every action: the groups and "expect".
const std::vector<ScriptActionDef>& scriptActions();

// What an action's steps are made of. Each step runs in one frame, in order.
class ScriptSteps {
public:
    using Step = std::function<void(ScriptHost&)>;
    using Where = std::function<std::optional<ImVec2>(ScriptHost&)>;
    enum class Poll { Done, Wait, Failed };
    // Runs every frame until it returns Done or Failed (error set); seconds since its first frame.
    using PollFunction = std::function<Poll(ScriptHost&, int framesWaited, double seconds, std::string& error)>;

    explicit ScriptSteps(ScriptRunner& runner) : runner_(runner) {}

    void then(Step step) { queue_.push_back(std::move(step)); }
    void poll(PollFunction poll);
    void idle(int frames = 1);
    void fail(const std::string& message) { runner_.fail(message); }
    // Presses and releases a key combination ("ctrl+shift+z"), with the mouse where it is.
    void keys(const std::string& combo);
    void moveTo(Where where, const std::string& what);
    void dragTo(Where where, const std::string& what, int frames);
    void mouseButton(int button, bool down);
    void typeAndEnter(const std::string& text);
    void ensureMouseOnCanvas();
    // Clicks through a menu path, e.g. {"Edit", "Undo"}.
    void clickMenu(const std::vector<std::string>& path);
    // Checks that the last steps added one node of type (nodesBefore set when they started).
    void expectNewNode(const std::string& type);

    // State shared between the steps of one action, or between actions (a slider drag).
    std::size_t nodesBefore = 0;
    int dragNode = -1;
    std::string dragParam;

private:
    friend class ScriptRunner;
    void pollStep(PollFunction poll, int waited, double started, bool front);
    ScriptRunner& runner_;
    std::deque<Step> queue_;
};

// Shared by the groups.
bool isPin(const nlohmann::json& j);
PinRef pinOf(const nlohmann::json& j);
CanvasPoint pointOf(const nlohmann::json& j);
// A key combination as the runner presses it; nullopt when it is not one.
struct KeyCombo {
    int key = 0;
    bool ctrl = false, shift = false, alt = false;
};
std::optional<KeyCombo> parseKeyCombo(const std::string& text);

}  // namespace relevo::editor
