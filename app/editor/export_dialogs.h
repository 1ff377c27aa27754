// File → Export GLSL and File → Export baked maps: the two dialogs and the exports they run (also
// run by scripts), writing what `relevo export` and `relevo bake` write.
#pragma once
#include <atomic>
#include <memory>
#include <string>

#include "app/editor/document.h"
#include "app/editor/editor_log.h"
#include "app/editor/preview_worker.h"

namespace relevo::editor {

// An export run on the render thread (it bakes, so it needs the render context): started by
// startGlslExport or startMapExport, finished when done.
class GpuExport {
public:
    bool done() const { return done_.load(); }
    // Once done: whether it worked, and why not.
    bool ok() const { return ok_; }
    const std::string& error() const { return error_; }
    // Once done, the first call logs the outcome; later calls do nothing.
    void report(EditorLog& log);

private:
    friend std::shared_ptr<GpuExport> startMapExport(PreviewWorker&, const Document&, const std::string&, const std::string&, int);
    friend std::shared_ptr<GpuExport> startGlslExport(PreviewWorker&, const Document&, const std::string&);
    std::atomic<bool> done_{false};
    bool ok_ = false, reported_ = false;
    std::string error_, what_;  // what_: "baked maps to PATH", "GLSL to DIR"
};
// File > Export GLSL: the folder relevo export writes with its defaults (programs, material.glsl, the
// maps baked at 1024², image copies, uniforms.json, README.md). When the render thread cannot draw, the
// folder without the maps (uniforms.json and README.md say so), and the log says why.
std::shared_ptr<GpuExport> startGlslExport(PreviewWorker& worker, const Document& doc, const std::string& dir);
// A bake of 16-bit height and normal maps (normalPath may be empty) of size² texels.
std::shared_ptr<GpuExport> startMapExport(PreviewWorker& worker, const Document& doc, const std::string& heightPath,
                                          const std::string& normalPath, int size);

class ExportDialogs {
public:
    // Shows a dialog from the next frame, its paths beside the document.
    void showGlsl(const std::string& documentPath);
    void showMaps(const std::string& documentPath);
    void draw(const Document& doc, EditorLog& log, PreviewWorker& worker);

private:
    std::shared_ptr<GpuExport> running_, runningGlsl_;  // the dialogs' exports in flight
    bool openGlsl_ = false, openMaps_ = false;
    char dir_[1024] = {}, height_[1024] = {}, normal_[1024] = {};
    int size_ = 1024;
};

}  // namespace relevo::editor
