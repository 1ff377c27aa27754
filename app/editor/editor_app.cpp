// The editor application: window and ImGui setup, the frame loop, menus, global shortcuts, the panels'
// layout, History/Shortcuts windows, screenshots and the script host. Index: [SECTION] Setup, Frame,
// Menus, Windows, Script host, Entry point.
#include <epoxy/gl.h>
// GLFW after epoxy, which must come first; GLFW then adds no GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>

#include <algorithm>
#include <fstream>
#include <functional>

#include "app/editor/document.h"
#include "app/editor/editor_window.h"
#include "app/editor/node_thumbnails.h"
#include "app/render/material_export.h"
#include "core/autosave.h"
#include "core/bounds.h"
#include "core/limits.h"
#include "core/recent_files.h"
#include "core/render_settings.h"
#include "core/surface.h"
#include "core/validate.h"
#include "app/editor/editor.h"
#include "app/editor/editor_log.h"
#include "app/editor/inspector_panel.h"
#include "app/editor/node_canvas.h"
#include "app/editor/preview_panel.h"
#include "app/image/oiio_image_loader.h"
#include "core/node_def.h"
#include "core/shader_library.h"

namespace relevo::editor {
namespace fs = std::filesystem;

std::string layoutFilePath() {
    const std::string dir = relevoConfigDir();
    return dir.empty() ? std::string() : (fs::path(dir) / "editor-layout.ini").string();
}

namespace {

struct Shortcut {
    const char* keys;
    const char* action;
};
const Shortcut kShortcuts[] = {
    {"Tab, Shift+A, right-click", "Add node (type to search, Enter to insert at the cursor)"},
    {"Drag pin → pin", "Link (a link into a connected input replaces it)"},
    {"Drag a link off an input", "Detach it; drop on empty canvas to add a linked node"},
    {"Click, Shift/Ctrl+click, drag box", "Select, add to selection, box select"},
    {"Drag a node", "Move the selection"},
    {"Ctrl+D, Shift+D", "Duplicate"},
    {"Ctrl+C / Ctrl+X / Ctrl+V", "Copy / cut / paste (JSON on the system clipboard)"},
    {"Delete, Backspace, X", "Delete selected nodes"},
    {"Ctrl+A", "Select all"},
    {"F", "Frame selection"},
    {"Home", "Frame all"},
    {"Middle drag, Space+drag", "Pan"},
    {"Mouse wheel", "Zoom about the cursor"},
    {"Ctrl+Z", "Undo"},
    {"Ctrl+Shift+Z, Ctrl+Y", "Redo"},
    {"Ctrl+S", "Save"},
    {"Ctrl+Shift+S", "Save as"},
    {"Ctrl+O", "Open"},
    {"Ctrl+N", "New material"},
    {"F1", "This list"},
    {"Escape", "Cancel a drag / clear the selection"},
};

Preset newMaterial() {
    Preset p;
    p.description = "New material";
    const NodeId out = p.graph.addNode(std::string(kOutputNodeType));
    p.editor.nodePositions[out] = {600, 260};
    return p;
}

class EditorApp final : public ScriptHost {
public:
    EditorApp(const EditorOptions& options) : options_(options), canvas_(doc_, log_), inspector_(doc_, log_) {}
    ~EditorApp() override { shutdown(); }
    int run();

    // [SECTION] Script host
    Document& document() override { return doc_; }
    NodeCanvas& canvas() override { return canvas_; }
    InspectorPanel& inspector() override { return inspector_; }
    SyntheticInput& input() override { return synthetic_; }
    bool save(const std::string& path, std::string& error) override;
    void requestScreenshot(const std::string& path) override { screenshotRequest_ = path; }
    std::optional<std::pair<ImVec2, ImVec2>> menuRect(const std::string& path) const override {
        auto it = menuRects_.find(path);
        if (it == menuRects_.end() || it->second.frame + 1 < frame_) return std::nullopt;
        return std::pair{it->second.min, it->second.max};
    }
    ActionResult hostAction(const std::string& name, const nlohmann::json& action, int framesWaited, std::string& error) override;
    std::string hostExpect(const nlohmann::json& action) override;
    void handleDrop(const std::vector<std::string>& paths);

private:
    struct MenuRect {
        ImVec2 min, max;
        long frame;
    };

    bool setUp();
    // Dear ImGui's backends, the drop callback and the preview on gfx_.
    bool attachGraphics();
    // After a GPU reset: autosave, then a new window with new contexts, keeping the view.
    void recoverFromContextLoss();
    bool vsync() const { return !options_.script && options_.screenshotPath.empty(); }
    void shutdown();
    bool open(const std::string& path);
    // New / Open / close: runs what now, or after the unsaved-changes prompt when there are changes.
    void guarded(const std::string& what, std::function<void()> action);
    void resolvePrompt(const std::string& choice);
    void newDocument();
    void requestOpen(const std::string& path);
    bool exportGlsl(const std::string& dir, std::string& error);
    bool exportMaps(const std::string& heightPath, const std::string& normalPath, int size, std::string& error);
    void autosaveTick();
    void drawFileBrowser();
    void drawExportPopups();
    void drawPresetBrowser();
    void drawRecoveryPrompt();
    void drawUnsavedPrompt();
    void remember(const std::string& path);
    // One line for a file read at start and ignored (recovery, recent files), in the log and on stderr.
    void logIgnored(const std::string& line);
    // Was no PRESET given (the default material opened)? Then unsaved work is offered back too.
    bool startedWithoutFile() const;
    void makePreview(const std::string& baseDir);
    void frame();
    void drawMenus();
    void drawPanels();
    void drawHistory();
    void drawShortcuts();
    void drawLog();
    void globalShortcuts();
    NodeBadges badges();
    bool takeScreenshot(const std::string& path);
    void updateTitle();
    bool beginMenu(const std::string& key, const char* label);
    bool menuItem(const std::string& key, const char* label, const char* shortcut = nullptr, bool enabled = true);

    EditorOptions options_;
    Document doc_;
    EditorLog log_;
    NodeCanvas canvas_;
    InspectorPanel inspector_;
    std::unique_ptr<PreviewPanel> preview_;
    std::unique_ptr<EditorWindow> gfx_;  // the window and its contexts; made anew after a GPU reset
    GLFWwindow* window_ = nullptr;        // gfx_'s
    int contextResets_ = 0;
    bool contextLostForGood_ = false;
    bool imguiReady_ = false;
    std::string iniPath_;
    SyntheticInput synthetic_;
    std::unique_ptr<ScriptRunner> runner_;
    std::string screenshotRequest_;
    std::map<std::string, MenuRect> menuRects_;
    long frame_ = 0;
    bool showHistory_ = false, showShortcuts_ = false, resetLayout_ = false, quit_ = false;
    std::string title_;
    // The unsaved-changes prompt and what runs once it is answered.
    bool openPrompt_ = false, promptOpen_ = false;
    std::string promptWhat_;
    std::function<void()> afterPrompt_;
    // Files.
    RecentFiles recent_;
    Autosave autosave_;
    std::vector<Autosave::Recovery> recoveries_;
    bool openRecovery_ = false, recoveryOpen_ = false;
    double lastAutosave_ = 0;
    double waitStarted_ = 0;  // of the script's current wait_preview or wait_thumbnails
    int framesWhileUpdating_ = 0, lastUpdateFrames_ = 0;
    unsigned autosavedRevision_ = 0;
    std::string autosavedPath_;
    double autosaveInterval_ = 60;
    std::vector<std::string> drops_;
    enum class Browser { None, Open, SaveAs } browser_ = Browser::None;
    bool openBrowser_ = false;
    std::string browserDir_;
    char browserName_[256] = {};
    bool openExportGlsl_ = false, openExportMaps_ = false;
    char exportDir_[1024] = {}, exportHeight_[1024] = {}, exportNormal_[1024] = {};
    int exportSize_ = 1024;
    bool showPresets_ = false;
    struct PresetThumb {
        std::string path, name;
        std::optional<gl::RenderTarget> image;
        bool tried = false;
    };
    std::vector<PresetThumb> presets_;
    std::unique_ptr<NodeThumbnails> thumbnails_;
};

EditorApp* g_app = nullptr;  // for GLFW's drop callback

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
    std::string error;
    gfx_ = EditorWindow::create(width, height, vsync(), error);
    if (!gfx_) {
        std::cerr << "relevo edit: " << error << "\n";
        return false;
    }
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
    ImGui::StyleColorsDark();
    float xscale = 1, yscale = 1;
    glfwGetWindowContentScale(window_, &xscale, &yscale);
    if (xscale > 1.01f) ImGui::GetStyle().ScaleAllSizes(xscale);
    // A font with the symbols node descriptions use (·, Σ, ⁱ, →, …), rasterised at the monitor's scale;
    // Dear ImGui's built-in font (Latin-1 only) is the fallback.
    static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2000, 0x209F, 0x2190, 0x21FF,
                                     0x2200, 0x22FF, 0x25A0, 0x25FF, 0};
    bool fontLoaded = false;
    for (const char* font : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"}) {
        std::error_code fontError;
        if (fs::exists(font, fontError) && io.Fonts->AddFontFromFileTTF(font, 15.0f * xscale, nullptr, ranges)) {
            fontLoaded = true;
            break;
        }
    }
    if (!fontLoaded && xscale > 1.01f) io.FontGlobalScale = xscale;
    if (!attachGraphics()) return false;
    // A recent-files list that cannot be read (a FIFO, a link, garbage) is ignored, never waited on.
    if (const std::string ignored = recent_.load(); !ignored.empty()) logIgnored(ignored);
    autosaveInterval_ = autosaveIntervalSeconds();
    return true;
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
        if (!g_app) return;
        std::vector<std::string> list(paths, paths + count);
        g_app->handleDrop(list);
    });
    makePreview(doc_.path().empty() ? std::string() : fs::absolute(doc_.path()).parent_path().string());
    return true;
}

void EditorApp::recoverFromContextLoss() {
    // The work first: the document lives in memory, but a driver that reset once may do worse next.
    std::string error;
    if (autosave_.write(doc_.preset(), doc_.path(), error)) {
        autosavedRevision_ = doc_.revision();
        autosavedPath_ = doc_.path();
    } else log_.error("autosave after the GPU reset: " + error);
    const PreviewPanel::ViewState view = preview_->viewState();
    int width = 0, height = 0;
    glfwGetWindowSize(window_, &width, &height);
    // Everything that holds GL objects of the lost contexts goes with them.
    thumbnails_.reset();
    const int abandoned = PreviewWorker::abandonedThreads();
    preview_.reset();
    presets_.clear();
    // A render thread left compiling (PreviewWorker::abandon) still has its context current: its
    // window stays until the process ends.
    if (PreviewWorker::abandonedThreads() > abandoned) {
        gfx_->detachImGui();
        static_cast<void>(gfx_.release());
    }
    gfx_.reset();
    window_ = nullptr;
    gfx_ = EditorWindow::create(width, height, vsync(), error);
    if (gfx_) window_ = gfx_->window();
    if (!gfx_ || !attachGraphics()) {
        std::cerr << "relevo edit: the GPU reset the OpenGL context and a new one could not be made"
                  << (gfx_ ? std::string() : ": " + error) << "; the work is in the recovery file\n";
        contextLostForGood_ = true;
        quit_ = true;
        return;
    }
    preview_->restore(view);
    ++contextResets_;
    updateTitle();
    const std::string what = "the GPU reset the OpenGL context: the work was autosaved and the contexts were made anew";
    std::cerr << "relevo edit: " << what << "\n";
    log_.error(what);
}

void EditorApp::makePreview(const std::string& baseDir) {
    thumbnails_.reset();  // it uses the preview's render thread
    if (preview_) {
        // The same render threads go on (a compile in flight for the old document is not waited
        // for, and their contexts stay theirs): a new folder and new node previews.
        preview_->setBaseDir(baseDir);
        thumbnails_ = std::make_unique<NodeThumbnails>(preview_->worker());
        return;
    }
    preview_ = std::make_unique<PreviewPanel>(baseDir, 320, 240, gfx_->renderContextBinder(), gfx_->compileContextBinder());
    preview_->editSettings = [this](const MaterialSettings& s, const std::string& what) {
        std::string error;
        if (!inspector_.editSettings(s, what, error)) log_.error(error);
    };
    thumbnails_ = std::make_unique<NodeThumbnails>(preview_->worker());
    canvas_.thumbnail = [this](NodeId id) { return thumbnails_ ? thumbnails_->texture(id) : std::nullopt; };
}

bool EditorApp::startedWithoutFile() const {
    // `relevo edit` without a PRESET opens the default material, app/cli/cmd_edit.cpp's
    // defaultMaterialPath(): materialsDir + "/marble.json", the string compared here.
    return options_.presetPath.empty() || options_.presetPath == options_.materialsDir + "/marble.json";
}

void EditorApp::logIgnored(const std::string& line) {
    // The log for the user, stderr for whoever started the editor (and for tests).
    log_.error(line);
    std::cerr << "relevo edit: " << line << "\n";
}

void EditorApp::remember(const std::string& path) {
    std::string error;
    if (!recent_.add(path, error)) log_.error(error);
}

void EditorApp::shutdown() {
    // The layout first: an abandoned render thread below leaves ImGui's context undestroyed, and
    // with it the save DestroyContext would have made.
    if (imguiReady_ && ImGui::GetIO().IniFilename) ImGui::SaveIniSettingsToDisk(ImGui::GetIO().IniFilename);
    thumbnails_.reset();
    preview_.reset();
    if (PreviewWorker::abandonedThreads() > 0) {
        // A render thread still compiles in its context: the windows and the display connection must
        // outlive it, so they stay until the process ends (runEditor ends it with std::_Exit).
        static_cast<void>(gfx_.release());
        window_ = nullptr;
        presets_.clear();
        return;
    }
    presets_.clear();
    gfx_.reset();  // Dear ImGui's backends, then both windows
    window_ = nullptr;
    if (imguiReady_) {
        ImGui::DestroyContext();
        imguiReady_ = false;
    }
    glfwTerminate();
}

bool EditorApp::open(const std::string& path) {
    PresetLoad load = loadPresetFile(path);
    for (const Diagnostic& d : load.diagnostics) {
        Diagnostic shown = d;
        if (shown.file.empty()) shown.file = path;
        (d.severity == Severity::Error ? std::cerr : std::cerr) << formatDiagnostic(shown) << "\n";
        if (d.severity == Severity::Error) log_.error(formatDiagnostic(shown));
        else log_.info(formatDiagnostic(shown));
    }
    if (!load.preset) return false;
    if (!autosavedPath_.empty() || doc_.path() != path) autosave_.discard(doc_.path());
    doc_ = Document(std::move(*load.preset), path);
    canvas_.resetView();
    log_.info("opened " + path);
    remember(path);
    if (preview_) makePreview(fs::absolute(path).parent_path().string());
    return true;
}

bool EditorApp::save(const std::string& path, std::string& error) {
    doc_.setView(canvas_.pan(), canvas_.zoom());
    const std::string before = doc_.path();
    if (!doc_.save(path, error)) {
        log_.error(error);
        return false;
    }
    // Saved work needs no recovery file (the old name's neither, after Save as).
    autosave_.discard(before);
    autosave_.discard(path);
    log_.info("saved " + path);
    remember(path);
    return true;
}

// [SECTION] Frame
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
    if (!options_.presetPath.empty() && !open(options_.presetPath)) return 1;
    if (options_.presetPath.empty()) doc_ = Document(newMaterial(), "");
    // Work autosaved by a process that did not exit cleanly: offer it back, only this document's
    // (core/autosave.h); a start without a file also offers unsaved work of earlier sessions.
    std::vector<std::string> ignored;
    recoveries_ = autosave_.pending(doc_.path(), &ignored);
    if (startedWithoutFile() && !doc_.path().empty())
        for (Autosave::Recovery& r : autosave_.pending("", &ignored)) recoveries_.push_back(std::move(r));
    for (const std::string& line : ignored) logIgnored("recovery file ignored: " + line);
    openRecovery_ = !recoveries_.empty();
    lastAutosave_ = glfwGetTime();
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
            guarded("quit", [this] { quit_ = true; });
        }
        if (!drops_.empty()) handleDrop(std::exchange(drops_, {}));
        autosaveTick();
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
                    last = preview_->showing(doc_.graph()) || glfwGetTime() - settleStart > kSettleSeconds;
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
            std::string error;
            if (!options_.saveTo.empty() && !save(options_.saveTo, error)) {
                std::cerr << "relevo edit: " << error << "\n";
                return 1;
            }
            break;
        }
    }
    // A clean exit leaves no recovery file.
    autosave_.discard(doc_.path());
    return 0;
}

void EditorApp::frame() {
    ImGui::NewFrame();
    if (thumbnails_) thumbnails_->update(doc_.graph());
    globalShortcuts();
    drawMenus();
    drawPanels();
    if (showHistory_) drawHistory();
    if (showShortcuts_) drawShortcuts();
    drawFileBrowser();
    drawExportPopups();
    if (showPresets_) drawPresetBrowser();
    drawUnsavedPrompt();
    drawRecoveryPrompt();
    updateTitle();
}

void EditorApp::updateTitle() {
    const std::string name = doc_.path().empty() ? "untitled" : fs::path(doc_.path()).filename().string();
    const std::string title = "Relevo — " + name + (doc_.dirty() ? " *" : "");
    if (title != title_) {
        title_ = title;
        glfwSetWindowTitle(window_, title_.c_str());
    }
}

void EditorApp::globalShortcuts() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (io.KeyCtrl && !io.KeyShift && pressed(GLFW_KEY_Z)) doc_.undo();
    if (io.KeyCtrl && ((io.KeyShift && pressed(GLFW_KEY_Z)) || pressed(GLFW_KEY_Y))) doc_.redo();
    if (io.KeyCtrl && pressed(GLFW_KEY_S)) {
        std::string error;
        if (io.KeyShift || doc_.path().empty()) openBrowser_ = true, browser_ = Browser::SaveAs;
        else save(doc_.path(), error);
    }
    if (io.KeyCtrl && pressed(GLFW_KEY_O)) openBrowser_ = true, browser_ = Browser::Open;
    if (io.KeyCtrl && pressed(GLFW_KEY_N)) guarded("new", [this] { newDocument(); });
    if (!io.KeyCtrl && pressed(GLFW_KEY_P) && thumbnails_)
        for (NodeId id : canvas_.selection())
            if (!thumbnails_->hidden.erase(id)) thumbnails_->hidden.insert(id);
    if (pressed(GLFW_KEY_F1)) showShortcuts_ = !showShortcuts_;
}

// [SECTION] Menus
bool EditorApp::beginMenu(const std::string& key, const char* label) {
    const bool open = ImGui::BeginMenu(label);
    menuRects_[key] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), frame_};
    return open;
}

bool EditorApp::menuItem(const std::string& key, const char* label, const char* shortcut, bool enabled) {
    const bool clicked = ImGui::MenuItem(label, shortcut, false, enabled);
    menuRects_[key] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), frame_};
    return clicked;
}

void EditorApp::drawMenus() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (beginMenu("File", "File")) {
        if (menuItem("File/New", "New", "Ctrl+N")) guarded("new", [this] { newDocument(); });
        if (menuItem("File/Open…", "Open…", "Ctrl+O")) openBrowser_ = true, browser_ = Browser::Open;
        if (beginMenu("File/Open Recent", "Open Recent")) {
            if (recent_.entries().empty()) ImGui::TextDisabled("(none)");
            for (std::size_t i = 0; i < recent_.entries().size(); ++i) {
                const std::string path = recent_.entries()[i];
                if (menuItem("File/Open Recent/" + std::to_string(i), path.c_str())) requestOpen(path);
            }
            ImGui::EndMenu();
        }
        if (menuItem("File/Presets…", "Presets…")) showPresets_ = true;
        if (menuItem("File/Save", "Save", "Ctrl+S")) {
            std::string error;
            if (doc_.path().empty()) openBrowser_ = true, browser_ = Browser::SaveAs;
            else save(doc_.path(), error);
        }
        if (menuItem("File/Save as…", "Save as…", "Ctrl+Shift+S")) openBrowser_ = true, browser_ = Browser::SaveAs;
        ImGui::Separator();
        if (menuItem("File/Export GLSL…", "Export GLSL…", nullptr, doc_.validated().ok)) openExportGlsl_ = true;
        if (menuItem("File/Export baked maps…", "Export baked maps…", nullptr, doc_.validated().ok)) openExportMaps_ = true;
        ImGui::Separator();
        if (menuItem("File/Quit", "Quit")) glfwSetWindowShouldClose(window_, GLFW_TRUE);
        ImGui::EndMenu();
    }
    if (beginMenu("Edit", "Edit")) {
        const auto& stack = doc_.stack();
        const std::string undoLabel = stack.canUndo() ? "Undo " + stack.history()[stack.position() - 1] : std::string("Undo");
        const std::string redoLabel = stack.canRedo() ? "Redo " + stack.history()[stack.position()] : std::string("Redo");
        if (menuItem("Edit/Undo", undoLabel.c_str(), "Ctrl+Z", stack.canUndo())) doc_.undo();
        if (menuItem("Edit/Redo", redoLabel.c_str(), "Ctrl+Shift+Z", stack.canRedo())) doc_.redo();
        if (menuItem("Edit/History", "History", nullptr)) showHistory_ = true;
        ImGui::Separator();
        const bool any = !canvas_.selection().empty();
        if (menuItem("Edit/Cut", "Cut", "Ctrl+X", any)) canvas_.cut();
        if (menuItem("Edit/Copy", "Copy", "Ctrl+C", any)) canvas_.copy();
        if (menuItem("Edit/Paste", "Paste", "Ctrl+V")) canvas_.paste();
        if (menuItem("Edit/Duplicate", "Duplicate", "Ctrl+D", any)) canvas_.duplicate();
        if (menuItem("Edit/Delete", "Delete", "Del", any)) canvas_.deleteSelection();
        if (menuItem("Edit/Select all", "Select all", "Ctrl+A")) canvas_.selectAll();
        ImGui::EndMenu();
    }
    if (beginMenu("Add", "Add")) {
        if (menuItem("Add/Node…", "Node…", "Tab / Shift+A")) canvas_.openAddMenu();
        ImGui::EndMenu();
    }
    if (beginMenu("View", "View")) {
        if (menuItem("View/Frame selection", "Frame selection", "F")) canvas_.frameSelection();
        if (menuItem("View/Frame all", "Frame all", "Home")) canvas_.frameAll();
        if (menuItem("View/History", "History", nullptr)) showHistory_ = true;
        if (menuItem("View/Reset layout", "Reset layout")) resetLayout_ = true;
        if (thumbnails_) {
            if (menuItem("View/Node previews", thumbnails_->enabled ? "Hide node previews" : "Show node previews")) thumbnails_->enabled = !thumbnails_->enabled;
            if (menuItem("View/Toggle node preview", "Toggle selected nodes' previews", "P", !canvas_.selection().empty()))
                for (NodeId id : canvas_.selection())
                    if (!thumbnails_->hidden.erase(id)) thumbnails_->hidden.insert(id);
        }
        ImGui::EndMenu();
    }
    if (beginMenu("Help", "Help")) {
        if (menuItem("Help/Shortcuts", "Shortcuts", "F1")) showShortcuts_ = true;
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

// [SECTION] Windows
NodeBadges EditorApp::badges() {
    NodeBadges out;
    for (const Diagnostic& d : doc_.validated().diagnostics)
        if (d.nodeId >= 0) out[d.nodeId].push_back((d.severity == Severity::Error ? "error: " : "warning: ") + d.message);
    if (preview_)
        for (const Diagnostic& d : preview_->diagnostics()) {
            // Validation problems are already there; the preview adds compile errors mapped through #line.
            if (d.nodeId >= 0 && doc_.validated().ok) out[d.nodeId].push_back("shader: " + d.message);
        }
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
    if (ImGui::Begin("Preview")) preview_->draw(doc_.graph());
    ImGui::End();

    place(0, canvasHeight, split, 1 - canvasHeight);
    if (ImGui::Begin("Diagnostics")) drawLog();
    ImGui::End();
}

void EditorApp::drawLog() {
    const ValidatedGraph& v = doc_.validated();
    int shown = 0;
    auto line = [&](const Diagnostic& d) {
        const ImVec4 colour = d.severity == Severity::Error ? ImVec4{1, 0.45f, 0.4f, 1} : ImVec4{1, 0.8f, 0.4f, 1};
        ImGui::PushStyleColor(ImGuiCol_Text, colour);
        ImGui::PushID(shown++);
        if (ImGui::Selectable(formatDiagnostic(d).c_str()) && d.nodeId >= 0) {
            canvas_.setSelection({d.nodeId});
            canvas_.frameSelection();
        }
        ImGui::PopID();
        ImGui::PopStyleColor();
    };
    for (const Diagnostic& d : v.diagnostics) line(d);
    if (preview_)
        for (const Diagnostic& d : preview_->diagnostics())
            if (!v.diagnostics.empty() ? d.nodeId < 0 && d.message.find("valid") == std::string::npos : true) line(d);
    if (shown == 0) ImGui::TextColored({0.5f, 0.85f, 0.5f, 1}, "The graph is valid.");
    ImGui::Separator();
    for (const LogEntry& e : log_.entries()) {
        if (e.error) ImGui::TextColored({1, 0.55f, 0.5f, 1}, "%s", e.text.c_str());
        else ImGui::TextDisabled("%s", e.text.c_str());
    }
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);
}

void EditorApp::drawHistory() {
    ImGui::SetNextWindowSize({360, 420}, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("History", &showHistory_)) {
        const auto& stack = doc_.stack();
        const auto steps = stack.history();
        if (ImGui::Selectable("(opened)", stack.position() == 0)) doc_.jumpTo(0);
        for (std::size_t i = 0; i < steps.size(); ++i) {
            ImGui::PushID(static_cast<int>(i));
            const bool undone = i >= stack.position();
            if (undone) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
            if (ImGui::Selectable(steps[i].c_str(), stack.position() == i + 1)) doc_.jumpTo(i + 1);
            if (undone) ImGui::PopStyleColor();
            ImGui::PopID();
        }
    }
    ImGui::End();
}

void EditorApp::drawShortcuts() {
    ImGui::SetNextWindowSize({560, 520}, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Shortcuts", &showShortcuts_)) {
        if (ImGui::BeginTable("##shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
            for (const Shortcut& s : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(s.keys);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(s.action);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

// [SECTION] Files
void EditorApp::guarded(const std::string& what, std::function<void()> action) {
    if (!doc_.dirty()) {
        action();
        return;
    }
    promptWhat_ = what;
    afterPrompt_ = std::move(action);
    openPrompt_ = true;
}

void EditorApp::resolvePrompt(const std::string& choice) {
    std::function<void()> action = std::exchange(afterPrompt_, {});
    promptOpen_ = false;
    if (choice == "cancel" || !action) return;
    if (choice == "save") {
        std::string error;
        if (doc_.path().empty()) {
            openBrowser_ = true;
            browser_ = Browser::SaveAs;
            return;
        }
        if (!save(doc_.path(), error)) return;
    }
    if (choice == "discard") autosave_.discard(doc_.path());
    action();
}

void EditorApp::newDocument() {
    autosave_.discard(doc_.path());
    doc_ = Document(newMaterial(), "");
    canvas_.resetView();
    log_.info("new material");
}

void EditorApp::requestOpen(const std::string& path) {
    guarded("open " + path, [this, path] { open(path); });
}

bool EditorApp::exportGlsl(const std::string& dir, std::string& error) {
    RenderSettings settings = renderSettingsFor(doc_.graph().settings);
    // The guaranteed bounds size and cull patches and frame the camera in uniforms.json, as relevo export.
    OiioImageLoader images;
    const std::string baseDir = doc_.path().empty() ? std::string() : fs::path(doc_.path()).parent_path().string();
    applyDisplacementBounds(settings, displacementBoundsOf(graphBounds(doc_.graph(), validate(doc_.graph()),
                                                                       surfaceDomain(settings.surface, settings.shape), &images, baseDir)));
    const std::string source = doc_.path().empty() ? std::string("untitled.json") : fs::path(doc_.path()).filename().string();
    if (!exportShaderSet(doc_.graph(), source, settings, defaultExportCamera(settings), dir, error)) {
        log_.error("export GLSL: " + error);
        return false;
    }
    log_.info("exported GLSL to " + dir);
    return true;
}

bool EditorApp::exportMaps(const std::string& heightPath, const std::string& normalPath, int size, std::string& error) {
    OiioImageLoader images;
    GLint maxLevel = 64;
    glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &maxLevel);
    const std::string base = doc_.path().empty() ? std::string() : fs::absolute(doc_.path()).parent_path().string();
    MaterialRenderer renderer(&images, base, maxLevel);
    Diagnostics diagnostics;
    bool ok = renderer.setGraph(doc_.graph(), diagnostics) &&
              exportBakedMaps(renderer, size, renderSettingsFor(doc_.graph().settings), heightPath, normalPath,
                              [](const std::string& p, const ImagePixels& pixels, std::string& e) { return writeImage(p, pixels, 16, e); },
                              diagnostics, error);
    if (!ok) {
        if (error.empty() && !diagnostics.empty()) error = formatDiagnostic(diagnostics.front());
        log_.error("export baked maps: " + error);
        return false;
    }
    log_.info("exported baked maps to " + heightPath);
    return true;
}

void EditorApp::autosaveTick() {
    const double now = glfwGetTime();
    if (now - lastAutosave_ < autosaveInterval_) return;
    lastAutosave_ = now;
    if (!doc_.dirty() || (doc_.revision() == autosavedRevision_ && autosavedPath_ == doc_.path())) return;
    std::string error;
    if (autosave_.write(doc_.preset(), doc_.path(), error)) {
        autosavedRevision_ = doc_.revision();
        autosavedPath_ = doc_.path();
    } else log_.error("autosave: " + error);
}

void EditorApp::handleDrop(const std::vector<std::string>& paths) {
    for (const std::string& p : paths) {
        std::string ext = fs::path(p).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (ext == ".json") {
            requestOpen(p);
            return;  // one document at a time
        }
        static const std::set<std::string> images{".png", ".jpg", ".jpeg", ".exr", ".tif", ".tiff", ".hdr", ".tga", ".bmp"};
        if (!images.count(ext)) {
            log_.error("dropped file not used (neither a preset nor an image): " + p);
            continue;
        }
        // An image becomes an image_height node reading it, at the view's centre.
        const ImVec2 a = canvas_.regionMin(), b = canvas_.regionMax();
        const CanvasPoint at = canvas_.toCanvas({(a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f});
        std::string error;
        if (!doc_.execute(makeAddNode("image_height", at), error) || doc_.lastCreated().empty()) {
            log_.error(error);
            continue;
        }
        const NodeId id = doc_.lastCreated().front();
        std::error_code ec;
        doc_.closeMerge();
        if (!doc_.execute(makeSetParam(id, "path", ParamValue::makeString(fs::absolute(p, ec).string())), error)) log_.error(error);
        doc_.closeMerge();
        canvas_.setSelection({id});
        log_.info("added image " + p);
    }
}

void EditorApp::drawUnsavedPrompt() {
    if (openPrompt_) {
        ImGui::OpenPopup("Unsaved changes");
        openPrompt_ = false;
    }
    promptOpen_ = false;
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        promptOpen_ = true;
        ImGui::Text("The material has unsaved changes. Save them before you %s?", promptWhat_.c_str());
        const char* choice = nullptr;
        if (ImGui::Button("Save")) choice = "save";
        ImGui::SameLine();
        if (ImGui::Button("Discard")) choice = "discard";
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) choice = "cancel";
        if (!afterPrompt_) choice = choice ? choice : "cancel";  // answered by a script
        if (choice) {
            if (afterPrompt_) resolvePrompt(choice);
            ImGui::CloseCurrentPopup();
            promptOpen_ = false;
        }
        ImGui::EndPopup();
    }
}

void EditorApp::drawRecoveryPrompt() {
    if (openRecovery_) {
        ImGui::OpenPopup("Recover unsaved work");
        openRecovery_ = false;
    }
    recoveryOpen_ = false;
    if (ImGui::BeginPopupModal("Recover unsaved work", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        recoveryOpen_ = !recoveries_.empty();
        if (recoveries_.empty()) ImGui::CloseCurrentPopup();
        else {
            const Autosave::Recovery& r = recoveries_.front();
            ImGui::Text("Relevo did not exit cleanly. Autosaved work was found for %s.",
                        r.documentPath.empty() ? "an unsaved material" : r.documentPath.c_str());
            if (ImGui::Button("Recover")) hostAction("recover", nlohmann::json{{"accept", true}}, 0, promptWhat_);
            ImGui::SameLine();
            if (ImGui::Button("Discard")) hostAction("recover", nlohmann::json{{"accept", false}}, 0, promptWhat_);
        }
        ImGui::EndPopup();
    }
}

void EditorApp::drawFileBrowser() {
    const char* title = browser_ == Browser::SaveAs ? "Save material as" : "Open material";
    if (openBrowser_) {
        openBrowser_ = false;
        std::error_code ec;
        browserDir_ = doc_.path().empty() ? fs::current_path(ec).string() : fs::absolute(doc_.path(), ec).parent_path().string();
        const std::string name = doc_.path().empty() ? std::string("material.json") : fs::path(doc_.path()).filename().string();
        std::snprintf(browserName_, sizeof browserName_, "%s", name.c_str());
        ImGui::OpenPopup(title);
    }
    ImGui::SetNextWindowSize({640, 460}, ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal(title, nullptr)) return;
    ImGui::TextUnformatted(browserDir_.c_str());
    if (ImGui::Button("Up")) browserDir_ = fs::path(browserDir_).parent_path().string();
    ImGui::SameLine();
    ImGui::TextDisabled(browser_ == Browser::SaveAs ? "presets (*.json)" : "presets (*.json); drop images on the window");
    std::vector<fs::directory_entry> dirs, files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(browserDir_, fs::directory_options::skip_permission_denied, ec)) {
        const std::string name = e.path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        if (e.is_directory(ec)) dirs.push_back(e);
        else if (e.path().extension() == ".json") files.push_back(e);
    }
    auto byName = [](const fs::directory_entry& x, const fs::directory_entry& y) { return x.path().filename() < y.path().filename(); };
    std::sort(dirs.begin(), dirs.end(), byName);
    std::sort(files.begin(), files.end(), byName);
    std::string chosen;
    if (ImGui::BeginChild("##files", {0, -ImGui::GetFrameHeightWithSpacing() * 2}, true)) {
        for (const auto& d : dirs)
            if (ImGui::Selectable(("[dir] " + d.path().filename().string()).c_str())) browserDir_ = d.path().string();
        for (const auto& f : files) {
            const std::string name = f.path().filename().string();
            if (ImGui::Selectable(name.c_str(), name == browserName_, ImGuiSelectableFlags_AllowDoubleClick)) {
                std::snprintf(browserName_, sizeof browserName_, "%s", name.c_str());
                if (ImGui::IsMouseDoubleClicked(0)) chosen = f.path().string();
            }
        }
    }
    ImGui::EndChild();
    ImGui::SetNextItemWidth(400);
    const bool enter = ImGui::InputText("file name", browserName_, sizeof browserName_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button(browser_ == Browser::SaveAs ? "Save" : "Open") || enter)
        chosen = fs::path(browserName_).is_absolute() ? std::string(browserName_) : (fs::path(browserDir_) / browserName_).string();
    ImGui::SameLine();
    bool close = ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE);
    if (!chosen.empty()) {
        std::string error;
        if (browser_ == Browser::SaveAs) {
            if (save(chosen, error)) {
                close = true;
                if (afterPrompt_) afterPrompt_();  // "Save" in the unsaved-changes prompt of an unsaved material
                afterPrompt_ = {};
            }
        } else {
            close = true;
            requestOpen(chosen);
        }
    }
    if (close) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

void EditorApp::drawExportPopups() {
    const std::string stem = doc_.path().empty() ? std::string("untitled") : fs::path(doc_.path()).stem().string();
    const fs::path dir = doc_.path().empty() ? fs::path(".") : fs::absolute(doc_.path()).parent_path();
    if (openExportGlsl_) {
        openExportGlsl_ = false;
        std::snprintf(exportDir_, sizeof exportDir_, "%s", (dir / (stem + "-glsl")).string().c_str());
        ImGui::OpenPopup("Export GLSL");
    }
    if (openExportMaps_) {
        openExportMaps_ = false;
        std::snprintf(exportHeight_, sizeof exportHeight_, "%s", (dir / (stem + "-height.png")).string().c_str());
        std::snprintf(exportNormal_, sizeof exportNormal_, "%s", (dir / (stem + "-normal.png")).string().c_str());
        ImGui::OpenPopup("Export baked maps");
    }
    if (ImGui::BeginPopupModal("Export GLSL", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextDisabled("The shader set and uniforms.json, as relevo export writes them.");
        ImGui::SetNextItemWidth(520);
        ImGui::InputText("folder", exportDir_, sizeof exportDir_);
        std::string error;
        if (ImGui::Button("Export") && exportGlsl(exportDir_, error)) ImGui::CloseCurrentPopup();
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    if (ImGui::BeginPopupModal("Export baked maps", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextDisabled("16-bit height and normal maps, as relevo bake writes them.");
        ImGui::SetNextItemWidth(520);
        ImGui::InputText("height map", exportHeight_, sizeof exportHeight_);
        ImGui::SetNextItemWidth(520);
        ImGui::InputText("normal map", exportNormal_, sizeof exportNormal_);
        ImGui::SetNextItemWidth(120);
        ImGui::InputInt("size", &exportSize_);
        exportSize_ = std::clamp(exportSize_, 1, limits::kBakeSize);
        std::string error;
        if (ImGui::Button("Export") && exportMaps(exportHeight_, exportNormal_, exportSize_, error)) ImGui::CloseCurrentPopup();
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
}

void EditorApp::drawPresetBrowser() {
    if (presets_.empty() && !options_.materialsDir.empty()) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(options_.materialsDir, ec))
            if (e.path().extension() == ".json") presets_.push_back({e.path().string(), e.path().stem().string(), std::nullopt, false});
        std::sort(presets_.begin(), presets_.end(), [](const PresetThumb& a, const PresetThumb& b) { return a.name < b.name; });
    }
    ImGui::SetNextWindowSize({520, 420}, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Presets", &showPresets_)) {
        // One thumbnail rendered per frame (a compile each on llvmpipe); cached for the session.
        bool rendered = false;
        for (PresetThumb& p : presets_) {
            if (p.tried || rendered) continue;
            p.tried = rendered = true;
            PresetLoad load = loadPresetFile(p.path);
            if (!load.preset) continue;
            OiioImageLoader images;
            MaterialRenderer renderer(&images, fs::path(p.path).parent_path().string(), 64);
            Diagnostics d;
            p.image = gl::RenderTarget::create({112, 84, {gl::ColorFormat::RGBA8}, gl::DepthFormat::Depth24}).toOptional();
            if (!p.image || !renderer.setGraph(load.preset->graph, d)) continue;
            GLint previous = 0, viewport[4];
            glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
            glGetIntegerv(GL_VIEWPORT, viewport);
            p.image->bind();
            p.image->clear(glm::vec4(0.09f, 0.09f, 0.11f, 1.0f));
            RenderSettings settings = renderSettingsFor(load.preset->graph.settings);
            settings.tessInner = settings.tessOuter = 16;
            OrbitCamera camera;
            camera.distance = framingDistance(surfaceMaxExtent(settings.surface, settings.shape) * 1.1, camera.fovYDegrees, 0.85);
            renderer.draw(ProgramKind::Tessellated, settings, camera, 112.0 / 84.0, d);
            glDisable(GL_DEPTH_TEST);
            glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
            glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
        }
        int column = 0;
        for (PresetThumb& p : presets_) {
            ImGui::PushID(p.path.c_str());
            ImGui::BeginGroup();
            const bool clicked = p.image ? ImGui::ImageButton(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(p.image->colorTexture())), {112, 84}, {0, 1}, {1, 0})
                                         : ImGui::Button("…", {118, 90});
            ImGui::TextUnformatted(p.name.c_str());
            ImGui::EndGroup();
            if (clicked) requestOpen(p.path);
            ImGui::PopID();
            if (++column % 4 != 0) ImGui::SameLine();
        }
    }
    ImGui::End();
}

// [SECTION] Script host: editor-level actions
ScriptHost::ActionResult EditorApp::hostAction(const std::string& name, const nlohmann::json& j, int waited, std::string& error) {
    using R = ActionResult;
    auto failWith = [&](std::string e) {
        error = std::move(e);
        return R::Failed;
    };
    if (name == "new") guarded("new", [this] { newDocument(); });
    else if (name == "open") requestOpen(j["path"].get<std::string>());
    else if (name == "open_recent") {
        const auto i = j["index"].get<std::size_t>();
        if (i >= recent_.entries().size()) return failWith("no recent file " + std::to_string(i));
        requestOpen(recent_.entries()[i]);
    } else if (name == "drop") handleDrop(j["paths"].get<std::vector<std::string>>());
    else if (name == "confirm") {
        if (!afterPrompt_) return waited > 10 ? failWith("no unsaved-changes prompt is open") : R::Wait;
        const std::string choice = j["choice"].get<std::string>();
        if (choice != "save" && choice != "discard" && choice != "cancel") return failWith("choice: save, discard or cancel");
        resolvePrompt(choice);
    } else if (name == "recover") {
        if (recoveries_.empty()) return failWith("no recovery file was offered");
        const Autosave::Recovery r = recoveries_.front();
        recoveries_.clear();
        std::error_code ec;
        if (j["accept"].get<bool>()) {
            // A document's recovery (offered only when it records the open document) stays that
            // document's: Save writes the file the user opened. Unsaved work stays unsaved: Save asks.
            // The path inside the recovery file is never a save target.
            const std::string path = r.documentPath.empty() ? std::string() : doc_.path();
            doc_ = Document(r.preset, path);
            doc_.markModified();
            canvas_.resetView();
            makePreview(path.empty() ? std::string() : fs::absolute(path).parent_path().string());
            log_.info("recovered autosaved work" + (path.empty() ? std::string() : " of " + path));
        }
        // Recovered work is autosaved again under its own name at the next tick.
        fs::remove(r.recoveryFile, ec);
    } else if (name == "close") glfwSetWindowShouldClose(window_, GLFW_TRUE);
    else if (name == "export_glsl") {
        if (!exportGlsl(j["dir"].get<std::string>(), error)) return R::Failed;
    } else if (name == "export_maps") {
        if (!exportMaps(j["path"].get<std::string>(), j.value("normal", std::string()), j.value("size", 1024), error)) return R::Failed;
    } else if (name == "wait_preview") {
        // Time, not frames: the frame loop runs on while the render thread compiles.
        if (waited == 0) waitStarted_ = glfwGetTime();
        // path: until the images of that path show (the compiled ones arrive after the interpreter's).
        const std::string path = j.value("path", std::string());
        if (!path.empty() && path != "interpreted" && path != "compiled") return failWith("path: interpreted or compiled");
        const bool pathShown = path.empty() || (preview_->shownPath() && (*preview_->shownPath() == EvaluationPath::Interpreted) == (path == "interpreted"));
        if (!preview_->showing(doc_.graph()) || !pathShown)
            return glfwGetTime() - waitStarted_ < j.value("seconds", 120.0) ? R::Wait : failWith("the preview did not update in time");
    } else if (name == "save_preview") {
        const std::string v = j.value("viewport", std::string("tess"));
        const int index = v == "pom" ? 1 : v == "difference" ? 2 : v == "tess" ? 0 : -1;
        if (index < 0) return failWith("viewport: tess, pom or difference");
        auto pixels = preview_->pixels(index);
        if (!pixels || !writeImage(j["path"].get<std::string>(), *pixels, 8, error)) return failWith(error.empty() ? "no preview image" : error);
    } else if (name == "preview") {
        if (j.contains("wireframe")) preview_->wireframe = j["wireframe"].get<bool>();
        if (j.contains("difference")) preview_->difference = j["difference"].get<bool>();
        if (j.value("reset", false)) preview_->resetCamera();
        OrbitCamera& c = preview_->camera();
        if (j.contains("rotate")) {
            c.azimuthDegrees += j["rotate"][0].get<double>();
            c.elevationDegrees = std::clamp(c.elevationDegrees + j["rotate"][1].get<double>(), -89.0, 89.0);
        }
        if (j.contains("zoom")) c.distance = std::clamp(c.distance / j["zoom"].get<double>(), 0.2, 200.0);
        if (j.contains("pan")) c.target += glm::vec3(j["pan"][0].get<float>(), j["pan"][1].get<float>(), 0.0f);
    } else if (name == "thumbnails") {
        if (j.contains("enabled")) thumbnails_->enabled = j["enabled"].get<bool>();
        if (j.contains("budget")) thumbnails_->budgetCount = j["budget"].get<int>();
        if (j.contains("node")) {
            const NodeId id = j["node"].get<int>();
            if (j.value("show", thumbnails_->hidden.count(id) > 0)) thumbnails_->hidden.erase(id);
            else thumbnails_->hidden.insert(id);
        }
    } else if (name == "wait_thumbnails") {
        if (waited == 0) waitStarted_ = glfwGetTime();
        const bool done = j.contains("node") ? !thumbnails_->stale(j["node"].get<int>()) : thumbnails_->pending() == 0;
        if (!done || waited < 2)
            return glfwGetTime() - waitStarted_ < j.value("seconds", 120.0) ? R::Wait : failWith("node previews did not finish in time");
    } else if (name == "preset_browser") showPresets_ = j.value("open", true);
    else if (name == "simulate_context_loss") gfx_->simulateLoss();
    return R::Done;
}

std::string EditorApp::hostExpect(const nlohmann::json& j) {
    const NodeBadges b = badges();
    auto shaderBadge = [&](NodeId id) {
        auto it = b.find(id);
        if (it == b.end()) return false;
        for (const std::string& s : it->second)
            if (s.rfind("shader: ", 0) == 0 || s.rfind("error: ", 0) == 0) return true;
        return false;
    };
    if (j.contains("badge") && !shaderBadge(j["badge"].get<int>())) return "expected a badge on node " + j["badge"].dump();
    if (j.contains("no_badge") && shaderBadge(j["no_badge"].get<int>())) return "expected no badge on node " + j["no_badge"].dump();
    if (j.contains("preview_older") && preview_->showingOlder() != j["preview_older"].get<bool>())
        return std::string("expected the preview ") + (j["preview_older"].get<bool>() ? "to keep an older image" : "to show the graph");
    if (j.contains("context_resets") && contextResets_ != j["context_resets"].get<int>())
        return "expected " + j["context_resets"].dump() + " context resets, got " + std::to_string(contextResets_);
    if (j.contains("preview_path")) {
        const std::string want = j["preview_path"].get<std::string>();
        const auto shown = preview_->shownPath();
        const std::string got = !shown ? "none" : *shown == EvaluationPath::Interpreted ? "interpreted" : "compiled";
        if (got != want) return "expected the preview drawn " + want + ", got " + got;
    }
    if (j.contains("compiling") && preview_->compiling() != j["compiling"].get<bool>())
        return std::string("expected ") + (j["compiling"].get<bool>() ? "a compile in flight" : "no compile in flight");
    if (j.contains("preview_threaded") && preview_->threaded() != j["preview_threaded"].get<bool>())
        return std::string("expected the preview to render ") + (j["preview_threaded"].get<bool>() ? "on its own thread" : "inline");
    if (j.contains("frames_during_last_update")) {
        const int frames = std::max(lastUpdateFrames_, framesWhileUpdating_), want = j["frames_during_last_update"].get<int>();
        if (frames < want) return "expected at least " + std::to_string(want) + " frames during the last preview update, got " + std::to_string(frames);
    }
    if (j.contains("path") && doc_.path() != j["path"].get<std::string>()) return "expected the file " + j["path"].dump() + ", got \"" + doc_.path() + "\"";
    if (j.contains("recent")) {
        std::vector<std::string> want;
        for (const auto& e : j["recent"]) want.push_back(fs::absolute(e.get<std::string>()).lexically_normal().string());
        const auto& got = recent_.entries();
        if (got.size() < want.size() || !std::equal(want.begin(), want.end(), got.begin())) return "expected recent files " + nlohmann::json(want).dump() + " first, got " + nlohmann::json(got).dump();
    }
    if (j.contains("prompt")) {
        const std::string want = j["prompt"].get<std::string>();
        const std::string got = afterPrompt_ ? "unsaved" : !recoveries_.empty() ? "recovery" : "none";
        if (want != got) return "expected prompt " + want + ", got " + got;
    }
    if (j.contains("max_thumbnail_uploads_per_frame") && thumbnails_->maxUploadsPerFrame() != j["max_thumbnail_uploads_per_frame"].get<int>())
        return "expected the busiest frame to upload " + j["max_thumbnail_uploads_per_frame"].dump() + " node previews, it uploaded " +
               std::to_string(thumbnails_->maxUploadsPerFrame());
    if (j.contains("thumbnails_pending") && int(thumbnails_->pending()) != j["thumbnails_pending"].get<int>())
        return "expected " + j["thumbnails_pending"].dump() + " pending node previews, got " + std::to_string(thumbnails_->pending());
    if (j.contains("thumbnail") && !thumbnails_->texture(j["thumbnail"].get<int>())) return "expected a preview on node " + j["thumbnail"].dump();
    if (j.contains("no_thumbnail") && thumbnails_->texture(j["no_thumbnail"].get<int>())) return "expected no preview on node " + j["no_thumbnail"].dump();
    if (j.contains("recovery_file")) {
        std::error_code ec;
        const bool exists = fs::exists(autosave_.recoveryPath(doc_.path()), ec);
        if (exists != j["recovery_file"].get<bool>()) return std::string("expected the recovery file ") + (exists ? "gone" : "written");
    }
    return {};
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
    std::string error;
    if (!writeImage(path, image, 8, error)) {
        std::cerr << "relevo edit: " << error << "\n";
        return false;
    }
    log_.info("screenshot " + path);
    return true;
}

}  // namespace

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
