// Pin/parameter type helpers and the implicit conversion table.
#include "core/types.h"

namespace relevo {

int dimension(PinType t) {
    switch (t) {
        case PinType::Float: return 1;
        case PinType::Vec2: return 2;
        case PinType::Vec3: return 3;
        case PinType::Generic: return 0;
    }
    return 0;
}

PinType vectorType(int d) { return d == 3 ? PinType::Vec3 : d == 2 ? PinType::Vec2 : PinType::Float; }

std::string_view pinTypeName(PinType t) {
    switch (t) {
        case PinType::Float: return "float";
        case PinType::Vec2: return "vec2";
        case PinType::Vec3: return "vec3";
        case PinType::Generic: return "generic";
    }
    return "?";
}

const std::array<ConversionRule, 5>& conversionTable() {
    // Deliberately small: widening a scalar is always meaningful; dropping or inventing vector
    // components silently is not, so vec2↔vec3 and vecN→float need an explicit split/combine.
    static const std::array<ConversionRule, 5> table{{
        {PinType::Float, PinType::Float, Conversion::Identity, "float → float"},
        {PinType::Vec2, PinType::Vec2, Conversion::Identity, "vec2 → vec2"},
        {PinType::Vec3, PinType::Vec3, Conversion::Identity, "vec3 → vec3"},
        {PinType::Float, PinType::Vec2, Conversion::Splat, "float → vec2(x, x)"},
        {PinType::Float, PinType::Vec3, Conversion::Splat, "float → vec3(x, x, x)"},
    }};
    return table;
}

std::optional<Conversion> conversionBetween(PinType from, PinType to) {
    for (const ConversionRule& rule : conversionTable())
        if (rule.from == from && rule.to == to) return rule.conversion;
    return std::nullopt;
}

Value convertValue(const Value& value, PinType to) {
    if (value.type == to) return value;
    Value out;
    out.type = to;
    for (int i = 0; i < dimension(to); ++i) out[i] = value[0];  // the only non-identity rule is splat
    return out;
}

std::string_view paramTypeName(ParamType t) {
    switch (t) {
        case ParamType::Float: return "float";
        case ParamType::Int: return "int";
        case ParamType::Vec2: return "vec2";
        case ParamType::Vec3: return "vec3";
        case ParamType::Color: return "color";
        case ParamType::Enum: return "enum";
        case ParamType::String: return "string";
    }
    return "?";
}

int componentCount(ParamType t) {
    switch (t) {
        case ParamType::Float:
        case ParamType::Int:
        case ParamType::Enum: return 1;
        case ParamType::Vec2: return 2;
        case ParamType::Vec3:
        case ParamType::Color: return 3;
        case ParamType::String: return 0;
    }
    return 0;
}

}  // namespace relevo
