// Image loading for one material (#18 round 2): documented formats by case-insensitive extension,
// non-finite pixels as 0 in every float format, one decode and one texture per file however many
// nodes and hard links name it, the budget checked before any decode, textures larger than the
// driver allows refused (a faked small GL_MAX_TEXTURE_SIZE), and non-finite bake texels repaired.
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <limits>

#include "app/image/oiio_image_loader.h"
#include "core/graph_builder.h"
#include "core/material_images.h"
#include "render_test_support.h"
#include "tests/support/files.h"
#include "tests/support/status.h"

namespace relevo::render_test {
namespace {

namespace fs = std::filesystem;

// An OiioImageLoader that counts what it decodes.
class CountingLoader : public ImageLoader {
public:
    Result<std::shared_ptr<const ImageSampler>> load(const std::string& path) override {
        ++loads;
        return inner.load(path);
    }
    Result<ImageHeader> inspect(const std::string& path) override { return inner.inspect(path); }
    OiioImageLoader inner;
    int loads = 0;
};

// n image nodes reading paths[i], summed into the output.
Graph imageGraph(const std::vector<std::string>& paths) {
    Graph g;
    GraphBuilder b(g);
    NodeId sum = -1;
    for (const std::string& path : paths) {
        const NodeId image = b.add("image_height");
        b.set(image, "path", ParamValue::makeString(path));
        if (sum < 0) {
            sum = image;
            continue;
        }
        const NodeId add = b.add("add");
        b.link(sum, "out", add, "a");
        b.link(image, "out", add, "b");
        sum = add;
    }
    b.link(sum, "out", b.add("output"), "displacement");
    return g;
}

std::string pointerOf(const Graph& g, NodeId id) { return imagePathPointer(g, id); }

TEST(ImageFormats, DocumentedExtensionsInAnyCaseAreRead) {
    relevo::test::TempDir dir;
    const ImagePixels pixels = testImage(4, 3, 3, 2);  // three channels: Radiance HDR has no other layout
    for (const char* name : {"a.png", "b.PNG", "c.jpg", "d.JPEG", "e.tif", "f.TIFF", "g.exr", "h.hdr"}) {
        SCOPED_TRACE(name);
        // Written under a lower-case name (the writer picks by extension), read under the given one.
        std::string lower = name;
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        ASSERT_TRUE(relevo::test::succeeded(writeImage((dir.path() / ("w-" + lower)).string(), pixels, 8)));
        fs::rename(dir.path() / ("w-" + lower), dir.path() / name);
        OiioImageLoader loader;
        auto image = loader.load((dir.path() / name).string());
        ASSERT_TRUE(relevo::test::succeeded(image));
        EXPECT_EQ((*image)->pixels().width, 4);
        EXPECT_EQ((*image)->pixels().height, 3);
    }
}

// Every pixel format a file can hold reads back as its values in [0, 1], scanline and tiled, and a
// second channel (alpha to PNG and TIFF) is data, not multiplied into the first: the loader reads the
// file's own format and converts it itself (OIIO's converting read allocates 64 MiB a call), so each
// format and layout is checked against what was written.
TEST(ImageFormats, EveryPixelFormatReadsBackItsValues) {
    relevo::test::TempDir dir;
    const int width = 37, height = 21, channels = 2;  // tiles of 16 do not divide it
    std::vector<float> values(static_cast<std::size_t>(width) * height * channels);
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>((i * 7919) % 256) / 255.0f;
    struct Case {
        const char* name;
        OIIO::TypeDesc type;
        bool tiled;
        float tolerance;
    };
    for (const Case& c : {Case{"u8.png", OIIO::TypeDesc::UINT8, false, 0.5f / 255}, Case{"u16.png", OIIO::TypeDesc::UINT16, false, 1e-4f},
                          Case{"u8.tif", OIIO::TypeDesc::UINT8, false, 0.5f / 255}, Case{"u16-tiled.tif", OIIO::TypeDesc::UINT16, true, 1e-4f},
                          Case{"float-tiled.tif", OIIO::TypeDesc::FLOAT, true, 0.0f}, Case{"half.exr", OIIO::TypeDesc::HALF, false, 1e-3f},
                          Case{"float-tiled.exr", OIIO::TypeDesc::FLOAT, true, 0.0f}}) {
        SCOPED_TRACE(c.name);
        const std::string path = (dir.path() / c.name).string();
        auto out = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(out);
        OIIO::ImageSpec spec(width, height, channels, c.type);
        if (c.tiled) spec.tile_width = spec.tile_height = 16;
        spec.attribute("oiio:UnassociatedAlpha", 1);  // the second channel is data: written as it is
        ASSERT_TRUE(out->open(path, spec));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
        ASSERT_TRUE(out->close());
        OiioImageLoader loader;
        auto image = loader.load(path);
        ASSERT_TRUE(relevo::test::succeeded(image));
        const ImagePixels& read = (*image)->pixels();
        ASSERT_EQ(read.width, width);
        ASSERT_EQ(read.height, height);
        ASSERT_EQ(read.channels, channels);
        ASSERT_EQ(read.data.size(), values.size());
        for (std::size_t i = 0; i < values.size(); ++i) ASSERT_NEAR(read.data[i], values[i], c.tolerance) << "value " << i;
    }
}

// EXR (half and float) and float TIFF hold NaN and ±inf; the decoded image holds 0 there.
TEST(ImageFormats, NonFinitePixelsBecomeZeroInEveryFloatFormat) {
    relevo::test::TempDir dir;
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<float> values = {0.25f, nan, inf, -inf};
    for (const auto& [name, type] : {std::pair{"half.exr", OIIO::TypeDesc::HALF}, std::pair{"float.exr", OIIO::TypeDesc::FLOAT},
                                     std::pair{"float.tif", OIIO::TypeDesc::FLOAT}}) {
        SCOPED_TRACE(name);
        const std::string path = (dir.path() / name).string();
        auto out = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(path, OIIO::ImageSpec(4, 1, 1, type)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
        ASSERT_TRUE(out->close());
        OiioImageLoader loader;
        auto image = loader.load(path);
        ASSERT_TRUE(relevo::test::succeeded(image));
        EXPECT_EQ((*image)->pixels().data, (std::vector<float>{0.25f, 0.0f, 0.0f, 0.0f}));
    }
}

class MaterialImagesTest : public RenderTest {};

// Four nodes, three names of one file (two hard links, one symbolic link): one decode, one texture,
// counted once; two copies are two files, over a budget of one, refused with nothing decoded.
TEST_F(MaterialImagesTest, HardLinksDecodeOnceAndShareOneTexture) {
    relevo::test::TempDir dir;
    std::string error;
    ASSERT_TRUE(relevo::test::succeeded(writeImage((dir.path() / "a.png").string(), testImage(8, 8, 1, 3), 8)));
    fs::create_hard_link(dir.path() / "a.png", dir.path() / "b.png");
    fs::create_hard_link(dir.path() / "a.png", dir.path() / "c.png");
    fs::create_symlink("a.png", dir.path() / "d.png");
    fs::copy_file(dir.path() / "a.png", dir.path() / "copy.png");
    const std::size_t oneFile = 8 * 8 * 1 * sizeof(float);

    const Graph links = imageGraph({"a.png", "b.png", "c.png", "d.png"});
    CountingLoader loader;
    Diagnostics diagnostics;
    const MaterialImages loaded = loadMaterialImages(links, imageNodes(links), &loader, dir.path().string(), diagnostics,
                                                     MaterialImageLimits{oneFile, 0, {}});
    ASSERT_TRUE(loaded.ok) << (diagnostics.empty() ? "" : formatDiagnostic(diagnostics.front()));
    EXPECT_EQ(loaded.decodedBytes, oneFile);
    EXPECT_EQ(loader.loads, 1);
    ASSERT_EQ(loaded.byNode.size(), 4u);
    for (const auto& [node, image] : loaded.byNode) EXPECT_EQ(image, loaded.byNode.begin()->second);

    // The renderer: one texture for the four nodes, and the GPU samples what the CPU does.
    MaterialRenderer renderer(&loader, dir.path().string(), maxTessLevel());
    ASSERT_TRUE(renderer.setGraph(links, diagnostics));
    EXPECT_EQ(renderer.imageTextureCount(), 1u);
    auto evaluator = Evaluator::create(links, diagnostics, &loader, dir.path().string());
    ASSERT_TRUE(evaluator);
    const std::vector<SurfacePoint> points = randomPoints(16, 1.0, 7);
    auto gpu = renderer.evaluate(points, std::nullopt, diagnostics);
    ASSERT_TRUE(gpu);
    for (std::size_t i = 0; i < points.size(); ++i) EXPECT_NEAR((*gpu)[i][0], evaluator->evaluate(points[i]).displacement, 4e-4);  // gpu_eval_test: 1e-4 per image

    const Graph copies = imageGraph({"a.png", "copy.png"});
    CountingLoader fresh;
    Diagnostics refused;
    const MaterialImages over = loadMaterialImages(copies, imageNodes(copies), &fresh, dir.path().string(), refused,
                                                   MaterialImageLimits{oneFile, 0, {}});
    EXPECT_FALSE(over.ok);
    EXPECT_EQ(fresh.loads, 0) << "nothing is decoded when the headers are over the budget";
    ASSERT_EQ(refused.size(), 1u);
    EXPECT_EQ(refused[0].pointer, pointerOf(copies, copies.nodes[1].id));
    EXPECT_NE(refused[0].message.find("(2 distinct files)"), std::string::npos) << refused[0].message;
}

// A faked GL_MAX_TEXTURE_SIZE of 32: a 64 × 32 image is refused at its node before decoding (it would
// sample as 0 on the GPU), a 32 × 32 one is drawn.
TEST_F(MaterialImagesTest, TexturesLargerThanTheGpuAllowsAreRefused) {
    relevo::test::TempDir dir;
    std::string error;
    ASSERT_TRUE(relevo::test::succeeded(writeImage((dir.path() / "wide.png").string(), testImage(64, 32, 1, 4), 8)));
    ASSERT_TRUE(relevo::test::succeeded(writeImage((dir.path() / "fits.png").string(), testImage(32, 32, 1, 5), 8)));
    CountingLoader loader;
    MaterialRenderer renderer(&loader, dir.path().string(), maxTessLevel());
    EXPECT_GE(renderer.maxTextureSize(), 16384);  // GL 4.5's minimum
    renderer.setMaxTextureSize(32);
    const Graph wide = imageGraph({"fits.png", "wide.png"});
    Diagnostics diagnostics;
    EXPECT_FALSE(renderer.setGraph(wide, diagnostics));
    EXPECT_EQ(loader.loads, 0);
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].pointer, "/nodes/1/params/path");
    EXPECT_EQ(diagnostics[0].message, "image '" + (dir.path() / "wide.png").string() +
                                          "' is 64×32; the limit is 32 on a side (GL_MAX_TEXTURE_SIZE of this GPU)");
    diagnostics.clear();
    EXPECT_TRUE(renderer.setGraph(imageGraph({"fits.png"}), diagnostics));
    EXPECT_EQ(renderer.imageTextureCount(), 1u);
}

// The bake's repair of NaN and ±inf texels, on a made-up 2 × 2 bake.
TEST(BakeRepair, NonFiniteTexelsGetTheFiniteRangeAndAWarning) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    BakedMaps maps;
    maps.size = 2;
    maps.heightNormal = {0.5f, 0, 0, 1, nan, 0, 0, 1, inf, nan, 0, 1, -2.0f, 0, 0, 1};
    Diagnostics diagnostics;
    ASSERT_TRUE(repairNonFiniteTexels(maps, diagnostics));
    EXPECT_EQ(maps.hmin, -2.0);
    EXPECT_EQ(maps.hmax, 0.5);
    EXPECT_EQ(maps.heightNormal, (std::vector<float>{0.5f, 0, 0, 1, 0.0f, 0, 0, 1, 0.5f, 0, 0, 1, -2.0f, 0, 0, 1}));
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].severity, Severity::Warning);
    EXPECT_NE(diagnostics[0].message.find("1 NaN and 1 infinite heights and 1 non-finite normals among 4 texels, the first at "
                                          "uv (0.75, 0.75)"),
              std::string::npos)
        << diagnostics[0].message;

    BakedMaps nothing;
    nothing.size = 1;
    nothing.heightNormal = {nan, 0, 0, 1};
    diagnostics.clear();
    EXPECT_FALSE(repairNonFiniteTexels(nothing, diagnostics));
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].severity, Severity::Error);
}

}  // namespace
}  // namespace relevo::render_test
