// Shared pieces of the GL tests: the fixture (tests/support/gl_context.h) and loading test shaders.
#pragma once

#include "app/gl/headless_context.h"
#include "app/gl/program.h"

#include <gtest/gtest.h>

#include "tests/support/gl_context.h"

#include <string>

namespace relevo::gl::test {

// Text of tests/gl/data/<name>; adds a test failure and returns "" when it cannot be read.
std::string readShader(const std::string& name);

// The four-stage full-screen quad patch pipeline used by several tests.
ProgramSources quadPatchSources();

using GlTest = relevo::test::GlContextTest;

}  // namespace relevo::gl::test
