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
