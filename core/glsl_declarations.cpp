// A tokenizer just deep enough for global declarations: identifiers, numbers and punctuation,
// with comments and preprocessor lines (and their backslash continuations) skipped.
#include "core/glsl_declarations.h"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace relevo {
namespace {

struct Token {
    enum class Kind { Identifier, Number, Punct } kind = Kind::Punct;
    std::string_view text;
    std::size_t begin = 0;
    int line = 1;
};

bool identStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

Diagnostic parseError(int line, const std::string& what) {
    return Diagnostic::error(ErrorCode::Internal, "GLSL line " + std::to_string(line) + ": " + what + " (the export's layout pass cannot read it)");
}

Result<std::vector<Token>> tokenize(std::string_view text) {
    std::vector<Token> tokens;
    int line = 1;
    bool lineStart = true;  // only whitespace since the last newline
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (c == '\n') {
            ++line, ++i, lineStart = true;
            continue;
        }
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
            continue;
        }
        if (c == '#' && lineStart) {  // a preprocessor line, with its continuations
            while (i < text.size() && text[i] != '\n') {
                if (text[i] == '\\' && i + 1 < text.size() && text[i + 1] == '\n') ++line, ++i;
                ++i;
            }
            continue;
        }
        lineStart = false;
        if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
            while (i < text.size() && text[i] != '\n') ++i;
            continue;
        }
        if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
            const std::size_t close = text.find("*/", i + 2);
            if (close == std::string_view::npos) return parseError(line, "an unterminated /* comment");
            line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(i), text.begin() + static_cast<std::ptrdiff_t>(close), '\n'));
            i = close + 2;
            continue;
        }
        Token t;
        t.begin = i;
        t.line = line;
        std::size_t j = i + 1;
        if (identStart(c)) {
            while (j < text.size() && identChar(text[j])) ++j;
            t.kind = Token::Kind::Identifier;
        } else if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])))) {
            while (j < text.size() && (identChar(text[j]) || text[j] == '.')) ++j;
            t.kind = Token::Kind::Number;
        }
        t.text = text.substr(i, j - i);
        tokens.push_back(t);
        i = j;
    }
    return tokens;
}

bool is(const Token& t, std::string_view text) { return t.text == text; }

const std::string_view kQualifiers[] = {"uniform", "in",      "out",       "inout",   "buffer",  "patch",    "flat",     "smooth",
                                        "noperspective", "centroid", "sample", "const", "invariant", "precise", "highp", "mediump",
                                        "lowp",    "readonly", "writeonly", "coherent", "volatile", "restrict", "shared"};
bool isQualifier(std::string_view word) { return std::find(std::begin(kQualifiers), std::end(kQualifiers), word) != std::end(kQualifiers); }

std::optional<int> integerLiteral(std::string_view text) {
    if (!text.empty() && (text.back() == 'u' || text.back() == 'U')) text.remove_suffix(1);
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value <= 0) return std::nullopt;
    return value;
}

// One top-level statement: tokens [first, last] (last is its ';').
Result<std::optional<GlslGlobalDeclaration>> readDeclaration(std::string_view text, const std::vector<Token>& tokens, std::size_t first,
                                                             std::size_t last) {
    GlslGlobalDeclaration d;
    d.begin = tokens[first].begin;
    d.end = tokens[last].begin + 1;
    d.line = tokens[first].line;
    std::size_t i = first;
    if (is(tokens[i], "layout")) {
        if (i + 1 > last || !is(tokens[i + 1], "(")) return parseError(d.line, "layout without (");
        std::size_t close = i + 2;
        while (close < last && !is(tokens[close], ")")) ++close;
        if (close >= last) return parseError(d.line, "an unclosed layout(");
        d.hasLayout = true;
        d.layoutClose = tokens[close].begin;
        const std::size_t open = tokens[i + 1].begin + 1;
        d.layoutText = std::string(text.substr(open, d.layoutClose - open));
        i = close + 1;
    }
    while (i < last && tokens[i].kind == Token::Kind::Identifier && isQualifier(tokens[i].text)) d.qualifiers.emplace_back(tokens[i++].text);
    const bool storage = d.has("uniform") || d.has("in") || d.has("out") || d.has("buffer");
    if (!storage || i >= last) return std::optional<GlslGlobalDeclaration>();  // not an interface variable, or qualifiers alone
    if (tokens[i].kind != Token::Kind::Identifier) return parseError(d.line, "a declaration without a type");
    d.type = std::string(tokens[i++].text);
    if (i < last && is(tokens[i], "(")) return std::optional<GlslGlobalDeclaration>();  // a prototype, e.g. `out` inside its parameters
    if (i < last && is(tokens[i], "[")) return parseError(d.line, "an array type before the name");
    if (i < last && is(tokens[i], "{")) {  // an interface block: its members are not looked into
        d.isBlock = true;
        int depth = 0;
        for (; i < last; ++i) {
            if (is(tokens[i], "{")) ++depth;
            if (is(tokens[i], "}") && --depth == 0) break;
        }
        ++i;
        if (i < last && tokens[i].kind == Token::Kind::Identifier) {
            GlslDeclarator instance;
            instance.name = std::string(tokens[i].text);
            d.declarators.push_back(std::move(instance));
        }
        return std::optional<GlslGlobalDeclaration>(std::move(d));
    }
    while (i < last) {
        if (tokens[i].kind != Token::Kind::Identifier) return parseError(tokens[i].line, "a declaration of " + d.type + " without a name");
        GlslDeclarator v;
        v.name = std::string(tokens[i++].text);
        if (i < last && is(tokens[i], "[")) {
            v.isArray = true;
            if (i + 1 < last && is(tokens[i + 1], "]")) {
                i += 2;
            } else if (i + 2 < last && is(tokens[i + 2], "]") && integerLiteral(tokens[i + 1].text)) {
                v.arraySize = integerLiteral(tokens[i + 1].text);
                i += 3;
            } else {
                return parseError(tokens[i].line, "the array size of " + v.name + " is not an integer literal");
            }
            if (i < last && is(tokens[i], "[")) return parseError(tokens[i].line, v.name + " has more than one array dimension");
        }
        if (i < last && is(tokens[i], "=")) {  // skip the initializer up to a ',' outside brackets
            v.hasInitializer = true;
            int depth = 0;
            for (++i; i < last; ++i) {
                if (is(tokens[i], "(") || is(tokens[i], "[") || is(tokens[i], "{")) ++depth;
                if (is(tokens[i], ")") || is(tokens[i], "]") || is(tokens[i], "}")) --depth;
                if (depth == 0 && is(tokens[i], ",")) break;
            }
        }
        d.declarators.push_back(std::move(v));
        if (i < last && !is(tokens[i], ",")) return parseError(tokens[i].line, "unexpected '" + std::string(tokens[i].text) + "' in a declaration");
        if (i < last) ++i;
    }
    return std::optional<GlslGlobalDeclaration>(std::move(d));
}

}  // namespace

bool GlslGlobalDeclaration::has(std::string_view qualifier) const {
    return std::find(qualifiers.begin(), qualifiers.end(), qualifier) != qualifiers.end();
}

std::optional<int> GlslGlobalDeclaration::layoutValue(std::string_view key) const {
    auto tokens = tokenize(layoutText);
    if (!tokens) return std::nullopt;
    const std::vector<Token>& t = *tokens;
    for (std::size_t i = 0; i + 2 < t.size(); ++i)
        if (is(t[i], key) && is(t[i + 1], "=") && (i == 0 || is(t[i - 1], ","))) {
            int value = 0;
            const std::string_view digits = t[i + 2].text;
            const auto [stop, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
            if (ec == std::errc() && stop == digits.data() + digits.size()) return value;
        }
    return std::nullopt;
}

Result<std::vector<GlslGlobalDeclaration>> globalDeclarations(std::string_view text) {
    auto tokenized = tokenize(text);
    if (!tokenized) return std::move(tokenized).error();
    const std::vector<Token>& tokens = *tokenized;
    std::vector<GlslGlobalDeclaration> out;
    int braces = 0, parens = 0;
    std::size_t start = 0;  // the statement's first token
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        const Token& t = tokens[i];
        if (is(t, "(")) ++parens;
        if (is(t, ")") && --parens < 0) return parseError(t.line, "an unbalanced ')'");
        if (is(t, "{")) {
            if (braces == 0 && parens == 0 && i > start && is(tokens[i - 1], ")")) {  // a function body: skip it whole
                int depth = 0;
                for (; i < tokens.size(); ++i) {
                    if (is(tokens[i], "{")) ++depth;
                    if (is(tokens[i], "}") && --depth == 0) break;
                }
                if (i == tokens.size()) return parseError(t.line, "an unclosed function body");
                start = i + 1;
                continue;
            }
            ++braces;
        }
        if (is(t, "}") && --braces < 0) return parseError(t.line, "an unbalanced '}'");
        if (is(t, ";") && braces == 0 && parens == 0) {
            if (i > start) {
                auto declaration = readDeclaration(text, tokens, start, i);
                if (!declaration) return std::move(declaration).error();
                if (*declaration) out.push_back(std::move(**declaration));
            }
            start = i + 1;
        }
    }
    if (braces != 0 || parens != 0) return parseError(tokens.empty() ? 1 : tokens.back().line, "unbalanced brackets at the end");
    if (start < tokens.size()) return parseError(tokens[start].line, "a statement without its ';' at the end");
    return out;
}

std::vector<std::size_t> identifierOffsets(std::string_view text, std::string_view name) {
    std::vector<std::size_t> out;
    auto tokens = tokenize(text);
    if (!tokens) return out;
    for (const Token& t : *tokens)
        if (t.kind == Token::Kind::Identifier && t.text == name) out.push_back(t.begin);
    return out;
}

}  // namespace relevo
