// Script actions on the preview and the node previews: waits, images, camera and switches.
#include <algorithm>
#include <filesystem>

#include "app/editor/node_thumbnails.h"
#include "app/editor/preview_panel.h"
#include "app/editor/previewed_graph.h"
#include "app/editor/script/script_actions.h"
#include "app/image/oiio_image_loader.h"

namespace relevo::editor {
namespace {

using json = nlohmann::json;
using Steps = ScriptSteps;
using Poll = ScriptSteps::Poll;

Poll waitOr(bool done, double seconds, const json& j, const char* timeout, std::string& error) {
    if (done) return Poll::Done;
    if (seconds < j.value("seconds", 120.0)) return Poll::Wait;
    error = timeout;
    return Poll::Failed;
}

void waitPreview(Steps& s, const json& j) {
    // path: until the images of that path show (the compiled ones arrive after the interpreter's).
    const std::string path = j.value("path", std::string());
    s.poll([j, path](ScriptHost& h, int, double seconds, std::string& error) {
        if (!path.empty() && path != "interpreted" && path != "compiled") {
            error = "path: interpreted or compiled";
            return Poll::Failed;
        }
        const PreviewPanel& p = h.preview();
        const bool pathShown = path.empty() || (p.shownPath() && (*p.shownPath() == EvaluationPath::Interpreted) == (path == "interpreted"));
        const Graph shown = previewedGraph(h.document().graph(), h.canvas().previewedNode()).graph;
        return waitOr(p.showing(shown) && pathShown, seconds, j, "the preview did not update in time", error);
    });
}

void savePreview(Steps& s, const json& j) {
    s.poll([j](ScriptHost& h, int, double, std::string& error) {
        const std::string v = j.value("viewport", std::string("tess"));
        const int index = v == "pom" ? 1 : v == "difference" ? 2 : v == "tess" ? 0 : -1;
        if (index < 0) error = "viewport: tess, pom or difference";
        else if (auto pixels = h.preview().pixels(index); !pixels) error = "no preview image";
        else if (Status written = writeImage(j["path"].get<std::string>(), *pixels, 8); !written) error = locatedMessage(written.error());
        return error.empty() ? Poll::Done : Poll::Failed;
    });
}

void previewControls(Steps& s, const json& j) {
    s.poll([j](ScriptHost& h, int, double, std::string&) {
        PreviewPanel& p = h.preview();
        if (j.contains("wireframe")) p.wireframe = j["wireframe"].get<bool>();
        if (j.contains("grid")) p.grid = j["grid"].get<bool>();
        if (j.contains("msaa")) p.msaa = j["msaa"].get<bool>();
        if (j.contains("difference")) p.difference = j["difference"].get<bool>();
        if (j.contains("environment")) p.environment = j["environment"].get<bool>();
        if (j.contains("environment_strength")) p.environmentStrength = std::max(j["environment_strength"].get<double>(), 0.0);
        if (j.contains("environment_rotation")) p.environmentRotation = std::clamp(j["environment_rotation"].get<double>(), -180.0, 180.0);
        if (j.contains("environment_path")) {
            const std::string path = j["environment_path"].get<std::string>();
            p.environmentPath = path.empty() ? path : std::filesystem::absolute(path).lexically_normal().string();
        }
        if (j.contains("background")) p.background = j["background"].get<bool>();
        if (j.contains("layout")) {
            const std::string l = j["layout"].get<std::string>();
            p.layout = l == "tessellated" ? PreviewLayout::Tessellated : l == "pom" ? PreviewLayout::Pom : PreviewLayout::SideBySide;
        }
        if (j.value("reset", false)) p.resetCamera();
        OrbitCamera& c = p.camera();
        if (j.contains("rotate")) {
            c.azimuthDegrees += j["rotate"][0].get<double>();
            c.elevationDegrees = std::clamp(c.elevationDegrees + j["rotate"][1].get<double>(), -89.0, 89.0);
        }
        if (j.contains("zoom")) c.distance = std::clamp(c.distance / j["zoom"].get<double>(), 0.2, 200.0);
        if (j.contains("pan")) c.target += glm::vec3(j["pan"][0].get<float>(), j["pan"][1].get<float>(), 0.0f);
        return Poll::Done;
    });
}

void thumbnailSwitches(Steps& s, const json& j) {
    s.poll([j](ScriptHost& h, int, double, std::string&) {
        NodeThumbnails& t = h.thumbnails();
        if (j.contains("enabled")) t.enabled = j["enabled"].get<bool>();
        if (j.contains("budget")) t.budgetCount = j["budget"].get<int>();
        if (j.contains("node")) {
            const NodeId id = j["node"].get<int>();
            if (j.value("show", t.hidden.count(id) > 0)) t.hidden.erase(id);
            else t.hidden.insert(id);
        }
        return Poll::Done;
    });
}

void waitThumbnails(Steps& s, const json& j) {
    s.poll([j](ScriptHost& h, int waited, double seconds, std::string& error) {
        const NodeThumbnails& t = h.thumbnails();
        const bool done = j.contains("presets") ? h.presetThumbnails() >= j["presets"].get<int>()
                          : j.contains("node")  ? !t.stale(j["node"].get<int>())
                                                : t.pending() == 0;
        return waitOr(done && waited >= 2, seconds, j, "node previews did not finish in time", error);
    });
}

}  // namespace

std::vector<ScriptActionDef> previewActions() {
    return {
        {"wait_preview", {{"seconds", Field::Number, false}, {"path", Field::String, false}},
         "wait (up to seconds, default 120) until the preview shows the graph or shows its error; with path (interpreted, compiled), drawn by that path",
         waitPreview},
        {"save_preview", {{"path", Field::String, true}, {"viewport", Field::String, false}},
         "write a preview viewport's image (tess, pom or difference; default tess) as a PNG", savePreview},
        {"preview", {{"wireframe", Field::Bool, false}, {"grid", Field::Bool, false}, {"msaa", Field::Bool, false}, {"difference", Field::Bool, false}, {"reset", Field::Bool, false},
                     {"environment", Field::Bool, false}, {"environment_strength", Field::Number, false}, {"environment_rotation", Field::Number, false},
                     {"environment_path", Field::String, false},
                     {"background", Field::Bool, false},
                     {"rotate", Field::Point, false}, {"zoom", Field::Number, false}, {"pan", Field::Point, false},
                     {"layout", Field::String, false}},
         "preview controls: wireframe, ground grid, MSAA, difference view, reset camera, environment light on/off, its strength, its rotation (degrees about z), "
         "its .hdr/.exr map (environment_path; \"\": none), the map as background, rotate [daz, del] degrees, zoom factor, pan [dx, dy], layout (side_by_side, tessellated, pom)",
         previewControls, [](const json& a) -> std::optional<std::pair<std::string, std::string>> {
             if (!a.contains("layout")) return std::nullopt;
             const std::string l = a["layout"].get<std::string>();
             if (l == "side_by_side" || l == "tessellated" || l == "pom") return std::nullopt;
             return std::pair{std::string("/layout"), std::string("expected side_by_side, tessellated or pom")};
         }},
        {"thumbnails", {{"enabled", Field::Bool, false}, {"node", Field::Int, false}, {"show", Field::Bool, false}, {"budget", Field::Int, false}},
         "per-node previews: globally on/off, one node's on/off, renders per frame", thumbnailSwitches},
        {"wait_thumbnails", {{"seconds", Field::Number, false}, {"node", Field::Int, false}, {"presets", Field::Int, false}},
         "wait (up to seconds, default 120) until every node preview (or node's) is up to date, or the preset browser shows `presets` thumbnails",
         waitThumbnails},
    };
}

}  // namespace relevo::editor
