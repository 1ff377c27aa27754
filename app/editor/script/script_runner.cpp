// Playing a script: one step per frame, the synthetic input the steps set, and the steps' primitives.
#include <GLFW/glfw3.h>

#include <map>
#include <sstream>

#include "app/editor/script/script_actions.h"
#include "app/editor/work_session.h"

namespace relevo::editor {
namespace {

std::optional<int> keyCode(const std::string& name) {
    static const std::map<std::string, int> named{
        {"tab", GLFW_KEY_TAB},         {"enter", GLFW_KEY_ENTER},   {"return", GLFW_KEY_ENTER},   {"escape", GLFW_KEY_ESCAPE},
        {"esc", GLFW_KEY_ESCAPE},      {"delete", GLFW_KEY_DELETE}, {"backspace", GLFW_KEY_BACKSPACE}, {"home", GLFW_KEY_HOME},
        {"space", GLFW_KEY_SPACE},     {"up", GLFW_KEY_UP},         {"down", GLFW_KEY_DOWN},      {"left", GLFW_KEY_LEFT},
        {"right", GLFW_KEY_RIGHT},     {"f1", GLFW_KEY_F1},         {"end", GLFW_KEY_END}};
    if (auto it = named.find(name); it != named.end()) return it->second;
    if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
    return std::nullopt;
}

}  // namespace

Document& ScriptHost::document() { return session().document(); }

std::optional<KeyCombo> parseKeyCombo(const std::string& text) {
    KeyCombo c;
    std::stringstream ss(text);
    std::string part;
    bool haveKey = false;
    while (std::getline(ss, part, '+')) {
        for (char& ch : part) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        if (part == "ctrl" || part == "control" || part == "cmd") c.ctrl = true;
        else if (part == "shift") c.shift = true;
        else if (part == "alt") c.alt = true;
        else if (auto k = keyCode(part); k && !haveKey) {
            c.key = *k;
            haveKey = true;
        } else return std::nullopt;
    }
    if (!haveKey) return std::nullopt;
    return c;
}

void SyntheticInput::apply(ImGuiIO& io) {
    io.MousePos = mouse;
    for (int i = 0; i < 3; ++i) io.MouseDown[i] = buttons[i];
    for (bool& k : io.KeysDown) k = false;
    for (int k : keys) io.KeysDown[k] = true;
    io.KeysDown[GLFW_KEY_LEFT_CONTROL] = ctrl;
    io.KeysDown[GLFW_KEY_LEFT_SHIFT] = shift;
    io.KeysDown[GLFW_KEY_LEFT_ALT] = alt;
    io.KeyCtrl = ctrl;
    io.KeyShift = shift;
    io.KeyAlt = alt;
    io.KeySuper = false;
    if (!chars.empty()) io.AddInputCharactersUTF8(chars.c_str());
    chars.clear();
    io.MouseWheel = wheel;
    wheel = 0;
}

// [SECTION] Runner
ScriptRunner::ScriptRunner(Script script) : script_(std::move(script)), steps_(std::make_unique<ScriptSteps>(*this)) {}
ScriptRunner::~ScriptRunner() = default;

void ScriptRunner::fail(const std::string& message) {
    if (!error_.empty()) return;
    error_ = script_.file + ":" + (current_ ? current_->pointer : std::string()) + ": error: " +
             (current_ ? current_->name + ": " : std::string()) + message;
    steps_->queue_.clear();
    finished_ = true;
}

void ScriptRunner::beforeFrame(ScriptHost& host) {
    if (finished_) return;
    if (!started_) {
        started_ = true;
        const ImVec2 a = host.canvas().regionMin(), b = host.canvas().regionMax();
        host.input().mouse = {(a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f};
        steps_->idle(2);  // let the layout settle before the first action
    }
    while (steps_->queue_.empty()) {
        if (next_ >= script_.actions.size()) {
            finished_ = true;
            return;
        }
        current_ = &script_.actions[next_++];
        for (const ScriptActionDef& a : scriptActions())
            if (current_->name == a.name) a.start(*steps_, current_->json);
        if (finished_) return;
    }
    ScriptSteps::Step step = std::move(steps_->queue_.front());
    steps_->queue_.pop_front();
    step(host);
}

// [SECTION] Steps
void ScriptSteps::poll(PollFunction poll) {
    pollStep(std::move(poll), 0, 0, false);
    idle();
}

void ScriptSteps::pollStep(PollFunction poll, int waited, double started, bool front) {
    Step step = [this, poll, waited, started](ScriptHost& h) {
        // Time, not frames, for waits: the frame loop runs on while the render thread compiles.
        const double now = glfwGetTime(), since = waited == 0 ? now : started;
        std::string error;
        switch (poll(h, waited, now - since, error)) {
            case Poll::Done: return;
            case Poll::Failed: return fail(error);
            case Poll::Wait: return pollStep(poll, waited + 1, since, true);
        }
    };
    if (front) queue_.push_front(std::move(step));
    else queue_.push_back(std::move(step));
}

void ScriptSteps::idle(int frames) {
    for (int i = 0; i < frames; ++i) queue_.push_back([](ScriptHost&) {});
}

void ScriptSteps::keys(const std::string& text) {
    const KeyCombo c = *parseKeyCombo(text);
    then([c](ScriptHost& h) {
        SyntheticInput& in = h.input();
        in.ctrl = c.ctrl;
        in.shift = c.shift;
        in.alt = c.alt;
        in.keys = {c.key};
    });
    then([](ScriptHost& h) {
        SyntheticInput& in = h.input();
        in.keys.clear();
        in.ctrl = in.shift = in.alt = false;
    });
    idle();
}

void ScriptSteps::moveTo(Where where, const std::string& what) {
    then([this, where, what](ScriptHost& h) {
        const auto p = where(h);
        if (!p) return fail("cannot find " + what);
        const ImVec2 a = h.canvas().regionMin(), b = h.canvas().regionMax();
        if (p->x < a.x || p->y < a.y || p->x >= b.x || p->y >= b.y)
            return fail(what + " is outside the visible canvas (frame the view first)");
        h.input().mouse = *p;
    });
}

void ScriptSteps::dragTo(Where where, const std::string& what, int frames) {
    // Intermediate positions so the handlers see a real drag, then the end point.
    for (int i = 1; i <= frames; ++i) {
        then([this, where, what, i, frames](ScriptHost& h) {
            const auto p = where(h);
            if (!p) return fail("cannot find " + what);
            SyntheticInput& in = h.input();
            const float t = float(i) / float(frames);
            in.mouse = {in.mouse.x + (p->x - in.mouse.x) * t, in.mouse.y + (p->y - in.mouse.y) * t};
            if (i == frames) in.mouse = *p;
        });
    }
}

void ScriptSteps::mouseButton(int button, bool down) {
    then([button, down](ScriptHost& h) { h.input().buttons[button] = down; });
}

void ScriptSteps::typeAndEnter(const std::string& text) {
    idle();
    then([text](ScriptHost& h) { h.input().chars = text; });
    idle();
    then([](ScriptHost& h) { h.input().keys = {GLFW_KEY_ENTER}; });
    then([](ScriptHost& h) { h.input().keys.clear(); });
    idle();
}

void ScriptSteps::ensureMouseOnCanvas() {
    then([](ScriptHost& h) {
        const ImVec2 a = h.canvas().regionMin(), b = h.canvas().regionMax();
        ImVec2& m = h.input().mouse;
        if (m.x < a.x || m.y < a.y || m.x >= b.x || m.y >= b.y) m = {(a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f};
    });
}

void ScriptSteps::expectNewNode(const std::string& type) {
    then([this, type](ScriptHost& h) {
        const auto& nodes = h.document().graph().nodes;
        if (nodes.size() != nodesBefore + 1 || nodes.back().type != type)
            fail("the add-node menu did not add a '" + type + "' node" +
                 (h.canvas().lastRefusal().empty() ? std::string() : ": " + h.canvas().lastRefusal()));
    });
}

void ScriptSteps::clickMenu(const std::vector<std::string>& path) {
    std::string key;
    for (std::size_t i = 0; i < path.size(); ++i) {
        key += (i ? "/" : "") + path[i];
        then([this, key](ScriptHost& h) {
            const auto r = h.menuRect(key);
            if (!r) return fail("no menu item '" + key + "' is showing");
            h.input().mouse = {(r->first.x + r->second.x) * 0.5f, (r->first.y + r->second.y) * 0.5f};
        });
        idle();
        mouseButton(0, true);
        mouseButton(0, false);
        idle(2);
    }
}

}  // namespace relevo::editor
