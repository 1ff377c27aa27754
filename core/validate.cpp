// Validation of a material graph: ids, types, parameters, links, required inputs, output, cycles.
#include "core/validate.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <set>

#include "core/float_precision.h"

namespace relevo {
namespace {

std::string pinName(const PinRef& p) { return std::to_string(p.node) + "." + p.pin; }

std::string formatNumber(double x) {
    if (x == std::floor(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

class Validator {
public:
    explicit Validator(const Graph& g) : graph_(g) {}

    ValidatedGraph run() {
        checkNodes();
        checkLinks();
        checkRequiredInputs();
        checkOutput();
        order();
        if (cycleFree_) resolveTypes();
        result_.ok = !hasErrors(result_.diagnostics);
        if (!result_.ok) result_.order.clear();
        if (result_.ok) checkFloatPrecision();
        return std::move(result_);
    }

private:
    void error(std::string message, NodeId node, std::string pointer) {
        result_.diagnostics.push_back({Severity::Error, std::move(message), {}, std::move(pointer), node, 0, 0});
    }
    void warning(std::string message, NodeId node, std::string pointer) {
        result_.diagnostics.push_back({Severity::Warning, std::move(message), {}, std::move(pointer), node, 0, 0});
    }
    std::string nodePointer(NodeId id) const {
        for (std::size_t i = 0; i < graph_.nodes.size(); ++i)
            if (graph_.nodes[i].id == id) return "/nodes/" + std::to_string(i);
        return {};
    }
    const NodeDef* defOf(NodeId id) const {
        auto it = defs_.find(id);
        return it == defs_.end() ? nullptr : it->second;
    }

    // Where the GPU's float32 will not follow the reference (core/float_precision.h): warnings only,
    // since the material is valid and the CPU evaluates it fine.
    void checkFloatPrecision() {
        for (Diagnostic& d : float32PrecisionWarnings(graph_, result_)) warning(std::move(d.message), d.nodeId, nodePointer(d.nodeId));
    }

    void checkNodes() {
        std::set<NodeId> seen;
        for (std::size_t i = 0; i < graph_.nodes.size(); ++i) {
            const Node& n = graph_.nodes[i];
            const std::string ptr = "/nodes/" + std::to_string(i);
            if (n.id < 1) error("node id " + std::to_string(n.id) + " must be a positive integer", n.id, ptr + "/id");
            if (!seen.insert(n.id).second) {
                error("duplicate node id " + std::to_string(n.id), n.id, ptr + "/id");
                continue;
            }
            const NodeDef* def = findNodeDef(n.type);
            if (!def) {
                error("unknown node type '" + n.type + "'", n.id, ptr + "/type");
                continue;
            }
            defs_[n.id] = def;
            for (const auto& [name, value] : n.params) {
                const int pi = def->paramIndex(name);
                if (pi < 0) {
                    error("node type '" + n.type + "' has no parameter '" + name + "'", n.id, ptr + "/params/" + name);
                    continue;
                }
                if (auto problem = checkParamValue(def->params[static_cast<std::size_t>(pi)], value))
                    error(*problem, n.id, ptr + "/params/" + name);
            }
            for (const std::string& problem : checkNodeParams(*def, n, graph_)) error(problem, n.id, ptr + "/params");
        }
    }

    void checkLinks() {
        for (std::size_t i = 0; i < graph_.links.size(); ++i) {
            const Link& l = graph_.links[i];
            const std::string ptr = "/links/" + std::to_string(i);
            bool ok = true;
            const NodeDef* fromDef = defOf(l.from.node);
            const NodeDef* toDef = defOf(l.to.node);
            if (!graph_.findNode(l.from.node)) {
                error("dangling link: source node " + std::to_string(l.from.node) + " does not exist", l.to.node, ptr + "/from");
                ok = false;
            } else if (fromDef && fromDef->outputIndex(l.from.pin) < 0) {
                error("dangling link: node " + std::to_string(l.from.node) + " (" + fromDef->type + ") has no output '" +
                          l.from.pin + "'",
                      l.from.node, ptr + "/from");
                ok = false;
            }
            if (!graph_.findNode(l.to.node)) {
                error("dangling link: target node " + std::to_string(l.to.node) + " does not exist", l.from.node, ptr + "/to");
                ok = false;
            } else if (toDef && toDef->inputIndex(l.to.pin) < 0) {
                error("dangling link: node " + std::to_string(l.to.node) + " (" + toDef->type + ") has no input '" +
                          l.to.pin + "'",
                      l.to.node, ptr + "/to");
                ok = false;
            }
            if (!ok || !fromDef || !toDef) continue;
            if (!result_.sourceOf.emplace(l.to, l.from).second) {
                error("input " + pinName(l.to) + " takes at most one link; it has several", l.to.node, ptr + "/to");
                continue;
            }
            validLinks_.push_back(l);
        }
    }

    void checkRequiredInputs() {
        for (const Node& n : graph_.nodes) {
            const NodeDef* def = defOf(n.id);
            if (!def) continue;
            for (const PinDef& pin : def->inputs)
                if (pin.fallback == InputDefault::Required && !result_.sourceOf.count({n.id, pin.name}))
                    error("missing required input '" + pin.name + "' of node " + std::to_string(n.id) + " (" + def->type + ")",
                          n.id, nodePointer(n.id));
        }
    }

    void checkOutput() {
        std::vector<NodeId> outputs;
        for (const Node& n : graph_.nodes)
            if (n.type == kOutputNodeType) outputs.push_back(n.id);
        if (outputs.empty()) error("no material output: add an 'output' node", -1, "/nodes");
        for (std::size_t i = 1; i < outputs.size(); ++i)
            error("more than one material output (nodes " + std::to_string(outputs[0]) + " and " +
                      std::to_string(outputs[i]) + ")",
                  outputs[i], nodePointer(outputs[i]));
        if (!outputs.empty()) result_.outputNode = outputs[0];
    }

    // Kahn's algorithm, always taking the smallest ready id, so the order never depends on file
    // order or container iteration.
    void order() {
        std::map<NodeId, int> indegree;
        std::map<NodeId, std::vector<NodeId>> successors;
        for (const auto& [id, def] : defs_) indegree[id] = 0;
        for (const Link& l : validLinks_) {
            successors[l.from.node].push_back(l.to.node);
            ++indegree[l.to.node];
        }
        std::priority_queue<NodeId, std::vector<NodeId>, std::greater<>> ready;
        for (const auto& [id, d] : indegree)
            if (d == 0) ready.push(id);
        while (!ready.empty()) {
            const NodeId id = ready.top();
            ready.pop();
            result_.order.push_back(id);
            for (NodeId next : successors[id])
                if (--indegree[next] == 0) ready.push(next);
        }
        if (result_.order.size() == indegree.size()) return;
        cycleFree_ = false;
        reportCycles(indegree, successors);
    }

    void reportCycles(const std::map<NodeId, int>& indegree, std::map<NodeId, std::vector<NodeId>>& successors) {
        // Nodes left with indegree > 0 are on or behind a cycle; walk successors among them until a
        // node repeats, which names exactly the nodes on one cycle. Repeat until all are covered.
        std::set<NodeId> remaining;
        for (const auto& [id, d] : indegree)
            if (d > 0) remaining.insert(id);
        // Keep only nodes that lead into a cycle (strip those with no successor left, repeatedly):
        // then every walk along remaining successors must come back on itself.
        for (bool stripped = true; stripped;) {
            stripped = false;
            for (auto it = remaining.begin(); it != remaining.end();) {
                const auto& succ = successors[*it];
                const bool leads = std::any_of(succ.begin(), succ.end(), [&](NodeId s) { return remaining.count(s) > 0; });
                if (leads) {
                    ++it;
                } else {
                    it = remaining.erase(it);
                    stripped = true;
                }
            }
        }
        std::set<NodeId> reported;
        for (NodeId start : remaining) {
            if (reported.count(start)) continue;
            std::vector<NodeId> path;
            std::map<NodeId, std::size_t> position;
            NodeId at = start;
            bool deadEnd = false;
            while (!position.count(at)) {
                position[at] = path.size();
                path.push_back(at);
                auto& succ = successors[at];
                std::sort(succ.begin(), succ.end());
                auto next = std::find_if(succ.begin(), succ.end(), [&](NodeId s) { return remaining.count(s) > 0; });
                if (next == succ.end()) {
                    deadEnd = true;  // cannot happen after the stripping above; kept as a guard
                    break;
                }
                at = *next;
            }
            if (deadEnd) continue;
            std::vector<NodeId> cycle(path.begin() + static_cast<long>(position[at]), path.end());
            if (std::any_of(cycle.begin(), cycle.end(), [&](NodeId n) { return reported.count(n) > 0; })) continue;
            // Name the cycle from its smallest id, so the message is stable.
            std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
            std::string names;
            for (NodeId n : cycle) {
                names += std::to_string(n) + " → ";
                reported.insert(n);
            }
            names += std::to_string(cycle.front());
            error("cycle through nodes " + names, cycle.front(), nodePointer(cycle.front()));
        }
    }

    void resolveTypes() {
        std::map<PinRef, PinType> outputTypes;
        for (NodeId id : result_.order) {
            const NodeDef* def = defOf(id);
            // The generic type is the widest type linked into a generic input; vec2 with vec3 is an error.
            int width = 1;
            std::string widthFrom;
            for (const PinDef& pin : def->inputs) {
                if (pin.type != PinType::Generic) continue;
                auto src = result_.sourceOf.find({id, pin.name});
                if (src == result_.sourceOf.end()) continue;
                const int d = dimension(outputTypes[src->second]);
                if (d > 1 && width > 1 && d != width) {
                    error("type mismatch at node " + std::to_string(id) + " (" + def->type + "): input '" + pin.name +
                              "' is " + std::string(pinTypeName(vectorType(d))) + " but " + widthFrom + " is " +
                              std::string(pinTypeName(vectorType(width))),
                          id, nodePointer(id));
                    continue;
                }
                if (d > width) {
                    width = d;
                    widthFrom = "'" + pin.name + "'";
                }
            }
            result_.genericTypes[id] = vectorType(width);
            for (const PinDef& pin : def->outputs)
                outputTypes[{id, pin.name}] = pin.type == PinType::Generic ? vectorType(width) : pin.type;
        }
        for (std::size_t i = 0; i < graph_.links.size(); ++i) {
            const Link& l = graph_.links[i];
            auto fromType = outputTypes.find(l.from);
            if (fromType == outputTypes.end() || !defOf(l.to.node)) continue;
            const NodeDef* toDef = defOf(l.to.node);
            const int pi = toDef->inputIndex(l.to.pin);
            if (pi < 0) continue;
            const PinType toType = pinTypeOf(l.to.node, toDef->inputs[static_cast<std::size_t>(pi)]);
            if (!conversionBetween(fromType->second, toType))
                error("type mismatch: " + pinName(l.from) + " is " + std::string(pinTypeName(fromType->second)) + " but " +
                          pinName(l.to) + " takes " + std::string(pinTypeName(toType)) +
                          (dimension(fromType->second) > dimension(toType) ? " (use a 'split' node to pick a component)" : ""),
                      l.to.node, "/links/" + std::to_string(i));
        }
    }

    PinType pinTypeOf(NodeId id, const PinDef& pin) const {
        if (pin.type != PinType::Generic) return pin.type;
        auto it = result_.genericTypes.find(id);
        return it == result_.genericTypes.end() ? PinType::Float : it->second;
    }

    const Graph& graph_;
    ValidatedGraph result_;
    std::map<NodeId, const NodeDef*> defs_;
    std::vector<Link> validLinks_;
    bool cycleFree_ = true;
};

}  // namespace

PinType ValidatedGraph::pinType(const Node& node, const PinDef& pin) const {
    if (pin.type != PinType::Generic) return pin.type;
    auto it = genericTypes.find(node.id);
    return it == genericTypes.end() ? PinType::Float : it->second;
}

ValidatedGraph validate(const Graph& graph) { return Validator(graph).run(); }

std::optional<std::string> checkParamValue(const ParamDef& def, const ParamValue& value) {
    if (value.type != def.type)
        return "expected " + std::string(paramTypeName(def.type)) + ", got " + std::string(paramTypeName(value.type));
    if (def.type == ParamType::String) {
        if (value.text.size() > static_cast<std::size_t>(def.max))
            return "string longer than " + formatNumber(def.max) + " bytes";
        for (unsigned char ch : value.text)
            if (ch < 0x20 || ch == 0x7f) return "string contains a control character";
        return std::nullopt;
    }
    const int n = componentCount(def.type);
    for (int i = 0; i < n; ++i) {
        const double x = value.number[static_cast<std::size_t>(i)];
        if (!std::isfinite(x)) return "expected a finite number";
        const bool integral = def.type == ParamType::Int || def.type == ParamType::Enum;
        if (integral && x != std::floor(x)) return "expected integer in [" + formatNumber(def.min) + ", " + formatNumber(def.max) + "], got " + formatNumber(x);
        if (x < def.min || x > def.max) {
            const std::string kind = integral ? "integer" : "number";
            if (def.type == ParamType::Enum) return "expected one of the enum's values, got index " + formatNumber(x);
            return "expected " + kind + " in [" + formatNumber(def.min) + ", " + formatNumber(def.max) + "], got " + formatNumber(x);
        }
    }
    return std::nullopt;
}

std::vector<std::string> checkNodeParams(const NodeDef& def, const Node& node, const Graph& graph) {
    std::vector<std::string> problems;
    auto number = [&](const char* name) { return graph.param(node, name).number[0]; };
    if (def.type == "remap" && number("inMin") == number("inMax"))
        problems.push_back("remap needs inMin ≠ inMax (both are " + formatNumber(number("inMin")) + ")");
    if (def.type == "parameter" && number("min") > number("max"))
        problems.push_back("parameter's min (" + formatNumber(number("min")) + ") is above its max (" + formatNumber(number("max")) + ")");
    if (def.type == "parameter" && (number("value") < number("min") || number("value") > number("max")))
        problems.push_back("parameter's value " + formatNumber(number("value")) + " is outside [min, max]");
    return problems;
}

}  // namespace relevo
