// Frame pacing for the benchmark's timing loop.
#pragma once
#include <epoxy/gl.h>

namespace relevo::bench {

// Keeps at most two frames queued on the GPU: before a frame is submitted the one before the last
// must be done. Without it the CPU queued up to the whole query ring (64 frames) of a case whose
// frames take a second each, and the NVIDIA driver reset the context during the minute-long wait.
class FramePacer {
public:
    FramePacer() = default;
    FramePacer(const FramePacer&) = delete;
    FramePacer& operator=(const FramePacer&) = delete;
    ~FramePacer();
    // Call after submitting a frame; returns once the frame before it has finished on the GPU.
    void submitted();

private:
    GLsync previous_ = nullptr;
};

}  // namespace relevo::bench
