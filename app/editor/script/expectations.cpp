// The "expect" action's fields: each checks one thing about the editor's state.
#include <algorithm>
#include <filesystem>
#include <set>

#include "app/editor/canvas_layout.h"
#include "app/editor/inspector_panel.h"
#include "app/editor/node_thumbnails.h"
#include "app/editor/preview_panel.h"
#include "app/editor/script/script_actions.h"
#include "app/editor/script/script_values.h"
#include "app/editor/work_session.h"
#include "core/node_groups.h"

namespace relevo::editor {
namespace fs = std::filesystem;
namespace {

using json = nlohmann::json;

std::string yesNo(bool b) { return b ? "true" : "false"; }
std::string mismatch(const std::string& what, const json& want, const std::string& got) {
    return "expected " + what + " " + want.dump() + ", got " + got;
}

// A node's badge that is a problem (an error or a shader error; warnings are not).
bool problemBadge(ScriptHost& h, NodeId id) {
    const NodeBadges b = h.badges();
    auto it = b.find(id);
    return it != b.end() && std::any_of(it->second.begin(), it->second.end(), [](const NodeBadge& x) { return x.kind != NodeBadge::Kind::Warning; });
}

std::string shownPathName(const PreviewPanel& p) {
    const auto shown = p.shownPath();
    return !shown ? "none" : *shown == EvaluationPath::Interpreted ? "interpreted" : "compiled";
}

std::string linkHolds(ScriptHost& h, const json& l, bool want, const char* key) {
    if (!l.is_array() || l.size() != 2 || !isPin(l[0]) || !isPin(l[1])) return std::string(key) + ": expected [[id, pin], [id, pin]]";
    const Link link{pinOf(l[0]), pinOf(l[1])};
    const auto& links = h.document().graph().links;
    const bool found = std::find(links.begin(), links.end(), link) != links.end();
    return found == want ? std::string() : std::string(key) + " " + l.dump() + " does not hold";
}

std::string paramHolds(ScriptHost& h, const json& p) {
    if (!p.is_array() || p.size() != 3 || !p[0].is_number_integer() || !p[1].is_string()) return "param: expected [node id, \"name\", value]";
    const Graph& g = h.document().graph();
    const Node* n = g.findNode(p[0].get<int>());
    const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
    const int pi = def ? def->paramIndex(p[1].get<std::string>()) : -1;
    if (pi < 0) return "param: no such node parameter";
    const auto want = paramFromJson(def->params[static_cast<std::size_t>(pi)], p[2]);
    return want && g.param(*n, p[1].get<std::string>()) == *want ? std::string() : "param " + p.dump() + " does not hold";
}

// An expected set of node ids against the one found ("muted", "collapsed", "selection").
std::string idsAre(const char* what, const json& v, const std::set<NodeId>& got) {
    std::set<NodeId> want;
    for (const json& e : v) want.insert(e.get<int>());
    if (want == got) return {};
    std::string list;
    for (NodeId id : got) list += (list.empty() ? "" : ",") + std::to_string(id);
    return mismatch(what, v, "[" + list + "]");
}

std::string mutedAre(ScriptHost& h, const json& v) {
    std::set<NodeId> muted;
    for (const Node& n : h.document().graph().nodes)
        if (n.muted) muted.insert(n.id);
    return idsAre("muted", v, muted);
}
std::string collapsedAre(ScriptHost& h, const json& v) { return idsAre("collapsed", v, h.document().preset().editor.collapsed); }
std::string selectionIs(ScriptHost& h, const json& v) { return idsAre("selection", v, h.canvas().selection()); }

std::string recentStartsWith(ScriptHost& h, const json& v) {
    std::vector<std::string> want;
    for (const auto& e : v) want.push_back(fs::absolute(e.get<std::string>()).lexically_normal().string());
    const auto& got = h.session().recent().entries();
    if (got.size() >= want.size() && std::equal(want.begin(), want.end(), got.begin())) return {};
    return "expected recent files " + json(want).dump() + " first, got " + json(got).dump();
}

}  // namespace

const std::vector<Expectation>& expectations() {
    static const std::vector<Expectation> table{
        {"badge", Field::Int, [](ScriptHost& h, const json& v) {
             return problemBadge(h, v.get<int>()) ? std::string() : "expected a badge on node " + v.dump();
         }},
        {"no_badge", Field::Int, [](ScriptHost& h, const json& v) {
             return problemBadge(h, v.get<int>()) ? "expected no badge on node " + v.dump() : std::string();
         }},
        {"preview_older", Field::Bool, [](ScriptHost& h, const json& v) {
             if (h.preview().showingOlder() == v.get<bool>()) return std::string();
             return std::string("expected the preview ") + (v.get<bool>() ? "to keep an older image" : "to show the graph");
         }},
        {"context_resets", Field::Int, [](ScriptHost& h, const json& v) {
             return h.contextResets() == v.get<int>() ? std::string()
                                                     : "expected " + v.dump() + " context resets, got " + std::to_string(h.contextResets());
         }},
        {"preview_mesh", Field::Bool, [](ScriptHost& h, const json& v) {
             if (h.preview().showingMesh() == v.get<bool>()) return std::string();
             return std::string("expected the tessellated view to show ") + (v.get<bool>() ? "the settings' mesh" : "the surface");
         }},
        {"mesh", Field::String, [](ScriptHost& h, const json& v) {
             const std::string& got = h.document().graph().settings.mesh;
             return got == v.get<std::string>() ? std::string() : mismatch("mesh setting", v, "\"" + got + "\"");
         }},
        {"preview_environment", Field::Bool, [](ScriptHost& h, const json& v) {
             if (h.preview().showingEnvironment() == v.get<bool>()) return std::string();
             return std::string("expected the preview ") + (v.get<bool>() ? "lit by the environment map" : "without environment light") +
                    (h.preview().environmentError().empty() ? "" : " (" + h.preview().environmentError() + ")");
         }},
        {"environment_error", Field::String, [](ScriptHost& h, const json& v) {  // a part of the message; "": none
             const std::string got = h.preview().environmentError(), want = v.get<std::string>();
             if (want.empty() ? got.empty() : got.find(want) != std::string::npos) return std::string();
             return "expected the environment error to contain \"" + want + "\", got \"" + got + "\"";
         }},
        {"preview_path", Field::String, [](ScriptHost& h, const json& v) {
             const std::string got = shownPathName(h.preview());
             return got == v.get<std::string>() ? std::string() : "expected the preview drawn " + v.get<std::string>() + ", got " + got;
         }},
        {"preview_width_at_least", Field::Int, [](ScriptHost& h, const json& v) {
             // The shown images are rendered at the size their viewport is drawn, at least this wide.
             const auto shown = h.preview().shownSize();
             const auto drawn = h.preview().viewportSize();
             if (!shown) return std::string("expected a preview image");
             if (*shown != drawn)
                 return "the preview image is " + std::to_string((*shown)[0]) + "×" + std::to_string((*shown)[1]) + ", its viewport " +
                        std::to_string(drawn[0]) + "×" + std::to_string(drawn[1]);
             if ((*shown)[0] < v.get<int>()) return "the preview image is " + std::to_string((*shown)[0]) + " wide, expected at least " + v.dump();
             return std::string();
         }},
        {"compiling", Field::Bool, [](ScriptHost& h, const json& v) {
             if (h.preview().compiling() == v.get<bool>()) return std::string();
             return std::string("expected ") + (v.get<bool>() ? "a compile in flight" : "no compile in flight");
         }},
        {"preview_threaded", Field::Bool, [](ScriptHost& h, const json& v) {
             if (h.preview().threaded() == v.get<bool>()) return std::string();
             return std::string("expected the preview to render ") + (v.get<bool>() ? "on its own thread" : "inline");
         }},
        {"frames_during_last_update", Field::Int, [](ScriptHost& h, const json& v) {
             const int frames = h.framesDuringLastUpdate();
             if (frames >= v.get<int>()) return std::string();
             return "expected at least " + v.dump() + " frames during the last preview update, got " + std::to_string(frames);
         }},
        {"path", Field::String, [](ScriptHost& h, const json& v) {
             const std::string& got = h.document().path();
             return got == v.get<std::string>() ? std::string() : "expected the file " + v.dump() + ", got \"" + got + "\"";
         }},
        {"recent", Field::Strings, recentStartsWith},
        {"prompt", Field::String, [](ScriptHost& h, const json& v) {
             const std::string got = h.session().promptPending() ? "unsaved" : !h.session().recoveries().empty() ? "recovery" : "none";
             return got == v.get<std::string>() ? std::string() : "expected prompt " + v.get<std::string>() + ", got " + got;
         }},
        {"max_thumbnail_uploads_per_frame", Field::Int, [](ScriptHost& h, const json& v) {
             const int got = h.thumbnails().maxUploadsPerFrame();
             return got == v.get<int>() ? std::string()
                                        : "expected the busiest frame to upload " + v.dump() + " node previews, it uploaded " + std::to_string(got);
         }},
        {"thumbnails_pending", Field::Int, [](ScriptHost& h, const json& v) {
             const auto got = h.thumbnails().pending();
             return int(got) == v.get<int>() ? std::string() : "expected " + v.dump() + " pending node previews, got " + std::to_string(got);
         }},
        {"thumbnail", Field::Int, [](ScriptHost& h, const json& v) {
             return h.thumbnails().texture(v.get<int>()) ? std::string() : "expected a preview on node " + v.dump();
         }},
        {"no_thumbnail", Field::Int, [](ScriptHost& h, const json& v) {
             return h.thumbnails().texture(v.get<int>()) ? "expected no preview on node " + v.dump() : std::string();
         }},
        {"thumbnail_inside", Field::Int, [](ScriptHost& h, const json& v) {
             // The preview lies inside its node's rectangle, at least its texels' size at zoom 1.
             const auto node = h.canvas().nodeScreenRect(v.get<int>());
             const auto image = h.canvas().thumbnailScreenRect(v.get<int>());
             if (!node || !image) return "expected a preview slot in node " + v.dump();
             const bool inside = image->first.x >= node->first.x && image->first.y >= node->first.y &&
                                 image->second.x <= node->second.x && image->second.y <= node->second.y;
             if (!inside) return "the preview of node " + v.dump() + " is not inside the node";
             const float side = (image->second.x - image->first.x) / static_cast<float>(h.canvas().zoom());
             if (side < 63.5f) return "the preview of node " + v.dump() + " is " + std::to_string(side) + " canvas units wide, under 64";
             return std::string();
         }},
        {"all_nodes_visible", Field::Bool, [](ScriptHost& h, const json& v) {
             const bool got = h.canvas().everyNodeVisible();
             return got == v.get<bool>() ? std::string() : std::string("expected ") + (v.get<bool>() ? "every node" : "some node not") + " visible in the canvas";
         }},
        {"ui_scale", Field::Number, [](ScriptHost& h, const json& v) {
             return std::abs(h.uiScale() - v.get<double>()) < 1e-6 ? std::string() : "expected UI scale " + v.dump() + ", got " + std::to_string(h.uiScale());
         }},
        {"minimap", Field::Bool, [](ScriptHost& h, const json& v) {
             const bool shown = h.canvas().minimap().has_value();
             return shown == v.get<bool>() ? std::string() : std::string("expected the minimap ") + (v.get<bool>() ? "shown" : "hidden");
         }},
        {"no_overlaps", Field::Bool, [](ScriptHost& h, const json& v) {
             // No two nodes' rectangles (with their previews) overlap.
             const auto& nodes = h.document().graph().nodes;
             std::string overlapping;
             for (std::size_t i = 0; i < nodes.size() && overlapping.empty(); ++i)
                 for (std::size_t k = i + 1; k < nodes.size(); ++k) {
                     const auto a = h.canvas().nodeScreenRect(nodes[i].id), b = h.canvas().nodeScreenRect(nodes[k].id);
                     if (a && b && a->first.x < b->second.x && b->first.x < a->second.x && a->first.y < b->second.y && b->first.y < a->second.y) {
                         overlapping = "nodes " + std::to_string(nodes[i].id) + " and " + std::to_string(nodes[k].id) + " overlap";
                         break;
                     }
                 }
             return overlapping.empty() == v.get<bool>() ? std::string() : overlapping.empty() ? std::string("expected overlapping nodes") : overlapping;
         }},
        {"recovery_file", Field::Bool, [](ScriptHost& h, const json& v) {
             std::error_code ec;
             const bool exists = fs::exists(h.session().recoveryFile(), ec);
             return exists == v.get<bool>() ? std::string() : std::string("expected the recovery file ") + (exists ? "gone" : "written");
         }},
        {"nodes", Field::Int, [](ScriptHost& h, const json& v) {
             const auto n = h.document().graph().nodes.size();
             return n == v.get<std::size_t>() ? std::string() : mismatch("nodes", v, std::to_string(n));
         }},
        {"links", Field::Int, [](ScriptHost& h, const json& v) {
             const auto n = h.document().graph().links.size();
             return n == v.get<std::size_t>() ? std::string() : mismatch("links", v, std::to_string(n));
         }},
        {"selected", Field::Ids, selectionIs},
        {"muted", Field::Ids, mutedAre},
        {"collapsed", Field::Ids, collapsedAre},
        {"preview_samples_at_least", Field::Int, [](ScriptHost& h, const json& v) {
             const int got = h.preview().shownSamples();
             return got >= v.get<int>() ? std::string() : "expected the preview multisampled at least " + v.dump() + "×, got " + std::to_string(got);
         }},
        {"frames", Field::Strings, [](ScriptHost& h, const json& v) {  // the canvas frames' titles, in order
             std::vector<std::string> got;
             for (const CanvasFrame& f : h.document().preset().editor.frames) got.push_back(f.title);
             return got == v.get<std::vector<std::string>>() ? std::string() : mismatch("frames", v, json(got).dump());
         }},
        {"groups", Field::Any, [](ScriptHost& h, const json& v) {  // [{"name", "nodes": [ids]}], in order
             json got = json::array();
             for (const NodeGroup& g : h.document().preset().editor.groups) got.push_back({{"name", g.name}, {"nodes", g.nodes}});
             return got == v ? std::string() : mismatch("groups", v, got.dump());
         }},
        {"group_pins", Field::Any, [](ScriptHost& h, const json& v) {  // {"index", "inputs": [pins], "outputs": [pins]}: what its box shows
             const auto& groups = h.document().preset().editor.groups;
             const std::size_t i = v.value("index", std::size_t(0));
             if (i >= groups.size()) return "no group " + std::to_string(i);
             const GroupPins pins = groupPins(h.document().graph(), groups[i]);
             json got{{"index", i}, {"inputs", json::array()}, {"outputs", json::array()}};
             for (const PinRef& p : pins.inputs) got["inputs"].push_back({p.node, p.pin});
             for (const PinRef& p : pins.outputs) got["outputs"].push_back({p.node, p.pin});
             return got == v ? std::string() : mismatch("group pins", v, got.dump());
         }},
        {"opened_group", Field::Int, [](ScriptHost& h, const json& v) {  // -1: the top level
             const int got = h.canvas().openedGroup() ? static_cast<int>(*h.canvas().openedGroup()) : -1;
             return got == v.get<int>() ? std::string() : mismatch("opened group", v, std::to_string(got));
         }},
        {"hidden", Field::Ids, [](ScriptHost& h, const json& v) {  // the nodes this level of the canvas does not draw
             std::set<NodeId> hidden;
             for (const Node& n : h.document().graph().nodes)
                 if (!h.canvas().shown(n.id)) hidden.insert(n.id);
             return idsAre("hidden", v, hidden);
         }},
        {"group_box_in_view", Field::Int, [](ScriptHost& h, const json& v) {  // group v's box is drawn, whole, on the canvas
             const auto r = h.canvas().groupScreenRect(v.get<std::size_t>());
             if (!r) return "group " + v.dump() + " has no box at this level";
             const ImVec2 lo = h.canvas().regionMin(), hi = h.canvas().regionMax();
             return r->first.x >= lo.x && r->first.y >= lo.y && r->second.x <= hi.x && r->second.y <= hi.y ? std::string()
                                                                                                          : "group " + v.dump() + "'s box is not wholly in view";
         }},
        {"exposed_parameters", Field::Strings, [](ScriptHost& h, const json& v) {  // the Exposed parameters section's names
             std::vector<std::string> got;
             for (const ExposedParameter& e : exposedParameters(h.document().graph())) got.push_back(e.name);
             return got == v.get<std::vector<std::string>>() ? std::string() : mismatch("exposed parameters", v, json(got).dump());
         }},
        {"previewed_node", Field::Int, [](ScriptHost& h, const json& v) {  // 0: the material
             const int got = h.canvas().previewedNode().value_or(0);
             return got == v.get<int>() ? std::string() : mismatch("previewed node", v, std::to_string(got));
         }},
        {"title_bar_only", Field::Int, [](ScriptHost& h, const json& v) {
             // The node's drawn rectangle is its title bar: no rows, no preview.
             const auto rect = h.canvas().nodeScreenRect(v.get<int>());
             if (!rect) return "no node " + v.dump();
             const float height = rect->second.y - rect->first.y, title = static_cast<float>(canvas::kTitleHeight * h.canvas().zoom());
             return height <= title + 0.5f ? std::string() : "node " + v.dump() + " is " + std::to_string(height) + " px tall, its title bar " + std::to_string(title);
         }},
        {"can_undo", Field::Bool, [](ScriptHost& h, const json& v) {
             const bool got = h.document().stack().canUndo();
             return got == v.get<bool>() ? std::string() : mismatch("can_undo", v, yesNo(got));
         }},
        {"can_redo", Field::Bool, [](ScriptHost& h, const json& v) {
             const bool got = h.document().stack().canRedo();
             return got == v.get<bool>() ? std::string() : mismatch("can_redo", v, yesNo(got));
         }},
        {"history", Field::Int, [](ScriptHost& h, const json& v) {
             const auto n = h.document().stack().size();
             return n == v.get<std::size_t>() ? std::string() : mismatch("history size", v, std::to_string(n));
         }},
        {"dirty", Field::Bool, [](ScriptHost& h, const json& v) {
             const bool got = h.document().dirty();
             return got == v.get<bool>() ? std::string() : mismatch("dirty", v, yesNo(got));
         }},
        {"link", Field::Any, [](ScriptHost& h, const json& v) { return linkHolds(h, v, true, "link"); }},
        {"no_link", Field::Any, [](ScriptHost& h, const json& v) { return linkHolds(h, v, false, "no_link"); }},
        {"param", Field::Any, paramHolds},
    };
    return table;
}

}  // namespace relevo::editor
