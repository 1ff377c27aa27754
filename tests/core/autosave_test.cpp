// Recovery files (core/autosave) and the recent-files list (core/recent_files) read only as the
// editor's own files: one document's recovery per file, checked name against content, and never a
// link, FIFO, device, other user's file or oversized text; hostile contents are refused, not crashed on.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <future>
#include <string>

#include "core/autosave.h"
#include "core/limits.h"
#include "core/recent_files.h"
#include "tests/support/files.h"
#include "tests/support/status.h"

namespace relevo {
namespace {

namespace fs = std::filesystem;
using relevo::test::readBytes;
using relevo::test::TempDir;
using relevo::test::writeBytes;

Preset workPreset(const std::string& description) {
    Preset p;
    p.description = description;
    const NodeId out = p.graph.addNode("output");
    p.editor.nodePositions[out] = {100, 200};
    return p;
}

class Recovery : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(test::succeeded(savePresetFile(workPreset("on disk"), doc())));
    }
    std::string recoveryDir() const { return (tmp_.path() / "recovery").string(); }
    std::string doc() const { return (tmp_.path() / "marble.json").string(); }
    std::string other() const { return (tmp_.path() / "victim.json").string(); }
    // Runs call on a thread and fails the test if it does not return within 5 s; a FIFO that blocked an
    // open is then opened for writing, which releases the reader, so the test ends either way.
    template <class F>
    void withinSeconds(F call, const std::string& fifo) {
        auto done = std::async(std::launch::async, call);
        if (done.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
            ADD_FAILURE() << "blocked on " << fifo;
            const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
            if (fd >= 0) ::close(fd);
        }
        done.get();
    }
    TempDir tmp_;
    Autosave autosave_{(tmp_.path() / "recovery").string()};
};

// The one line pending() gives for a refused candidate names the file and the reason.
void expectIgnoredWith(const std::vector<std::string>& ignored, const std::string& file, const std::string& reason) {
    ASSERT_EQ(ignored.size(), 1u);
    EXPECT_NE(ignored[0].find(file), std::string::npos) << ignored[0];
    EXPECT_NE(ignored[0].find(reason), std::string::npos) << ignored[0];
}

TEST_F(Recovery, AGoodRecoveryRoundTripsForItsDocumentUnderAnyNameOfIt) {
    const Preset work = workPreset("unsaved work");
    ASSERT_TRUE(test::succeeded(autosave_.write(work, doc())));
    const std::string file = autosave_.recoveryPath(doc());
    EXPECT_EQ(fs::path(file).parent_path(), fs::path(recoveryDir()));
    EXPECT_EQ(fs::path(file).filename().string().rfind("marble-", 0), 0u) << file;
    // The canonical path is recorded on the first line.
    const std::string text = readBytes(file);
    EXPECT_NE(text.substr(0, text.find('\n')).find("\"document\":\"" + Autosave::canonicalDocument(doc()) + "\""), std::string::npos) << text;
    // The same document named through a link or with ./ finds the same file.
    fs::create_symlink(doc(), tmp_.path() / "link.json");
    const std::string dotted = (tmp_.path() / "." / "marble.json").string();
    EXPECT_EQ(autosave_.recoveryPath((tmp_.path() / "link.json").string()), file);
    EXPECT_EQ(autosave_.recoveryPath(dotted), file);
    std::vector<std::string> ignored;
    const auto found = Autosave(recoveryDir()).pending(dotted, &ignored);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].preset, work);
    EXPECT_EQ(found[0].recoveryFile, file);
    EXPECT_EQ(found[0].documentPath, Autosave::canonicalDocument(doc()));
    EXPECT_TRUE(ignored.empty());
}

TEST_F(Recovery, AnotherDocumentsRecoveryIsNotOfferedNorOpened) {
    ASSERT_TRUE(test::succeeded(autosave_.write(workPreset("victim's"), other())));
    std::vector<std::string> ignored;
    EXPECT_TRUE(autosave_.pending(doc(), &ignored).empty());
    EXPECT_TRUE(Autosave(recoveryDir()).pending("", &ignored).empty());  // a document's file is not unsaved work
    EXPECT_TRUE(ignored.empty());
    EXPECT_EQ(Autosave(recoveryDir()).pending(other()).size(), 1u);  // it is still there for its own document
}

TEST_F(Recovery, ARecordedPathOtherThanTheOneItsNameDerivesFromIsRefused) {
    // The victim's recovery copied to the name of marble.json's: Recover + Save would have written victim.json.
    ASSERT_TRUE(test::succeeded(autosave_.write(workPreset("victim's"), other())));
    fs::create_directories(recoveryDir());
    fs::copy_file(autosave_.recoveryPath(other()), autosave_.recoveryPath(doc()));
    std::vector<std::string> ignored;
    EXPECT_TRUE(autosave_.pending(doc(), &ignored).empty());
    expectIgnoredWith(ignored, autosave_.recoveryPath(doc()), "records the document '" + Autosave::canonicalDocument(other()) + "'");
    EXPECT_TRUE(test::failedWith(Autosave::readRecovery(autosave_.recoveryPath(doc()), Autosave::canonicalDocument(doc())), ErrorCode::Schema));
    // Unsaved work's name with a document recorded inside is refused the same way.
    Autosave later(recoveryDir());
    const std::string untitled = (fs::path(recoveryDir()) / "untitled-0123456789abcdef.autosave").string();
    fs::copy_file(autosave_.recoveryPath(other()), untitled);
    ignored.clear();
    EXPECT_TRUE(later.pending("", &ignored).empty());
    expectIgnoredWith(ignored, untitled, "records the document");
}

TEST_F(Recovery, ASymbolicLinkIsNotFollowed) {
    // A valid recovery of this very document elsewhere, linked in: the link is refused all the same.
    Autosave elsewhere((tmp_.path() / "elsewhere").string());
    ASSERT_TRUE(test::succeeded(elsewhere.write(workPreset("linked"), doc())));
    fs::create_directories(recoveryDir());
    fs::create_symlink(elsewhere.recoveryPath(doc()), autosave_.recoveryPath(doc()));
    std::vector<std::string> ignored;
    EXPECT_TRUE(autosave_.pending(doc(), &ignored).empty());
    expectIgnoredWith(ignored, autosave_.recoveryPath(doc()), "symbolic link");
    EXPECT_TRUE(
        test::failedWith(Autosave::readRecovery(autosave_.recoveryPath(doc()), Autosave::canonicalDocument(doc())), ErrorCode::NotRegularFile));
}

TEST_F(Recovery, AFifoIsRefusedWithoutBlocking) {
    fs::create_directories(recoveryDir());
    const std::string fifo = autosave_.recoveryPath(doc()), untitled = recoveryDir() + "/untitled-00000000000000ff.autosave";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    ASSERT_EQ(::mkfifo(untitled.c_str(), 0600), 0);
    std::vector<std::string> ignored;
    withinSeconds([&] { EXPECT_TRUE(autosave_.pending(doc(), &ignored).empty()); }, fifo);
    expectIgnoredWith(ignored, fifo, "a FIFO, not a regular file");
    ignored.clear();
    withinSeconds([&] { EXPECT_TRUE(autosave_.pending("", &ignored).empty()); }, untitled);
    expectIgnoredWith(ignored, untitled, "a FIFO, not a regular file");
}

TEST_F(Recovery, AFileOfAnotherUserIsRefused) {
    if (::geteuid() != 0) GTEST_SKIP() << "changing a file's owner needs root";
    ASSERT_TRUE(test::succeeded(autosave_.write(workPreset("planted"), doc())));
    ASSERT_EQ(::chown(autosave_.recoveryPath(doc()).c_str(), 65534, 65534), 0);
    std::vector<std::string> ignored;
    EXPECT_TRUE(autosave_.pending(doc(), &ignored).empty());
    expectIgnoredWith(ignored, autosave_.recoveryPath(doc()), "owned by user 65534, not by this user");
}

TEST_F(Recovery, HostileContentsAreRefusedWithALineNamingTheFile) {
    ASSERT_TRUE(test::succeeded(autosave_.write(workPreset("good"), doc())));
    const std::string file = autosave_.recoveryPath(doc()), good = readBytes(file);
    const std::string header = good.substr(0, good.find('\n') + 1);
    const std::string headerNoDocument = "{\"format\":\"relevo-recovery\",\"version\":2}\n";
    struct Case {
        const char* what;
        std::string bytes;
        const char* reason;
    };
    const std::vector<Case> cases = {
        {"empty", "", "no header line"},
        {"a number", "42\n", "line 1 is not a JSON object"},
        {"a string", "\"x\"\n", "line 1 is not a JSON object"},
        {"an array", "[1,2]\n" + good, "line 1 is not a JSON object"},
        {"version 1's single JSON object", "{\"format\":\"relevo-recovery\",\"document\":\"\",\"preset\":{}}", "no header line"},
        {"a header nested 40000 deep", std::string(40000, '[') + "\n", "no header line"},
        {"a header nested 5000 deep", std::string(5000, '[') + std::string(5000, ']') + "\n", "line 1 is not a JSON object"},
        {"no document", headerNoDocument + good.substr(header.size()), "no \"document\" string"},
        {"a number for the document", "{\"format\":\"relevo-recovery\",\"version\":2,\"document\":7}\n", "no \"document\" string"},
        {"a newer version", "{\"format\":\"relevo-recovery\",\"version\":3,\"document\":\"\"}\n", "another version"},
        {"a preset nested 100000 deep", header + std::string(100000, '[') + std::string(100000, ']'), "nested 100000 levels deep"},
        {"a truncated preset", good.substr(0, header.size() + (good.size() - header.size()) / 2), "invalid JSON"},
        {"a number for the preset", header + "42", "expected a JSON object"},
        {"garbage after the preset", good + "}", "bytes after the JSON document"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        writeBytes(file, c.bytes);
        std::vector<std::string> ignored;
        EXPECT_TRUE(autosave_.pending(doc(), &ignored).empty());
        expectIgnoredWith(ignored, file, c.reason);
    }
    writeBytes(file, good);  // and the good one still loads, so the refusals above are the contents'
    EXPECT_EQ(autosave_.pending(doc()).size(), 1u);
}

TEST_F(Recovery, AnOversizedFileIsRefusedBeforeItIsRead) {
    fs::create_directories(recoveryDir());
    const std::string file = autosave_.recoveryPath(doc());
    {
        const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        ASSERT_GE(fd, 0);
        // Sparse: the size alone refuses it, nothing is read.
        ASSERT_EQ(::ftruncate(fd, static_cast<off_t>(limits::kPresetFileBytes + kRecoveryHeaderBytes + 1)), 0);
        ::close(fd);
    }
    std::vector<std::string> ignored;
    EXPECT_TRUE(autosave_.pending(doc(), &ignored).empty());
    expectIgnoredWith(ignored, file, "larger than the limit");
}

TEST_F(Recovery, UnsavedWorkIsKeyedPerSessionAndOfferedOnlyWithoutADocument) {
    Autosave crashed(recoveryDir()), running(recoveryDir());
    ASSERT_TRUE(test::succeeded(crashed.write(workPreset("crashed session"), "")));
    ASSERT_TRUE(test::succeeded(running.write(workPreset("this session"), "")));
    EXPECT_NE(crashed.recoveryPath(""), running.recoveryPath(""));
    const auto found = running.pending("");
    ASSERT_EQ(found.size(), 1u);  // not its own live file
    EXPECT_EQ(found[0].preset.description, "crashed session");
    EXPECT_TRUE(found[0].documentPath.empty());
    EXPECT_TRUE(running.pending(doc()).empty());  // opening a file offers no unsaved work
    EXPECT_TRUE(running.discard(""));
    EXPECT_TRUE(fs::exists(crashed.recoveryPath("")));  // discarding one session's leaves the other's
}

TEST(OwnRegularFile, DevicesAndFoldersAreRefused) {
    const Result<std::string> device = readOwnRegularFile("/dev/zero", 1024);
    ASSERT_TRUE(test::failedWith(device, ErrorCode::NotRegularFile));
    EXPECT_EQ(device.error().file, "/dev/zero");
    EXPECT_NE(locatedMessage(device.error()).find("/dev/zero: it is a character device"), std::string::npos) << locatedMessage(device.error());
    TempDir tmp;
    const Result<std::string> folder = readOwnRegularFile(tmp.path().string(), 1024);
    ASSERT_TRUE(test::failedWith(folder, ErrorCode::NotRegularFile));
    EXPECT_NE(folder.error().message.find("a folder"), std::string::npos) << folder.error().message;
    EXPECT_TRUE(test::failedWith(readOwnRegularFile((tmp.path() / "none").string(), 1024), ErrorCode::FileMissing));
}

class Recent : public ::testing::Test {
protected:
    std::string file() const { return (tmp_.path() / "recent.json").string(); }
    TempDir tmp_;
};

TEST_F(Recent, AFifoIsIgnoredWithoutBlocking) {
    ASSERT_EQ(::mkfifo(file().c_str(), 0600), 0);
    RecentFiles r(file());
    std::string why;
    auto done = std::async(std::launch::async, [&] { why = r.load(); });
    if (done.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
        ADD_FAILURE() << "blocked on the FIFO";
        const int fd = ::open(file().c_str(), O_WRONLY | O_NONBLOCK);
        if (fd >= 0) ::close(fd);
    }
    done.get();
    EXPECT_TRUE(r.entries().empty());
    EXPECT_NE(why.find(file() + ": it is a FIFO"), std::string::npos) << why;
}

TEST_F(Recent, LinksGarbageOversizedAndBadEntriesAreIgnored) {
    const std::string good = "[\"/a/one.json\", \"/b/two.json\"]";
    writeBytes(tmp_.path() / "real.json", good);
    fs::create_symlink(tmp_.path() / "real.json", file());
    RecentFiles r(file());
    EXPECT_NE(r.load().find("symbolic link"), std::string::npos);
    EXPECT_TRUE(r.entries().empty());
    fs::remove(file());
    for (const std::string& garbage : {std::string("{not json"), std::string("42"), std::string(200000, '['),
                                       std::string(RecentFiles::kMaxFileBytes + 1, ' ')}) {
        writeBytes(file(), garbage);
        EXPECT_FALSE(r.load().empty()) << garbage.substr(0, 20);
        EXPECT_TRUE(r.entries().empty());
    }
    // Relative paths, control characters and non-strings are dropped, the rest kept.
    writeBytes(file(), "[\"/a/one.json\", \"relative.json\", \"/a/new\\nline.json\", 5, [\"/x\"], \"/b/two.json\"]");
    EXPECT_NE(r.load().find("4 entries"), std::string::npos);
    EXPECT_EQ(r.entries(), (std::vector<std::string>{"/a/one.json", "/b/two.json"}));
    writeBytes(file(), good);
    EXPECT_EQ(r.load(), "");
    EXPECT_EQ(r.entries().size(), 2u);
}

}  // namespace
}  // namespace relevo
