// Image errors through the built `relevo`, as a user meets them (#18 round 2): only PNG, JPEG, TIFF,
// OpenEXR and Radiance HDR are read, by extension and signature; every image error is located at the
// node's path parameter (FILE:/nodes/N/params/path); the material's images are budgeted on their
// headers, a file counted once however many hard links name it; a bake with NaN or ±inf texels gives
// a warning and a finite height range, never a blank render. Nothing in tests/hostile changes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include "tests/support/files.h"
#include "tests/support/process.h"

namespace {

namespace fs = std::filesystem;

using CommandRun = relevo::test::CommandResult;
using relevo::test::shellQuote;

// Runs relevo in dir, so relative image paths and messages stay short.
CommandRun relevo(const fs::path& dir, const std::string& args) {
    return relevo::test::runShellIn(dir.string(), shellQuote(RELEVO_BINARY) + " " + args);
}

// Every file under dir and its bytes (not the tests' own sources): nothing may change, appear or go.
std::map<fs::path, std::string> snapshot(const fs::path& dir) {
    std::map<fs::path, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file() && e.path().extension() != ".cpp" && e.path().extension() != ".py" && e.path().extension() != ".txt")
            files[e.path()] = relevo::test::readBytes(e.path());
    return files;
}

fs::path scratchDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("relevo-image-errors-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

void expectLocatedError(const CommandRun& r, const std::string& expected) {
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << "expected «" << expected << "» in:\n" << r.out;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
}

const char* const kReads = "; it reads PNG (.png), JPEG (.jpg, .jpeg), TIFF (.tif, .tiff), OpenEXR (.exr), Radiance HDR (.hdr)";

// Each preset of the corpus (made by make_corpus.py) and the line it must print, pointer and all.
const std::map<std::string, std::string>& expectedLines() {
    static const std::map<std::string, std::string> lines = {
        {"image_png_named_tif.json", "/nodes/0/params/path: error: cannot read image 'images/png_named.tif': the file is PNG, not TIFF as its extension says (node 1)"},
        {"image_tif_named_png.json", "/nodes/0/params/path: error: cannot read image 'images/tif_named.png': the file is TIFF, not PNG as its extension says"},
        {"image_jpeg_named_png.json", "/nodes/0/params/path: error: cannot read image 'images/jpeg_named.png': the file is JPEG, not PNG as its extension says"},
        {"image_hdr_named_exr.json", "/nodes/0/params/path: error: cannot read image 'images/hdr_named.exr': the file is Radiance HDR, not OpenEXR as its extension says"},
        {"image_png_named_hdr.json", "/nodes/0/params/path: error: cannot read image 'images/png_named.hdr': the file is PNG, not Radiance HDR as its extension says"},
        {"image_png_without_extension_.json", std::string("/nodes/0/params/path: error: cannot read image 'images/png_without_extension': the file name has no extension") + kReads},
        {"image_dicom_dcm.json", std::string("/nodes/0/params/path: error: cannot read image 'images/dicom.dcm': '.dcm' is not an image format Relevo reads") + kReads},
        {"image_movie_mp4.json", "/nodes/0/params/path: error: cannot read image 'images/movie.mp4': '.mp4' is not an image format Relevo reads"},
        {"image_photo_heic.json", "/nodes/0/params/path: error: cannot read image 'images/photo.heic': '.heic' is not an image format Relevo reads"},
        {"image_volume_vdb.json", "/nodes/0/params/path: error: cannot read image 'images/volume.vdb': '.vdb' is not an image format Relevo reads"},
        {"image_camera_raw.json", "/nodes/0/params/path: error: cannot read image 'images/camera.raw': '.raw' is not an image format Relevo reads"},
        {"image_generated_nul.json", "/nodes/0/params/path: error: cannot read image 'images/generated.nul': '.nul' is not an image format Relevo reads"},
        {"image_zero_byte_png.json", "/nodes/0/params/path: error: cannot read image 'images/zero_byte.png': the file is empty"},
        {"image_text_named_tif.json", "/nodes/0/params/path: error: cannot read image 'images/text_named.tif': not a TIFF file (it does not start with the TIFF signature)"},
        {"image_missing_file.json", "/nodes/0/params/path: error: cannot read image 'images/does_not_exist.png': no such file"},
        {"image_budget_two_files.json",
         "/nodes/1/params/path: error: the images of this material decode to 2048 MiB in all (2 distinct files); the limit is "
         "1024 MiB; image 'images/budget_b.png' (16384×16384, 1 channel, 1024 MiB) takes it past the limit (node 3)"},
    };
    return lines;
}

// The CPU path (eval) gives exactly these lines. The format refusals come from one material with an
// image node per refused file (image_every_format_refusal.json): every one is reported, each at its
// own node's position, and the per-file presets of the corpus say the same.
TEST(ImageErrors, FormatRefusalsNameTheNodesPath) {
    const fs::path dir = RELEVO_HOSTILE_DIR;
    const auto before = snapshot(dir);
    const char* const files[] = {"png_named.tif", "tif_named.png", "jpeg_named.png", "hdr_named.exr", "png_named.hdr", "png_without_extension",
                                 "dicom.dcm", "movie.mp4", "photo.heic", "volume.vdb", "camera.raw", "generated.nul"};
    const std::string all = "image_every_format_refusal.json";
    const CommandRun r = relevo(dir, "eval " + all + " --at 0,0,0");
    for (std::size_t i = 0; i < std::size(files); ++i) {
        std::string stem = files[i];  // image_<stem>_<extension>.json, as make_corpus.py names them
        const std::size_t dot = stem.rfind('.');
        const std::string single = "image_" + (dot == std::string::npos ? stem + "_" : stem.replace(dot, 1, "_")) + ".json";
        SCOPED_TRACE(single);
        std::string line = expectedLines().at(single);
        // The same message, at the node's position in the combined file (node ids 10, 11, …).
        line.replace(0, line.find("/params"), "/nodes/" + std::to_string(i));
        if (const std::size_t node = line.rfind(" (node "); node != std::string::npos)
            line = line.substr(0, node) + " (node " + std::to_string(10 + i) + ")";
        expectLocatedError(r, all + ":" + line);
    }
    EXPECT_TRUE(snapshot(dir) == before) << "a file in tests/hostile changed";
}

// The others, one preset each: an empty or missing file, and the material's budget.
TEST(ImageErrors, FileAndBudgetRefusalsNameTheNodesPath) {
    const fs::path dir = RELEVO_HOSTILE_DIR;
    const auto before = snapshot(dir);
    for (const char* name : {"image_zero_byte_png.json", "image_missing_file.json", "image_budget_two_files.json"}) {
        SCOPED_TRACE(name);
        expectLocatedError(relevo(dir, std::string("eval ") + name + " --at 0,0,0"), name + (":" + expectedLines().at(name)));
    }
    EXPECT_TRUE(snapshot(dir) == before) << "a file in tests/hostile changed";
}

// The GPU commands (render, bake) load images through the renderer: the same lines, and no output.
TEST(ImageErrors, FormatAndBudgetRefusalsNameTheNodesPathOnTheGpu) {
    const fs::path dir = RELEVO_HOSTILE_DIR;
    const auto before = snapshot(dir);
    const fs::path scratch = scratchDir("gpu");
    for (const char* name : {"image_png_named_tif.json", "image_generated_nul.json", "image_budget_two_files.json"}) {
        SCOPED_TRACE(name);
        const std::string line = std::string(name) + ":" + expectedLines().at(name);
        const fs::path out = scratch / "out.png";
        expectLocatedError(relevo(dir, "render " + shellQuote(name) + " -o " + shellQuote(out.string()) + " --size 32x16 --bake-size 16"), line);
        expectLocatedError(relevo(dir, "bake " + shellQuote(name) + " -o " + shellQuote(out.string()) + " --size 16"), line);
        EXPECT_FALSE(fs::exists(out));
    }
    EXPECT_TRUE(fs::is_empty(scratch));
    fs::remove_all(scratch);
    EXPECT_TRUE(snapshot(dir) == before);
}

// Hard links (and symbolic links) of one file are one file: counted once against the budget and
// decoded once; two copies of it are two files and over the budget, refused before decoding.
TEST(ImageErrors, HardLinksOfOneFileCountOnceAgainstTheBudget) {
    const fs::path scratch = scratchDir("links");
    fs::copy_file(fs::path(RELEVO_HOSTILE_DIR) / "images" / "budget_a.png", scratch / "a.png");
    fs::create_hard_link(scratch / "a.png", scratch / "b.png");
    fs::create_symlink("a.png", scratch / "c.png");
    fs::copy_file(scratch / "a.png", scratch / "copy.png");
    auto presetOf = [&](const std::string& first, const std::string& second) {
        return std::string(R"({"format": "relevo-material", "version": 1, "nodes": [)") +
               R"({"id": 1, "type": "image_height", "params": {"path": ")" + first + R"("}},)" +
               R"({"id": 3, "type": "image_height", "params": {"path": ")" + second + R"("}},)" +
               R"({"id": 4, "type": "add"}, {"id": 2, "type": "output"}], "links": [)" +
               R"({"from": {"node": 1, "pin": "out"}, "to": {"node": 4, "pin": "a"}},)" +
               R"({"from": {"node": 3, "pin": "out"}, "to": {"node": 4, "pin": "b"}},)" +
               R"({"from": {"node": 4, "pin": "out"}, "to": {"node": 2, "pin": "displacement"}}]})";
    };
    relevo::test::writeBytes(scratch / "links.json", presetOf("a.png", "b.png"));
    relevo::test::writeBytes(scratch / "symlink.json", presetOf("a.png", "c.png"));
    relevo::test::writeBytes(scratch / "copies.json", presetOf("a.png", "copy.png"));
    const auto before = snapshot(scratch);
    for (const char* command : {"eval %s --at 0,0,0", "render %s -o out.png --size 32x16 --bake-size 16"}) {
        auto run = [&](const char* preset) {
            char args[128];
            std::snprintf(args, sizeof args, command, preset);
            return relevo(scratch, args);
        };
        SCOPED_TRACE(command);
        for (const char* preset : {"links.json", "symlink.json"}) {
            SCOPED_TRACE(preset);
            // 1 GiB in all: within the budget, so the (short) pixels are read, once, and fail for both nodes.
            const CommandRun r = run(preset);
            const std::string second = preset == std::string("links.json") ? "b.png" : "c.png";
            expectLocatedError(r, std::string(preset) + ":/nodes/0/params/path: error: cannot read the pixels of image 'a.png'");
            expectLocatedError(r, std::string(preset) + ":/nodes/1/params/path: error: image '" + second +
                                      "' is the same file as 'a.png': cannot read the pixels of image 'a.png'");
            EXPECT_EQ(r.out.find("the limit is 1024 MiB"), std::string::npos) << r.out;
        }
        expectLocatedError(run("copies.json"), "copies.json:/nodes/1/params/path: error: the images of this material decode to "
                                               "2048 MiB in all (2 distinct files)");
    }
    EXPECT_TRUE(snapshot(scratch) == before) << "a refused command wrote or changed a file";
    fs::remove_all(scratch);
}

// "height range: LO HI" from relevo bake's output, as numbers (NaN when missing).
std::array<double, 2> heightRange(const std::string& out) {
    const std::size_t at = out.find("height range: ");
    if (at == std::string::npos) return {NAN, NAN};
    std::istringstream in(out.substr(at + 14));
    std::string lo, hi;
    in >> lo >> hi;
    return {std::strtod(lo.c_str(), nullptr), std::strtod(hi.c_str(), nullptr)};
}

// 0 / 0 and 1 / 0 in one column of the bake: a warning that counts the texels and says where, a
// range of the finite heights, the maps written and the render drawn; exit 0.
struct BakeCase {
    const char* preset;
    const char* warning;
    std::array<double, 2> range;  // of the finite heights: 0/0 is 1 elsewhere, 1/x spans ±1/0.125
};

class NonFiniteBake : public ::testing::TestWithParam<BakeCase> {};

TEST_P(NonFiniteBake, GivesAWarningAndAFiniteRange) {
    const BakeCase c = GetParam();
    const fs::path dir = fs::path(RELEVO_HOSTILE_DIR) / "bake";
    const auto before = snapshot(dir);
    const fs::path scratch = scratchDir(std::string("bake-") + c.preset);
    const fs::path height = scratch / "height.png", normal = scratch / "normal.png", render = scratch / "render.png";
    const CommandRun bake = relevo(dir, std::string("bake ") + c.preset + " -o " + shellQuote(height.string()) + " --normal " +
                                            shellQuote(normal.string()) + " --size 16");
    EXPECT_EQ(bake.exitCode, 0) << bake.out;
    EXPECT_NE(bake.out.find(std::string(c.preset) + ": " + c.warning), std::string::npos) << bake.out;
    EXPECT_NE(bake.out.find("texels, the first at uv (0.53125, 0.96875)"), std::string::npos) << bake.out;
    EXPECT_EQ(heightRange(bake.out), c.range) << bake.out;
    EXPECT_TRUE(fs::exists(height) && fs::exists(normal));
    const CommandRun draw =
        relevo(dir, std::string("render ") + c.preset + " -o " + shellQuote(render.string()) + " --size 64x32 --bake-size 16");
    EXPECT_EQ(draw.exitCode, 0) << draw.out;
    EXPECT_NE(draw.out.find(c.warning), std::string::npos) << draw.out;
    EXPECT_TRUE(fs::exists(render));
    fs::remove_all(scratch);
    EXPECT_TRUE(snapshot(dir) == before);
}

INSTANTIATE_TEST_SUITE_P(ImageErrors, NonFiniteBake,
                         ::testing::Values(BakeCase{"nan_divide.json", "warning: the bake has 16 NaN and 0 infinite heights", {1.0, 1.0}},
                                           BakeCase{"inf_divide.json", "warning: the bake has 0 NaN and 16 infinite heights", {-8.0, 8.0}}));

}  // namespace
