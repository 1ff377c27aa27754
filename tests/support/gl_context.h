// The OpenGL scaffolding of the GL, surface and renderer tests: one debug OpenGL 4.5 context per test
// process, and a fixture that makes it current with no stale error before each test and checks that
// the test left no GL error behind.
#pragma once
#include <gtest/gtest.h>

#include <string>

#include "app/gl/headless_context.h"

namespace relevo::test {

// Created on first use (debug context); null with error when creation failed.
gl::HeadlessContext* sharedGlContext(std::string& error);

// Fails (never skips) without a context: CI has llvmpipe, so a missing context is a bug.
class GlContextTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    gl::HeadlessContext* ctx = nullptr;
};

}  // namespace relevo::test
