// The hostile corpus (tests/hostile/, made by make_corpus.py), run through the built `relevo` as a user
// would: every *.json is refused with exit code 1 and a message naming the file, well within a second,
// without changing a byte of it (or of any image); image_*.json go through `relevo eval` and
// `relevo render`, which load their images. strings/*.json are valid presets whose string fields hold
// GLSL-looking text: `relevo export` must succeed and no trace of the text may reach the GLSL.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include "tests/support/files.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct CommandRun {
    int exitCode = -1;
    std::string out;  // stdout and stderr together
    double seconds = 0;
};

std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Runs relevo in dir (so relative image paths and messages stay short) and times it.
CommandRun relevo(const fs::path& dir, const std::string& args) {
    const std::string command = "cd " + quote(dir.string()) + " && " + quote(RELEVO_BINARY) + " " + args + " 2>&1";
    const auto start = Clock::now();
    FILE* pipe = ::popen(command.c_str(), "r");
    CommandRun r;
    std::array<char, 4096> buf{};
    while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) r.out.append(buf.data(), n);
    const int status = ::pclose(pipe);
    r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}


// Every file of the corpus (not the tests' own sources) and its bytes, to prove nothing was changed, added or removed.
std::map<fs::path, std::string> snapshot() {
    std::map<fs::path, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(RELEVO_HOSTILE_DIR)) {
        const std::string ext = e.path().extension().string();
        if (e.is_regular_file() && ext != ".cpp" && ext != ".py" && ext != ".txt") files[e.path()] = relevo::test::readBytes(e.path());
    }
    return files;
}

// The time bound: 1 s as the issue asks; sanitizer builds (several times slower to start) raise it
// with RELEVO_HOSTILE_TIME_LIMIT_S.
double timeLimit(double normal) {
    if (const char* s = std::getenv("RELEVO_HOSTILE_TIME_LIMIT_S"); s && *s) return std::max(normal, std::atof(s));
    return normal;
}

std::vector<fs::path> corpus(const fs::path& dir) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

fs::path scratchDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("relevo-hostile-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

void expectRefused(const CommandRun& r, const std::string& file, double limit) {
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find(file), std::string::npos) << "the message must name the file:\n" << r.out;
    EXPECT_NE(r.out.find("error"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
    EXPECT_LT(r.seconds, limit) << r.out;
}

TEST(Hostile, CorpusIsLargeEnough) {
    std::size_t images = 0;
    for (const auto& e : fs::directory_iterator(fs::path(RELEVO_HOSTILE_DIR) / "images")) images += e.is_regular_file();
    EXPECT_GE(corpus(RELEVO_HOSTILE_DIR).size() + images, 40u);
    EXPECT_GE(images, 8u);
}

TEST(Hostile, EveryPresetIsRefusedQuicklyWithoutChangingFiles) {
    const fs::path dir = RELEVO_HOSTILE_DIR;
    const auto before = snapshot();
    const fs::path scratch = scratchDir("format");
    for (const fs::path& file : corpus(dir)) {
        const std::string name = file.filename().string();
        SCOPED_TRACE(name);
        const bool image = name.rfind("image_", 0) == 0;
        const CommandRun r = image ? relevo(dir, "eval " + quote(name) + " --at 0,0,0") : relevo(dir, "validate " + quote(name));
        expectRefused(r, name, timeLimit(1.0));
        if (image) {  // every image error is located at its node's path (image_errors_test.cpp has the messages)
            EXPECT_NE(r.out.find(name + ":/nodes/"), std::string::npos) << r.out;
            EXPECT_NE(r.out.find("/params/path: error: "), std::string::npos) << r.out;
            continue;
        }
        // format on a copy: a file that does not load is never written; one that loads (graph problems
        // are kept by format) is rewritten whole.
        const fs::path copy = scratch / name;
        fs::copy_file(file, copy, fs::copy_options::overwrite_existing);
        const CommandRun f = relevo(scratch, "format " + quote(name));
        EXPECT_NE(f.exitCode, 2) << f.out;
        if (f.exitCode == 1) {
            EXPECT_EQ(relevo::test::readBytes(copy), relevo::test::readBytes(file)) << "format changed a file it refused";
        }
        EXPECT_LT(f.seconds, timeLimit(1.0));
        for (const auto& e : fs::directory_iterator(scratch))
            EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "temporary file left: " << e.path();
    }
    fs::remove_all(scratch);
    EXPECT_TRUE(snapshot() == before) << "a file in tests/hostile changed";
}

TEST(Hostile, BrokenImagesAreRefusedByRender) {
    const fs::path dir = RELEVO_HOSTILE_DIR;
    const auto before = snapshot();
    const fs::path scratch = scratchDir("render");
    for (const fs::path& file : corpus(dir)) {
        const std::string name = file.filename().string();
        if (name.rfind("image_", 0) != 0) continue;
        SCOPED_TRACE(name);
        const fs::path out = scratch / "out.png";
        const CommandRun r = relevo(dir, "render " + quote(name) + " -o " + quote(out.string()) + " --size 32x16 --bake-size 16");
        expectRefused(r, name, timeLimit(5.0));
        EXPECT_FALSE(fs::exists(out)) << "render wrote an image for a preset it refused";
    }
    fs::remove_all(scratch);
    EXPECT_TRUE(snapshot() == before);
}

TEST(Hostile, HugeFilesAreRefusedBeforeParsing) {
    const fs::path scratch = scratchDir("huge");
    // Made here rather than committed: 5 MiB of valid JSON, and deep nesting beyond any recursion.
    {
        std::ofstream f(scratch / "huge.json", std::ios::binary);
        f << "{\"format\": \"relevo-material\", \"version\": 1, \"description\": \"" << std::string(5u << 20, 'x')
          << "\", \"nodes\": [], \"links\": []}\n";
        std::ofstream d(scratch / "deep.json", std::ios::binary);
        d << std::string(2'000'000, '[') << std::string(2'000'000, ']');
    }
    for (const char* name : {"huge.json", "deep.json"}) {
        SCOPED_TRACE(name);
        const std::string before = relevo::test::readBytes(scratch / name);
        expectRefused(relevo(scratch, std::string("validate ") + name), name, timeLimit(1.0));
        expectRefused(relevo(scratch, std::string("format ") + name), name, timeLimit(1.0));
        EXPECT_TRUE(relevo::test::readBytes(scratch / name) == before);
    }
    fs::remove_all(scratch);
}

TEST(Hostile, StringFieldsNeverReachGeneratedGlsl) {
    const fs::path dir = fs::path(RELEVO_HOSTILE_DIR) / "strings";
    const auto before = snapshot();
    int checked = 0;
    for (const fs::path& file : corpus(dir)) {
        const std::string name = file.filename().string();
        SCOPED_TRACE(name);
        const std::string text = relevo::test::readBytes(file);
        ASSERT_NE(text.find("RELEVO_INJECTED"), std::string::npos) << "each strings/ preset carries the marker";
        const fs::path out = scratchDir("export-" + file.stem().string());
        // The export copies the images the graph reads (and bakes with them): the image preset's
        // hostile file name is given a real image, in a scratch copy of the folder.
        const fs::path source = scratchDir("source-" + file.stem().string());
        fs::copy_file(file, source / name);
        if (name == "image_path_glsl.json") {
            fs::create_directories(source / "*");  // the name's "*/" is a folder
            fs::copy_file(fs::path(RELEVO_SOURCE_DIR) / "tests/fuzz/seeds/image/gray8.png", source / "*/ } #define RELEVO_INJECTED 1.png");
        }
        const CommandRun r = relevo(source, "export " + quote(name) + " --bake-size 16 -o " + quote(out.string()));
        ASSERT_EQ(r.exitCode, 0) << r.out;
        int stages = 0;
        for (const auto& e : fs::directory_iterator(out)) {
            const std::string ext = e.path().extension().string();
            if (ext != ".vert" && ext != ".tesc" && ext != ".tese" && ext != ".frag" && ext != ".comp") continue;
            ++stages;
            const std::string glsl = relevo::test::readBytes(e.path());
            for (const char* needle : {"RELEVO_INJECTED", "*/ }", "discard; } /*"})
                EXPECT_EQ(glsl.find(needle), std::string::npos) << needle << " in " << e.path().filename();
        }
        EXPECT_GE(stages, 10);
        fs::remove_all(out);
        fs::remove_all(source);
        ++checked;
    }
    EXPECT_GE(checked, 5);
    EXPECT_TRUE(snapshot() == before);
}

}  // namespace
