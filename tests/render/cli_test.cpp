// `relevo render` writes a PNG of the requested size; `relevo bake` writes 16-bit height and normal
// maps of the requested size. Read back with OpenImageIO, which reports the stored format.
#include <OpenImageIO/imageio.h>

#include <fstream>

#include "render_test_support.h"
#include "tests/support/files.h"

namespace relevo::render_test {
namespace {

struct StoredImage {
    int width = 0, height = 0, channels = 0;
    OIIO::TypeDesc format;
};

std::optional<StoredImage> readSpec(const std::filesystem::path& path) {
    auto input = OIIO::ImageInput::open(path.string());
    if (!input) return std::nullopt;
    const OIIO::ImageSpec& spec = input->spec();
    return StoredImage{spec.width, spec.height, spec.nchannels, spec.format};
}

int relevo(const std::string& arguments, std::string& output) {
    return runCommand(shellQuote(RELEVO_BINARY) + " " + arguments, output);
}

std::string lumpy() { return shellQuote((sourceDir() / "materials" / "lumpy.json").string()); }

// Pixels lighter than the dark background: something was drawn there.
int litPixels(const Image& image) {
    int lit = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) lit += image.at(x, y, 0) > 80;
    return lit;
}

TEST(CliRenderTest, RenderWritesAPngOfTheRequestedSize) {
    const auto dir = freshTempDir("cli_render");
    for (const char* variant : {"tess", "both"}) {
        const auto out = dir / (std::string(variant) + ".png");
        std::string output;
        ASSERT_EQ(relevo("render " + lumpy() + " -o " + shellQuote(out.string()) + " --variant " + variant +
                             " --size 96x40 --bake-size 32 --tess 8",
                         output),
                  0)
            << output;
        const auto spec = readSpec(out);
        ASSERT_TRUE(spec) << out << " does not read back";
        EXPECT_EQ(spec->width, 96);
        EXPECT_EQ(spec->height, 40);
        EXPECT_EQ(spec->format, OIIO::TypeDesc::UINT8);
        // Something was drawn: the surface is lighter than the dark background somewhere.
        std::string error;
        const auto image = readPng(out, error);
        ASSERT_TRUE(image) << error;
        EXPECT_GT(litPixels(*image), 96 * 40 / 20) << variant;
    }
}

// --mesh draws a triangle mesh instead of the surface; a preset's "mesh" setting does the same; a bad
// mesh is refused naming the file and the line, and POM with a mesh is a usage error.
TEST(CliRenderTest, RenderDrawsAMeshFromTheFlagOrThePresetsSetting) {
    const auto dir = freshTempDir("cli_mesh");
    const std::string box = shellQuote((sourceDir() / "materials" / "meshes" / "rounded_box.obj").string());
    std::string output;
    ASSERT_EQ(relevo("render " + lumpy() + " --mesh " + box + " --size 96x72 --tess 4 -o " + shellQuote((dir / "flag.png").string()), output), 0)
        << output;
    EXPECT_NE(output.find("mesh: "), std::string::npos) << output;  // the mesh program drew
    std::string error;
    auto image = readPng(dir / "flag.png", error);
    ASSERT_TRUE(image) << error;
    EXPECT_GT(litPixels(*image), 96 * 72 / 20);

    // The same mesh named by the preset's setting, relative to the preset's folder.
    std::filesystem::create_directories(dir / "meshes");
    std::filesystem::copy_file(sourceDir() / "materials" / "meshes" / "rounded_box.obj", dir / "meshes" / "box.obj");
    std::string preset = test::readBytes(sourceDir() / "materials" / "lumpy.json");
    preset.replace(preset.find("\"settings\": {"), 13, "\"settings\": {\"mesh\": \"meshes/box.obj\", ");
    std::ofstream(dir / "lumpy.json") << preset;
    ASSERT_EQ(relevo("render " + shellQuote((dir / "lumpy.json").string()) + " --size 96x72 --tess 4 -o " + shellQuote((dir / "setting.png").string()),
                     output),
              0)
        << output;
    auto fromSetting = readPng(dir / "setting.png", error);
    ASSERT_TRUE(fromSetting) << error;
    EXPECT_EQ(fromSetting->rgba, image->rgba);

    const std::string bad = (sourceDir() / "tests" / "hostile" / "meshes" / "index_out_of_range.obj").string();
    EXPECT_EQ(relevo("render " + lumpy() + " --mesh " + shellQuote(bad) + " -o " + shellQuote((dir / "bad.png").string()), output), 1);
    EXPECT_NE(output.find("index_out_of_range.obj:"), std::string::npos) << output;
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.png"));
    EXPECT_EQ(relevo("render " + lumpy() + " --mesh " + box + " --variant pom -o " + shellQuote((dir / "pom.png").string()), output), 2) << output;
}

TEST(CliRenderTest, BakeWrites16BitHeightAndNormalMapsOfTheRequestedSize) {
    const auto dir = freshTempDir("cli_bake");
    const auto height = dir / "height.png", normal = dir / "normal.png";
    std::string output;
    ASSERT_EQ(relevo("bake " + lumpy() + " -o " + shellQuote(height.string()) + " --normal " + shellQuote(normal.string()) +
                         " --size 48",
                     output),
              0)
        << output;
    EXPECT_NE(output.find("height range:"), std::string::npos) << output;
    const auto h = readSpec(height), n = readSpec(normal);
    ASSERT_TRUE(h && n) << output;
    EXPECT_EQ(h->width, 48);
    EXPECT_EQ(h->height, 48);
    EXPECT_EQ(h->channels, 1);
    EXPECT_EQ(h->format, OIIO::TypeDesc::UINT16);
    EXPECT_EQ(n->width, 48);
    EXPECT_EQ(n->height, 48);
    EXPECT_EQ(n->channels, 3);
    EXPECT_EQ(n->format, OIIO::TypeDesc::UINT16);
    // The height map spans its range: (h − hmin) / (hmax − hmin) reaches 0 and 1.
    auto input = OIIO::ImageInput::open(height.string());
    ASSERT_TRUE(input);
    std::vector<float> pixels(48 * 48);
    ASSERT_TRUE(input->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, pixels.data()));
    const auto [lo, hi] = std::minmax_element(pixels.begin(), pixels.end());
    EXPECT_NEAR(*lo, 0.0f, 1e-4f);
    EXPECT_NEAR(*hi, 1.0f, 1e-4f);
}

TEST(CliRenderTest, PrecomputedMapModeRendersFromHeightAndNormalMaps) {
    // The thesis's first method: bake maps, then render with the images as the displacement and normals.
    const auto dir = freshTempDir("cli_maps");
    const auto height = dir / "height.png", normal = dir / "normal.png", out = dir / "maps.png";
    std::string output;
    ASSERT_EQ(relevo("bake " + lumpy() + " -o " + shellQuote(height.string()) + " --normal " + shellQuote(normal.string()) +
                         " --size 64",
                     output),
              0)
        << output;
    ASSERT_EQ(relevo("render " + lumpy() + " -o " + shellQuote(out.string()) + " --height-map " + shellQuote(height.string()) +
                         " --normal-map " + shellQuote(normal.string()) + " --size 96x40 --bake-size 32 --tess 8",
                     output),
              0)
        << output;
    std::string error;
    const auto image = readPng(out, error);
    ASSERT_TRUE(image) << error;
    EXPECT_GT(litPixels(*image), 96 * 40 / 20);
    // A normal map that is not there is an error naming it, and no image is written.
    const auto missing = dir / "no-such-normals.png", notWritten = dir / "never.png";
    EXPECT_EQ(relevo("render " + lumpy() + " -o " + shellQuote(notWritten.string()) + " --height-map " +
                         shellQuote(height.string()) + " --normal-map " + shellQuote(missing.string()) + " --size 32x16 --bake-size 16",
                     output),
              1);
    EXPECT_NE(output.find(missing.string()), std::string::npos) << output;
    EXPECT_FALSE(std::filesystem::exists(notWritten));
}

}  // namespace
}  // namespace relevo::render_test
