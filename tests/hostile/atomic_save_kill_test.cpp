// Crash-safe saving, proven: a process saving large presets is SIGKILLed at random moments (both
// savePresetFile in a forked child and the `relevo format` command), and after every kill the target
// is byte for byte the complete old or the complete new version. A full disk (RLIMIT_FSIZE with
// SIGXFSZ ignored, so write() fails with EFBIG) leaves the old file intact and is reported.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <thread>

#include "core/limits.h"
#include "core/preset.h"
#include "tests/support/files.h"
#include "tests/support/status.h"

namespace relevo {
namespace {

namespace fs = std::filesystem;



// A preset near the node limit (a few hundred KiB canonical); variant changes every value.
Preset bigPreset(int variant) {
    std::ostringstream j;
    j << "{\"format\": \"relevo-material\", \"version\": 1, \"description\": \"variant " << variant << "\", \"nodes\": [";
    const int n = static_cast<int>(limits::kNodes) - 1;
    for (int i = 1; i <= n; ++i) j << "{\"id\": " << i << ", \"type\": \"constant\", \"params\": {\"value\": " << (i * 0.001 + variant) << "}}, ";
    j << "{\"id\": " << n + 1 << ", \"type\": \"output\"}], \"links\": [{\"from\": {\"node\": 1, \"pin\": \"out\"}, \"to\": {\"node\": "
      << n + 1 << ", \"pin\": \"displacement\"}}]}";
    PresetLoad load = parsePreset(j.str(), "big.json");
    EXPECT_TRUE(load.preset.has_value());
    return *load.preset;
}

fs::path scratchDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("relevo-save-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

// Temporary files a killed saver could not remove (".NAME.tmp-XXXXXX"); removed, and counted.
int removeLeftoverTemps(const fs::path& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp") != std::string::npos) {
            fs::remove(e.path());
            ++n;
        }
    return n;
}

void killAt(pid_t child, std::chrono::microseconds delay) {
    std::this_thread::sleep_for(delay);
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
}

TEST(CrashSafeSave, SigkillDuringSavePresetFileLeavesOldOrNew) {
    const fs::path dir = scratchDir("kill");
    const fs::path target = dir / "material.json";
    const Preset a = bigPreset(1), b = bigPreset(2);
    const std::string oldText = serializePreset(a), newText = serializePreset(b);
    ASSERT_NE(oldText, newText);
    // Kills spread over about three saves' time (a sanitizer build saves several times slower).
    const auto start = std::chrono::steady_clock::now();
    ASSERT_TRUE(relevo::test::succeeded(savePresetFile(b, (dir / "timing.json").string())));
    const auto saveTime = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start);
    const int range = std::max(2'000, static_cast<int>(saveTime.count() * 3));
    std::mt19937 random(20240613);
    int sawOld = 0, sawNew = 0;
    for (int i = 0; i < 30; ++i) {
        ASSERT_TRUE(relevo::test::succeeded(savePresetFile(a, target.string())));
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            for (;;) (void)savePresetFile(b, target.string());
        }
        killAt(child, std::chrono::microseconds(std::uniform_int_distribution<int>(0, range)(random)));
        const std::string now = relevo::test::readBytes(target);
        ASSERT_TRUE(now == oldText || now == newText) << "iteration " << i << ": target is neither version (" << now.size() << " bytes)";
        (now == oldText ? sawOld : sawNew)++;
        ASSERT_TRUE(parsePreset(now, target.string()).preset.has_value());
        EXPECT_LE(removeLeftoverTemps(dir), 1);
    }
    // The kills must have landed on both sides of the rename at least once for the test to mean much.
    std::cout << "[          ] a save takes " << saveTime.count() / 1000 << " ms; after 30 kills: old " << sawOld << ", new " << sawNew << "\n";
    EXPECT_GT(sawNew, 0);
    fs::remove_all(dir);
}

TEST(CrashSafeSave, SigkillDuringRelevoFormatLeavesOldOrNew) {
    const fs::path dir = scratchDir("kill-cli");
    const fs::path target = dir / "material.json", source = dir / "source.json";
    const std::string oldText = serializePreset(bigPreset(1)), newText = serializePreset(bigPreset(2));
    relevo::test::writeBytes(source, newText);
    // One uninterrupted run first: its duration spreads the kills over start-up, parsing and saving.
    const auto start = std::chrono::steady_clock::now();
    const pid_t first = ::fork();
    ASSERT_GE(first, 0);
    if (first == 0) {
        ::execl(RELEVO_BINARY, RELEVO_BINARY, "format", source.c_str(), "-o", (dir / "timing.json").c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    int firstStatus = 0;
    ::waitpid(first, &firstStatus, 0);
    ASSERT_TRUE(WIFEXITED(firstStatus) && WEXITSTATUS(firstStatus) == 0);
    const auto runTime = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start);
    std::mt19937 random(7);
    int sawOld = 0, sawNew = 0;
    for (int i = 0; i < 20; ++i) {
        relevo::test::writeBytes(target, oldText);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            ::execl(RELEVO_BINARY, RELEVO_BINARY, "format", source.c_str(), "-o", target.c_str(), static_cast<char*>(nullptr));
            ::_exit(127);
        }
        const auto range = static_cast<int>(runTime.count() * 6 / 5);
        killAt(child, std::chrono::microseconds(std::uniform_int_distribution<int>(0, range)(random)));
        const std::string now = relevo::test::readBytes(target);
        ASSERT_TRUE(now == oldText || now == newText) << "iteration " << i << ": target is neither version";
        (now == oldText ? sawOld : sawNew)++;
        EXPECT_LE(removeLeftoverTemps(dir), 1);
    }
    std::cout << "[          ] relevo format runs " << runTime.count() / 1000 << " ms; after 20 kills: old " << sawOld
              << ", new " << sawNew << "\n";
    EXPECT_EQ(relevo::test::readBytes(source), newText);
    fs::remove_all(dir);
}

// Runs f in a child whose files may not grow beyond limitBytes (write() then fails with EFBIG).
template <typename F>
int inChildWithFileSizeLimit(rlim_t limitBytes, F f) {
    const pid_t child = ::fork();
    if (child == 0) {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{limitBytes, limitBytes};
        if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(120);
        ::_exit(f());
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(CrashSafeSave, FullDiskLeavesOldFileAndReportsError) {
    const fs::path dir = scratchDir("full");
    const fs::path target = dir / "material.json";
    const Preset a = bigPreset(1), b = bigPreset(2);
    const std::string oldText = serializePreset(a);
    relevo::test::writeBytes(target, oldText);
    const fs::path errorFile = dir / "error.txt";
    const int code = inChildWithFileSizeLimit(64 * 1024, [&] {
        const Status saved = savePresetFile(b, target.string());
        if (saved) return 3;
        FILE* f = std::fopen(errorFile.c_str(), "w");  // a few bytes: under the limit
        std::fputs(saved.error().message.c_str(), f);
        std::fclose(f);
        return saved.error().code == ErrorCode::FileIo ? 0 : 4;
    });
    ASSERT_EQ(code, 0) << "the save must fail, with ErrorCode::FileIo";
    const std::string error = relevo::test::readBytes(errorFile);
    EXPECT_NE(error.find(target.string()), std::string::npos) << error;
    EXPECT_NE(error.find("File too large"), std::string::npos) << error;
    EXPECT_EQ(relevo::test::readBytes(target), oldText);
    fs::remove(errorFile);
    EXPECT_EQ(removeLeftoverTemps(dir), 0) << "a failed save must remove its temporary file";

    // The same through the command line.
    const fs::path source = dir / "source.json";
    relevo::test::writeBytes(source, serializePreset(b));
    const int cli = inChildWithFileSizeLimit(64 * 1024, [&] {
        const int devnull = ::open("/dev/null", O_WRONLY);
        ::dup2(devnull, 1);
        ::dup2(devnull, 2);
        ::execl(RELEVO_BINARY, RELEVO_BINARY, "format", source.c_str(), "-o", target.c_str(), static_cast<char*>(nullptr));
        return 127;
    });
    EXPECT_EQ(cli, 1);
    EXPECT_EQ(relevo::test::readBytes(target), oldText);
    EXPECT_EQ(removeLeftoverTemps(dir), 0);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace relevo
