// Validation of a material graph: ids, types, parameters, links, required inputs, output, cycles.
#include "core/validate.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <queue>
#include <set>

#include "core/float_precision.h"
#include "core/graph_cost.h"
#include "core/limits.h"
#include "core/numeric_guards.h"

namespace relevo {
namespace {

std::string pinName(const PinRef& p) { return std::to_string(p.node) + "." + p.pin; }

class Validator {
public:
    explicit Validator(const Graph& g) : graph_(g) { indexNodes(); }

    ValidatedGraph run() {
        checkNodes();
        checkLinks();
        indexLinksInto();
        checkRequiredInputs();
        checkOutput();
        order();
        if (cycleFree_) resolveTypes();
        if (cycleFree_ && !hasErrors(result_.diagnostics)) bypassMuted();
        result_.ok = !hasErrors(result_.diagnostics);
        if (!result_.ok) result_.order.clear();
        if (result_.ok) checkCost();
        if (!result_.ok) result_.order.clear();
        if (result_.ok) checkFloatPrecision();
        if (result_.ok) appendNumericGuardWarnings(graph_, result_.sourceOf, result_.diagnostics);  // core/numeric_guards.h
        return std::move(result_);
    }

private:
    void error(ErrorCode code, std::string message, NodeId node, std::string pointer) {
        result_.diagnostics.push_back(Diagnostic::error(code, std::move(message)).at(std::move(pointer), node));
    }

    // [SECTION] The node index. Each id's first node in file order, sorted by id, so that a link end
    // costs one binary search instead of a scan of the node list (which made validation quadratic).
    struct NodeSlot {
        NodeId id = 0;
        std::size_t position = 0;             // in graph_.nodes
        const NodeDef* def = nullptr;         // set by checkNodes; null for an unknown type
        PinType genericType = PinType::Float;  // set by resolveTypes
    };
    void indexNodes() {
        slots_.reserve(graph_.nodes.size());
        for (std::size_t i = 0; i < graph_.nodes.size(); ++i) slots_.push_back({graph_.nodes[i].id, i});
        std::stable_sort(slots_.begin(), slots_.end(), [](const NodeSlot& a, const NodeSlot& b) { return a.id < b.id; });
        // unique keeps the first of equal ids, which the stable sort left as the earliest in the file.
        slots_.erase(std::unique(slots_.begin(), slots_.end(), [](const NodeSlot& a, const NodeSlot& b) { return a.id == b.id; }),
                     slots_.end());
    }
    // The slot's index in slots_ (slots_.size() when no node has the id).
    std::size_t slotIndex(NodeId id) const {
        auto it = std::lower_bound(slots_.begin(), slots_.end(), id, [](const NodeSlot& s, NodeId i) { return s.id < i; });
        return it != slots_.end() && it->id == id ? static_cast<std::size_t>(it - slots_.begin()) : slots_.size();
    }
    const NodeSlot* slotOf(NodeId id) const {
        const std::size_t i = slotIndex(id);
        return i < slots_.size() ? &slots_[i] : nullptr;
    }
    std::string nodePointer(NodeId id) const {
        const NodeSlot* slot = slotOf(id);
        return slot ? "/nodes/" + std::to_string(slot->position) : std::string();
    }
    const NodeDef* defOf(NodeId id) const {
        const NodeSlot* slot = slotOf(id);
        return slot ? slot->def : nullptr;
    }

    // A link whose two ends exist and have definitions, resolved once by checkLinks.
    struct ResolvedLink {
        std::size_t index = 0;          // in graph_.links
        std::size_t from = 0, to = 0;   // slots
        int output = 0, input = 0;      // pin indices in the two definitions
        bool linked = false;            // it is the one link into its input, held in sourceOf
    };

    // A valid graph above the cost limits would compile and draw for minutes on a software driver
    // (core/graph_cost.h): refused, with what to change.
    void checkCost() {
        const GraphCost cost = graphCost(graph_, result_);
        if (cost.nodes > limits::kNodesPerSample)
            error(ErrorCode::GraphCost, "the graph is too costly to draw: the output depends on " + std::to_string(cost.nodes) +
                      " nodes (limit " + std::to_string(limits::kNodesPerSample) + ")",
                  -1, "/nodes");
        if (cost.noiseEvaluations > limits::kNoiseEvaluationsPerSample)
            error(ErrorCode::GraphCost, "the graph is too costly to draw: " + std::to_string(cost.noiseEvaluations) +
                      " noise evaluations per sample (limit " + std::to_string(limits::kNoiseEvaluationsPerSample) +
                      "; a fractal node counts each octave): use fewer noise nodes or octaves",
                  -1, "/nodes");
        result_.ok = !hasErrors(result_.diagnostics);
    }

    // Where the GPU's float32 will not follow the reference (core/float_precision.h): warnings only,
    // since the material is valid and the CPU evaluates it fine.
    void checkFloatPrecision() {
        for (Diagnostic& d : float32PrecisionWarnings(graph_, result_)) {
            d.pointer = nodePointer(d.nodeId);
            result_.diagnostics.push_back(std::move(d));
        }
    }

    void checkNodes() {
        for (std::size_t i = 0; i < graph_.nodes.size(); ++i) {
            const Node& n = graph_.nodes[i];
            auto ptr = [i] { return "/nodes/" + std::to_string(i); };  // made only for an error
            if (n.id < 1) error(ErrorCode::Schema, "node id " + std::to_string(n.id) + " must be a positive integer", n.id, ptr() + "/id");
            NodeSlot& slot = slots_[slotIndex(n.id)];
            if (slot.position != i) {
                error(ErrorCode::Schema, "duplicate node id " + std::to_string(n.id), n.id, ptr() + "/id");
                continue;
            }
            const NodeDef* def = findNodeDef(n.type);
            if (!def) {
                error(ErrorCode::UnknownNodeType, "unknown node type '" + n.type + "'", n.id, ptr() + "/type");
                continue;
            }
            slot.def = def;
            ++definedNodes_;
            for (const auto& [name, value] : n.params) {
                const int pi = def->paramIndex(name);
                if (pi < 0) {
                    error(ErrorCode::UnknownParam, "node type '" + n.type + "' has no parameter '" + name + "'", n.id, ptr() + "/params/" + name);
                    continue;
                }
                if (Status valid = checkParamValue(def->params[static_cast<std::size_t>(pi)], value); !valid)
                    result_.diagnostics.push_back(std::move(valid).error().at(ptr() + "/params/" + name, n.id));
            }
            for (const std::string& problem : checkNodeParams(*def, n, graph_)) error(ErrorCode::ParamRule, problem, n.id, ptr() + "/params");
        }
    }

    void checkLinks() {
        for (std::size_t i = 0; i < graph_.links.size(); ++i) {
            const Link& l = graph_.links[i];
            auto ptr = [i] { return "/links/" + std::to_string(i); };
            bool ok = true;
            const std::size_t from = slotIndex(l.from.node), to = slotIndex(l.to.node);
            const NodeDef* fromDef = from < slots_.size() ? slots_[from].def : nullptr;
            const NodeDef* toDef = to < slots_.size() ? slots_[to].def : nullptr;
            const int output = fromDef ? fromDef->outputIndex(l.from.pin) : -1;
            const int input = toDef ? toDef->inputIndex(l.to.pin) : -1;
            if (from == slots_.size()) {
                error(ErrorCode::Link, "dangling link: source node " + std::to_string(l.from.node) + " does not exist", l.to.node, ptr() + "/from");
                ok = false;
            } else if (fromDef && output < 0) {
                error(ErrorCode::Link, "dangling link: node " + std::to_string(l.from.node) + " (" + fromDef->type + ") has no output '" +
                          l.from.pin + "'",
                      l.from.node, ptr() + "/from");
                ok = false;
            }
            if (to == slots_.size()) {
                error(ErrorCode::Link, "dangling link: target node " + std::to_string(l.to.node) + " does not exist", l.from.node, ptr() + "/to");
                ok = false;
            } else if (toDef && input < 0) {
                error(ErrorCode::Link, "dangling link: node " + std::to_string(l.to.node) + " (" + toDef->type + ") has no input '" +
                          l.to.pin + "'",
                      l.to.node, ptr() + "/to");
                ok = false;
            }
            if (!ok || !fromDef || !toDef) continue;
            const bool linked = result_.sourceOf.emplace(l.to, l.from).second;
            resolvedLinks_.push_back({i, from, to, output, input, linked});
            if (!linked) error(ErrorCode::Link, "input " + pinName(l.to) + " takes at most one link; it has several", l.to.node, ptr() + "/to");
        }
    }

    // The links sourceOf holds into each slot: linksInto_[linksIntoFirst_[s] .. linksIntoFirst_[s + 1]).
    void indexLinksInto() {
        linksIntoFirst_.assign(slots_.size() + 1, 0);
        for (const ResolvedLink& l : resolvedLinks_) linksIntoFirst_[l.to + 1] += l.linked;
        for (std::size_t s = 0; s < slots_.size(); ++s) linksIntoFirst_[s + 1] += linksIntoFirst_[s];
        linksInto_.resize(linksIntoFirst_.back());
        std::vector<std::size_t> filled(linksIntoFirst_.begin(), linksIntoFirst_.end() - 1);
        for (const ResolvedLink& l : resolvedLinks_)
            if (l.linked) linksInto_[filled[l.to]++] = &l;
    }
    // The link into input `input` of the node in slot `slot` (sourceOf's entry), or null.
    const ResolvedLink* linkInto(std::size_t slot, std::size_t input) const {
        for (std::size_t k = linksIntoFirst_[slot]; k < linksIntoFirst_[slot + 1]; ++k)
            if (linksInto_[k]->input == static_cast<int>(input)) return linksInto_[k];
        return nullptr;
    }

    void checkRequiredInputs() {
        for (const Node& n : graph_.nodes) {
            const std::size_t slot = slotIndex(n.id);
            const NodeDef* def = slots_[slot].def;
            if (!def || n.muted) continue;  // a muted node is not evaluated
            for (std::size_t p = 0; p < def->inputs.size(); ++p)
                if (const PinDef& pin = def->inputs[p]; pin.fallback == InputDefault::Required && !linkInto(slot, p))
                    error(ErrorCode::MissingInput, "missing required input '" + pin.name + "' of node " + std::to_string(n.id) + " (" + def->type + ")",
                          n.id, nodePointer(n.id));
        }
    }

    void checkOutput() {
        std::vector<NodeId> outputs;
        for (const Node& n : graph_.nodes)
            if (n.type == kOutputNodeType) outputs.push_back(n.id);
        if (outputs.empty()) error(ErrorCode::Output, "no material output: add an 'output' node", -1, "/nodes");
        for (std::size_t i = 1; i < outputs.size(); ++i)
            error(ErrorCode::Output, "more than one material output (nodes " + std::to_string(outputs[0]) + " and " +
                      std::to_string(outputs[i]) + ")",
                  outputs[i], nodePointer(outputs[i]));
        if (!outputs.empty()) result_.outputNode = outputs[0];
        for (NodeId id : outputs)
            if (const Node* n = graph_.findNode(id); n && n->muted)
                error(ErrorCode::Output, "the material output (node " + std::to_string(id) + ") cannot be muted", id, nodePointer(id));
    }

    // Kahn's algorithm, always taking the smallest ready id, so the order never depends on file
    // order or container iteration. It runs over slot indices (ascending ids) in flat arrays.
    void order() {
        const std::size_t n = slots_.size();
        std::vector<int> indegree(n, 0);
        // The successors of slot s are successors[first[s] .. first[s + 1]), in link order.
        std::vector<std::size_t> first(n + 1, 0), successors(resolvedLinks_.size());
        for (const ResolvedLink& l : resolvedLinks_)
            if (l.linked) {
                ++first[l.from + 1];
                ++indegree[l.to];
            }
        for (std::size_t s = 0; s < n; ++s) first[s + 1] += first[s];
        std::vector<std::size_t> filled(first.begin(), first.end() - 1);
        for (const ResolvedLink& l : resolvedLinks_)
            if (l.linked) successors[filled[l.from]++] = l.to;
        std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
        for (std::size_t s = 0; s < n; ++s)
            if (slots_[s].def && indegree[s] == 0) ready.push(s);
        result_.order.reserve(definedNodes_);
        while (!ready.empty()) {
            const std::size_t s = ready.top();
            ready.pop();
            result_.order.push_back(slots_[s].id);
            for (std::size_t k = first[s]; k < first[s + 1]; ++k)
                if (--indegree[successors[k]] == 0) ready.push(successors[k]);
        }
        if (result_.order.size() == definedNodes_) return;
        cycleFree_ = false;
        // The cycle report is rare and not timed: it takes the nodes' remaining indegrees and
        // successor lists as maps by id.
        std::map<NodeId, int> remaining;
        for (std::size_t s = 0; s < n; ++s)
            if (slots_[s].def) remaining[slots_[s].id] = indegree[s];
        std::map<NodeId, std::vector<NodeId>> successorIds;
        for (const ResolvedLink& l : resolvedLinks_)
            if (l.linked) successorIds[slots_[l.from].id].push_back(slots_[l.to].id);
        reportCycles(remaining, successorIds);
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
            error(ErrorCode::Cycle, "cycle through nodes " + names, cycle.front(), nodePointer(cycle.front()));
        }
    }

    // [SECTION] Muted nodes (Blender's mute). A muted node leaves the order; a link out of it becomes
    // the link into its first input of the output's type (followed through further muted nodes), or
    // goes, so that its consumer reads its own default — an error where that input is required.
    // Runs once types are resolved: "the same type" is the pins' concrete types.
    void bypassMuted() {
        std::set<NodeId> muted;
        for (const Node& n : graph_.nodes)
            if (n.muted && slots_[slotIndex(n.id)].def) muted.insert(n.id);
        if (muted.empty()) return;
        const std::map<PinRef, PinRef> linked = result_.sourceOf;
        // What output `out` of a muted node passes on; the chain ends since the graph has no cycle.
        auto passedOn = [&](PinRef out) -> std::optional<PinRef> {
            while (muted.count(out.node)) {
                const Node& node = *graph_.findNode(out.node);
                const NodeDef& def = *slots_[slotIndex(out.node)].def;
                const int o = def.outputIndex(out.pin);
                if (o < 0) return std::nullopt;
                const PinType type = result_.pinType(node, def.outputs[static_cast<std::size_t>(o)]);
                auto through = std::find_if(def.inputs.begin(), def.inputs.end(), [&](const PinDef& in) { return result_.pinType(node, in) == type; });
                if (through == def.inputs.end()) return std::nullopt;
                auto source = linked.find({out.node, through->name});
                if (source == linked.end()) return std::nullopt;
                out = source->second;
            }
            return out;
        };
        for (auto it = result_.sourceOf.begin(); it != result_.sourceOf.end();) {
            if (muted.count(it->first.node)) {  // a muted node's own inputs: nothing reads them
                it = result_.sourceOf.erase(it);
                continue;
            }
            if (!muted.count(it->second.node)) {
                ++it;
                continue;
            }
            if (auto source = passedOn(it->second)) {
                it->second = *source;
                ++it;
                continue;
            }
            const NodeDef& def = *slots_[slotIndex(it->first.node)].def;
            const int input = def.inputIndex(it->first.pin);
            if (input >= 0 && def.inputs[static_cast<std::size_t>(input)].fallback == InputDefault::Required)
                error(ErrorCode::MissingInput, "input '" + it->first.pin + "' of node " + std::to_string(it->first.node) + " (" + def.type +
                          ") needs a value, but muted node " + std::to_string(it->second.node) +
                          " passes none on (none of its inputs of that type is linked): unmute it or link one",
                      it->first.node, nodePointer(it->first.node));
            it = result_.sourceOf.erase(it);
        }
        std::erase_if(result_.order, [&](NodeId id) { return muted.count(id) > 0; });
    }

    // The concrete type of output `output` of the node in slot `slot`, once its types are resolved.
    PinType outputType(std::size_t slot, int output) const {
        const PinType declared = slots_[slot].def->outputs[static_cast<std::size_t>(output)].type;
        return declared == PinType::Generic ? slots_[slot].genericType : declared;
    }

    // Runs in topological order, so every node's inputs come from nodes already resolved.
    void resolveTypes() {
        for (NodeId id : result_.order) {
            const std::size_t slot = slotIndex(id);
            const NodeDef* def = slots_[slot].def;
            // The generic type is the widest type linked into a generic input; vec2 with vec3 is an error.
            int width = 1;
            std::string widthFrom;
            for (std::size_t p = 0; p < def->inputs.size(); ++p) {
                const PinDef& pin = def->inputs[p];
                if (pin.type != PinType::Generic) continue;
                const ResolvedLink* src = linkInto(slot, p);
                if (!src) continue;
                const int d = dimension(outputType(src->from, src->output));
                if (d > 1 && width > 1 && d != width) {
                    error(ErrorCode::TypeMismatch, "type mismatch at node " + std::to_string(id) + " (" + def->type + "): input '" + pin.name +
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
            slots_[slot].genericType = vectorType(width);
            result_.genericTypes.emplace(id, slots_[slot].genericType);
        }
        // Every link whose ends are known, in link order, including the extra ones into an input.
        for (const ResolvedLink& r : resolvedLinks_) {
            const Link& l = graph_.links[r.index];
            const PinType fromType = outputType(r.from, r.output);
            const PinDef& toPin = slots_[r.to].def->inputs[static_cast<std::size_t>(r.input)];
            const PinType toType = toPin.type == PinType::Generic ? slots_[r.to].genericType : toPin.type;
            if (!conversionBetween(fromType, toType))
                error(ErrorCode::TypeMismatch, "type mismatch: " + pinName(l.from) + " is " + std::string(pinTypeName(fromType)) + " but " +
                          pinName(l.to) + " takes " + std::string(pinTypeName(toType)) +
                          (dimension(fromType) > dimension(toType) ? " (use a 'split' node to pick a component)" : ""),
                      l.to.node, "/links/" + std::to_string(r.index));
        }
    }

    const Graph& graph_;
    ValidatedGraph result_;
    std::vector<NodeSlot> slots_;
    std::size_t definedNodes_ = 0;  // nodes with a definition: those the order must hold
    std::vector<ResolvedLink> resolvedLinks_;  // in link order
    std::vector<std::size_t> linksIntoFirst_;   // see indexLinksInto
    std::vector<const ResolvedLink*> linksInto_;  // into resolvedLinks_, which is complete by then
    bool cycleFree_ = true;
};

}  // namespace

PinType ValidatedGraph::pinType(const Node& node, const PinDef& pin) const {
    if (pin.type != PinType::Generic) return pin.type;
    auto it = genericTypes.find(node.id);
    return it == genericTypes.end() ? PinType::Float : it->second;
}

ValidatedGraph validate(const Graph& graph) { return Validator(graph).run(); }

Status checkParamValue(const ParamDef& def, const ParamValue& value) {
    const auto refused = [](ErrorCode code, std::string message) { return Diagnostic::error(code, std::move(message)); };
    if (value.type != def.type)
        return refused(ErrorCode::Schema, "expected " + std::string(paramTypeName(def.type)) + ", got " + std::string(paramTypeName(value.type)));
    if (def.type == ParamType::String) {
        if (value.text.size() > static_cast<std::size_t>(def.max))
            return refused(ErrorCode::Limit, "string longer than " + formatNumber(def.max) + " bytes");
        for (unsigned char ch : value.text)
            if (ch < 0x20 || ch == 0x7f) return refused(ErrorCode::ParamRange, "string contains a control character");
        return {};
    }
    const int n = componentCount(def.type);
    for (int i = 0; i < n; ++i) {
        const double x = value.number[static_cast<std::size_t>(i)];
        if (!std::isfinite(x)) return refused(ErrorCode::ParamRange, "expected a finite number");
        const bool integral = def.type == ParamType::Int || def.type == ParamType::Enum;
        if (integral && x != std::floor(x))
            return refused(ErrorCode::ParamRange,
                           "expected integer in [" + formatNumber(def.min) + ", " + formatNumber(def.max) + "], got " + formatNumber(x));
        if (x < def.min || x > def.max) {
            const std::string kind = integral ? "integer" : "number";
            if (def.type == ParamType::Enum) return refused(ErrorCode::ParamRange, "expected one of the enum's values, got index " + formatNumber(x));
            return refused(ErrorCode::ParamRange,
                           "expected " + kind + " in [" + formatNumber(def.min) + ", " + formatNumber(def.max) + "], got " + formatNumber(x));
        }
    }
    return {};
}

std::vector<std::string> checkNodeParams(const NodeDef& def, const Node& node, const Graph& graph) {
    std::vector<std::string> problems;
    if (!def.checkParams) return problems;
    std::vector<ParamValue> params;
    params.reserve(def.params.size());
    for (const ParamDef& p : def.params) params.push_back(graph.param(node, p.name));
    def.checkParams(params, problems);
    return problems;
}

}  // namespace relevo
