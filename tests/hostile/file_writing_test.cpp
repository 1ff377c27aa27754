// Every file relevo writes goes through one atomic writer (issue #18, "Files"): nothing planted at a
// temporary name can redirect a write; symbolic links, FIFOs, devices and read-only targets are
// refused (exit 1, a message naming the file) unless --force; a write past RLIMIT_FSIZE (EFBIG, what
// a full disk looks like here: no root for a tiny tmpfs) fails with exit 1, the old file intact byte
// for byte and no temporary file left; and an export is all or nothing.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "tests/support/files.h"

namespace relevo {
namespace {

namespace fs = std::filesystem;
using relevo::test::readBytes;
using relevo::test::writeBytes;

const std::string kMaterial = std::string(RELEVO_SOURCE_DIR) + "/materials/marble.json";
const std::string kVictimText = "the file a planted link points at; no write may reach it\n";
const std::string kOldText = "the old output, to be kept byte for byte\n";

struct RelevoRun {
    int exitCode = -1;  // 128 + signal when killed
    std::string out;    // stdout and stderr together
};

// Runs relevo with args, its output captured in a file outside the folders the tests inspect. With
// fileSizeLimit, no file may grow past it (write() fails with EFBIG); SIGXFSZ is reset to its default
// so that only relevo's own handling keeps it alive.
RelevoRun relevo(const std::vector<std::string>& args, std::optional<rlim_t> fileSizeLimit = std::nullopt) {
    const fs::path log = fs::temp_directory_path() / ("relevo-files-log-" + std::to_string(::getpid()));
    const pid_t child = ::fork();
    if (child == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        ::signal(SIGXFSZ, SIG_DFL);
        if (fileSizeLimit) {
            const rlimit limit{*fileSizeLimit, *fileSizeLimit};
            if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(120);
        }
        std::vector<char*> argv{const_cast<char*>(RELEVO_BINARY)};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(RELEVO_BINARY, argv.data());
        ::_exit(127);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    RelevoRun r{WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), readBytes(log)};
    fs::remove(log);
    return r;
}

// 'path', as messages name files (appended, not prepended: GCC 12 warns falsely on "'" + string).
std::string quoted(const fs::path& path) {
    std::string text = "'";
    text += path.string();
    text += "'";
    return text;
}

std::vector<std::string> renderArgs(const fs::path& out) {
    return {"render", kMaterial, "-o", out.string(), "--size", "256x128", "--bake-size", "16"};
}
std::vector<std::string> bakeArgs(const fs::path& out) { return {"bake", kMaterial, "-o", out.string(), "--size", "128"}; }
std::vector<std::string> formatArgs(const fs::path& out) { return {"format", kMaterial, "-o", out.string()}; }
std::vector<std::string> withForce(std::vector<std::string> args) {
    args.push_back("--force");
    return args;
}

// The commands that write one user-chosen file, by name.
std::map<std::string, std::vector<std::string> (*)(const fs::path&)> fileWriters() {
    return {{"render", renderArgs}, {"bake", bakeArgs}, {"format", formatArgs}};
}

std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// render and bake need a GPU (EGL); where there is none they are skipped, format still runs.
bool gpuAvailable() {
    static const bool available = [] {
        relevo::test::TempDir dir;
        return relevo(renderArgs(dir.path() / "probe.png")).exitCode == 0;
    }();
    return available;
}

bool usable(const std::string& command) { return command == "format" || gpuAvailable(); }

TEST(FileWriting, SymlinksPlantedAtTemporaryNamesCannotRedirectTheWrite) {
    for (const auto& [command, args] : fileWriters()) {
        if (!usable(command)) continue;
        SCOPED_TRACE(command);
        relevo::test::TempDir dir, elsewhere;
        const fs::path victim = elsewhere.path() / "victim";
        writeBytes(victim, kVictimText);
        const fs::path out = dir.path() / (command == "format" ? "out.json" : "out.png");
        // The old writer's ".NAME.tmpPID.EXT" for every pid the child may get, and other plausible names.
        const std::string name = out.filename().string(), ext = out.extension().string();
        std::vector<std::string> planted{"." + name + ".tmp", "." + name + ".tmp-", name + ".tmp", name + "~", "." + name + ".new"};
        for (pid_t pid = ::getpid(); pid < ::getpid() + 2000; ++pid) planted.push_back("." + name + ".tmp" + std::to_string(pid) + ext);
        for (const std::string& p : planted) fs::create_symlink(victim, dir.path() / p);

        const RelevoRun r = relevo(args(out));
        EXPECT_EQ(r.exitCode, 0) << r.out;
        EXPECT_EQ(readBytes(victim), kVictimText) << "a planted link redirected the write";
        EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out)));
        EXPECT_EQ(entries(dir.path()).size(), planted.size() + 1) << "a temporary file was left";
    }
}

TEST(FileWriting, SymlinkedTargetIsRefusedAndReplacedOnlyWithForce) {
    for (const auto& [command, args] : fileWriters()) {
        if (!usable(command)) continue;
        SCOPED_TRACE(command);
        relevo::test::TempDir dir;
        const fs::path victim = dir.path() / "victim", out = dir.path() / "link.png";
        writeBytes(victim, kVictimText);
        fs::create_symlink(victim, out);

        const RelevoRun refused = relevo(args(out));
        EXPECT_EQ(refused.exitCode, 1) << refused.out;
        EXPECT_NE(refused.out.find(quoted(out) + ": it is a symbolic link"), std::string::npos) << refused.out;
        EXPECT_TRUE(fs::is_symlink(out));
        EXPECT_EQ(readBytes(victim), kVictimText);

        const RelevoRun forced = relevo(withForce(args(out)));
        EXPECT_EQ(forced.exitCode, 0) << forced.out;
        EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out))) << "--force replaces the link itself";
        EXPECT_EQ(readBytes(victim), kVictimText) << "--force must not write through the link";
        EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"link.png", "victim"}));
    }
}

TEST(FileWriting, FifoIsRefusedAndReplacedOnlyWithForce) {
    relevo::test::TempDir dir;
    const fs::path fifo = dir.path() / "fifo.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    const RelevoRun refused = relevo(formatArgs(fifo));
    EXPECT_EQ(refused.exitCode, 1) << refused.out;
    EXPECT_NE(refused.out.find(quoted(fifo) + ": it is a FIFO, not a regular file"), std::string::npos) << refused.out;
    EXPECT_TRUE(fs::is_fifo(fifo));
    const RelevoRun forced = relevo(withForce(formatArgs(fifo)));
    EXPECT_EQ(forced.exitCode, 0) << forced.out;
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(fifo)));
}

TEST(FileWriting, DeviceIsRefusedEvenWithForce) {
    for (const auto& [command, args] : fileWriters()) {
        if (!usable(command)) continue;
        SCOPED_TRACE(command);
        for (bool force : {false, true}) {
            const RelevoRun r = relevo(force ? withForce(args("/dev/null")) : args("/dev/null"));
            EXPECT_EQ(r.exitCode, 1) << r.out;
            EXPECT_NE(r.out.find("'/dev/null': it is a character device, not a regular file"), std::string::npos) << r.out;
            EXPECT_TRUE(fs::is_character_file("/dev/null")) << "/dev/null was replaced";
        }
    }
}

TEST(FileWriting, ReadOnlyTargetIsRefusedAndReplacedOnlyWithForce) {
    for (const auto& [command, args] : fileWriters()) {
        if (!usable(command)) continue;
        SCOPED_TRACE(command);
        relevo::test::TempDir dir;
        const fs::path out = dir.path() / "kept.png";
        writeBytes(out, kOldText);
        fs::permissions(out, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
        const RelevoRun refused = relevo(args(out));
        EXPECT_EQ(refused.exitCode, 1) << refused.out;
        EXPECT_NE(refused.out.find(quoted(out) + ": it is read-only"), std::string::npos) << refused.out;
        EXPECT_EQ(readBytes(out), kOldText);
        const RelevoRun forced = relevo(withForce(args(out)));
        EXPECT_EQ(forced.exitCode, 0) << forced.out;
        EXPECT_NE(readBytes(out), kOldText);
        EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"kept.png"});
    }
}

TEST(FileWriting, FileSizeLimitLeavesTheOldFileAndNoTemporary) {
    for (const auto& [command, args] : fileWriters()) {
        if (!usable(command)) continue;
        SCOPED_TRACE(command);
        relevo::test::TempDir dir;
        const fs::path out = dir.path() / (command == "format" ? "out.json" : "out.png");
        writeBytes(out, kOldText);
        const RelevoRun r = relevo(args(out), 2048);  // every output here is larger (marble.json: ~5 KiB)
        EXPECT_EQ(r.exitCode, 1) << r.out;
        EXPECT_NE(r.out.find(quoted(out)), std::string::npos) << "the message names the file: " << r.out;
        EXPECT_NE(r.out.find("File too large"), std::string::npos) << "the message gives the cause: " << r.out;
        EXPECT_EQ(readBytes(out), kOldText);
        EXPECT_EQ(entries(dir.path()), std::vector<std::string>{out.filename().string()}) << "a temporary file was left";
    }
}

TEST(FileWriting, WriterRefusesFolderTargetWithoutTouchingIt) {
    relevo::test::TempDir dir;
    const Status written = writeFileAtomically(dir.path().string(), "x", {}, {.force = true});
    ASSERT_FALSE(written);
    EXPECT_EQ(written.error().code, ErrorCode::WriteRefused);
    EXPECT_NE(written.error().message.find("it is a folder"), std::string::npos) << written.error().message;
    EXPECT_TRUE(fs::is_directory(dir.path()));
}

// The export's files and their bytes.
std::map<std::string, std::string> exportFiles(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const std::string& name : entries(dir)) files[name] = readBytes(dir / name);
    return files;
}

std::vector<std::string> exportArgs(const fs::path& dir) { return {"export", kMaterial, "--bake-size", "16", "-o", dir.string()}; }

// A file size limit under which the export fails at its third file or later (write order: the
// tessellated program's four stages first), after writing at least two.
rlim_t limitFailingAfterTwoFiles(const std::map<std::string, std::string>& files) {
    const std::vector<std::string> order{"tessellated.vert", "tessellated.tesc", "tessellated.tese", "tessellated.frag",
                                         "pom.vert", "pom.tesc", "pom.tese", "pom.frag", "bake.vert", "bake.frag",
                                         "mesh.vert", "mesh.tesc", "mesh.tese", "mesh.frag", "material.glsl",
                                         "height.exr", "height.png", "normal.exr", "normal.png", "uniforms.json", "README.md"};
    std::size_t largestSoFar = std::max(files.at(order[0]).size(), files.at(order[1]).size());
    for (std::size_t i = 2; i < order.size(); ++i)
        if (files.at(order[i]).size() > largestSoFar) return static_cast<rlim_t>(largestSoFar);
    ADD_FAILURE() << "no limit lets two files through and stops a later one";
    return 0;
}

TEST(FileWriting, ExportIsAllOrNothing) {
    relevo::test::TempDir parent;
    const fs::path out = parent.path() / "shaders";
    const RelevoRun first = relevo(exportArgs(out));
    ASSERT_EQ(first.exitCode, 0) << first.out;
    const auto earlier = exportFiles(out);
    ASSERT_EQ(earlier.size(), 21u);  // 14 stages, material.glsl, 4 maps, uniforms.json, README.md
    const rlim_t limit = limitFailingAfterTwoFiles(earlier);

    // Replacing an earlier export works and leaves nothing beside it.
    const RelevoRun again = relevo(exportArgs(out));
    EXPECT_EQ(again.exitCode, 0) << again.out;
    EXPECT_EQ(exportFiles(out), earlier);
    EXPECT_EQ(entries(parent.path()), std::vector<std::string>{"shaders"});

    // A failing export over an earlier one: the earlier one stays, complete.
    const RelevoRun failed = relevo(exportArgs(out), limit);
    EXPECT_EQ(failed.exitCode, 1) << failed.out;
    EXPECT_NE(failed.out.find("File too large"), std::string::npos) << failed.out;
    EXPECT_NE(failed.out.find(out.string() + "/"), std::string::npos) << "the message names the file: " << failed.out;
    EXPECT_EQ(exportFiles(out), earlier);
    EXPECT_EQ(entries(parent.path()), std::vector<std::string>{"shaders"}) << "a temporary folder was left";

    // A failing first export: nothing at all.
    const fs::path fresh = parent.path() / "fresh";
    const RelevoRun failedFresh = relevo(exportArgs(fresh), limit);
    EXPECT_EQ(failedFresh.exitCode, 1) << failedFresh.out;
    EXPECT_FALSE(fs::exists(fs::symlink_status(fresh)));
    EXPECT_EQ(entries(parent.path()), std::vector<std::string>{"shaders"});
}

TEST(FileWriting, ExportNeverReplacesAFolderWithOtherFiles) {
    relevo::test::TempDir parent;
    const fs::path out = parent.path() / "project";
    fs::create_directories(out);
    writeBytes(out / "notes.txt", kOldText);
    const RelevoRun r = relevo(exportArgs(out));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("holds files that are not a Relevo export's"), std::string::npos) << r.out;
    EXPECT_EQ(entries(out), std::vector<std::string>{"notes.txt"});
    EXPECT_EQ(readBytes(out / "notes.txt"), kOldText);
}

TEST(FileWriting, ExportToASymlinkedFolderIsRefusedAndReplacedOnlyWithForce) {
    relevo::test::TempDir parent;
    const fs::path target = parent.path() / "target", link = parent.path() / "link";
    fs::create_directories(target);
    fs::create_directory_symlink(target, link);
    const RelevoRun refused = relevo(exportArgs(link));
    EXPECT_EQ(refused.exitCode, 1) << refused.out;
    EXPECT_NE(refused.out.find("it is a symbolic link"), std::string::npos) << refused.out;
    EXPECT_TRUE(fs::is_symlink(link));
    const RelevoRun forced = relevo(withForce(exportArgs(link)));
    EXPECT_EQ(forced.exitCode, 0) << forced.out;
    EXPECT_TRUE(fs::is_directory(fs::symlink_status(link))) << "--force replaces the link with the export";
    EXPECT_EQ(exportFiles(link).size(), 21u);
    EXPECT_TRUE(entries(target).empty()) << "nothing was written through the link";
}

}  // namespace
}  // namespace relevo
