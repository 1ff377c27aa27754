// The assembler's pragma grammar, byte for byte: which lines are relevo pragmas (blanks around and
// between the words, a trailing '\r'), which stay as they are, the #line markers around each
// expansion, and a last line without its '\n'. The assembler scans lines by hand (it once used
// std::regex), so these pin the grammar the templates were written against.
#include <gtest/gtest.h>

#include "core/glsl_generator.h"
#include "core/shader_library.h"
#include "tests/support/status.h"

namespace relevo {
namespace {

// A library file with no pragmas of its own, as the assembler splices it in.
std::string libraryText(const char* path) {
    std::string text = shaderFile(path).value_or("");
    if (!text.empty() && text.back() != '\n') text += '\n';
    return text;
}

std::string assembledText(const std::string& text, NoiseLookup noise = kDefaultNoiseLookup) {
    const Result<std::string> out = assembleStageText(text, noise);
    EXPECT_TRUE(test::succeeded(out));
    return out ? *out : std::string();
}

TEST(GlslAssembly, PragmasMayHaveBlanksAroundTheirWords) {
    const std::string jet = libraryText("lib/jet.glsl");
    ASSERT_FALSE(jet.empty());
    // Line 1 is the #version line; the text's own numbering (source 1000) resumes after each pragma,
    // and the first file it includes is source 0.
    EXPECT_EQ(assembledText("#version 450\n  #pragma   relevo\tinclude \"lib/jet.glsl\"  \r\nvoid f();\n"),
              "#version 450\n#line 1000002 1000\n#line 1 0\n" + jet + "#line 1000003 1000\nvoid f();\n");
}

TEST(GlslAssembly, AFileIsIncludedOncePerStage) {
    const std::string jet = libraryText("lib/jet.glsl");
    EXPECT_EQ(assembledText("#version 450\n#pragma relevo include \"lib/jet.glsl\"\n#pragma relevo include \"lib/jet.glsl\"\nx\n"),
              "#version 450\n#line 1000002 1000\n#line 1 0\n" + jet + "#line 1000003 1000\n#line 1000004 1000\nx\n");
}

TEST(GlslAssembly, LinesOutsideTheGrammarStayAsTheyAre) {
    const std::string lines =
        "#pragma relevoinclude \"lib/jet.glsl\"\n"
        "#pragma relevo include \"lib/jet.glsl\" x\n"
        "#pragma relevo include lib/jet.glsl\n"
        "#pragma relevo include \"\"\n"
        "#pragma relevo include \"lib/jet glsl\"\n"
        "#pragma relevo materials\n"
        "# pragma relevo material\n"
        "#pragma relevo bogus\n"
        "#pragma relevo\n"
        "int y; #pragma relevo material\n";
    EXPECT_EQ(assembledText("#version 450\n" + lines + "last line without its newline"),
              "#version 450\n#line 1000002 1000\n" + lines + "last line without its newline\n");
}

TEST(GlslAssembly, MaterialAndVariantPragmas) {
    const std::string lookup = libraryText("lib/noise_lookup_texture_2d.glsl");
    ASSERT_FALSE(lookup.empty());
    // A stage text assembles without a material: its pragma expands to nothing but keeps the numbering.
    EXPECT_EQ(assembledText("#version 450\n#pragma relevo material \n#pragma relevo noise_lookup\t\r\nz\n", NoiseLookup::Texture2D),
              "#version 450\n#line 1000002 1000\n#line 1000003 1000\n#line 1 0\n" + lookup + "#line 1000004 1000\nz\n");
}

TEST(GlslAssembly, TheFirstLineIsCopiedEvenWhenItIsAPragma) {
    EXPECT_EQ(assembledText("#pragma relevo material\nx\n"), "#pragma relevo material\n#line 1000002 1000\nx\n");
    EXPECT_EQ(assembledText(""), "");
    EXPECT_EQ(assembledText("\n"), "\n#line 1000002 1000\n");
}

TEST(GlslAssembly, AMissingFileIsAnError) {
    const Result<std::string> out = assembleStageText("#version 450\n#pragma relevo include \"lib/missing.glsl\"\n", kDefaultNoiseLookup);
    ASSERT_TRUE(test::failedWith(out, ErrorCode::Internal));
    EXPECT_EQ(out.error().message, "missing shader file shaders/lib/missing.glsl");
}

}  // namespace
}  // namespace relevo
