// Script actions that are gestures on the canvas, keys and menus.
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "app/editor/canvas_layout.h"
#include "app/editor/script/script_actions.h"

namespace relevo::editor {
namespace {

using json = nlohmann::json;
using Steps = ScriptSteps;
using Check = std::optional<std::pair<std::string, std::string>>;

ScriptSteps::Where pinAt(PinRef pin, bool input) {
    return [pin, input](ScriptHost& h) { return h.canvas().pinScreen(pin, input); };
}
ScriptSteps::Where canvasAt(CanvasPoint p) {
    return [p](ScriptHost& h) { return std::optional<ImVec2>(h.canvas().toScreen(p)); };
}
std::string pinName(const PinRef& p) { return "pin " + std::to_string(p.node) + "." + p.pin; }

void addNode(Steps& s, const json& j) {
    const std::string type = j["type"].get<std::string>();
    s.then([&s](ScriptHost& h) { s.nodesBefore = h.document().graph().nodes.size(); });
    s.moveTo(canvasAt(pointOf(j["at"])), "canvas point");
    s.idle();
    s.keys("shift+a");  // Tab would close an opened group
    s.typeAndEnter(type);
    s.expectNewNode(type);
}

void link(Steps& s, const json& j) {
    const PinRef from = pinOf(j["from"]), to = pinOf(j["to"]);
    const bool refused = j.value("expect_refused", false);
    const std::string reason = j.value("reason", std::string());
    s.moveTo(pinAt(from, false), "output " + pinName(from));
    s.mouseButton(0, true);
    s.dragTo(pinAt(to, true), "input " + pinName(to), 3);
    s.idle();
    s.mouseButton(0, false);
    s.idle();
    s.then([&s, from, to, refused, reason](ScriptHost& h) {
        bool linked = false;
        for (const Link& l : h.document().graph().links) linked |= l.from == from && l.to == to;
        const std::string why = h.canvas().lastRefusal();
        if (refused && linked) return s.fail("expected the link to be refused, but it was made");
        if (!refused && !linked) return s.fail("the link was not made" + (why.empty() ? std::string() : ": " + why));
        // The reason is the message the user reads: the script checks its wording.
        if (refused && why.find(reason) == std::string::npos)
            return s.fail("refused with \"" + why + "\", expected a reason containing \"" + reason + "\"");
    });
}

void dragLinkToEmpty(Steps& s, const json& j) {
    const bool fromOutput = j.contains("from");
    const PinRef pin = pinOf(fromOutput ? j["from"] : j["to"]);
    const std::string type = j["type"].get<std::string>();
    s.then([&s](ScriptHost& h) { s.nodesBefore = h.document().graph().nodes.size(); });
    s.moveTo(pinAt(pin, !fromOutput), pinName(pin));
    s.mouseButton(0, true);
    s.dragTo(canvasAt(pointOf(j["at"])), "canvas point", 3);
    s.mouseButton(0, false);
    s.idle(2);
    s.typeAndEnter(type);
    s.expectNewNode(type);
    s.then([&s, pin, fromOutput](ScriptHost& h) {
        const NodeId created = h.document().graph().nodes.back().id;
        bool linked = false;
        for (const Link& l : h.document().graph().links)
            linked |= fromOutput ? (l.from == pin && l.to.node == created) : (l.to == pin && l.from.node == created);
        if (!linked) s.fail("the new node was not linked to " + std::to_string(pin.node) + "." + pin.pin);
    });
}

Check oneEndOfTheLink(const json& a) {
    if (a.contains("from") == a.contains("to"))
        return std::pair{std::string(), std::string("drag_link_to_empty needs exactly one of \"from\" (an output) and \"to\" (an input)")};
    return std::nullopt;
}

void detach(Steps& s, const json& j) {
    const PinRef input = pinOf(j["input"]);
    s.moveTo(pinAt(input, true), "input " + pinName(input));
    s.mouseButton(0, true);
    if (j.contains("at")) s.dragTo(canvasAt(pointOf(j["at"])), "canvas point", 3);
    else
        s.dragTo([input](ScriptHost& h) -> std::optional<ImVec2> {
            auto p = h.canvas().pinScreen(input, true);
            if (p) p->x -= 60;
            return p;
        }, "a point left of the input", 3);
    s.mouseButton(0, false);
    s.idle();
    s.then([&s, input](ScriptHost& h) {
        for (const Link& l : h.document().graph().links)
            if (l.to == input) return s.fail("the link into " + std::to_string(input.node) + "." + input.pin + " is still there");
    });
}

// The mouse (a button held) moves by [dx, dy] canvas units in four steps.
void moveBy(Steps& s, CanvasPoint by) {
    for (int i = 1; i <= 4; ++i)
        s.then([by](ScriptHost& h) {
            SyntheticInput& in = h.input();
            in.mouse.x += static_cast<float>(by[0] * h.canvas().zoom() / 4);
            in.mouse.y += static_cast<float>(by[1] * h.canvas().zoom() / 4);
        });
}

// Presses a node's title (shift held for shift), then runs between() with the button down.
void pressNode(Steps& s, const json& j, const std::function<void()>& between) {
    const NodeId node = j["node"].get<int>();
    s.moveTo([node](ScriptHost& h) { return h.canvas().nodeTitleScreen(node); }, "node " + std::to_string(node));
    const bool shift = j.value("shift", false);
    if (shift) s.then([](ScriptHost& h) { h.input().shift = true; });
    s.mouseButton(0, true);
    between();
    s.mouseButton(0, false);
    if (shift) s.then([](ScriptHost& h) { h.input().shift = false; });
    s.idle();
}

// Alt+click on the middle of the link from → to: a reroute is inserted there (NodeCanvas::insertReroute).
void altClickLink(Steps& s, const json& j) {
    const Link link{pinOf(j["from"]), pinOf(j["to"])};
    s.moveTo([link](ScriptHost& h) { return h.canvas().linkPointScreen(link, 0.5f); }, "the link " + pinName(link.from) + " → " + pinName(link.to));
    s.then([](ScriptHost& h) { h.input().alt = true; });
    s.mouseButton(0, true);
    s.idle();
    s.mouseButton(0, false);
    s.then([](ScriptHost& h) { h.input().alt = false; });
    s.idle();
}

// Drags frame `index` by its title by [dx, dy] canvas units: the frame and the nodes inside it move.
void dragFrame(Steps& s, const json& j) {
    const std::size_t index = j["index"].get<std::size_t>();
    const CanvasPoint by = pointOf(j["by"]);
    auto before = std::make_shared<std::pair<std::array<double, 4>, std::map<NodeId, CanvasPoint>>>();
    s.then([index, before](ScriptHost& h) {
        const auto& frames = h.document().preset().editor.frames;
        if (index < frames.size()) before->first = frames[index].rect;
        for (const Node& n : h.document().graph().nodes) before->second[n.id] = h.canvas().nodePosition(n.id);
    });
    s.moveTo([index](ScriptHost& h) { return h.canvas().frameTitleScreen(index); }, "frame " + std::to_string(index) + "'s title");
    s.mouseButton(0, true);
    moveBy(s, by);
    s.mouseButton(0, false);
    s.idle();
    s.then([&s, index, by, before](ScriptHost& h) {
        const auto& frames = h.document().preset().editor.frames;
        if (index >= frames.size()) return s.fail("no frame " + std::to_string(index));
        if (std::abs(frames[index].rect[0] - (before->first[0] + by[0])) > 1.0 || std::abs(frames[index].rect[1] - (before->first[1] + by[1])) > 1.0)
            s.fail("frame " + std::to_string(index) + " did not move by the drag");
    });
}

// Drags from a pin of the opened group's nodes onto its input side (an input) or output side (an output).
void exposeOnGroup(Steps& s, const json& j) {
    const bool input = j.contains("input");
    const PinRef pin = pinOf(input ? j["input"] : j["output"]);
    s.moveTo(pinAt(pin, input), pinName(pin));
    s.mouseButton(0, true);
    s.dragTo([input](ScriptHost& h) -> std::optional<ImVec2> { return h.canvas().groupSideScreen(input); }, input ? "the group's input side" : "the group's output side", 3);
    s.mouseButton(0, false);
    s.idle();
}

// Clicks group `index`'s box by its title (twice: opens it), at the top level.
void clickGroup(Steps& s, const json& j) {
    const std::size_t index = j["index"].get<std::size_t>();
    s.moveTo([index](ScriptHost& h) -> std::optional<ImVec2> {
        const auto r = h.canvas().groupScreenRect(index);
        if (!r) return std::nullopt;
        return ImVec2{r->first.x + 12, r->first.y + static_cast<float>(canvas::kTitleHeight * h.canvas().zoom() * 0.5)};
    }, "group " + std::to_string(index) + "'s box");
    if (!j.contains("by")) {
        for (int i = 0; i < (j.value("double", false) ? 2 : 1); ++i) {
            s.mouseButton(0, true);
            s.mouseButton(0, false);
        }
        s.idle();
        return;
    }
    // Dragged by [dx, dy] canvas units: every node of the group moves by as much.
    const CanvasPoint by = pointOf(j["by"]);
    auto before = std::make_shared<std::map<NodeId, CanvasPoint>>();
    s.then([index, before](ScriptHost& h) {
        const auto& groups = h.document().preset().editor.groups;
        if (index < groups.size())
            for (NodeId id : groups[index].nodes) (*before)[id] = h.canvas().nodePosition(id);
    });
    s.mouseButton(0, true);
    moveBy(s, by);
    s.mouseButton(0, false);
    s.idle();
    s.then([&s, by, before](ScriptHost& h) {
        // All of them by the same amount, the drag's within the mouse's whole-pixel steps.
        if (before->empty()) return s.fail("no group to drag");
        const CanvasPoint first = h.canvas().nodePosition(before->begin()->first);
        const double dx = first[0] - before->begin()->second[0], dy = first[1] - before->begin()->second[1];
        const double slack = 2.0 / h.canvas().zoom();
        if (std::abs(dx - by[0]) > slack || std::abs(dy - by[1]) > slack)
            return s.fail("the group's nodes moved by (" + std::to_string(dx) + ", " + std::to_string(dy) + "), not by the drag");
        for (const auto& [id, p] : *before) {
            const CanvasPoint q = h.canvas().nodePosition(id);
            if (std::abs(q[0] - p[0] - dx) > 1e-6 || std::abs(q[1] - p[1] - dy) > 1e-6)
                return s.fail("node " + std::to_string(id) + " did not move with its group's box");
        }
    });
}

void move(Steps& s, const json& j) {
    const NodeId node = j["node"].get<int>();
    const CanvasPoint by = pointOf(j["by"]);
    auto target = std::make_shared<CanvasPoint>();
    pressNode(s, j, [&] {
        s.then([node, by, target](ScriptHost& h) {
            const CanvasPoint p = h.canvas().nodePosition(node);
            *target = {p[0] + by[0], p[1] + by[1]};
        });
        moveBy(s, by);
    });
    s.then([&s, node, target](ScriptHost& h) {
        const CanvasPoint p = h.canvas().nodePosition(node);
        if (std::abs(p[0] - (*target)[0]) > 1.0 || std::abs(p[1] - (*target)[1]) > 1.0)
            s.fail("node " + std::to_string(node) + " did not move to the expected position");
    });
}

void boxSelect(Steps& s, const json& j) {
    s.moveTo(canvasAt(pointOf(j["from"])), "canvas point");
    s.mouseButton(0, true);
    s.dragTo(canvasAt(pointOf(j["to"])), "canvas point", 3);
    s.mouseButton(0, false);
    s.idle();
}

Check knownKeys(const json& a) {
    if (!parseKeyCombo(a["keys"].get<std::string>())) return std::pair{std::string("/keys"), std::string("unknown key combination")};
    return std::nullopt;
}

Check frameCount(const json& a) {
    if (a["count"].get<int>() < 0 || a["count"].get<int>() > 10000) return std::pair{std::string("/count"), std::string("expected 0 to 10000")};
    return std::nullopt;
}

// An action that is a shortcut pressed over the canvas.
template <const char* Combo>
void shortcut(Steps& s, const json&) {
    s.ensureMouseOnCanvas();
    s.keys(Combo);
}
constexpr char kUndo[] = "ctrl+z", kRedo[] = "ctrl+shift+z", kCopy[] = "ctrl+c", kCut[] = "ctrl+x", kDuplicate[] = "ctrl+d",
               kDelete[] = "delete", kSelectAll[] = "ctrl+a", kFrameAll[] = "home", kFrameSelection[] = "f", kArrange[] = "shift+p";

}  // namespace

std::vector<ScriptActionDef> canvasActions() {
    return {
        {"add_node", {{"type", Field::String, true}, {"at", Field::Point, true}}, "Shift+A at the canvas point `at`, type `type`, Enter", addNode},
        {"link", {{"from", Field::Pin, true}, {"to", Field::Pin, true}, {"expect_refused", Field::Bool, false}, {"reason", Field::String, false}},
         "drag from output pin [id, name] to input pin; expect_refused: the link must be refused (reason: text it contains)", link},
        {"drag_link_to_empty", {{"from", Field::Pin, false}, {"to", Field::Pin, false}, {"at", Field::Point, true}, {"type", Field::String, true}},
         "drag from an output (from) or unlinked input (to) to the empty canvas point `at`, pick `type` in the add menu", dragLinkToEmpty, oneEndOfTheLink},
        {"preview_node", {{"node", Field::Int, true}}, "ctrl+shift+click a node's title: preview its value in 3D (again: the material)",
         [](Steps& s, const json& j) {
             s.then([](ScriptHost& h) { h.input().ctrl = true; });
             pressNode(s, json{{"node", j["node"]}, {"shift", true}}, [] {});
             s.then([](ScriptHost& h) { h.input().ctrl = false; });
         }},
        {"drag_frame", {{"index", Field::Int, true}, {"by", Field::Point, true}}, "drag a canvas frame by its title by [dx, dy] canvas units",
         dragFrame},
        {"click_group", {{"index", Field::Int, true}, {"double", Field::Bool, false}, {"by", Field::Point, false}},
         "click a group's box by its title (double: open the group; by [dx, dy]: drag it, its nodes must move as much)",
         clickGroup},
        {"expose_on_group", {{"input", Field::Pin, false}, {"output", Field::Pin, false}},
         "in an opened group, drag from a node's input (or output) onto the group's input (output) side: the pin joins the group's box",
         exposeOnGroup, [](const json& a) -> Check {
             if (a.contains("input") == a.contains("output")) return std::pair{std::string(), std::string("expose_on_group needs exactly one of \"input\" and \"output\"")};
             return std::nullopt;
         }},
        {"alt_click_link", {{"from", Field::Pin, true}, {"to", Field::Pin, true}}, "alt+click the middle of the link from → to (inserts a reroute)",
         altClickLink},
        {"detach", {{"input", Field::Pin, true}, {"at", Field::Point, false}}, "drag a link off an input onto empty canvas", detach},
        {"move", {{"node", Field::Int, true}, {"by", Field::Point, true}}, "drag a node (and the selection it is in) by [dx, dy] canvas units", move},
        {"click", {{"node", Field::Int, true}, {"shift", Field::Bool, false}}, "click a node's title (shift: add to the selection)",
         [](Steps& s, const json& j) { pressNode(s, j, [] {}); }},
        {"box_select", {{"from", Field::Point, true}, {"to", Field::Point, true}}, "drag a selection box between two canvas points", boxSelect},
        {"select", {{"nodes", Field::Ids, true}}, "set the selection",
         [](Steps& s, const json& j) {
             std::set<NodeId> ids;
             for (const json& e : j["nodes"]) ids.insert(e.get<int>());
             s.then([ids](ScriptHost& h) { h.canvas().setSelection(ids); });
         }},
        {"key", {{"keys", Field::String, true}}, "press a key combination, e.g. \"ctrl+shift+z\", \"tab\", \"f\", \"home\"",
         [](Steps& s, const json& j) {
             s.ensureMouseOnCanvas();
             s.keys(j["keys"].get<std::string>());
         },
         knownKeys},
        {"menu", {{"path", Field::Strings, true}}, "click a menu item, e.g. [\"Edit\", \"Undo\"]",
         [](Steps& s, const json& j) { s.clickMenu(j["path"].get<std::vector<std::string>>()); }},
        {"undo", {}, "Ctrl+Z", shortcut<kUndo>},
        {"redo", {}, "Ctrl+Shift+Z", shortcut<kRedo>},
        {"copy", {}, "Ctrl+C", shortcut<kCopy>},
        {"cut", {}, "Ctrl+X", shortcut<kCut>},
        {"paste", {{"at", Field::Point, false}}, "Ctrl+V (with the mouse at `at`)",
         [](Steps& s, const json& j) {
             if (j.contains("at")) s.moveTo(canvasAt(pointOf(j["at"])), "canvas point");
             else s.ensureMouseOnCanvas();
             s.keys("ctrl+v");
         }},
        {"duplicate", {}, "Ctrl+D", shortcut<kDuplicate>},
        {"delete", {}, "Delete", shortcut<kDelete>},
        {"select_all", {}, "Ctrl+A", shortcut<kSelectAll>},
        {"frame_all", {}, "Home", shortcut<kFrameAll>},
        {"frame_selection", {}, "F", shortcut<kFrameSelection>},
        {"arrange", {}, "Shift+P: arrange the selected nodes (all when none is selected) in columns from the output", shortcut<kArrange>},
        {"screenshot", {{"path", Field::String, true}}, "save the window as a PNG after this frame",
         [](Steps& s, const json& j) {
             const std::string path = j["path"].get<std::string>();
             s.then([path](ScriptHost& h) { h.requestScreenshot(path); });
             s.idle();
         }},
        {"frames", {{"count", Field::Int, true}}, "let count frames pass", [](Steps& s, const json& j) { s.idle(j["count"].get<int>()); },
         frameCount},
    };
}

}  // namespace relevo::editor
