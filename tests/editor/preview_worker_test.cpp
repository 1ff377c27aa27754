// The preview's render thread as the editor's one place for GPU work (#16 item 4): jobs run there
// with its context current, and a render context that cannot be made current is reported — the
// worker is never left busy and nothing waits for it.
#include <epoxy/gl.h>

#include <chrono>
#include <thread>

#include "app/editor/preview_worker.h"
#include "core/graph_builder.h"
#include "tests/support/gl_context.h"
#include "tests/support/status.h"

namespace relevo::editor {
namespace {

using namespace std::chrono_literals;

class PreviewWorkerTest : public test::GlContextTest {};

Graph simpleGraph() {
    Graph g;
    GraphBuilder b(g);
    b.link(b.add("noise"), "out", b.add("output"), "displacement");
    return g;
}

template <typename Condition>
bool within(std::chrono::seconds limit, Condition done) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (!done())
        if (std::chrono::steady_clock::now() > end) return false;
        else std::this_thread::sleep_for(5ms);
    return true;
}

TEST_F(PreviewWorkerTest, AFailingRenderContextIsReportedAndNothingWaitsForIt) {
    PreviewWorker worker([](bool) { return false; }, "", 32, 24, EvaluationPath::Interpreted, false);
    ASSERT_TRUE(within(10s, [&] { return worker.failure().has_value(); }));
    EXPECT_NE(worker.failure()->find("could not be made current"), std::string::npos);
    const auto frame = worker.takeFinished();
    ASSERT_TRUE(frame);
    EXPECT_TRUE(frame->failed);
    ASSERT_FALSE(frame->diagnostics.empty());
    // Requests are dropped, not queued for a thread that will never draw them.
    worker.submit(PreviewRequest{simpleGraph(), {}, {}});
    EXPECT_FALSE(worker.busy());
    // A job is told at once that it will not run.
    bool called = false, ran = true;
    worker.submitJob([&](bool run) {
        called = true;
        ran = run;
    });
    EXPECT_TRUE(called);
    EXPECT_FALSE(ran);
}

TEST_F(PreviewWorkerTest, JobsRunOnTheRenderThreadWithItsContextCurrent) {
    Result<std::unique_ptr<gl::HeadlessContext>> made = gl::HeadlessContext::create();
    ASSERT_TRUE(test::succeeded(made));
    std::unique_ptr<gl::HeadlessContext> second = std::move(*made);
    ASSERT_TRUE(ctx->makeCurrent());  // creating one may have made it current here
    {
        PreviewWorker worker(
            [&](bool bind) {
                if (bind) return second->makeCurrent();
                second->releaseCurrent();
                return true;
            },
            "", 32, 24, EvaluationPath::Interpreted, false);
        std::atomic<bool> done{false};
        std::thread::id where;
        GLint maxLevel = 0;
        worker.submitJob([&](bool run) {
            if (run) {
                where = std::this_thread::get_id();
                glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &maxLevel);
            }
            done.store(true);
        });
        ASSERT_TRUE(within(30s, [&] { return done.load(); }));
        EXPECT_NE(where, std::this_thread::get_id());
        EXPECT_GE(maxLevel, 64);  // a GL 4.5 context was current there
        EXPECT_FALSE(worker.failure());
    }
    ASSERT_TRUE(ctx->makeCurrent());
}

}  // namespace
}  // namespace relevo::editor
