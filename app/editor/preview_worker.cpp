// The preview's render thread and the hand-over of finished images.
#include "app/editor/preview_worker.h"

#include <chrono>
#include <cstdlib>

namespace relevo::editor {

std::atomic<int> PreviewWorker::abandoned_{0};

PreviewWorker::PreviewWorker(std::function<bool(bool)> bindContext, std::string baseDir, int width, int height,
                             EvaluationPath path, bool withThumbnails)
    : bindContext_(std::move(bindContext)), path_(path), withThumbnails_(withThumbnails) {
    if (!bindContext_) {
        inline_ = std::make_unique<PreviewRenderer>(baseDir, width, height, path_);
        if (withThumbnails_) inlineThumbnails_ = std::make_unique<ThumbnailRenderer>(std::move(baseDir));
        return;
    }
    thread_ = std::thread([this, baseDir = std::move(baseDir), width, height]() mutable { run(std::move(baseDir), width, height); });
}

PreviewWorker::~PreviewWorker() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    inline_.reset();
    inlineThumbnails_.reset();
    for (GLsync& s : released_)
        if (s) glDeleteSync(std::exchange(s, nullptr));
}

void PreviewWorker::abandon() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) {
        thread_.detach();
        ++abandoned_;
    }
}

void PreviewWorker::setBaseDir(std::string baseDir) {
    if (!threaded()) {
        inline_->setBaseDir(baseDir);
        if (inlineThumbnails_) inlineThumbnails_->setBaseDir(std::move(baseDir));
        return;
    }
    std::lock_guard lock(mutex_);
    newBaseDir_ = std::move(baseDir);
}

void PreviewWorker::applyBaseDir(PreviewRenderer& renderer, ThumbnailRenderer* thumbnails) {
    std::optional<std::string> dir;
    {
        std::lock_guard lock(mutex_);
        dir = std::exchange(newBaseDir_, std::nullopt);
    }
    if (!dir) return;
    renderer.setBaseDir(*dir);
    if (thumbnails) thumbnails->setBaseDir(*dir);
}

void PreviewWorker::submit(const PreviewRequest& request) {
    if (!threaded()) {
        renderOne(request);
        return;
    }
    {
        std::lock_guard lock(mutex_);
        if (failure_) return;  // nothing will draw it: busy() must not stay true
        pending_ = request;
    }
    wake_.notify_one();
}

void PreviewWorker::submitJob(Job job) {
    if (!threaded()) {
        job(true);
        return;
    }
    {
        std::lock_guard lock(mutex_);
        if (!failure_ && !stop_) {
            jobs_.push_back(std::move(job));
            job = nullptr;
        }
    }
    if (job) job(false);
    else wake_.notify_one();
}

std::optional<std::string> PreviewWorker::failure() const {
    std::lock_guard lock(mutex_);
    return failure_;
}

void PreviewWorker::submitThumbnails(ThumbnailRequest request) {
    if (!withThumbnails_) return;
    {
        std::lock_guard lock(mutex_);
        thumbnails_ = std::move(request);
        nextThumbnail_ = 0;
    }
    wake_.notify_one();
}

std::vector<ThumbnailResult> PreviewWorker::takeThumbnails(int inlineBudget) {
    if (!threaded() && inlineThumbnails_)
        for (int i = 0; i < inlineBudget && renderOneThumbnail(*inlineThumbnails_); ++i) {
        }
    std::lock_guard lock(mutex_);
    return std::exchange(thumbnailResults_, {});
}

bool PreviewWorker::renderOneThumbnail(ThumbnailRenderer& renderer) {
    std::shared_ptr<const Graph> graph;
    std::pair<NodeId, std::string> node;
    {
        std::lock_guard lock(mutex_);
        if (!thumbnails_.graph || nextThumbnail_ >= thumbnails_.nodes.size()) return false;
        graph = thumbnails_.graph;
        node = thumbnails_.nodes[nextThumbnail_++];
    }
    ThumbnailResult result{node.first, node.second, renderer.render(*graph, node.first)};
    std::lock_guard lock(mutex_);
    thumbnailResults_.push_back(std::move(result));
    return true;
}

bool PreviewWorker::busy() const {
    std::lock_guard lock(mutex_);
    return pending_.has_value() || rendering_;
}

std::optional<PreviewFrame> PreviewWorker::takeFinished() {
    std::lock_guard lock(mutex_);
    if (!finished_) return std::nullopt;
    PreviewFrame frame = std::move(*finished_);
    finished_.reset();
    if (shown_ >= 0 && shown_ != frame.set) {
        // Everything the display context has issued so far may still sample the old set.
        if (released_[shown_]) glDeleteSync(released_[shown_]);
        released_[shown_] = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        glFlush();  // so the fence reaches the GPU and the worker's wait can end
    }
    shown_ = frame.set;
    return frame;
}

int PreviewWorker::freeSet() const {
    const int finishedSet = finished_ ? finished_->set : -1;
    for (int s = 0; s < PreviewRenderer::kSets; ++s)
        if (s != shown_ && s != finishedSet) return s;
    return -1;  // unreachable with three sets
}

void PreviewWorker::renderOne(const PreviewRequest& request) {
    PreviewRenderer& renderer = threaded() ? *renderer_ : *inline_;
    int set;
    GLsync guard = nullptr;
    {
        std::lock_guard lock(mutex_);
        set = freeSet();
        guard = std::exchange(released_[set], nullptr);
    }
    if (guard) {
        glWaitSync(guard, 0, GL_TIMEOUT_IGNORED);  // the GPU waits; this thread goes on
        glDeleteSync(guard);
    }
    PreviewFrame frame = renderer.render(request, set);
    std::lock_guard lock(mutex_);
    finished_ = std::move(frame);  // an unshown older frame is dropped: its set is free again
}

void PreviewWorker::run(std::string baseDir, int width, int height) {
    if (!bindContext_(true)) {
        const std::string why = "preview: the render thread's OpenGL context could not be made current";
        PreviewFrame frame;
        frame.failed = true;
        frame.diagnostics.push_back(Diagnostic::error(ErrorCode::Gpu, why));
        std::deque<Job> dropped;
        {
            std::lock_guard lock(mutex_);
            failure_ = why;
            pending_.reset();
            dropped = std::exchange(jobs_, {});
            finished_ = std::move(frame);
        }
        for (Job& job : dropped) job(false);
        return;
    }
    renderer_ = std::make_unique<PreviewRenderer>(baseDir, width, height, path_);
    auto thumbnails = withThumbnails_ ? std::make_unique<ThumbnailRenderer>(std::move(baseDir)) : nullptr;
    for (;;) {
        PreviewRequest request;
        {
            std::unique_lock lock(mutex_);
            const auto thumbnailWaits = [this] { return thumbnails_.graph && nextThumbnail_ < thumbnails_.nodes.size(); };
            wake_.wait(lock, [&] { return stop_ || pending_.has_value() || !jobs_.empty() || thumbnailWaits(); });
            if (stop_) break;
            if (!pending_ && !jobs_.empty()) {
                Job job = std::move(jobs_.front());
                jobs_.pop_front();
                lock.unlock();
                applyBaseDir(*renderer_, thumbnails.get());
                job(true);
                continue;
            }
            if (!pending_) {
                // Node previews only while no preview request waits, one node at a time.
                lock.unlock();
                applyBaseDir(*renderer_, thumbnails.get());
                if (thumbnails) renderOneThumbnail(*thumbnails);
                continue;
            }
            request = std::move(*pending_);
            pending_.reset();
            rendering_ = true;
        }
        applyBaseDir(*renderer_, thumbnails.get());
        // RELEVO_PREVIEW_COMPILE_DELAY=S (tests): the compiling thread sleeps S seconds before each
        // request, uninterruptibly like a driver's compile, so the order interpreter-then-compiled and
        // quitting during a compile can be tested on any machine.
        if (path_ == EvaluationPath::Specialised)
            if (const char* delay = std::getenv("RELEVO_PREVIEW_COMPILE_DELAY"))
                std::this_thread::sleep_for(std::chrono::duration<double>(std::strtod(delay, nullptr)));
        renderOne(request);
        std::lock_guard lock(mutex_);
        rendering_ = false;
    }
    std::deque<Job> dropped;
    {
        std::lock_guard lock(mutex_);
        dropped = std::exchange(jobs_, {});
    }
    for (Job& job : dropped) job(false);
    renderer_.reset();  // their GL objects belong to this thread's context
    thumbnails.reset();
    glFinish();
    bindContext_(false);
}

}  // namespace relevo::editor
