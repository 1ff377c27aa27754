// Every node type's GLSL (shaders/nodes/<type>.glsl, as the build embeds it) against its definition.
// GLSL matches a call's arguments by position, so a snippet whose arguments drift from the
// definition's pin and parameter lists (a parameter added or moved on one side only) still compiles
// and then computes with its neighbour's value. This test couples the two by name: each function the
// generator calls (core/glsl_generator.cpp) must take, in the generator's order, arguments of the
// definition's GLSL types named as the definition's pins and parameters (glsl::isReservedWord gives
// the one exception: a trailing underscore).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "core/glsl_syntax.h"
#include "core/node_def.h"
#include "core/shader_library.h"

namespace relevo {
namespace {

// [SECTION] The snippet's side: every `void node_...(...)` in a GLSL text.
struct GlslArgument {
    std::string qualifier;  // "", "in", "out", "inout" (and any other qualifier words, space-separated)
    std::string type;
    std::string name;
};
struct GlslFunction {
    std::string name;
    std::vector<GlslArgument> arguments;
    int line = 0;
};

// The text with comments and preprocessor lines blanked (line breaks kept, for line numbers).
std::string codeOf(std::string_view text) {
    std::string code(text);
    for (std::size_t i = 0; i < code.size(); ++i) {
        if (code.compare(i, 2, "//") == 0) {
            for (; i < code.size() && code[i] != '\n'; ++i) code[i] = ' ';
        } else if (code.compare(i, 2, "/*") == 0) {
            const std::size_t end = std::min(code.find("*/", i + 2), code.size() - 2) + 2;
            for (; i < end; ++i)
                if (code[i] != '\n') code[i] = ' ';
            --i;
        }
    }
    std::size_t lineStart = 0;
    while (lineStart < code.size()) {
        std::size_t lineEnd = code.find('\n', lineStart);
        if (lineEnd == std::string::npos) lineEnd = code.size();
        const std::size_t first = code.find_first_not_of(" \t", lineStart);
        if (first < lineEnd && code[first] == '#') std::fill(code.begin() + static_cast<std::ptrdiff_t>(first), code.begin() + static_cast<std::ptrdiff_t>(lineEnd), ' ');
        lineStart = lineEnd + 1;
    }
    return code;
}

std::vector<std::string> words(const std::string& s) {
    std::vector<std::string> w;
    std::string current;
    for (char ch : s) {
        if (std::isspace(static_cast<unsigned char>(ch))) {
            if (!current.empty()) w.push_back(current);
            current.clear();
        } else {
            current += ch;
        }
    }
    if (!current.empty()) w.push_back(current);
    return w;
}

// Every definition of a function named node_... (prototypes skipped), with its arguments.
std::vector<GlslFunction> nodeFunctions(std::string_view text) {
    const std::string code = codeOf(text);
    static const std::regex head(R"(\bvoid\s+(node_\w+)\s*\()");
    std::vector<GlslFunction> found;
    for (auto it = std::sregex_iterator(code.begin(), code.end(), head); it != std::sregex_iterator(); ++it) {
        GlslFunction f;
        f.name = (*it)[1].str();
        const std::size_t at = static_cast<std::size_t>(it->position());
        f.line = 1 + static_cast<int>(std::count(code.begin(), code.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
        const std::size_t open = at + static_cast<std::size_t>(it->length());
        const std::size_t close = code.find(')', open);
        if (close != std::string::npos) {
            const std::size_t next = code.find_first_not_of(" \t\r\n", close + 1);
            if (next != std::string::npos && code[next] == ';') continue;  // a prototype: its definition counts
        }
        std::string list = code.substr(open, close == std::string::npos ? std::string::npos : close - open);
        std::size_t start = 0;
        while (start <= list.size()) {
            std::size_t comma = list.find(',', start);
            if (comma == std::string::npos) comma = list.size();
            std::vector<std::string> w = words(list.substr(start, comma - start));
            if (!w.empty() && !(w.size() == 1 && w[0] == "void")) {
                GlslArgument a;
                a.name = w.back();
                a.type = w.size() >= 2 ? w[w.size() - 2] : "";
                for (std::size_t k = 0; k + 2 < w.size(); ++k) a.qualifier += (a.qualifier.empty() ? "" : " ") + w[k];
                f.arguments.push_back(std::move(a));
            }
            start = comma + 1;
        }
        found.push_back(std::move(f));
    }
    return found;
}

// [SECTION] The definition's side: the arguments the generator passes, in its order.
enum class Part { Node, Begin, Octave, End };  // node_<type>, or the octave protocol of octaveLoop nodes

struct Expected {
    GlslArgument argument;
    std::string what;  // "input 'x'", "parameter 'min'", "output 'out'", "the surface point" ...
};

std::string functionName(const NodeDef& def, Part part, bool jet) {
    static const char* suffix[] = {"", "_begin", "_octave", "_end"};
    return glsl::nodeFunction(def.type) + suffix[static_cast<int>(part)] + (jet ? "_jet" : "");
}

bool isGeneric(const NodeDef& def) {
    auto generic = [](const PinDef& p) { return p.type == PinType::Generic; };
    return std::any_of(def.inputs.begin(), def.inputs.end(), generic) || std::any_of(def.outputs.begin(), def.outputs.end(), generic);
}

// core/glsl_generator.cpp, Emitter::emitCall and octaveGroup: [the octave index], [the surface point
// where readsSurfacePoint], the inputs (not to _begin), the parameters that are neither text nor an
// input's inline value (a specialised one as an int literal), [the image's sampler], then the outputs
// (out) or the octave state; _end takes the state and the first output. `generic` is the type the
// node's generic pins resolve to.
std::vector<Expected> expectedArguments(const NodeDef& def, Part part, bool jet, PinType generic) {
    auto typeOf = [&](PinType t) {
        const PinType concrete = t == PinType::Generic ? generic : t;
        return jet ? glsl::jetTypeName(concrete) : glsl::typeName(concrete);
    };
    const std::string state = jet ? "RelevoOctaveJets" : "RelevoOctaves";
    std::vector<Expected> e;
    auto add = [&](std::string qualifier, std::string type, std::string name, std::string what) {
        e.push_back({{std::move(qualifier), std::move(type), std::move(name)}, std::move(what)});
    };
    if (part == Part::End) {
        add("", state, "s", "the octave state");
        add("out", typeOf(def.outputs.at(0).type), def.outputs.at(0).name, "output '" + def.outputs.at(0).name + "'");
    } else {
        if (part == Part::Octave) add("", "int", "i", "the octave index");
        if (def.readsSurfacePoint) {
            add("", typeOf(PinType::Vec3), "posObject", "the surface point's position");
            add("", typeOf(PinType::Vec2), "uv", "the surface point's uv");
            add("", typeOf(PinType::Vec3), "normalObject", "the surface point's normal");
        }
        if (part != Part::Begin)
            for (const PinDef& pin : def.inputs) add("", typeOf(pin.type), pin.name, "input '" + pin.name + "'");
        for (std::size_t p = 0; p < def.params.size(); ++p) {
            const ParamDef& param = def.params[p];
            if (param.type == ParamType::String || param.inputValue) continue;
            const bool specialised =
                std::find(def.specialisedParams.begin(), def.specialisedParams.end(), static_cast<int>(p)) != def.specialisedParams.end();
            add("", specialised ? "int" : glsl::typeName(param.type), param.name, "parameter '" + param.name + "'");
        }
        if (def.readsImage) add("", "sampler2D", "image", "the image");
        if (part == Part::Node)
            for (const PinDef& pin : def.outputs) add("out", typeOf(pin.type), pin.name, "output '" + pin.name + "'");
        else
            add(part == Part::Begin ? "out" : "inout", state, "s", "the octave state");
    }
    // The naming rule (glsl::isReservedWord): a name GLSL reserves, or one an earlier argument has,
    // takes a trailing underscore.
    std::set<std::string> seen;
    for (Expected& x : e) {
        if (glsl::isReservedWord(x.argument.name) || seen.count(x.argument.name)) x.argument.name += '_';
        seen.insert(x.argument.name);
    }
    return e;
}

// [SECTION] The comparison.
std::string spelled(const GlslArgument& a) { return (a.qualifier.empty() ? "" : a.qualifier + " ") + a.type + " " + a.name; }

// What is wrong with one overload against the arguments it should take (nothing when it matches).
void compare(const NodeDef& def, const GlslFunction& f, const std::string& overload, const std::vector<Expected>& expected,
             std::vector<std::string>& problems) {
    const std::string where = def.type + ": " + f.name + overload + " (nodes/" + def.type + ".glsl:" + std::to_string(f.line) + ")";
    const std::size_t n = std::min(f.arguments.size(), expected.size());
    for (std::size_t k = 0; k < n; ++k) {
        const GlslArgument& got = f.arguments[k];
        const GlslArgument& want = expected[k].argument;
        const std::string qualifier = got.qualifier == "in" ? "" : got.qualifier;  // `in` is the default
        const std::string position = " argument " + std::to_string(k + 1) + " (" + expected[k].what + ")";
        if (got.name != want.name)
            problems.push_back(where + position + ": GLSL names it '" + got.name + "', the definition '" + want.name + "'");
        if (got.type != want.type || qualifier != want.qualifier)
            problems.push_back(where + position + ": GLSL declares '" + spelled(got) + "', the definition gives '" + spelled(want) + "'");
    }
    if (f.arguments.size() != expected.size()) {
        std::string list;
        for (const Expected& x : expected) list += (list.empty() ? "" : ", ") + spelled(x.argument);
        problems.push_back(where + ": " + std::to_string(f.arguments.size()) + " arguments, the definition " +
                           std::to_string(expected.size()) + ": (" + list + ")");
    }
}

// Every problem of a node type's GLSL text: functions missing, unexpected or duplicated, and each
// overload's arguments.
std::vector<std::string> signatureProblems(const NodeDef& def, std::string_view text) {
    std::vector<std::string> problems;
    const std::vector<GlslFunction> functions = nodeFunctions(text);
    const std::vector<Part> parts = def.octaveLoop ? std::vector<Part>{Part::Begin, Part::Octave, Part::End} : std::vector<Part>{Part::Node};
    const bool generic = isGeneric(def);
    std::set<std::string> known;
    for (Part part : parts) {
        for (bool jet : {false, true}) {
            const std::string name = functionName(def, part, jet);
            known.insert(name);
            std::vector<const GlslFunction*> overloads;
            for (const GlslFunction& f : functions)
                if (f.name == name) overloads.push_back(&f);
            if (overloads.empty()) {
                problems.push_back(def.type + ": nodes/" + def.type + ".glsl has no " + name);
                continue;
            }
            if (!generic) {
                if (overloads.size() > 1) problems.push_back(def.type + ": " + name + " has " + std::to_string(overloads.size()) + " overloads, the definition one");
                compare(def, *overloads[0], "", expectedArguments(def, part, jet, PinType::Float), problems);
                continue;
            }
            // One overload per type the generic pins take: float, vec2, vec3 (as jets: vec3, mat3x2, mat3).
            std::set<PinType> covered;
            for (const GlslFunction* f : overloads) {
                // Which type this overload is for: the one whose expected arguments it matches best.
                PinType best = PinType::Float;
                std::size_t bestScore = 0;
                for (PinType t : {PinType::Float, PinType::Vec2, PinType::Vec3}) {
                    const std::vector<Expected> e = expectedArguments(def, part, jet, t);
                    std::size_t score = 0;
                    for (std::size_t k = 0; k < std::min(e.size(), f->arguments.size()); ++k) score += f->arguments[k].type == e[k].argument.type;
                    if (score > bestScore) best = t, bestScore = score;
                }
                if (!covered.insert(best).second)
                    problems.push_back(def.type + ": " + name + " has two overloads for generic " + std::string(pinTypeName(best)));
                compare(def, *f, " (generic " + std::string(pinTypeName(best)) + ")", expectedArguments(def, part, jet, best), problems);
            }
            for (PinType t : {PinType::Float, PinType::Vec2, PinType::Vec3})
                if (!covered.count(t)) problems.push_back(def.type + ": " + name + " has no overload for generic " + std::string(pinTypeName(t)));
        }
    }
    for (const GlslFunction& f : functions)
        if (!known.count(f.name))
            problems.push_back(def.type + ": nodes/" + def.type + ".glsl:" + std::to_string(f.line) + " defines " + f.name +
                               ", which the generator never calls (helpers are named relevo_...)");
    return problems;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
}

TEST(GlslSignature, EverySnippetMatchesItsDefinition) {
    for (const NodeDef& def : nodeLibrary()) {
        SCOPED_TRACE(def.type);
        const std::optional<std::string_view> text = embeddedShaderFile("nodes/" + def.type + ".glsl");
        ASSERT_TRUE(text) << "no embedded shaders/nodes/" << def.type << ".glsl";
        const std::vector<std::string> problems = signatureProblems(def, *text);
        EXPECT_TRUE(problems.empty()) << joined(problems);
    }
}

TEST(GlslSignature, EveryNodeSnippetHasADefinition) {
    for (const std::string& path : shaderFilePaths()) {
        if (path.rfind("nodes/", 0) != 0) continue;
        const std::string type = path.substr(6, path.size() - 6 - std::string(".glsl").size());
        EXPECT_NE(findNodeDef(type), nullptr) << "shaders/" << path << " belongs to no node type";
    }
}

// The check itself fails, and says where, when a snippet drifts: clamp's snippet with its max_
// argument named hi (as it once was), and with it missing.
TEST(GlslSignature, ADriftedSnippetIsReported) {
    const NodeDef& clamp = *findNodeDef("clamp");
    const std::string text(*embeddedShaderFile("nodes/clamp.glsl"));
    ASSERT_TRUE(signatureProblems(clamp, text).empty());

    std::string renamed = text;
    const std::size_t at = renamed.find("float max_");
    ASSERT_NE(at, std::string::npos);
    renamed.replace(at, std::string("float max_").size(), "float hi");
    const std::vector<std::string> problems = signatureProblems(clamp, renamed);
    ASSERT_EQ(problems.size(), 1u) << joined(problems);
    EXPECT_NE(problems[0].find("clamp: node_clamp (generic float)"), std::string::npos) << problems[0];
    EXPECT_NE(problems[0].find("argument 3 (parameter 'max')"), std::string::npos) << problems[0];
    EXPECT_NE(problems[0].find("GLSL names it 'hi', the definition 'max_'"), std::string::npos) << problems[0];

    std::string shorter = text;
    shorter.erase(shorter.find(", float max_"), std::string(", float max_").size());
    const std::vector<std::string> missing = signatureProblems(clamp, shorter);
    ASSERT_FALSE(missing.empty());
    EXPECT_NE(joined(missing).find("3 arguments, the definition 4"), std::string::npos) << joined(missing);
}

TEST(GlslSignature, ReservedWords) {
    for (const char* name : {"min", "max", "out", "clamp", "distance", "length", "input", "sample", "smooth", "vec3", "mat3x2",
                             "sampler2D", "gl_Position", "relevo_noise", "a__b"})
        EXPECT_TRUE(glsl::isReservedWord(name)) << name;
    for (const char* name : {"x", "fac", "color", "value", "offset", "scale", "vector", "images", "samples", "steps", "edge0", "point_1"})
        EXPECT_FALSE(glsl::isReservedWord(name)) << name;
}

}  // namespace
}  // namespace relevo
