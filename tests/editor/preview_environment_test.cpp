// The preview's environment light under Xvfb, driven by a script: on by default with the shipped
// map, off through the script's field, a missing map reported while the light alone draws, and the
// map as the background.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/image/oiio_image_loader.h"
#include "tests/support/process.h"
#include "tests/support/status.h"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace relevo;

json act(const std::string& name, json fields = json::object()) {
    fields["action"] = name;
    return fields;
}

ImagePixels loadPng(const std::string& file) {
    OiioImageLoader loader;
    auto image = loader.load(file);
    EXPECT_TRUE(relevo::test::succeeded(image));
    return image ? (*image)->pixels() : ImagePixels{};
}

// Mean of the RGB channels over the image, in 1/255 units; with corners, over the four 8 × 8 corners only.
double meanRgb(const ImagePixels& img, bool corners = false) {
    double sum = 0;
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const bool corner = (x < 8 || x >= img.width - 8) && (y < 8 || y >= img.height - 8);
            if (corners && !corner) continue;
            const float* p = &img.data[(std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * std::size_t(img.channels)];
            sum += (p[0] + p[1] + p[2]) / 3.0 * 255.0;
            ++n;
        }
    return n ? sum / n : 0.0;
}

TEST(PreviewEnvironment, TheScriptTurnsItOffReportsABadMapAndShowsTheBackground) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run through with_xvfb.sh";
    const fs::path dir = fs::temp_directory_path() / ("relevo-editor-env-test-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    auto at = [&](const std::string& name) { return (dir / name).string(); };
    const std::string shipped = std::string(RELEVO_SOURCE_DIR) + "/materials/environments/default.hdr";
    json s = json::array();
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_environment", true}, {"environment_error", ""}}));  // the shipped map, by default
    s.push_back(act("save_preview", {{"path", at("lit.png")}}));
    s.push_back(act("preview", {{"environment", false}}));
    s.push_back(act("frames", {{"count", 2}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_environment", false}}));
    s.push_back(act("save_preview", {{"path", at("off.png")}}));
    s.push_back(act("preview", {{"environment", true}, {"environment_path", at("missing.hdr")}}));
    s.push_back(act("frames", {{"count", 2}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_environment", false}, {"environment_error", at("missing.hdr")}}));
    s.push_back(act("save_preview", {{"path", at("bad.png")}}));
    s.push_back(act("screenshot", {{"path", at("bad_window.png")}}));
    s.push_back(act("preview", {{"environment_path", shipped}, {"background", true}, {"environment_strength", 0.8},
                                {"environment_rotation", 90.0}}));
    s.push_back(act("frames", {{"count", 2}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_environment", true}, {"environment_error", ""}}));
    s.push_back(act("save_preview", {{"path", at("background.png")}}));
    s.push_back(act("screenshot", {{"path", at("window.png")}}));
    std::ofstream(at("script.json")) << s.dump(1);
    const relevo::test::CommandResult r = relevo::test::runShell(std::string(RELEVO_BINARY) + " edit " + RELEVO_SOURCE_DIR +
                                                                 "/materials/marble.json --script " + at("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const ImagePixels lit = loadPng(at("lit.png")), off = loadPng(at("off.png")), bad = loadPng(at("bad.png")), back = loadPng(at("background.png"));
    ASSERT_EQ(lit.width, off.width);
    // The environment adds light: the lit image is brighter; the missing map draws what "off" draws.
    EXPECT_GT(meanRgb(lit), meanRgb(off) + 3.0) << "lit " << meanRgb(lit) << ", off " << meanRgb(off);
    EXPECT_NEAR(meanRgb(bad), meanRgb(off), 0.5);
    // The background replaces the dark clear colour (about 24/255) in the corners: the preview looks
    // down at the map's ground (about 0.2 · 0.8 there, 41/255).
    EXPECT_LT(meanRgb(lit, true), 40.0);
    EXPECT_GT(meanRgb(back, true), meanRgb(lit, true) + 10.0) << "no environment behind the object";
    if (!HasFailure()) fs::remove_all(dir);
}

// Mean of one channel over the image, in 1/255 units.
double meanChannel(const ImagePixels& img, int channel) {
    double sum = 0;
    for (std::size_t i = std::size_t(channel); i < img.data.size(); i += std::size_t(img.channels)) sum += img.data[i] * 255.0;
    return img.data.empty() ? 0.0 : sum / double(img.data.size() / std::size_t(img.channels));
}

// A map saved again by another program reaches the preview (the panel looks at its file twice a
// second, as at the graph's images).
TEST(PreviewEnvironment, AMapChangedOnDiskIsReadAgain) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run through with_xvfb.sh";
    const fs::path dir = fs::temp_directory_path() / ("relevo-editor-env-change-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    auto at = [&](const std::string& name) { return (dir / name).string(); };
    auto flat = [](float r, float g, float b) {
        ImagePixels p{16, 8, 3, {}};
        for (int i = 0; i < 16 * 8; ++i) p.data.insert(p.data.end(), {r, g, b});
        return p;
    };
    ASSERT_TRUE(relevo::test::succeeded(writeImage(at("red.exr"), flat(0.8f, 0.0f, 0.0f), 32)));
    ASSERT_TRUE(relevo::test::succeeded(writeImage(at("blue.exr"), flat(0.0f, 0.0f, 0.8f), 32)));
    fs::copy_file(at("red.exr"), at("sky.exr"));
    json s = json::array();
    s.push_back(act("preview", {{"environment_path", at("sky.exr")}}));
    s.push_back(act("frames", {{"count", 2}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_environment", true}}));
    s.push_back(act("save_preview", {{"path", at("red.png")}}));
    s.push_back(act("copy_file", {{"from", at("blue.exr")}, {"to", at("sky.exr")}}));
    s.push_back(act("frames", {{"count", 150}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", at("blue.png")}}));
    std::ofstream(at("script.json")) << s.dump(1);
    const relevo::test::CommandResult r = relevo::test::runShell(std::string(RELEVO_BINARY) + " edit " + RELEVO_SOURCE_DIR +
                                                                 "/materials/marble.json --script " + at("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const ImagePixels red = loadPng(at("red.png")), blue = loadPng(at("blue.png"));
    EXPECT_GT(meanChannel(blue, 2) - meanChannel(blue, 0), meanChannel(red, 2) - meanChannel(red, 0) + 10.0)
        << "the map saved again did not reach the preview";
    if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
