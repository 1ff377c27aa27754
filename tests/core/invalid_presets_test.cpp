// Every broken preset in tests/presets/invalid/ produces the diagnostic its .expected file names,
// never crashes, and leaves the file as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/preset.h"
#include "core/validate.h"
#include "test_support.h"
#include "tests/support/files.h"

namespace relevo {
namespace {

namespace fs = std::filesystem;


// Load then validate, as `relevo validate` does; diagnostics formatted as it prints them.
std::vector<std::string> diagnose(const fs::path& file) {
    PresetLoad load = loadPresetFile(file.string());
    Diagnostics all = load.diagnostics;
    if (load.preset) {
        const ValidatedGraph v = validate(load.preset->graph);
        all.insert(all.end(), v.diagnostics.begin(), v.diagnostics.end());
    }
    std::vector<std::string> lines;
    for (Diagnostic d : all) {
        d.file = file.filename().string();
        lines.push_back(formatDiagnostic(d));
    }
    return lines;
}

TEST(InvalidPresets, EachGivesItsDiagnostic) {
    const fs::path folder = test::testPath("presets/invalid");
    int cases = 0;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (entry.path().extension() != ".json") continue;
        ++cases;
        SCOPED_TRACE(entry.path().filename().string());
        fs::path expectedFile = entry.path();
        expectedFile.replace_extension(".expected");
        ASSERT_TRUE(fs::exists(expectedFile)) << "every invalid preset needs a .expected file";
        std::string expected = relevo::test::readBytes(expectedFile);
        while (!expected.empty() && expected.back() == '\n') expected.pop_back();

        const std::string before = relevo::test::readBytes(entry.path());
        const std::vector<std::string> lines = diagnose(entry.path());
        bool found = false;
        bool anyError = false;
        std::string got;
        for (const auto& l : lines) {
            found = found || l.find(expected) == 0;
            anyError = anyError || l.find(": error: ") != std::string::npos;
            got += "  " + l + "\n";
        }
        EXPECT_TRUE(found) << "expected a diagnostic starting with\n  " << expected << "\ngot\n" << got;
        EXPECT_TRUE(anyError);
        EXPECT_EQ(relevo::test::readBytes(entry.path()), before) << "loading must not change the file";
    }
    EXPECT_GE(cases, 40);
}

}  // namespace
}  // namespace relevo
