// Replays every input in tests/fuzz/regressions/ (fuzzer finds, kept once fixed) through the same
// code as the fuzz targets, in the normal build: preset-*.json through load → validate → generate,
// image-* through the OpenImageIO loader. None may crash; each preset must either load or be refused
// with an error diagnostic.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/image/oiio_image_loader.h"
#include "core/eval.h"
#include "core/glsl_generator.h"
#include "core/preset.h"
#include "core/validate.h"
#include "tests/support/files.h"

namespace relevo {
namespace {

namespace fs = std::filesystem;


std::vector<fs::path> inputs(const std::string& prefix) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(fs::path(RELEVO_FUZZ_DIR) / "regressions"))
        if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(FuzzRegressions, PresetsLoadOrAreRefusedCleanly) {
    for (const fs::path& file : inputs("preset-")) {
        SCOPED_TRACE(file.filename().string());
        PresetLoad load = parsePreset(relevo::test::readBytes(file), file.filename().string());
        if (!load.preset) {
            EXPECT_TRUE(hasErrors(load.diagnostics));
            continue;
        }
        PresetLoad again = parsePreset(serializePreset(*load.preset), "saved.json");
        ASSERT_TRUE(again.preset.has_value());
        EXPECT_TRUE(*again.preset == *load.preset);
        const ValidatedGraph validated = validate(load.preset->graph);
        if (!validated.ok) continue;
        const MaterialGlsl material = generateMaterial(load.preset->graph, validated);
        for (ProgramKind kind : {ProgramKind::Tessellated, ProgramKind::Pom, ProgramKind::Bake, ProgramKind::Eval, ProgramKind::Mesh}) {
            const auto program = assembleProgram(kind, material, TessSpacing::Equal);
            EXPECT_TRUE(program) << program.error().message;
        }
        Diagnostics diagnostics;
        if (auto evaluator = Evaluator::create(load.preset->graph, diagnostics)) {
            SurfacePoint p;
            p.position = {0.7, 0.5, 0.25};
            p.normal = {0, 0, 1};
            (void)evaluator->evaluate(p);
        }
    }
}

// Editor position keys are node ids in decimal: "4294967297" once wrapped onto node 1 and " +2" was
// taken for node 2; both are now dropped with a warning.
TEST(FuzzRegressions, EditorKeysOutsideTheIdRangeAreDropped) {
    PresetLoad load = parsePreset(relevo::test::readBytes(fs::path(RELEVO_FUZZ_DIR) / "regressions/preset-editor-key-wraps.json"), "k.json");
    ASSERT_TRUE(load.preset.has_value());
    const auto& positions = load.preset->editor.nodePositions;
    ASSERT_EQ(positions.size(), 1u);
    EXPECT_EQ(positions.at(1), (std::array<double, 2>{1, 2}));
    int warnings = 0;
    for (const Diagnostic& d : load.diagnostics) warnings += d.severity == Severity::Warning;
    EXPECT_EQ(warnings, 2);
}

TEST(FuzzRegressions, ImagesDecodeOrAreRefusedCleanly) {
    const fs::path folder = fs::temp_directory_path() / ("relevo-fuzz-replay-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    for (const fs::path& file : inputs("image-")) {
        SCOPED_TRACE(file.filename().string());
        // The file's own extension after "image-NAME" decides the name the loader sees.
        const fs::path copy = folder / ("input" + file.extension().string());
        fs::copy_file(file, copy, fs::copy_options::overwrite_existing);
        OiioImageLoader loader;
        auto image = loader.load(copy.string());
        if (!image) EXPECT_FALSE(image.error().message.empty());
        else EXPECT_LE((*image)->pixels().channels, kMaxImageChannels);
    }
    fs::remove_all(folder);
}

// Found by .ci/fuzz-long: a 3×3 tiled TIFF whose tiles claim 471 million pixels a side. OpenImageIO
// allocates a whole tile per read, so the loader must refuse it from the header (it ran out of memory).
TEST(FuzzRegressions, ATiffWhoseTilesExceedTheLimitsIsRefusedFromItsHeader) {
    const fs::path folder = fs::temp_directory_path() / ("relevo-fuzz-tile-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    const fs::path copy = folder / "input.tif";
    fs::copy_file(fs::path(RELEVO_FUZZ_DIR) / "regressions/image-tiff-tile-larger-than-memory.tif", copy);
    OiioImageLoader loader;
    auto image = loader.load(copy.string());
    ASSERT_FALSE(image);
    EXPECT_NE(image.error().message.find("has tiles of"), std::string::npos) << image.error().message;
    fs::remove_all(folder);
}

}  // namespace
}  // namespace relevo
