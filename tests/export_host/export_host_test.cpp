// Issue #14: an engine can draw an export without guessing. For every shipped preset, the independent
// host (host.cpp: only the export's files, no Relevo code) draws the tessellated and the POM programs
// per README.md and uniforms.json, and must match `relevo render` with the same flags at the same size:
// the tessellated program exactly, POM within 1/255 on 99.9 % of the pixels (from the 16-bit PNG
// maps, which quantise as the renderer's GL_RGBA16 textures do, and from the float EXR maps).
// All 16 presets take 163 s on llvmpipe (2 shared cores) with a cold program cache, as CI has (71 s
// warm), so by default a subset runs that covers
// every surface kind (cylinder, plane, torus, sphere) and the preset with the largest POM difference
// (ridge); RELEVO_EXPORT_HOST_ALL=1 runs every preset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "tests/export_host/export_test_support.h"
#include "tests/support/files.h"

#include <OpenImageIO/imageio.h>

namespace relevo::export_test {
namespace {

using test::shellQuote;

// Small and quick on llvmpipe: the presets' own settings at 160 x 120, baked at 256² for both.
const std::string kSize = "160x120", kBake = "256";

struct Comparison {
    std::size_t pixels = 0, differing = 0, beyondOne = 0, covered = 0;
    int largest = 0;
};

Comparison compare(const Rgba8& a, const Rgba8& b) {
    Comparison c;
    c.pixels = static_cast<std::size_t>(a.width) * a.height;
    for (std::size_t i = 0; i < c.pixels; ++i) {
        int diff = 0;
        for (std::size_t k = 0; k < 4; ++k) diff = std::max(diff, std::abs(int(a.data[4 * i + k]) - int(b.data[4 * i + k])));
        c.differing += diff > 0;
        c.beyondOne += diff > 1;
        c.largest = std::max(c.largest, diff);
        // Not the clear colour (0.09, 0.09, 0.11): the surface covers the pixel.
        c.covered += !(a.data[4 * i] == 23 && a.data[4 * i + 1] == 23 && a.data[4 * i + 2] == 28);
    }
    return c;
}

std::vector<std::filesystem::path> presetsToCheck() {
    const char* all = std::getenv("RELEVO_EXPORT_HOST_ALL");
    if (all && std::string(all) == "1") return shippedPresets();
    std::vector<std::filesystem::path> subset;
    for (const char* name : {"bark.json", "brick_wall.json", "hammered_metal.json", "marble.json", "ridge.json", "waves.json"})
        subset.push_back(std::string(RELEVO_SOURCE_DIR) + "/materials/" + name);
    // No shipped preset has three noise nodes ready together: this one makes the exported programs
    // run a Perlin batch, whose parameters the host sets as uniform array elements (u_perlin_gain[2]).
    subset.push_back(std::string(RELEVO_SOURCE_DIR) + "/tests/export_host/perlin_batch.json");
    return subset;
}

// Exports preset, draws both programs with the host and compares them with relevo render's.
void checkPreset(const std::filesystem::path& preset) {
    const std::string what = preset.filename().string();
    test::TempDir dir;
    const std::string exported = (dir.path() / "export").string();
    const std::string flags = " --size " + kSize + " --bake-size " + kBake;
    auto ex = test::runShell(relevoCommand("export " + shellQuote(preset.string()) + flags + " -o " + shellQuote(exported)));
    ASSERT_EQ(ex.exitCode, 0) << what << ": " << ex.out;
    for (const std::string& variant : std::vector<std::string>{"tess", "pom"}) {
        const std::string reference = (dir.path() / (variant + "_render.png")).string();
        auto r = test::runShell(relevoCommand("render " + shellQuote(preset.string()) + flags + " --variant " + variant + " -o " +
                                              shellQuote(reference)));
        ASSERT_EQ(r.exitCode, 0) << what << ": " << r.out;
        const Rgba8 expected = readPng(reference);
        ASSERT_FALSE(expected.data.empty()) << what;
        const std::string program = variant == "tess" ? "tessellated" : "pom";
        const std::vector<std::string> mapFormats = variant == "tess" ? std::vector<std::string>{"png"} : std::vector<std::string>{"png", "exr"};
        for (const std::string& maps : mapFormats) {
            const std::string drawn = (dir.path() / (variant + "_host_" + maps + ".png")).string();
            auto h = test::runShell(shellQuote(RELEVO_EXPORT_HOST) + " " + shellQuote(exported) + " " + program + " " +
                                    shellQuote(drawn) + " --height " + maps);
            ASSERT_EQ(h.exitCode, 0) << what << " " << program << ": " << h.out;
            const Rgba8 actual = readPng(drawn);
            ASSERT_EQ(actual.width, expected.width) << what;
            ASSERT_EQ(actual.height, expected.height) << what;
            const Comparison c = compare(expected, actual);
            EXPECT_GT(c.covered, c.pixels / 20) << what << " " << program << ": the surface hardly shows";
            if (variant == "tess") {
                EXPECT_EQ(c.differing, 0u) << what << ": the host's tessellated image differs from relevo render's in "
                                           << c.differing << " of " << c.pixels << " pixels (largest " << c.largest << ")";
            } else {
                EXPECT_LE(c.beyondOne * 1000, c.pixels) << what << " (" << maps << " maps): " << c.beyondOne << " of " << c.pixels
                                                        << " POM pixels differ by more than 1/255 (largest " << c.largest << ")";
            }
            std::printf("%-20s %-11s %s maps: %zu/%zu pixels differ, %zu by more than 1/255, largest %d, %zu covered\n", what.c_str(),
                        program.c_str(), maps.c_str(), c.differing, c.pixels, c.beyondOne, c.largest, c.covered);
        }
    }
}

TEST(ExportHost, PresetsDrawAsRelevoRenderDraws) {
    const auto presets = presetsToCheck();
    int checked = 0;
    for (const auto& preset : presets) {
        ASSERT_TRUE(std::filesystem::exists(preset)) << preset;
        ASSERT_NO_FATAL_FAILURE(checkPreset(preset));
        ++checked;
    }
    EXPECT_EQ(checked, static_cast<int>(presets.size()));
}

// The mesh program: an export made with --mesh carries mesh.bin and the mesh program's bounds and
// framing for it; the host draws it with glDrawElements and must match relevo render --mesh exactly.
// By default three cases, one shipped mesh each: glTF (rock), uv seams (rounded box), normals computed
// by Relevo (vase); RELEVO_EXPORT_HOST_ALL=1 draws every shipped preset, on the meshes in turn.
std::vector<std::pair<std::string, std::string>> meshCases() {
    const char* const meshes[] = {"rock.glb", "rounded_box.obj", "vase.obj"};
    const char* all = std::getenv("RELEVO_EXPORT_HOST_ALL");
    if (!all || std::string(all) != "1") return {{"marble.json", meshes[0]}, {"brick_wall.json", meshes[1]}, {"ridge.json", meshes[2]}};
    std::vector<std::pair<std::string, std::string>> cases;
    for (const auto& preset : shippedPresets()) cases.emplace_back(preset.filename().string(), meshes[cases.size() % 3]);
    return cases;
}

TEST(ExportHost, MeshesDrawAsRelevoRenderDrawsThem) {
    const std::string materials = std::string(RELEVO_SOURCE_DIR) + "/materials/";
    for (const auto& [presetName, meshName] : meshCases()) {
        const std::string what = presetName + " on " + meshName;
        const std::string preset = materials + presetName, mesh = materials + "meshes/" + meshName;
        test::TempDir dir;
        const std::string exported = (dir.path() / "export").string();
        const std::string flags = " --size " + kSize + " --mesh " + shellQuote(mesh);
        auto ex = test::runShell(relevoCommand("export " + shellQuote(preset) + flags + " --bake-size " + kBake + " -o " + shellQuote(exported)));
        ASSERT_EQ(ex.exitCode, 0) << what << ": " << ex.out;
        ASSERT_TRUE(std::filesystem::exists(dir.path() / "export" / "mesh.bin")) << what;
        const std::string reference = (dir.path() / "render.png").string(), drawn = (dir.path() / "host.png").string();
        auto r = test::runShell(relevoCommand("render " + shellQuote(preset) + flags + " -o " + shellQuote(reference)));
        ASSERT_EQ(r.exitCode, 0) << what << ": " << r.out;
        auto h = test::runShell(shellQuote(RELEVO_EXPORT_HOST) + " " + shellQuote(exported) + " mesh " + shellQuote(drawn));
        ASSERT_EQ(h.exitCode, 0) << what << ": " << h.out;
        const Rgba8 expected = readPng(reference), actual = readPng(drawn);
        ASSERT_FALSE(expected.data.empty()) << what;
        ASSERT_EQ(actual.width, expected.width) << what;
        ASSERT_EQ(actual.height, expected.height) << what;
        const Comparison c = compare(expected, actual);
        EXPECT_GT(c.covered, c.pixels / 20) << what << ": the mesh hardly shows";
        EXPECT_EQ(c.differing, 0u) << what << ": the host's mesh image differs from relevo render --mesh's in " << c.differing << " of "
                                   << c.pixels << " pixels (largest " << c.largest << ")";
        std::printf("%-32s mesh: %zu/%zu pixels differ, largest %d, %zu covered\n", what.c_str(), c.differing, c.pixels, c.largest, c.covered);
    }
}

// Without a mesh the mesh program is there but mesh.bin is not, and the host says why it cannot draw it.
TEST(ExportHost, TheMeshProgramWithoutAMeshIsRefusedByTheHost) {
    test::TempDir dir;
    const std::string exported = (dir.path() / "export").string();
    auto ex = test::runShell(relevoCommand("export " + shellQuote(std::string(RELEVO_SOURCE_DIR) + "/materials/lumpy.json") +
                                           " --size 64x48 --bake-size 16 -o " + shellQuote(exported)));
    ASSERT_EQ(ex.exitCode, 0) << ex.out;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "export" / "mesh.bin"));
    auto h = test::runShell(shellQuote(RELEVO_EXPORT_HOST) + " " + shellQuote(exported) + " mesh " + shellQuote((dir.path() / "x.png").string()));
    EXPECT_EQ(h.exitCode, 1);
    EXPECT_NE(h.out.find("no mesh.bin"), std::string::npos) << h.out;
}

// An image the graph reads: the host uploads the copy in images/ as uniforms.json describes it (rows
// flipped, float, the last channel repeated), and the picture is relevo render's.
TEST(ExportHost, AnImageDrawsAsRelevoRenderDrawsIt) {
    test::TempDir dir;
    auto output = OIIO::ImageOutput::create((dir.path() / "bumps.png").string());
    ASSERT_TRUE(output);
    const int w = 16, h = 8;  // not square and not symmetric, so a flipped or transposed upload shows
    std::vector<unsigned char> pixels(static_cast<std::size_t>(w) * h * 2);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            pixels[static_cast<std::size_t>(2 * (y * w + x))] = static_cast<unsigned char>(x * 16);
            pixels[static_cast<std::size_t>(2 * (y * w + x) + 1)] = static_cast<unsigned char>(y < 2 ? 255 : (x * y * 37) % 256);
        }
    ASSERT_TRUE(output->open((dir.path() / "bumps.png").string(), OIIO::ImageSpec(w, h, 2, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(output->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
    ASSERT_TRUE(output->close());
    test::writeBytes(dir.path() / "image.json", R"({"format": "relevo-material", "version": 1,
      "nodes": [{"id": 1, "type": "image_height", "params": {"path": "bumps.png", "channel": "b"}},
                {"id": 2, "type": "output"}],
      "links": [{"from": {"node": 1, "pin": "out"}, "to": {"node": 2, "pin": "displacement"}}],
      "settings": {"surface": "plane", "heightScale": 0.2}})");
    checkPreset(dir.path() / "image.json");
}

}  // namespace
}  // namespace relevo::export_test
