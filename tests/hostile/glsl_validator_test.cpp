// Generated programs pass glslangValidator (compile and link, OpenGL GLSL 4.50): every shipped
// material and every strings/ preset of the hostile corpus, each ProgramKind (and, for the first
// preset, the fractional tessellation spacing).
// This stands in for glslang inside the fuzz target (no glslang library is linked: see
// docs/LIMITS.md); the fuzz target stops at assembleProgram.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/glsl_generator.h"
#include "core/preset.h"
#include "core/validate.h"
#include "tests/support/process.h"

namespace relevo {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> presets() {
    std::vector<fs::path> files;
    for (const fs::path& dir : {fs::path(RELEVO_SOURCE_DIR) / "materials", fs::path(RELEVO_HOSTILE_DIR) / "strings"})
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(GlslangValidator, GeneratedProgramsCompileAndLink) {
    const fs::path dir = fs::temp_directory_path() / ("relevo-glslang-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    int programs = 0;
    bool first = true;  // the other spacings once: they change one layout line of the .tese
    for (const fs::path& file : presets()) {
        SCOPED_TRACE(file.filename().string());
        PresetLoad load = loadPresetFile(file.string());
        ASSERT_TRUE(load.preset.has_value());
        const ValidatedGraph validated = validate(load.preset->graph);
        ASSERT_TRUE(validated.ok);
        const MaterialGlsl material = generateMaterial(load.preset->graph, validated);
        for (ProgramKind kind : {ProgramKind::Tessellated, ProgramKind::Pom, ProgramKind::Bake, ProgramKind::Eval})
            for (TessSpacing spacing : {TessSpacing::Equal, TessSpacing::FractionalOdd}) {
                if (spacing != TessSpacing::Equal && (!first || kind == ProgramKind::Bake || kind == ProgramKind::Eval)) continue;
                SCOPED_TRACE(std::string(programName(kind)) + " " + std::string(spacingName(spacing)));
                auto program = assembleProgram(kind, material, spacing);
                ASSERT_TRUE(program) << program.error().message;
                std::string args;
                for (const auto& [ext, text] : {std::pair{".vert", &program->stages.vertex}, {".tesc", &program->stages.tessControl},
                                                {".tese", &program->stages.tessEvaluation}, {".frag", &program->stages.fragment},
                                                {".comp", &program->stages.compute}}) {
                    if (text->empty()) continue;
                    const fs::path stage = dir / (std::string("program") + ext);
                    std::ofstream(stage, std::ios::binary) << *text;
                    args += " " + stage.string();
                }
                const relevo::test::CommandResult r = relevo::test::runShell(std::string(GLSLANG_VALIDATOR) + " -l" + args);
                EXPECT_EQ(r.exitCode, 0) << r.out;
                ++programs;
            }
        first = false;
    }
    EXPECT_GE(programs, 40);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace relevo
