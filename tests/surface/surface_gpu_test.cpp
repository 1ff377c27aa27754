// GPU test of shaders/lib/surface.glsl: a compute probe evaluates the GLSL frame at random uv for each
// surface; the results must match core/surface.h (evaluateSurface) to float precision.
#include "core/surface.h"

#include "app/gl/headless_context.h"
#include "tests/support/gl_context.h"
#include "app/gl/objects.h"
#include "app/gl/program.h"
#include "core/shader_library.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace relevo {
namespace {

std::string readTestFile(const std::string& name) {
    const std::string path = std::string(RELEVO_SURFACE_TEST_DATA) + "/" + name;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        ADD_FAILURE() << "cannot read " << path;
        return {};
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// "#version" (from a file, as it must be the first line) + the library + the probe.
std::string probeSource() {
    const std::optional<std::string> lib = shaderFile("lib/surface.glsl");
    EXPECT_TRUE(lib.has_value()) << "lib/surface.glsl is not embedded";
    std::string version = readTestFile("version.glsl");
    if (!version.empty() && version.back() != '\n') version += '\n';
    return version + lib.value_or("") + "\n" + readTestFile("surface_probe.comp");
}

using SurfaceGpuTest = relevo::test::GlContextTest;

double norm3(const std::array<double, 3>& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

void runProbe(gl::LinkedProgram& program, SurfaceKind kind, const SurfaceShape& shape, const char* shapeName) {
    constexpr unsigned kCount = 512;
    std::mt19937 rng(42u + static_cast<unsigned>(kind));
    std::uniform_real_distribution<float> dist(0.0f, 1.0f);
    std::vector<float> uvs(2 * kCount);
    for (float& x : uvs) x = dist(rng);
    // Include the corners and the sphere poles.
    const float corners[] = {0, 0, 1, 0, 0, 1, 1, 1, 0, 0.5f, 1, 0.5f, 0.5f, 0, 0.5f, 1};
    std::copy(std::begin(corners), std::end(corners), uvs.begin());

    gl::Buffer in = gl::Buffer::create();
    glNamedBufferStorage(in.id(), static_cast<GLsizeiptr>(uvs.size() * sizeof(float)), uvs.data(), 0);
    gl::Buffer out = gl::Buffer::create();
    const std::size_t outFloats = std::size_t{kCount} * 6 * 4;
    glNamedBufferStorage(out.id(), static_cast<GLsizeiptr>(outFloats * sizeof(float)), nullptr, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, in.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, out.id());

    const std::array<float, 4> packed = surfaceShapeUniform(kind, shape);
    EXPECT_TRUE(program.set("u_surface", static_cast<int>(kind)));
    EXPECT_TRUE(program.setVec4("u_surfaceShape", packed.data()));
    EXPECT_TRUE(program.set("u_probeCount", kCount));
    program.use();
    glDispatchCompute((kCount + 63) / 64, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<float> result(outFloats);
    glGetNamedBufferSubData(out.id(), 0, static_cast<GLsizeiptr>(outFloats * sizeof(float)), result.data());
    glUseProgram(0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, 0);

    // The GPU sees the float-packed shape; evaluate the reference with exactly those values.
    SurfaceShape ref = shape;
    switch (kind) {
        case SurfaceKind::Sphere: ref.radius = packed[0]; break;
        case SurfaceKind::Cylinder: ref.radius = packed[0]; ref.cylinderHeight = packed[1]; break;
        case SurfaceKind::Torus: ref.torusMajor = packed[0]; ref.torusMinor = packed[1]; break;
        case SurfaceKind::Plane: ref.planeSize = packed[0]; break;
    }

    static const char* const kFields[] = {"position", "du", "dv", "normal", "normalDu", "normalDv"};
    int failures = 0;
    double worst = 0.0;
    for (unsigned i = 0; i < kCount; ++i) {
        const SurfaceFrame f = evaluateSurface(kind, uvs[2 * i], uvs[2 * i + 1], ref);
        const std::array<const std::array<double, 3>*, 6> expected = {&f.position, &f.du,       &f.dv,
                                                                      &f.normal,   &f.normalDu, &f.normalDv};
        for (std::size_t field = 0; field < 6; ++field) {
            const std::array<double, 3>& e = *expected[field];
            // Float32 trig and products: error grows with the vector's magnitude (du of the torus is ~8).
            const double tol = 1e-5 * std::max(1.0, norm3(e));
            for (std::size_t c = 0; c < 3; ++c) {
                const double g = result[(i * 6 + field) * 4 + c];
                const double err = std::abs(g - e[c]);
                worst = std::max(worst, err / tol);
                if (err > tol && ++failures <= 10) {
                    ADD_FAILURE() << surfaceName(kind) << " (" << shapeName << ") " << kFields[field] << "[" << c
                                  << "] at uv=(" << uvs[2 * i] << ", " << uvs[2 * i + 1] << "): gpu " << g
                                  << ", cpu " << e[c] << ", tolerance " << tol;
                }
            }
        }
    }
    EXPECT_EQ(failures, 0) << surfaceName(kind) << " (" << shapeName << ")";
    ::testing::Test::RecordProperty(std::string(surfaceName(kind)) + "_" + shapeName + "_worstErrorOverTolerance",
                   std::to_string(worst));
}

TEST_F(SurfaceGpuTest, GlslMatchesCpuForEverySurface) {
    gl::ProgramSources sources;
    sources.compute = probeSource();
    const gl::ProgramResult r = gl::compileProgram(sources);
    ASSERT_TRUE(r.ok()) << r.errorText();

    SurfaceShape custom;
    custom.radius = 1.7;
    custom.cylinderHeight = 3.2;
    custom.torusMajor = 2.0;
    custom.torusMinor = 0.6;
    custom.planeSize = 5.0;
    for (SurfaceKind kind : {SurfaceKind::Sphere, SurfaceKind::Cylinder, SurfaceKind::Torus, SurfaceKind::Plane}) {
        runProbe(*r.program, kind, SurfaceShape{}, "default");
        runProbe(*r.program, kind, custom, "custom");
    }
}

TEST_F(SurfaceGpuTest, LibraryDeclaresNoVersionLine) {
    const std::optional<std::string> lib = shaderFile("lib/surface.glsl");
    ASSERT_TRUE(lib.has_value());
    EXPECT_EQ(lib->find("#version"), std::string::npos);
}

}  // namespace
}  // namespace relevo
