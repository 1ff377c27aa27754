// The editor application: setup, the frame loop, the panels' layout, the diagnostics log, drops,
// screenshots and the entry point.
#include "app/editor/editor_app.h"

#include <epoxy/gl.h>
// GLFW after epoxy, which must come first; GLFW then adds no GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>

#include "app/editor/previewed_graph.h"
#include "app/editor/tool_windows.h"
#include "app/editor/ui_scale.h"
#include "app/image/oiio_image_loader.h"
#include "core/mesh.h"
#include "core/shader_library.h"

namespace relevo::editor {
namespace fs = std::filesystem;

std::string layoutFilePath() {
    const std::string dir = relevoConfigDir();
    return dir.empty() ? std::string() : (fs::path(dir) / "editor-layout.ini").string();
}

namespace {
EditorApp* g_app = nullptr;  // for GLFW's drop callback

// How a preset names a file it reads (a dropped image, a mesh): relative to the preset's folder (the
// file and what it reads move together), absolute for a material not saved yet.
std::string presetPathFor(const std::string& file, const std::string& documentPath) {
    std::error_code ec;
    const fs::path absolute = fs::absolute(file, ec).lexically_normal();
    if (documentPath.empty()) return absolute.string();
    const fs::path relative = absolute.lexically_relative(fs::absolute(documentPath, ec).parent_path().lexically_normal());
    return relative.empty() ? absolute.string() : relative.generic_string();
}
}  // namespace

EditorApp::EditorApp(const EditorOptions& options)
    : options_(options), session_(log_), canvas_(session_.document(), log_), inspector_(session_.document(), log_),
      presetBrowser_(options.materialsDir) {
    session_.documentReplaced = [this](const std::string& folder) {
        canvas_.resetView();
        if (preview_) makePreview(folder);
    };
    session_.beforeSave = [this] { session_.document().setView(canvas_.pan(), canvas_.zoom()); };
    session_.askSavePath = [this] { fileBrowser_.show(FileBrowser::Mode::SaveAs, session_.document().path()); };
}

// [SECTION] Setup
bool EditorApp::setUp() {
    glfwSetErrorCallback([](int code, const char* text) { std::cerr << "relevo edit: GLFW error " << code << ": " << text << "\n"; });
    if (!glfwInit()) {
        std::cerr << "relevo edit: cannot open a window (no display?)\n";
        return false;
    }
    int width = 1600, height = 1000;
    if (GLFWmonitor* m = glfwGetPrimaryMonitor())
        if (const GLFWvidmode* mode = glfwGetVideoMode(m)) {
            width = std::min(width, mode->width);
            height = std::min(height, mode->height);
        }
    Result<std::unique_ptr<EditorWindow>> window = EditorWindow::create(width, height, vsync());
    if (!window) {
        std::cerr << "relevo edit: " << window.error().message << "\n";
        return false;
    }
    gfx_ = std::move(*window);
    window_ = gfx_->window();

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    imguiReady_ = true;
    ImGuiIO& io = ImGui::GetIO();
    // The layout lives in the user's config folder, never in the working directory.
    iniPath_ = layoutFilePath();
    std::error_code ec;
    if (!iniPath_.empty()) fs::create_directories(fs::path(iniPath_).parent_path(), ec);
    io.IniFilename = iniPath_.empty() || ec ? nullptr : iniPath_.c_str();
    float xscale = 1, yscale = 1;
    glfwGetWindowContentScale(window_, &xscale, &yscale);
    monitorScale_ = std::max(xscale, 1.0f);
    fontAtMonitorScale_ = loadFonts(monitorScale_);
    std::string ignored;
    setUiScale(loadUiScale(ignored));
    if (!ignored.empty()) log_.error(ignored);
    if (!attachGraphics()) return false;
    session_.loadRecentFiles();
    return true;
}

bool EditorApp::loadFonts(float scale) {
    // A font with the symbols node descriptions use (·, Σ, ⁱ, →, …), rasterised at the monitor's scale;
    // Dear ImGui's built-in font (Latin-1 only) is the fallback.
    static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2000, 0x209F, 0x2190, 0x21FF,
                                     0x2200, 0x22FF, 0x25A0, 0x25FF, 0};
    ImGuiIO& io = ImGui::GetIO();
    for (const char* font : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"}) {
        std::error_code ec;
        if (fs::exists(font, ec) && io.Fonts->AddFontFromFileTTF(font, 15.0f * scale, nullptr, ranges)) return true;
    }
    return false;
}

void EditorApp::setUiScale(float scale) {
    uiScale_ = scale;
    applyUiScale(scale, monitorScale_);
    // Dear ImGui's own font is not rasterised at the monitor's scale: it is stretched by it too.
    if (!fontAtMonitorScale_) ImGui::GetIO().FontGlobalScale *= monitorScale_;
}

bool EditorApp::attachGraphics() {
    // ImGui's backend needs its GLSL version line as a string; like all GLSL it lives in shaders/.
    const std::string imguiShaders = shaderFile("editor/imgui_version.glsl").value_or(std::string());
    if (!gfx_->attachImGui(imguiShaders.substr(0, imguiShaders.find('\n')))) {
        std::cerr << "relevo edit: Dear ImGui's OpenGL backend did not start\n";
        return false;
    }
    g_app = this;
    glfwSetDropCallback(window_, [](GLFWwindow*, int count, const char** paths) {
        if (g_app) g_app->queueDrop(std::vector<std::string>(paths, paths + count));
    });
    const std::string& path = session_.document().path();
    makePreview(path.empty() ? std::string() : fs::absolute(path).parent_path().string());
    return true;
}

void EditorApp::makePreview(const std::string& folder) {
    thumbnails_.reset();  // it uses the preview's render thread
    if (preview_) {
        // The same render threads go on (a compile in flight for the old document is not waited
        // for, and their contexts stay theirs): a new folder and new node previews.
        preview_->setBaseDir(folder);
        thumbnails_ = std::make_unique<NodeThumbnails>(preview_->worker());
        return;
    }
    preview_ = std::make_unique<PreviewPanel>(folder, 320, 240, gfx_->renderContextBinder(), gfx_->compileContextBinder());
    // The shipped meshes for the surface menu's "Mesh…"; a chosen file is named relative to the preset.
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(fs::path(options_.materialsDir) / "meshes", ec))
        if (isMeshPath(entry.path().string())) preview_->shippedMeshes.push_back(entry.path().string());
    std::sort(preview_->shippedMeshes.begin(), preview_->shippedMeshes.end());
    // Lit by the shipped environment by default (materials/environments/README.md says where it comes from).
    preview_->shippedEnvironment = (fs::path(options_.materialsDir) / "environments" / "default.hdr").string();
    preview_->environmentPath = preview_->shippedEnvironment;
    preview_->presetPathFor = [this](const std::string& file) { return presetPathFor(file, session_.document().path()); };
    preview_->editSettings = [this](const MaterialSettings& s, const std::string& what) {
        if (Status done = inspector_.editSettings(s, what); !done) log_.error(done.error().message);
    };
    thumbnails_ = std::make_unique<NodeThumbnails>(preview_->worker());
    canvas_.thumbnail = [this](NodeId id) { return thumbnails_ ? thumbnails_->forCanvas(id) : std::nullopt; };
}

bool EditorApp::startedWithoutFile() const {
    // `relevo edit` without a PRESET opens the default material, app/cli/cmd_edit.cpp's
    // defaultMaterialPath(): materialsDir + "/marble.json", the string compared here.
    return options_.presetPath.empty() || options_.presetPath == options_.materialsDir + "/marble.json";
}

void EditorApp::shutdown() {
    // The layout first: an abandoned render thread below leaves ImGui's context undestroyed, and
    // with it the save DestroyContext would have made.
    if (imguiReady_ && ImGui::GetIO().IniFilename) ImGui::SaveIniSettingsToDisk(ImGui::GetIO().IniFilename);
    thumbnails_.reset();
    preview_.reset();
    presetBrowser_.releaseGpu();
    if (PreviewWorker::abandonedThreads() > 0) {
        // A render thread still compiles in its context: the windows and the display connection must
        // outlive it, so they stay until the process ends (runEditor ends it with std::_Exit).
        static_cast<void>(gfx_.release());
        window_ = nullptr;
        return;
    }
    gfx_.reset();  // Dear ImGui's backends, then both windows
    window_ = nullptr;
    if (imguiReady_) {
        ImGui::DestroyContext();
        imguiReady_ = false;
    }
    glfwTerminate();
}

// [SECTION] Frame loop
int EditorApp::run() {
    if (!options_.presetPath.empty()) {
        PresetLoad probe = loadPresetFile(options_.presetPath);
        if (!probe.preset) {
            for (const Diagnostic& d : probe.diagnostics) {
                Diagnostic shown = d;
                if (shown.file.empty()) shown.file = options_.presetPath;
                std::cerr << formatDiagnostic(shown) << "\n";
            }
            return 1;
        }
    }
    if (!setUp()) return 1;
    if (!options_.presetPath.empty() && !session_.open(options_.presetPath)) return 1;
    if (options_.presetPath.empty()) session_.openNew();
    session_.offerRecoveries(startedWithoutFile());
    if (options_.script) runner_ = std::make_unique<ScriptRunner>(*options_.script);
    const bool automated = runner_ || !options_.screenshotPath.empty();
    int framesLeft = options_.frames;
    double settleStart = -1;  // when the script was done; the preview gets a minute to catch up
    constexpr double kSettleSeconds = 60;
    while (!quit_) {
        glfwPollEvents();
        if (gfx_->lost() || preview_->contextLost()) {
            recoverFromContextLoss();
            if (contextLostForGood_) return 1;
        }
        if (glfwWindowShouldClose(window_)) {
            glfwSetWindowShouldClose(window_, GLFW_FALSE);
            session_.guarded("quitting", [this] { quit_ = true; });
        }
        if (!drops_.empty()) drop(std::exchange(drops_, {}));
        session_.autosaveTick(glfwGetTime());
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        bool last = false;
        if (automated) {
            if (runner_) runner_->beforeFrame(*this);
            synthetic_.apply(ImGui::GetIO());
            if (runner_ && runner_->failed()) {
                std::cerr << runner_->error() << "\n";
                ImGui::EndFrame();
                return 1;
            }
            const bool scriptDone = !runner_ || runner_->finished();
            if (scriptDone) {
                if (!runner_ && framesLeft > 0) --framesLeft;
                // The last frame waits (briefly) for the preview to show the final graph.
                else {
                    if (settleStart < 0) settleStart = glfwGetTime();
                    last = preview_->showing(previewedGraph(session_.document().graph(), canvas_.previewedNode()).graph) ||
                           glfwGetTime() - settleStart > kSettleSeconds;
                }
            }
        }
        frame();
        // Frames drawn while the preview's render thread worked: the frame loop does not wait for it.
        if (preview_->updating()) ++framesWhileUpdating_;
        else if (framesWhileUpdating_ > 0) lastUpdateFrames_ = std::exchange(framesWhileUpdating_, 0);
        ImGui::Render();
        int fbw = 0, fbh = 0;
        glfwGetFramebufferSize(window_, &fbw, &fbh);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fbw, fbh);
        glClearColor(0.07f, 0.07f, 0.08f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (!screenshotRequest_.empty()) {
            const std::string path = std::exchange(screenshotRequest_, std::string());
            if (!takeScreenshot(path)) return 1;
        }
        if (last && !options_.screenshotPath.empty() && !takeScreenshot(options_.screenshotPath)) return 1;
        glfwSwapBuffers(window_);
        ++frame_;
        if (last) {
            if (!options_.saveTo.empty())
                if (Status saved = session_.save(options_.saveTo); !saved) {
                    std::cerr << "relevo edit: " << locatedMessage(saved.error()) << "\n";
                    return 1;
                }
            break;
        }
    }
    session_.endCleanly();
    return 0;
}

void EditorApp::frame() {
    ImGui::NewFrame();
    Document& doc = session_.document();
    if (thumbnails_) thumbnails_->update(doc.graph(), preview_->imageFilesVersion());
    globalShortcuts();
    drawMenus();
    drawPanels();
    if (showHistory_) drawHistoryWindow(doc, showHistory_);
    if (showShortcuts_) drawShortcutsWindow(showShortcuts_);
    if (const auto choice = fileBrowser_.draw()) chooseFile(*choice);
    exports_.draw(doc, log_, preview_->worker());
    if (presetBrowser_.visible)
        if (const auto preset = presetBrowser_.draw(preview_->worker())) session_.requestOpen(*preset);
    session_.drawPrompts();
    updateTitle();
}

void EditorApp::updateTitle() {
    const Document& doc = session_.document();
    const std::string name = doc.path().empty() ? "untitled" : fs::path(doc.path()).filename().string();
    const std::string title = "Relevo — " + name + (doc.dirty() ? " *" : "");
    if (title != title_) {
        title_ = title;
        glfwSetWindowTitle(window_, title_.c_str());
    }
}

NodeBadges EditorApp::badges() {
    NodeBadges out;
    const ValidatedGraph& v = session_.document().validated();
    for (const Diagnostic& d : v.diagnostics)
        if (d.nodeId >= 0)
            out[d.nodeId].push_back({d.severity == Severity::Error ? NodeBadge::Kind::Error : NodeBadge::Kind::Warning, d.message});
    if (preview_ && v.ok)
        // Validation problems are already there; the preview adds compile errors mapped through #line.
        for (const Diagnostic& d : preview_->diagnostics())
            if (d.nodeId >= 0) out[d.nodeId].push_back({NodeBadge::Kind::Shader, d.message});
    return out;
}

void EditorApp::drawPanels() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    // Below the main menu bar (WorkPos only learns of it a frame late, and the first frame places the windows).
    const float menuHeight = ImGui::GetFrameHeight();
    const ImVec2 o{vp->Pos.x, vp->Pos.y + menuHeight}, s{vp->Size.x, vp->Size.y - menuHeight};
    const ImGuiCond cond = resetLayout_ ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
    resetLayout_ = false;
    const float split = 0.62f, canvasHeight = 0.74f, inspectorHeight = 0.5f;
    auto place = [&](float x, float y, float w, float h) {
        ImGui::SetNextWindowPos({o.x + x * s.x, o.y + y * s.y}, cond);
        ImGui::SetNextWindowSize({w * s.x, h * s.y}, cond);
    };

    place(0, 0, split, canvasHeight);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {0, 0});
    if (ImGui::Begin("Node canvas", nullptr, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) canvas_.draw(badges());
    ImGui::End();
    ImGui::PopStyleVar();

    place(split, 0, 1 - split, inspectorHeight);
    if (ImGui::Begin("Inspector")) inspector_.draw(canvas_.selection());
    ImGui::End();

    place(split, inspectorHeight, 1 - split, 1 - inspectorHeight);
    if (ImGui::Begin("Preview")) {
        PreviewedGraph shown = previewedGraph(session_.document().graph(), canvas_.previewedNode());
        preview_->caption = std::move(shown.caption);
        preview_->draw(shown.graph);
    }
    ImGui::End();

    place(0, canvasHeight, split, 1 - canvasHeight);
    if (ImGui::Begin("Diagnostics")) drawLog();
    ImGui::End();
}

void EditorApp::drawLog() {
    const ValidatedGraph& v = session_.document().validated();
    int shown = 0;
    auto line = [&](const Diagnostic& d) {
        const ImVec4 colour = d.severity == Severity::Error ? ImVec4{1, 0.45f, 0.4f, 1} : ImVec4{1, 0.8f, 0.4f, 1};
        ImGui::PushStyleColor(ImGuiCol_Text, colour);
        ImGui::PushID(shown++);
        const Node* node = d.nodeId >= 0 ? session_.document().graph().findNode(d.nodeId) : nullptr;
        const NodeDef* def = node ? findNodeDef(node->type) : nullptr;
        const std::string label = def ? def->title + " #" + std::to_string(node->id) : std::string();  // as the canvas titles it
        if (ImGui::Selectable(formatNodeDiagnostic(d, label).c_str()) && d.nodeId >= 0) {
            canvas_.setSelection({d.nodeId});
            canvas_.frameSelection();
        }
        ImGui::PopID();
        ImGui::PopStyleColor();
    };
    for (const Diagnostic& d : v.diagnostics) line(d);
    // The preview's own problems (compile errors, limits); its copies of the validation's (the renderer
    // validates too) are not repeated.
    auto fromValidation = [&](const Diagnostic& d) {
        return std::any_of(v.diagnostics.begin(), v.diagnostics.end(), [&](const Diagnostic& x) {
            return x.severity == d.severity && x.nodeId == d.nodeId && x.pointer == d.pointer && x.message == d.message;
        });
    };
    if (preview_)
        for (const Diagnostic& d : preview_->diagnostics())
            if (!fromValidation(d)) line(d);
    if (shown == 0) ImGui::TextColored({0.5f, 0.85f, 0.5f, 1}, "The graph is valid.");
    ImGui::Separator();
    for (const LogEntry& e : log_.entries()) {
        if (e.error) ImGui::TextColored({1, 0.55f, 0.5f, 1}, "%s", e.text.c_str());
        else ImGui::TextDisabled("%s", e.text.c_str());
    }
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);
}

// [SECTION] Drops, closing, screenshots
void EditorApp::queueDrop(std::vector<std::string> paths) {
    drops_.insert(drops_.end(), std::make_move_iterator(paths.begin()), std::make_move_iterator(paths.end()));
}

void EditorApp::close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

void EditorApp::drop(const std::vector<std::string>& paths) {
    Document& doc = session_.document();
    for (const std::string& p : paths) {
        std::string ext = fs::path(p).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (ext == ".json") {
            session_.requestOpen(p);
            return;  // one document at a time
        }
        if (isMeshPath(p)) {  // a mesh is drawn instead of the surface
            MaterialSettings s = doc.graph().settings;
            s.mesh = presetPathFor(p, doc.path());
            if (Status set = doc.execute(makeSetSettings(s, "mesh")); !set) log_.error(set.error().message);
            doc.closeMerge();
            log_.info("drawing the mesh " + p);
            continue;
        }
        if (!isReadableImagePath(p)) {
            log_.error("dropped file not used (neither a preset, a mesh nor a PNG, JPEG, TIFF, EXR or HDR image): " + p);
            continue;
        }
        // An image becomes an image_height node reading it, at the view's centre.
        const ImVec2 a = canvas_.regionMin(), b = canvas_.regionMax();
        const CanvasPoint at = canvas_.toCanvas({(a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f});
        if (Status added = doc.execute(makeAddNode("image_height", at)); !added || doc.lastCreated().empty()) {
            if (!added) log_.error(added.error().message);
            continue;
        }
        const NodeId id = doc.lastCreated().front();
        doc.closeMerge();
        if (Status set = doc.execute(makeSetParam(id, "path", ParamValue::makeString(presetPathFor(p, doc.path())))); !set)
            log_.error(set.error().message);
        doc.closeMerge();
        canvas_.setSelection({id});
        log_.info("added image " + p);
    }
}

bool EditorApp::takeScreenshot(const std::string& path) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    ImagePixels image{w, h, 4, {}};
    image.data.resize(rgba.size());
    const std::size_t row = static_cast<std::size_t>(w) * 4;
    for (int y = 0; y < h; ++y)  // GL rows are bottom-up
        for (std::size_t x = 0; x < row; ++x)
            image.data[static_cast<std::size_t>(y) * row + x] = rgba[static_cast<std::size_t>(h - 1 - y) * row + x] / 255.0f;
    for (std::size_t i = 3; i < image.data.size(); i += 4) image.data[i] = 1.0f;
    if (Status written = writeImage(path, image, 8); !written) {
        std::cerr << "relevo edit: " << locatedMessage(written.error()) << "\n";
        return false;
    }
    log_.info("screenshot " + path);
    return true;
}

// [SECTION] Entry point
int runEditor(const EditorOptions& options) {
    int code = 0;
    {
        EditorApp app(options);
        code = app.run();
    }
    // A render thread left compiling (PreviewWorker::abandon) may still be inside the driver: end the
    // process without running static destructors under it. Everything of ours is written by now.
    if (PreviewWorker::abandonedThreads() > 0) {
        std::cout.flush();
        std::cerr.flush();
        std::fflush(nullptr);
        std::_Exit(code);
    }
    return code;
}

}  // namespace relevo::editor
