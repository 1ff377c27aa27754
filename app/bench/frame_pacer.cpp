// Frame pacing: a fence per frame, waiting on the one before the last.
#include "app/bench/frame_pacer.h"

namespace relevo::bench {

FramePacer::~FramePacer() {
    if (previous_) glDeleteSync(previous_);
}

void FramePacer::submitted() {
    GLsync current = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    if (previous_) {
        // A minute at most: a hung GPU ends the wait (the reset check after the case reports it).
        for (int second = 0; second < 60; ++second)
            if (glClientWaitSync(previous_, GL_SYNC_FLUSH_COMMANDS_BIT, 1000000000ull) != GL_TIMEOUT_EXPIRED) break;
        glDeleteSync(previous_);
    }
    previous_ = current;
}

}  // namespace relevo::bench
