// The global declarations of one GLSL stage text, as core/export_layout.h needs them: every
// statement at brace depth 0, outside comments and preprocessor lines, whose storage qualifier is
// uniform, in, out or buffer, with where it lies in the text so that a layout can be added or the
// declaration removed. Function definitions, prototypes, constants and qualifier-only statements
// (`layout(vertices = 4) out;`) are skipped. Pure text processing.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"

namespace relevo {

struct GlslDeclarator {
    std::string name;
    bool isArray = false;
    std::optional<int> arraySize;  // absent for `name[]`
    bool hasInitializer = false;
};

struct GlslGlobalDeclaration {
    std::size_t begin = 0, end = 0;  // [begin, end) in the text; end is just past the ';'
    int line = 1;                    // of begin, counting the text's own lines from 1
    bool hasLayout = false;
    std::size_t layoutClose = 0;     // offset of the ')' closing layout(...), when hasLayout
    std::string layoutText;          // what stands between the parentheses of layout(...)
    std::vector<std::string> qualifiers;  // in order: uniform, in, out, buffer, patch, flat, ...
    std::string type;                // a block's name for a block
    bool isBlock = false;            // uniform/in/out/buffer Name { ... } [instance];
    std::vector<GlslDeclarator> declarators;

    bool has(std::string_view qualifier) const;
    // The value of `key = N` in the layout, if the layout names the key.
    std::optional<int> layoutValue(std::string_view key) const;
};

// The declarations in text order. Fails (Internal, naming the line) on text it cannot read:
// an unterminated comment, unbalanced brackets, an array size that is not an integer literal,
// more than one array dimension.
Result<std::vector<GlslGlobalDeclaration>> globalDeclarations(std::string_view text);

// Where each identifier token (outside comments and preprocessor lines) equal to name begins.
std::vector<std::size_t> identifierOffsets(std::string_view text, std::string_view name);

}  // namespace relevo
