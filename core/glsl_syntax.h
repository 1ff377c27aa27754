// GLSL spelling of Relevo's types and values: the only place the generator turns data into GLSL words
// (MaterialX keeps this in its Syntax class; so do we).
#pragma once
#include <string>

#include "core/types.h"

namespace relevo::glsl {

std::string typeName(PinType t);    // float, vec2, vec3
std::string typeName(ParamType t);  // float, int, vec2, vec3 (String has none)
std::string literal(PinType t, const std::array<double, 3>& v);  // e.g. vec3(0.8, 0.8, 0.8)
std::string floatLiteral(double x);  // always with a decimal point or exponent: 2.0, 1e-05
// Expression converting `expression` of type from to type to, following conversionTable().
std::string convert(const std::string& expression, PinType from, PinType to);
// Pads to vec3 with zeros (for probes): float x → vec3(x, 0.0, 0.0).
std::string padToVec3(const std::string& expression, PinType from);

// The same for jets (shaders/lib/jet.glsl): a float jet is a vec3, a vec2 jet a mat3x2, a vec3 jet a
// mat3; constants have zero derivatives.
std::string jetTypeName(PinType t);  // vec3, mat3x2, mat3
std::string jetLiteral(PinType t, const std::array<double, 3>& v);
// The jet of a constant expression: its value with zero derivatives.
std::string jetConstant(const std::string& expression);
// The first dimension(to) components of an expression of type `from` (to no wider than from), e.g.
// "u.xy"; the expression itself when the types are equal.
std::string leadingComponents(const std::string& expression, PinType from, PinType to);
std::string jetConvert(const std::string& expression, PinType from, PinType to);
std::string padJetToVec3(const std::string& expression, PinType from);  // a mat3 jet

std::string nodeFunction(std::string_view nodeType);  // node_<type>
// Whether a name cannot be a GLSL identifier of ours: a keyword or word reserved for future use
// (out, input, sample, smooth, vec3, sampler2D ...), a built-in function (min, max, clamp, distance,
// length ...), or in a reserved name space (gl_, a double underscore) or ours (relevo_, RELEVO_, node_).
// The arguments of a node's GLSL functions are named as its pins and parameters, with a trailing
// underscore where the name is one of these (clamp's min_ and max_, the out_ of the math nodes) or an
// earlier argument of the same function already has it (hsv's colour output color_ after its input
// color). tests/core/glsl_signature_test.cpp checks every snippet against its definition so.
bool isReservedWord(std::string_view name);
std::string includeLine(const std::string& shaderPath);  // #pragma relevo include "path"
// "#define NAME\n" for one of the generator's own fixed macro names (letters, digits, '_'; never text
// from a preset: anything else is refused as an empty string).
std::string defineLine(std::string_view macro);
// #line marker for line `line` of source-string `sourceNumber`. The emitted line number is
// sourceNumber · kLinesPerSource + line, so the origin can be recovered from the line alone when a
// driver reports source 0 (Mesa does for semantic errors).
inline constexpr long long kLinesPerSource = 1000;
std::string lineMarker(int line, int sourceNumber);
// The same marker and its '\n', appended to out without temporaries: the generator and assembler
// write one for every node line and every pragma.
void appendLineMarker(std::string& out, int line, int sourceNumber);

}  // namespace relevo::glsl
