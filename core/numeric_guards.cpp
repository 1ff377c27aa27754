// Numeric guards (core/numeric_guards.h): where float32 on the GPU and double on the CPU part ways
// on a constant of the graph, rather than on an input that varies over the surface.
#include "core/numeric_guards.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "core/node_def.h"

namespace relevo {
namespace {

constexpr double kFloatMax = std::numeric_limits<float>::max();  // 3.4028235e38
constexpr double kFloatMin = std::numeric_limits<float>::min();  // 1.1754944e-38, smallest normal

// The shortest text that reads back as x (0.1 and 0.10000000000000002 stay apart).
std::string number(double x) {
    char buf[32];
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, x);
        if (std::strtod(buf, nullptr) == x) break;
    }
    return buf;
}

// Three significant digits, for derived quantities.
std::string approx(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return buf;
}

// x as the GPU holds it: rounded to float32 (a literal in the generated GLSL or a float in the
// interpreter's parameter buffer) — 0 when it is below float32's range or subnormal, since GPUs may
// flush subnormals to zero. Values beyond float32's range do not occur (parameters are ≤ 1e6).
double asGpuFloat(double x) {
    const float f = static_cast<float>(x);
    return std::abs(static_cast<double>(f)) < kFloatMin ? 0.0 : static_cast<double>(f);
}

struct Warner {
    Diagnostics& out;
    void operator()(const Node& node, std::size_t index, const std::string& where, std::string message) const {
        out.push_back(Diagnostic::warning(ErrorCode::Precision, std::move(message)).at("/nodes/" + std::to_string(index) + where, node.id));
    }
};

// A node's parameters in the definition's order, missing ones at their defaults (as checkNodeParams
// passes them).
std::vector<ParamValue> paramsOf(const Graph& graph, const Node& node, const NodeDef& def) {
    std::vector<ParamValue> params;
    params.reserve(def.params.size());
    for (const ParamDef& p : def.params) params.push_back(graph.param(node, p.name));
    return params;
}

// The constant a divide's b input takes when it is a constant (unlinked with a constant default, or
// linked from a constant source node one step up), with a description of where it comes from.
struct ConstantInput {
    bool known = false;
    double value[3] = {0, 0, 0};
    int components = 1;
    std::string source;
};

ConstantInput constantInputB(const Graph& graph, const std::map<PinRef, PinRef>& sourceOf, const Node& node, const NodeDef& def) {
    ConstantInput c;
    const auto link = sourceOf.find({node.id, "b"});
    if (link == sourceOf.end()) {
        for (const PinDef& pin : def.inputs)
            if (pin.name == "b" && pin.fallback == InputDefault::Constant) {
                c.known = true;
                c.components = 3;
                const auto value = pin.valueParam >= 0 ? graph.param(node, pin.name).number : pin.constant;
                for (int i = 0; i < 3; ++i) c.value[i] = value[static_cast<std::size_t>(i)];
                c.source = "is unlinked and takes its inline value";
            }
        return c;
    }
    const Node* from = graph.findNode(link->second.node);
    if (!from) return c;
    const std::string id = std::to_string(from->id);
    if (from->type == "constant" || from->type == "parameter") {
        c.known = true;
        c.value[0] = graph.param(*from, "value").number[0];
        c.source = "is linked from " + from->type + " node " + id + " whose 'value' is";
        if (from->type == "parameter") c.source += " currently";
    } else if (from->type == "constant_vec3" || from->type == "color") {
        c.known = true;
        c.components = 3;
        const ParamValue v = graph.param(*from, "value");
        for (int i = 0; i < 3; ++i) c.value[i] = v.number[static_cast<std::size_t>(i)];
        c.source = "is linked from " + from->type + " node " + id + " whose 'value' is";
    }
    return c;
}

void checkDivide(const Graph& graph, const std::map<PinRef, PinRef>& sourceOf, const Node& node, std::size_t index, const NodeDef& def,
                 const Warner& warn) {
    const ConstantInput b = constantInputB(graph, sourceOf, node, def);
    if (!b.known) return;
    std::string shown, zeroIn;
    bool zero = false, zeroOnlyInFloat = true;
    for (int i = 0; i < b.components; ++i) {
        const double v = b.value[i];
        shown += (i ? ", " : "") + number(v);
        if (asGpuFloat(v) == 0.0) {
            zero = true;
            zeroOnlyInFloat = zeroOnlyInFloat && v != 0.0;
        }
    }
    if (!zero) return;
    if (b.components > 1) shown = "(" + shown + ")";
    warn(node, index, "",
         "divide's input 'b' " + b.source + " " + shown +
             (zeroOnlyInFloat ? ", which is 0 in float32 on the GPU" : "") +
             ": a division by zero (±inf or NaN on the CPU, undefined in GLSL on the GPU)");
}

}  // namespace

void appendNumericGuardWarnings(const Graph& graph, const std::map<PinRef, PinRef>& sourceOf, Diagnostics& diagnostics) {
    const Warner warn{diagnostics};
    for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
        const Node& node = graph.nodes[i];
        const NodeDef* def = findNodeDef(node.type);
        if (!def || node.muted) continue;
        // The definitions' own rules between parameters (remap's span: remapFloat32Warnings).
        if (def->paramWarnings) {
            std::vector<ParamWarning> found;
            def->paramWarnings(paramsOf(graph, node, *def), found);
            for (ParamWarning& w : found) warn(node, i, "/params/" + w.param, std::move(w.message));
        }
        // A rule of the graph around the node (what is linked into b), not of its parameters.
        if (node.type == "divide") checkDivide(graph, sourceOf, node, i, *def, warn);
    }
}

// remap: out = outMin + (x − inMin) · (outMax − outMin) / (inMax − inMin), in float32 on the GPU.
void remapFloat32Warnings(double inMin, double inMax, double outMin, double outMax, std::vector<ParamWarning>& warnings) {
    if (inMin == inMax) return;  // an error of validation already (remap's checkParams)
    // The GPU's span: both ends rounded to float32, subtracted in float32.
    const float span32f = static_cast<float>(inMax) - static_cast<float>(inMin);
    const double span32 = asGpuFloat(static_cast<double>(span32f));
    const std::string ends = "inMin " + number(inMin) + " and inMax " + number(inMax);
    if (span32 == 0.0) {
        const bool subnormal = span32f != 0.0f;
        warnings.push_back(
            {"inMax", "remap's " + ends +
                          (subnormal ? " are " + approx(static_cast<double>(span32f)) + " apart in float32, a subnormal that GPUs may flush to 0"
                                     : " are the same number in float32") +
                          ": the GPU divides by zero (inf or NaN) where the CPU divides by " + approx(inMax - inMin) +
                          "; move them at least " +
                          approx(std::max(kFloatMin, std::max(std::abs(inMin), std::abs(inMax)) * 1.2e-7)) + " apart"});
        return;
    }
    const double outSpan32 = static_cast<double>(static_cast<float>(outMax) - static_cast<float>(outMin));
    const double scale32 = outSpan32 / span32;
    if (std::abs(scale32) > kFloatMax)
        warnings.push_back({"inMax", "remap's scale (outMax − outMin) / (inMax − inMin) = " + approx(scale32) +
                                         " overflows float32 (largest " + approx(kFloatMax) +
                                         "): the GPU's result is ±inf or NaN where the CPU's is finite; widen [inMin, inMax] or "
                                         "narrow [outMin, outMax]"});
}

}  // namespace relevo
