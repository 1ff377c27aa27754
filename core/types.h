// Pin and parameter types, runtime values, and the one table of implicit type conversions.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace relevo {

// The types a pin carries. Generic pins take the node's resolved type (float, vec2 or vec3).
enum class PinType { Float, Vec2, Vec3, Generic };

int dimension(PinType t);            // 1, 2 or 3 (Generic: 0)
PinType vectorType(int dimension);   // 1 → Float, 2 → Vec2, 3 → Vec3
std::string_view pinTypeName(PinType t);  // "float", "vec2", "vec3", "generic"

// A value flowing through the graph. Components past the dimension are zero.
struct Value {
    PinType type = PinType::Float;
    std::array<double, 3> v{0.0, 0.0, 0.0};

    static Value scalar(double x) { return {PinType::Float, {x, 0.0, 0.0}}; }
    static Value vec2(double x, double y) { return {PinType::Vec2, {x, y, 0.0}}; }
    static Value vec3(double x, double y, double z) { return {PinType::Vec3, {x, y, z}}; }
    double operator[](int i) const { return v[static_cast<std::size_t>(i)]; }
    double& operator[](int i) { return v[static_cast<std::size_t>(i)]; }
};

// How a value of one type reaches a pin of another. The conversion table lives in types.cpp and is
// the only place that says which links are legal; validation, evaluator and code generator all ask it.
enum class Conversion { Identity, Splat };
struct ConversionRule {
    PinType from;
    PinType to;
    Conversion conversion;
    const char* description;
};
const std::array<ConversionRule, 5>& conversionTable();
std::optional<Conversion> conversionBetween(PinType from, PinType to);

// Applies a conversion to a concrete value (from must be a concrete type, to a concrete type).
Value convertValue(const Value& value, PinType to);

// Parameter types; Color is a vec3 shown with a colour picker, Enum an integer index into names.
enum class ParamType { Float, Int, Vec2, Vec3, Color, Enum, String };
std::string_view paramTypeName(ParamType t);

struct ParamValue {
    ParamType type = ParamType::Float;
    std::array<double, 3> number{0.0, 0.0, 0.0};  // Float/Int/Enum use number[0]
    std::string text;                              // String only

    static ParamValue makeFloat(double x) { return {ParamType::Float, {x, 0, 0}, {}}; }
    static ParamValue makeInt(int x) { return {ParamType::Int, {double(x), 0, 0}, {}}; }
    static ParamValue makeEnum(int x) { return {ParamType::Enum, {double(x), 0, 0}, {}}; }
    static ParamValue makeVec2(double x, double y) { return {ParamType::Vec2, {x, y, 0}, {}}; }
    static ParamValue makeVec3(double x, double y, double z) { return {ParamType::Vec3, {x, y, z}, {}}; }
    static ParamValue makeColor(double r, double g, double b) { return {ParamType::Color, {r, g, b}, {}}; }
    static ParamValue makeString(std::string s) { return {ParamType::String, {0, 0, 0}, std::move(s)}; }
    int asInt() const { return static_cast<int>(number[0]); }
    bool operator==(const ParamValue&) const = default;
};
int componentCount(ParamType t);  // numbers stored for the type: 1, 2, 3, or 0 for String

}  // namespace relevo
