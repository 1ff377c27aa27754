// The process's decoded-image cache (app/image/image_cache.h): loaders share one decode of a file, a
// file changed on disk is decoded again, and the cache stays within its byte budget (least recently
// used dropped first).
#include <gtest/gtest.h>

#include <filesystem>

#include "app/image/image_cache.h"
#include "app/image/oiio_image_loader.h"
#include "tests/support/files.h"
#include "tests/support/status.h"

namespace relevo {
namespace {

namespace fs = std::filesystem;

// w×h single-channel pixels, all `value`.
ImagePixels flat(int w, int h, float value) {
    ImagePixels p{w, h, 1, {}};
    p.data.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), value);
    return p;
}

std::string writePng(const fs::path& path, const ImagePixels& pixels) {
    EXPECT_TRUE(test::succeeded(writeImage(path.string(), pixels, 8)));
    return path.string();
}

TEST(ImageCache, LoadersSharingACacheDecodeAFileOnce) {
    test::TempDir dir;
    const std::string path = writePng(dir.path() / "a.png", flat(8, 8, 0.5f));
    ImageCache cache(1 << 20);
    OiioImageLoader first(cache), second(cache);
    const auto a = first.load(path);
    ASSERT_TRUE(test::succeeded(a));
    const auto b = second.load(path);
    ASSERT_TRUE(test::succeeded(b));
    EXPECT_EQ(a->get(), b->get());  // the same decoded image, not a second decode
    EXPECT_EQ(cache.size(), 1u);
    EXPECT_EQ(cache.bytes(), 8u * 8u * sizeof(float));
}

TEST(ImageCache, AFileChangedOnDiskIsDecodedAgain) {
    test::TempDir dir;
    const fs::path path = dir.path() / "height.png";
    writePng(path, flat(4, 4, 0.0f));
    ImageCache cache(1 << 20);
    OiioImageLoader loader(cache);
    const auto before = loader.load(path.string());
    ASSERT_TRUE(test::succeeded(before));
    EXPECT_NEAR((*before)->pixels().data[0], 0.0f, 1e-6);
    const std::string keyBefore = ImageCache::fileKey(path.string());
    // A new version: other pixels and size, and a later modification time for certain.
    writePng(path, flat(6, 6, 1.0f));
    fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(2));
    EXPECT_NE(ImageCache::fileKey(path.string()), keyBefore);
    const auto after = loader.load(path.string());
    ASSERT_TRUE(test::succeeded(after));
    EXPECT_EQ((*after)->pixels().width, 6);
    EXPECT_NEAR((*after)->pixels().data[0], 1.0f, 1e-6);
    const auto header = loader.inspect(path.string());
    ASSERT_TRUE(test::succeeded(header));
    EXPECT_EQ(header->width, 6);
}

TEST(ImageCache, StaysWithinItsBudgetDroppingTheLeastRecentlyUsed) {
    const std::size_t one = 16 * 16 * sizeof(float);
    ImageCache cache(3 * one);
    auto image = [](float v) { return std::make_shared<const ImageSampler>(flat(16, 16, v)); };
    cache.insert("a", image(0.1f));
    cache.insert("b", image(0.2f));
    cache.insert("c", image(0.3f));
    EXPECT_EQ(cache.bytes(), 3 * one);
    ASSERT_TRUE(cache.find("a"));  // a is now the most recently used: b goes first
    cache.insert("d", image(0.4f));
    EXPECT_EQ(cache.size(), 3u);
    EXPECT_LE(cache.bytes(), cache.budget());
    EXPECT_TRUE(cache.find("a"));
    EXPECT_FALSE(cache.find("b"));
    EXPECT_TRUE(cache.find("c"));
    EXPECT_TRUE(cache.find("d"));
    // An image larger than the whole budget is not kept (and evicts nothing).
    cache.insert("huge", std::make_shared<const ImageSampler>(flat(64, 64, 1.0f)));
    EXPECT_FALSE(cache.find("huge"));
    EXPECT_EQ(cache.size(), 3u);
    // Replacing an entry counts its bytes once.
    cache.insert("c", image(0.5f));
    EXPECT_EQ(cache.bytes(), 3 * one);
}

TEST(ImageCache, TheKeyFollowsLinksAndIsEmptyForMissingFiles) {
    test::TempDir dir;
    const std::string path = writePng(dir.path() / "a.png", flat(2, 2, 0.5f));
    std::error_code ec;
    fs::create_hard_link(path, dir.path() / "hard.png", ec);
    ASSERT_FALSE(ec) << ec.message();
    fs::create_symlink(path, dir.path() / "soft.png", ec);
    ASSERT_FALSE(ec) << ec.message();
    EXPECT_EQ(ImageCache::fileKey((dir.path() / "hard.png").string()), ImageCache::fileKey(path));
    EXPECT_EQ(ImageCache::fileKey((dir.path() / "soft.png").string()), ImageCache::fileKey(path));
    EXPECT_EQ(ImageCache::fileKey((dir.path() / "missing.png").string()), "");
}

}  // namespace
}  // namespace relevo
