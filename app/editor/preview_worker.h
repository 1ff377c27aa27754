// Runs the preview's PreviewRenderer on a thread of its own, with a GL context of its own that shares
// objects with the window's, so code generation, shader compiles and links, the driver's first-draw
// shader compiles (most of llvmpipe's cost) and slow draws never stall the editor's frame loop.
//
// The newest request wins: requests that arrive while one renders replace each other, and only the
// last is drawn next. Finished frames go to the display thread through takeFinished(). Node
// previews are rendered here too, one node at a time whenever no preview request waits, and come
// back as pixels (takeThumbnails()) for the display thread to upload. The images
// rotate through three sets (shown, finished, being drawn) so the display samples one set while the
// worker draws another; a fence from the display's context guards a set's reuse.
#pragma once
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "app/editor/preview_renderer.h"
#include "app/editor/thumbnail_renderer.h"

namespace relevo::editor {

// Node previews wanted for one graph, as (node, upstream key) pairs.
struct ThumbnailRequest {
    std::shared_ptr<const Graph> graph;
    std::vector<std::pair<NodeId, std::string>> nodes;
};
struct ThumbnailResult {
    NodeId node = 0;
    std::string key;
    std::optional<ThumbnailImage> image;  // empty: the node could not be drawn (keep the old image)
};

class PreviewWorker {
public:
    // bindContext(true) makes the worker's context current on the calling thread (the worker's) and
    // says whether it could; bindContext(false) releases it. Without one, every request is rendered
    // inline in submit(), in the caller's context (a fallback when no shared context could be made).
    // Must be constructed and destroyed on the display thread with its context current. path: how
    // its renderer evaluates graphs (PreviewRenderer); withThumbnails: it draws node previews too.
    PreviewWorker(std::function<bool(bool)> bindContext, std::string baseDir, int width, int height,
                  EvaluationPath path = EvaluationPath::Interpreted, bool withThumbnails = true);
    ~PreviewWorker();
    // Leaves the render thread to finish what it draws (a compile may take minutes on a software
    // driver) and to end by itself; the caller must then drop this object without destroying it
    // (release its unique_ptr). For quitting and GPU resets, which must never wait for a compile.
    // Threads left so are counted: the process then ends with std::_Exit (runEditor), so no static
    // destructor runs under a driver call still in flight.
    void abandon();
    static int abandonedThreads() { return abandoned_.load(); }

    // Relative image paths of later requests and node previews resolve against baseDir.
    void setBaseDir(std::string baseDir);
    PreviewWorker(const PreviewWorker&) = delete;
    PreviewWorker& operator=(const PreviewWorker&) = delete;

    void submit(const PreviewRequest& request);
    // The newest frame finished since the last call, which becomes the shown one; the set shown
    // before is released for reuse once the display context's commands so far have run.
    std::optional<PreviewFrame> takeFinished();
    // A request is waiting or being drawn (never while the render context failed).
    bool busy() const;
    // Why the render thread cannot draw (its context could not be made current); nullopt while it can.
    // Requests and jobs are then dropped, and the first frame taken reports it.
    std::optional<std::string> failure() const;

    // GPU work besides the preview (a bake, the preset browser's thumbnails): run on the render thread
    // with its context current, after any waiting preview request and before node previews; inline
    // when there is no render thread. The job reports through what it captures; it is given false
    // instead of run when the render context failed (or the worker stops first).
    using Job = std::function<void(bool run)>;
    void submitJob(Job job);

    // Replaces the node previews still to draw. Inline (no render thread), up to `inlineBudget` are
    // drawn per takeThumbnails() call instead.
    void submitThumbnails(ThumbnailRequest request);
    std::vector<ThumbnailResult> takeThumbnails(int inlineBudget);
    bool threaded() const { return static_cast<bool>(bindContext_); }

private:
    void run(std::string baseDir, int width, int height);
    // Applies a changed base folder (under mutex_ for the read; the renderers on this thread).
    void applyBaseDir(PreviewRenderer& renderer, ThumbnailRenderer* thumbnails);
    int freeSet() const;  // under mutex_
    void renderOne(const PreviewRequest& request);
    // Draws the next wanted node preview, if any; false when none was waiting.
    bool renderOneThumbnail(ThumbnailRenderer& renderer);

    std::function<bool(bool)> bindContext_;
    std::unique_ptr<PreviewRenderer> inline_;  // the fallback's renderers
    std::unique_ptr<ThumbnailRenderer> inlineThumbnails_;
    ThumbnailRequest thumbnails_;               // still to draw, front first
    std::size_t nextThumbnail_ = 0;
    std::vector<ThumbnailResult> thumbnailResults_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<PreviewRequest> pending_;
    std::deque<Job> jobs_;
    std::optional<std::string> failure_;
    std::optional<PreviewFrame> finished_;
    bool rendering_ = false;
    bool stop_ = false;
    EvaluationPath path_;
    bool withThumbnails_;
    std::optional<std::string> newBaseDir_;  // set by setBaseDir, taken by the render thread
    static std::atomic<int> abandoned_;
    int shown_ = -1;
    GLsync released_[PreviewRenderer::kSets] = {};  // display-context fences guarding each set's reuse
    std::unique_ptr<PreviewRenderer> renderer_;      // lives on the worker thread
    std::thread thread_;
};

}  // namespace relevo::editor
