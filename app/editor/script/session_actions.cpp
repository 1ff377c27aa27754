// Script actions on the work session: files, the prompts, exports, the preset browser, a GPU reset.
#include <filesystem>

#include "app/editor/export_dialogs.h"
#include "app/editor/preview_panel.h"
#include "app/editor/script/script_actions.h"
#include "app/editor/work_session.h"

namespace relevo::editor {
namespace {

using json = nlohmann::json;
using Steps = ScriptSteps;
using Poll = ScriptSteps::Poll;

// An action done in one frame: what it does, and an error message when it fails.
template <typename F>
void once(Steps& s, F action) {
    s.poll([action](ScriptHost& h, int, double, std::string& error) {
        error = action(h);
        return error.empty() ? Poll::Done : Poll::Failed;
    });
}

}  // namespace

std::vector<ScriptActionDef> sessionActions() {
    return {
        {"new", {}, "File > New (through the unsaved-changes prompt when there are changes)",
         [](Steps& s, const json&) { once(s, [](ScriptHost& h) { return h.session().requestNew(), std::string(); }); }},
        {"open", {{"path", Field::String, true}}, "open a preset as the file browser's Open does (prompting first when there are unsaved changes)",
         [](Steps& s, const json& j) {
             once(s, [path = j["path"].get<std::string>()](ScriptHost& h) { return h.session().requestOpen(path), std::string(); });
         }},
        {"open_recent", {{"index", Field::Int, true}}, "File > Open Recent's entry index (0: newest)",
         [](Steps& s, const json& j) {
             once(s, [i = j["index"].get<std::size_t>()](ScriptHost& h) {
                 const auto& recent = h.session().recent().entries();
                 if (i >= recent.size()) return "no recent file " + std::to_string(i);
                 h.session().requestOpen(recent[i]);
                 return std::string();
             });
         }},
        {"drop", {{"paths", Field::Strings, true}}, "files dropped onto the window: a preset opens, an image adds an image_height node",
         [](Steps& s, const json& j) {
             once(s, [paths = j["paths"].get<std::vector<std::string>>()](ScriptHost& h) { return h.drop(paths), std::string(); });
         }},
        {"confirm", {{"choice", Field::String, true}}, "answer the unsaved-changes prompt: save, discard or cancel (waits for it)",
         [](Steps& s, const json& j) {
             s.poll([choice = j["choice"].get<std::string>()](ScriptHost& h, int waited, double, std::string& error) {
                 if (!h.session().promptPending()) {
                     if (waited <= 10) return Poll::Wait;
                     error = "no unsaved-changes prompt is open";
                     return Poll::Failed;
                 }
                 if (choice != "save" && choice != "discard" && choice != "cancel") {
                     error = "choice: save, discard or cancel";
                     return Poll::Failed;
                 }
                 h.session().resolvePrompt(choice);
                 return Poll::Done;
             });
         }},
        {"recover", {{"accept", Field::Bool, true}}, "answer the start-up recovery prompt: recover the autosaved work or discard it (waits for it)",
         [](Steps& s, const json& j) {
             once(s, [accept = j["accept"].get<bool>()](ScriptHost& h) {
                 return h.session().answerRecovery(accept) ? std::string() : std::string("no recovery file was offered");
             });
         }},
        {"close", {}, "close the window (as its close button; prompts when there are unsaved changes)",
         [](Steps& s, const json&) { once(s, [](ScriptHost& h) { return h.close(), std::string(); }); }},
        {"export_glsl", {{"dir", Field::String, true}}, "File > Export GLSL into dir (what relevo export writes; waits for it)",
         [](Steps& s, const json& j) {
             // On the render thread, as the dialog's: it bakes.
             auto job = std::make_shared<std::shared_ptr<GpuExport>>();
             s.poll([job, dir = j["dir"].get<std::string>()](ScriptHost& h, int, double, std::string& error) {
                 if (!*job) *job = startGlslExport(h.preview().worker(), h.document(), dir);
                 if (!(*job)->done()) return Poll::Wait;
                 (*job)->report(h.log());
                 error = (*job)->error();
                 return (*job)->ok() ? Poll::Done : Poll::Failed;
             });
         }},
        {"export_maps", {{"path", Field::String, true}, {"normal", Field::String, false}, {"size", Field::Int, false}},
         "File > Export baked maps (what relevo bake writes; size default 1024)",
         [](Steps& s, const json& j) {
             // On the render thread, as the dialog's: the script waits for it.
             auto job = std::make_shared<std::shared_ptr<GpuExport>>();
             s.poll([job, height = j["path"].get<std::string>(), normal = j.value("normal", std::string()), size = j.value("size", 1024)](
                        ScriptHost& h, int, double, std::string& error) {
                 if (!*job) *job = startMapExport(h.preview().worker(), h.document(), height, normal, size);
                 if (!(*job)->done()) return Poll::Wait;
                 (*job)->report(h.log());
                 error = (*job)->error();
                 return (*job)->ok() ? Poll::Done : Poll::Failed;
             });
         }},
        {"preset_browser", {{"open", Field::Bool, false}}, "show (or hide) the preset browser",
         [](Steps& s, const json& j) {
             once(s, [open = j.value("open", true)](ScriptHost& h) { return h.showPresetBrowser(open), std::string(); });
         }},
        {"copy_file", {{"from", Field::String, true}, {"to", Field::String, true}},
         "copy a file over another, as another program changing a file the material reads would",
         [](Steps& s, const json& j) {
             once(s, [from = j["from"].get<std::string>(), to = j["to"].get<std::string>()](ScriptHost&) {
                 std::error_code ec;
                 std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing, ec);
                 return ec ? "cannot copy " + from + " to " + to + ": " + ec.message() : std::string();
             });
         }},
        {"simulate_context_loss", {}, "make the next frame see a GPU reset of the OpenGL context (as glGetGraphicsResetStatus would report)",
         [](Steps& s, const json&) { once(s, [](ScriptHost& h) { return h.simulateContextLoss(), std::string(); }); }},
    };
}

}  // namespace relevo::editor
