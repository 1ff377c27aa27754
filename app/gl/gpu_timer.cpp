// GL_TIME_ELAPSED ring timer and pipeline statistics queries.
#include "app/gl/gpu_timer.h"

#include <algorithm>
#include <cstdint>

namespace relevo::gl {

namespace {

double nanosecondsToMilliseconds(GLuint64 ns) { return static_cast<double>(ns) / 1.0e6; }

std::uint64_t blockingResult(const Query& q) {
    GLuint64 value = 0;
    glGetQueryObjectui64v(q.id(), GL_QUERY_RESULT, &value);
    return value;
}

// Mesa (22.x at least) rejects the statistics targets in glCreateQueries with GL_INVALID_ENUM
// although GL 4.5 allows them; a name from glGenQueries becomes a query of the right target at its
// first glBeginQuery, which every driver accepts.
Query genQuery() {
    GLuint n = 0;
    glGenQueries(1, &n);
    return Query(n);
}

}  // namespace

GpuTimer::GpuTimer(std::size_t ringSize) {
    slots_.resize(std::max<std::size_t>(ringSize, 1));
    for (auto& slot : slots_) slot.query = Query::create(GL_TIME_ELAPSED);
}

void GpuTimer::begin() {
    if (active_ != SIZE_MAX) return;
    collect();
    Slot& slot = slots_[next_];
    // Reusing a query whose result is still coming would wait or lose it; skipping a frame is cheaper.
    if (slot.pending) {
        ++dropped_;
        return;
    }
    glBeginQuery(GL_TIME_ELAPSED, slot.query.id());
    active_ = next_;
    next_ = (next_ + 1) % slots_.size();
}

void GpuTimer::end() {
    if (active_ == SIZE_MAX) return;
    glEndQuery(GL_TIME_ELAPSED);
    Slot& slot = slots_[active_];
    slot.pending = true;
    slot.serial = ++serial_;
    active_ = SIZE_MAX;
}

void GpuTimer::collect() {
    for (auto& slot : slots_) {
        if (!slot.pending) continue;
        GLint available = GL_FALSE;
        glGetQueryObjectiv(slot.query.id(), GL_QUERY_RESULT_AVAILABLE, &available);
        if (available != GL_TRUE) continue;
        GLuint64 ns = 0;
        glGetQueryObjectui64v(slot.query.id(), GL_QUERY_RESULT, &ns);
        slot.pending = false;
        // Slots are visited in ring order, not submission order; keep only the newest result.
        if (slot.serial > latestSerial_) {
            latestSerial_ = slot.serial;
            latest_ = nanosecondsToMilliseconds(ns);
        }
    }
}

std::optional<double> GpuTimer::latestMilliseconds() {
    collect();
    return latest_;
}

double GpuTimer::measure(const std::function<void()>& work) {
    Query q = Query::create(GL_TIME_ELAPSED);
    glBeginQuery(GL_TIME_ELAPSED, q.id());
    work();
    glEndQuery(GL_TIME_ELAPSED);
    return nanosecondsToMilliseconds(blockingResult(q));
}

bool PipelineStatistics::statisticsSupported() {
    // Core in GL 4.6 as well, but a 4.5 context only has it through the extension.
    return epoxy_has_gl_extension("GL_ARB_pipeline_statistics_query") || epoxy_gl_version() >= 46;
}

PipelineStatistics::PipelineStatistics() : statistics_(statisticsSupported()) {
    primitives_ = Query::create(GL_PRIMITIVES_GENERATED);
    if (statistics_) {
        clipping_ = genQuery();
        tessEvaluation_ = genQuery();
        fragment_ = genQuery();
    }
}

void PipelineStatistics::begin() {
    if (active_) return;
    glBeginQuery(GL_PRIMITIVES_GENERATED, primitives_.id());
    if (statistics_) {
        glBeginQuery(GL_CLIPPING_INPUT_PRIMITIVES_ARB, clipping_.id());
        glBeginQuery(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB, tessEvaluation_.id());
        glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, fragment_.id());
    }
    active_ = true;
    ended_ = false;
}

void PipelineStatistics::end() {
    if (!active_) return;
    glEndQuery(GL_PRIMITIVES_GENERATED);
    if (statistics_) {
        glEndQuery(GL_CLIPPING_INPUT_PRIMITIVES_ARB);
        glEndQuery(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB);
        glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
    }
    active_ = false;
    ended_ = true;
}

std::optional<PipelineCounts> PipelineStatistics::result() {
    if (!ended_) return std::nullopt;
    PipelineCounts counts;
    counts.primitivesGenerated = blockingResult(primitives_);
    if (statistics_) {
        counts.clippingInputPrimitives = blockingResult(clipping_);
        counts.tessEvaluationInvocations = blockingResult(tessEvaluation_);
        counts.fragmentShaderInvocations = blockingResult(fragment_);
    }
    return counts;
}

std::optional<PipelineCounts> PipelineStatistics::measure(const std::function<void()>& work) {
    PipelineStatistics stats;
    stats.begin();
    work();
    stats.end();
    return stats.result();
}

}  // namespace relevo::gl
