// GPU time of a section via GL_TIME_ELAPSED queries read without stalling, and pipeline statistics counters.
#pragma once

#include "app/gl/objects.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace relevo::gl {

// Per-frame use: begin(); draw; end(); then latestMilliseconds() gives the newest result the GPU
// has finished, a frame or few behind. A ring of queries keeps several frames in flight so reading
// never waits for the GPU. Needs a current context for its whole life; one timer section at a time
// (GL does not nest GL_TIME_ELAPSED queries). On llvmpipe a section that starts a new scene (the
// first draw after a framebuffer change, for instance) loses its start time and reads as time since
// boot; bind the framebuffer before begin() and warm up before benchmarking.
class GpuTimer {
public:
    explicit GpuTimer(std::size_t ringSize = 4);

    void begin();
    void end();
    // Collects every finished query without blocking; empty until the first one finishes.
    std::optional<double> latestMilliseconds();
    // Sections skipped because every query in the ring was still waiting on the GPU.
    std::size_t droppedSections() const { return dropped_; }

    // Runs work inside a GL_TIME_ELAPSED query and waits for the result: for benchmarks and tests.
    // Run the work once untimed first; see the llvmpipe note above.
    static double measure(const std::function<void()>& work);

private:
    struct Slot {
        Query query;
        bool pending = false;   // ended, result not collected
        std::uint64_t serial = 0;
    };
    void collect();

    std::vector<Slot> slots_;
    std::size_t next_ = 0;
    std::size_t active_ = SIZE_MAX;   // slot between begin() and end()
    std::uint64_t serial_ = 0;
    std::uint64_t latestSerial_ = 0;
    std::optional<double> latest_;
    std::size_t dropped_ = 0;
};

struct PipelineCounts {
    // Always present: GL_PRIMITIVES_GENERATED is core, counting what the last geometry stage emits.
    std::uint64_t primitivesGenerated = 0;
    // Present only with GL_ARB_pipeline_statistics_query.
    std::optional<std::uint64_t> clippingInputPrimitives;
    std::optional<std::uint64_t> tessEvaluationInvocations;
    std::optional<std::uint64_t> fragmentShaderInvocations;
};

// Counts around a section, read back blocking (statistics are for tests and benchmarks, not frames).
class PipelineStatistics {
public:
    PipelineStatistics();

    // Whether the ARB_pipeline_statistics_query counters are available on the current context.
    static bool statisticsSupported();
    bool statisticsAvailable() const { return statistics_; }

    void begin();
    void end();
    // Waits for the GPU. Empty if begin()/end() were not both called.
    std::optional<PipelineCounts> result();

    // Runs work between begin() and end() and returns the counts.
    static std::optional<PipelineCounts> measure(const std::function<void()>& work);

private:
    bool statistics_ = false;
    bool ended_ = false;
    bool active_ = false;
    Query primitives_;
    Query clipping_;
    Query tessEvaluation_;
    Query fragment_;
};

}  // namespace relevo::gl
