// GLSL spelling of types, literals and conversions.
#include "core/glsl_syntax.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace relevo::glsl {

std::string typeName(PinType t) {
    switch (t) {
        case PinType::Vec2: return "vec2";
        case PinType::Vec3: return "vec3";
        case PinType::Float:
        case PinType::Generic: break;
    }
    return "float";
}

std::string typeName(ParamType t) {
    switch (t) {
        case ParamType::Float: return "float";
        case ParamType::Int:
        case ParamType::Enum: return "int";
        case ParamType::Vec2: return "vec2";
        case ParamType::Vec3:
        case ParamType::Color: return "vec3";
        case ParamType::String: break;
    }
    return "";
}

std::string floatLiteral(double x) {
    if (!std::isfinite(x)) x = 0.0;  // node definitions hold finite constants; never emit inf/nan
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", x);
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

std::string literal(PinType t, const std::array<double, 3>& v) {
    const int n = dimension(t);
    if (n <= 1) return floatLiteral(v[0]);
    std::string s = typeName(t) + "(";
    for (int i = 0; i < n; ++i) s += (i ? ", " : "") + floatLiteral(v[static_cast<std::size_t>(i)]);
    return s + ")";
}

std::string convert(const std::string& expression, PinType from, PinType to) {
    if (from == to) return expression;
    // conversionTable() allows only float → vecN splats besides identity.
    return typeName(to) + "(" + expression + ")";
}

std::string padToVec3(const std::string& expression, PinType from) {
    switch (from) {
        case PinType::Vec3: return expression;
        case PinType::Vec2: return "vec3(" + expression + ", 0.0)";
        default: return "vec3(" + expression + ", 0.0, 0.0)";
    }
}

std::string jetTypeName(PinType t) {
    switch (t) {
        case PinType::Vec2: return "mat3x2";
        case PinType::Vec3: return "mat3";
        case PinType::Float:
        case PinType::Generic: break;
    }
    return "vec3";
}

std::string jetLiteral(PinType t, const std::array<double, 3>& v) { return jetConstant(literal(t, v)); }
std::string jetConstant(const std::string& expression) { return "relevo_jetConstant(" + expression + ")"; }

std::string leadingComponents(const std::string& expression, PinType from, PinType to) {
    if (from == to) return expression;
    return expression + (to == PinType::Float ? ".x" : to == PinType::Vec2 ? ".xy" : ".xyz");
}

std::string jetConvert(const std::string& expression, PinType from, PinType to) {
    if (from == to) return expression;
    // conversionTable() allows only float → vecN splats besides identity.
    return (to == PinType::Vec2 ? "relevo_jetSplat2(" : "relevo_jetSplat3(") + expression + ")";
}

std::string padJetToVec3(const std::string& expression, PinType from) {
    return from == PinType::Vec3 ? expression : "relevo_jetPad3(" + expression + ")";
}

std::string nodeFunction(std::string_view nodeType) { return "node_" + std::string(nodeType); }

namespace {
// GLSL 4.60 (§3.6 keywords and words reserved for future use, §8 built-in functions), sorted. The
// vector, matrix, sampler and image type names are matched by pattern in isReservedWord.
constexpr std::string_view kReservedWords[] = {
    "EmitStreamVertex", "EmitVertex", "EndPrimitive", "EndStreamPrimitive", "abs", "acos", "acosh", "active",
    "all", "allInvocations", "allInvocationsEqual", "any", "anyInvocation", "asin", "asinh", "asm", "atan", "atanh",
    "atomicAdd", "atomicAnd", "atomicCompSwap", "atomicCounter", "atomicCounterDecrement", "atomicCounterIncrement",
    "atomicExchange", "atomicMax", "atomicMin", "atomicOr", "atomicXor", "atomic_uint", "attribute", "barrier",
    "bitCount", "bitfieldExtract", "bitfieldInsert", "bitfieldReverse", "bool", "break", "buffer", "case", "cast",
    "ceil", "centroid", "clamp", "class", "coherent", "common", "const", "continue", "cos", "cosh", "cross", "dFdx",
    "dFdxCoarse", "dFdxFine", "dFdy", "dFdyCoarse", "dFdyFine", "default", "degrees", "determinant", "discard",
    "distance", "do", "dot", "double", "else", "enum", "equal", "exp", "exp2", "extern", "external", "faceforward",
    "false", "filter", "findLSB", "findMSB", "fixed", "flat", "float", "floatBitsToInt", "floatBitsToUint", "floor",
    "fma", "for", "fract", "frexp", "ftransform", "fwidth", "fwidthCoarse", "fwidthFine", "goto", "greaterThan",
    "greaterThanEqual", "groupMemoryBarrier", "half", "highp", "if", "imageAtomicAdd", "imageAtomicAnd",
    "imageAtomicCompSwap", "imageAtomicExchange", "imageAtomicMax", "imageAtomicMin", "imageAtomicOr",
    "imageAtomicXor", "imageLoad", "imageSamples", "imageSize", "imageStore", "imulExtended", "in", "inline", "inout",
    "input", "int", "intBitsToFloat", "interface", "interpolateAtCentroid", "interpolateAtOffset",
    "interpolateAtSample", "invariant", "inverse", "inversesqrt", "isinf", "isnan", "layout", "ldexp", "length",
    "lessThan", "lessThanEqual", "log", "log2", "long", "lowp", "matrixCompMult", "max", "mediump", "memoryBarrier",
    "memoryBarrierAtomicCounter", "memoryBarrierBuffer", "memoryBarrierImage", "memoryBarrierShared", "min", "mix",
    "mod", "modf", "namespace", "noinline", "noise1", "noise2", "noise3", "noise4", "noperspective", "normalize",
    "not", "notEqual", "out", "outerProduct", "output", "packDouble2x32", "packHalf2x16", "packSnorm2x16",
    "packSnorm4x8", "packUnorm2x16", "packUnorm4x8", "partition", "patch", "pow", "precise", "precision", "public",
    "radians", "readonly", "reflect", "refract", "resource", "restrict", "return", "round", "roundEven", "sample",
    "shadow1D", "shadow2D", "shared", "short", "sign", "sin", "sinh", "sizeof", "smooth", "smoothstep", "sqrt",
    "static", "step", "struct", "subpassLoad", "subroutine", "superp", "switch", "tan", "tanh", "template",
    "texelFetch", "texelFetchOffset", "texture", "texture1D", "texture2D", "texture3D", "textureCube",
    "textureGather", "textureGatherOffset", "textureGatherOffsets", "textureGrad", "textureGradOffset", "textureLod",
    "textureLodOffset", "textureOffset", "textureProj", "textureProjGrad", "textureProjGradOffset", "textureProjLod",
    "textureProjLodOffset", "textureProjOffset", "textureQueryLevels", "textureQueryLod", "textureSamples",
    "textureSize", "this", "transpose", "true", "trunc", "typedef", "uaddCarry", "uint", "uintBitsToFloat",
    "umulExtended", "uniform", "union", "unpackDouble2x32", "unpackHalf2x16", "unpackSnorm2x16", "unpackSnorm4x8",
    "unpackUnorm2x16", "unpackUnorm4x8", "unsigned", "using", "usubBorrow", "varying", "void", "volatile", "while",
    "writeonly"};

bool startsWith(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }
bool digits234(std::string_view s) { return s.size() == 1 && s[0] >= '2' && s[0] <= '4'; }
// vec2 … bvec4, ivec, uvec, dvec, hvec, fvec; mat2 … dmat4x4.
bool vectorOrMatrixType(std::string_view s) {
    if (!s.empty() && std::string_view("biudhf").find(s[0]) != std::string_view::npos && startsWith(s.substr(1), "vec"))
        s.remove_prefix(1);
    if (startsWith(s, "vec")) return digits234(s.substr(3));
    if (startsWith(s, "dmat")) s.remove_prefix(1);
    if (!startsWith(s, "mat")) return false;
    s.remove_prefix(3);
    return digits234(s.substr(0, 1)) && (s.size() == 1 || (s.size() == 3 && s[1] == 'x' && digits234(s.substr(2))));
}
}  // namespace

bool isReservedWord(std::string_view name) {
    if (std::find(std::begin(kReservedWords), std::end(kReservedWords), name) != std::end(kReservedWords)) return true;
    if (name.find("__") != std::string_view::npos) return true;
    for (std::string_view prefix : {"gl_", "relevo_", "RELEVO_", "node_"})
        if (startsWith(name, prefix)) return true;
    // Opaque types: sampler2D, isampler2DArray, samplerCubeShadow, samplerBuffer, uimage3D, subpassInputMS ...
    for (std::string_view prefix : {"sampler", "isampler", "usampler", "image", "iimage", "uimage"}) {
        if (!startsWith(name, prefix)) continue;
        const std::string_view rest = name.substr(prefix.size());
        if ((!rest.empty() && rest[0] >= '1' && rest[0] <= '3') || startsWith(rest, "Cube") || rest == "Buffer") return true;
    }
    for (std::string_view prefix : {"subpassInput", "isubpassInput", "usubpassInput"})
        if (name == prefix || (startsWith(name, prefix) && name.substr(prefix.size()) == "MS")) return true;
    return vectorOrMatrixType(name);
}
std::string includeLine(const std::string& shaderPath) { return "#pragma relevo include \"" + shaderPath + "\""; }
std::string defineLine(std::string_view macro) {
    const bool identifier = !macro.empty() && !(macro[0] >= '0' && macro[0] <= '9') &&
                            std::all_of(macro.begin(), macro.end(), [](char c) {
                                return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
                            });
    return identifier ? "#define " + std::string(macro) + "\n" : std::string();
}
std::string lineMarker(int line, int sourceNumber) {
    std::string marker;
    appendLineMarker(marker, line, sourceNumber);
    marker.pop_back();  // the '\n'
    return marker;
}

void appendLineMarker(std::string& out, int line, int sourceNumber) {
    // "#line ", up to 20 characters of a long long, ' ', up to 11 of an int, '\n': one append.
    char marker[48] = "#line ";
    char* end = std::to_chars(marker + 6, marker + 26, static_cast<long long>(sourceNumber) * kLinesPerSource + line).ptr;
    *end++ = ' ';
    end = std::to_chars(end, end + 11, sourceNumber).ptr;
    *end++ = '\n';
    out.append(marker, end);
}

}  // namespace relevo::glsl
