// The editor application: owns the window, the work session and the panels, runs the frame loop and
// is what scripts drive. Its parts live in files of their own: work_session (files, autosave,
// recovery), file_browser, export_dialogs, preset_browser, tool_windows, editor_menus.cpp (menus and
// global shortcuts), gpu_reset.cpp (a lost OpenGL context), script/ (scripted input).
#pragma once
#include <imgui.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/editor/editor.h"
#include "app/editor/editor_log.h"
#include "app/editor/editor_window.h"
#include "app/editor/export_dialogs.h"
#include "app/editor/file_browser.h"
#include "app/editor/inspector_panel.h"
#include "app/editor/node_canvas.h"
#include "app/editor/node_thumbnails.h"
#include "app/editor/preset_browser.h"
#include "app/editor/preview_panel.h"
#include "app/editor/script/script.h"
#include "app/editor/work_session.h"

struct GLFWwindow;

namespace relevo::editor {

class EditorApp final : public ScriptHost {
public:
    explicit EditorApp(const EditorOptions& options);
    ~EditorApp() override { shutdown(); }
    // The frame loop; the process exit code.
    int run();

    // ScriptHost
    WorkSession& session() override { return session_; }
    NodeCanvas& canvas() override { return canvas_; }
    InspectorPanel& inspector() override { return inspector_; }
    PreviewPanel& preview() override { return *preview_; }
    NodeThumbnails& thumbnails() override { return *thumbnails_; }
    EditorLog& log() override { return log_; }
    SyntheticInput& input() override { return synthetic_; }
    std::optional<std::pair<ImVec2, ImVec2>> menuRect(const std::string& path) const override;
    void requestScreenshot(const std::string& path) override { screenshotRequest_ = path; }
    void drop(const std::vector<std::string>& paths) override;
    void close() override;
    void showPresetBrowser(bool visible) override { presetBrowser_.visible = visible; }
    int presetThumbnails() const override { return presetBrowser_.thumbnails(); }
    float uiScale() const override { return uiScale_; }
    void simulateContextLoss() override { gfx_->simulateLoss(); }
    int contextResets() const override { return contextResets_; }
    int framesDuringLastUpdate() const override { return std::max(lastUpdateFrames_, framesWhileUpdating_); }
    NodeBadges badges() override;

    // Files dropped onto the window, taken at the start of the next frame (GLFW's callback).
    void queueDrop(std::vector<std::string> paths);

private:
    struct MenuRect {
        ImVec2 min, max;
        long frame;
    };

    // [editor_app.cpp]
    bool setUp();
    bool loadFonts(float scale);  // true when DejaVu Sans was rasterised at scale
    void setUiScale(float scale);
    bool attachGraphics();  // Dear ImGui's backends, the drop callback and the preview on gfx_
    void makePreview(const std::string& folder);
    bool vsync() const { return !options_.script && options_.screenshotPath.empty(); }
    void shutdown();
    void frame();
    void drawPanels();
    void drawLog();
    bool takeScreenshot(const std::string& path);
    void updateTitle();
    // Was no PRESET given (the default material opened)? Then unsaved work is offered back too.
    bool startedWithoutFile() const;
    // [editor_menus.cpp]
    void drawMenus();
    void globalShortcuts();
    void toggleSelectedPreviews();
    bool beginMenu(const std::string& key, const char* label);
    bool menuItem(const std::string& key, const char* label, const char* shortcut = nullptr, bool enabled = true);
    void chooseFile(const FileBrowser::Choice& choice);
    // [gpu_reset.cpp] After a GPU reset: autosave, then a new window with new contexts, keeping the view.
    void recoverFromContextLoss();

    EditorOptions options_;
    EditorLog log_;
    WorkSession session_;
    NodeCanvas canvas_;
    InspectorPanel inspector_;
    std::unique_ptr<EditorWindow> gfx_;  // the window and its contexts; made anew after a GPU reset
    GLFWwindow* window_ = nullptr;        // gfx_'s
    std::unique_ptr<PreviewPanel> preview_;
    std::unique_ptr<NodeThumbnails> thumbnails_;
    FileBrowser fileBrowser_;
    ExportDialogs exports_;
    PresetBrowser presetBrowser_;
    bool imguiReady_ = false;
    float monitorScale_ = 1.0f, uiScale_ = 1.0f;
    bool fontAtMonitorScale_ = false;
    std::string iniPath_;
    int contextResets_ = 0;
    bool contextLostForGood_ = false;
    // Scripts and screenshots.
    SyntheticInput synthetic_;
    std::unique_ptr<ScriptRunner> runner_;
    std::string screenshotRequest_;
    std::map<std::string, MenuRect> menuRects_;
    // The frame loop.
    long frame_ = 0;
    bool showHistory_ = false, showShortcuts_ = false, resetLayout_ = false, quit_ = false;
    std::string title_;
    int framesWhileUpdating_ = 0, lastUpdateFrames_ = 0;
    std::vector<std::string> drops_;
};

}  // namespace relevo::editor
