// Shared pieces of the GL tests: one headless context per process, a fixture, and loading test shaders.
#pragma once

#include "app/gl/headless_context.h"
#include "app/gl/program.h"

#include <gtest/gtest.h>

#include <string>

namespace relevo::gl::test {

// Created on first use with a debug context; null (with error) if creation failed.
HeadlessContext* sharedContext(std::string& error);

// Text of tests/gl/data/<name>; adds a test failure and returns "" when it cannot be read.
std::string readShader(const std::string& name);

// The four-stage full-screen quad patch pipeline used by several tests.
ProgramSources quadPatchSources();

// Fails (never skips) when there is no context: CI has llvmpipe, so a missing context is a bug.
class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    HeadlessContext* ctx = nullptr;
};

}  // namespace relevo::gl::test
