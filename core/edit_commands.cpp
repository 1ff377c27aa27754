// The editor's commands and the command stack: each command records exactly what it changed so that
// revert restores the preset to identical bytes (node and link order included).
#include "core/edit_commands.h"

#include "core/edit_command_support.h"
#include "core/limits.h"

#include <algorithm>
#include <functional>

#include "core/node_def.h"
#include "core/settings_table.h"
#include "core/validate.h"

namespace relevo {

// [SECTION] CommandStack
Status CommandStack::execute(Preset& preset, std::unique_ptr<EditCommand> command) {
    if (!command) return Diagnostic::error(ErrorCode::Internal, "no command");
    if (Status applied = command->apply(preset); !applied) return applied;
    const std::string key = command->mergeKey();
    if (mergeOpen_ && !key.empty() && position_ == steps_.size() && position_ > 0 &&
        steps_.back()->mergeKey() == key) {
        steps_.back()->mergeFrom(*command);
        if (clean_ == static_cast<long>(position_)) clean_ = -1;  // the saved state changed under the step
        return {};
    }
    steps_.resize(position_);
    if (clean_ > static_cast<long>(position_)) clean_ = -1;
    steps_.push_back(std::move(command));
    ++position_;
    mergeOpen_ = !key.empty();
    return {};
}

bool CommandStack::undo(Preset& preset) {
    mergeOpen_ = false;
    if (!canUndo()) return false;
    steps_[--position_]->revert(preset);
    return true;
}

bool CommandStack::redo(Preset& preset) {
    mergeOpen_ = false;
    if (!canRedo()) return false;
    // A redo re-applies a command to the state it was made on, so it cannot fail.
    (void)steps_[position_++]->apply(preset);
    return true;
}

void CommandStack::jumpTo(Preset& preset, std::size_t target) {
    target = std::min(target, steps_.size());
    while (position_ > target) undo(preset);
    while (position_ < target) redo(preset);
}

std::vector<std::string> CommandStack::history() const {
    std::vector<std::string> out;
    for (const auto& s : steps_) out.push_back(s->description());
    return out;
}

void CommandStack::clear() {
    steps_.clear();
    position_ = 0;
    clean_ = 0;
    mergeOpen_ = false;
}

// [SECTION] Link legality
namespace {

std::string pinLabel(const Graph& graph, const PinRef& p) {
    const Node* n = graph.findNode(p.node);
    const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
    return (def ? def->title : std::string("node")) + " " + std::to_string(p.node) + "." + p.pin;
}

// Does `target` depend on nothing downstream of `start`, i.e. is target reachable from start's outputs?
bool reachesDownstream(const Graph& graph, NodeId start, NodeId target) {
    std::set<NodeId> seen;
    std::vector<NodeId> todo{start};
    while (!todo.empty()) {
        const NodeId n = todo.back();
        todo.pop_back();
        if (n == target) return true;
        if (!seen.insert(n).second) continue;
        for (const Link& l : graph.links)
            if (l.from.node == n) todo.push_back(l.to.node);
    }
    return false;
}

// The messages of the type mismatches validation reports (to tell which ones a link adds).
std::set<std::string> typeErrors(const Graph& graph) {
    std::set<std::string> out;
    for (const Diagnostic& d : validate(graph).diagnostics)
        if (d.severity == Severity::Error && d.code == ErrorCode::TypeMismatch) out.insert(d.message);
    return out;
}

Diagnostic prefixed(std::string prefix, Diagnostic d) {
    d.message = std::move(prefix) + d.message;
    return d;
}

}  // namespace

Status linkRefusal(const Graph& graph, const PinRef& from, const PinRef& to) {
    const auto refused = [](ErrorCode code, std::string message) { return Diagnostic::error(code, std::move(message)); };
    const Node* fromNode = graph.findNode(from.node);
    const Node* toNode = graph.findNode(to.node);
    if (!fromNode || !toNode) return refused(ErrorCode::Link, "no node " + std::to_string(fromNode ? to.node : from.node));
    const NodeDef* fromDef = findNodeDef(fromNode->type);
    const NodeDef* toDef = findNodeDef(toNode->type);
    if (!fromDef || !toDef) return refused(ErrorCode::UnknownNodeType, "unknown node type");
    const int out = fromDef->outputIndex(from.pin);
    const int in = toDef->inputIndex(to.pin);
    if (out < 0) return refused(ErrorCode::Link, fromDef->title + " has no output '" + from.pin + "'");
    if (in < 0) return refused(ErrorCode::Link, toDef->title + " has no input '" + to.pin + "'");
    if (from.node == to.node) return refused(ErrorCode::Cycle, "a node cannot feed itself (cycle)");
    if (reachesDownstream(graph, to.node, from.node))
        return refused(ErrorCode::Cycle, "cycle: " + pinLabel(graph, from) + " already depends on " + toDef->title + " " + std::to_string(to.node));

    const PinType fromType = fromDef->outputs[static_cast<std::size_t>(out)].type;
    const PinType toType = toDef->inputs[static_cast<std::size_t>(in)].type;
    if (fromType != PinType::Generic && toType != PinType::Generic) {
        if (!conversionBetween(fromType, toType))
            return refused(ErrorCode::TypeMismatch, "type mismatch: " + pinLabel(graph, from) + " is " + std::string(pinTypeName(fromType)) +
                                                        " but " + pinLabel(graph, to) + " takes " + std::string(pinTypeName(toType)) +
                                                        (dimension(fromType) > dimension(toType) ? " (use a 'split' node to pick a component)" : ""));
        return {};
    }
    // Generic pins: ask the validator, which resolves generic types, whether the link adds a mismatch.
    Graph without = graph;
    std::erase_if(without.links, [&](const Link& l) { return l.to == to; });
    Graph with = without;
    with.links.push_back({from, to});
    const std::set<std::string> before = typeErrors(without);
    for (const std::string& e : typeErrors(with))
        if (!before.count(e)) return Diagnostic::error(ErrorCode::TypeMismatch, e);
    return {};
}

// [SECTION] Commands
namespace {

std::string titleOf(const std::string& type) {
    const NodeDef* def = findNodeDef(type);
    return def ? def->title : type;
}

// Removes nodes by id and remembers where they were, so revert can put them back in place.
struct Removal {
    std::vector<std::pair<std::size_t, Node>> nodes;
    std::vector<std::pair<std::size_t, Link>> links;
    std::map<NodeId, CanvasPoint> positions;
    std::vector<NodeGroup> groups;  // editor.groups before: removed nodes leave their group, an emptied group goes

    void take(Preset& p, const std::set<NodeId>& ids, const std::function<bool(const Link&)>& extraLinks = {}) {
        nodes.clear();
        links.clear();
        positions.clear();
        groups = p.editor.groups;
        for (NodeGroup& g : p.editor.groups) {
            for (NodeId id : ids) g.nodes.erase(id);
            for (auto* pins : {&g.inputs, &g.outputs}) std::erase_if(*pins, [&](const PinRef& pin) { return ids.count(pin.node) > 0; });
        }
        std::erase_if(p.editor.groups, [](const NodeGroup& g) { return g.nodes.empty(); });
        std::vector<Link> keptLinks;
        for (std::size_t i = 0; i < p.graph.links.size(); ++i) {
            const Link& l = p.graph.links[i];
            if (ids.count(l.from.node) || ids.count(l.to.node) || (extraLinks && extraLinks(l))) links.push_back({i, l});
            else keptLinks.push_back(l);
        }
        std::vector<Node> keptNodes;
        for (std::size_t i = 0; i < p.graph.nodes.size(); ++i) {
            if (ids.count(p.graph.nodes[i].id)) nodes.push_back({i, p.graph.nodes[i]});
            else keptNodes.push_back(p.graph.nodes[i]);
        }
        for (NodeId id : ids) {
            auto it = p.editor.nodePositions.find(id);
            if (it == p.editor.nodePositions.end()) continue;
            positions[id] = it->second;
            p.editor.nodePositions.erase(it);
        }
        p.graph.nodes = std::move(keptNodes);
        p.graph.links = std::move(keptLinks);
    }
    void restore(Preset& p) const {
        for (const auto& [i, n] : nodes) p.graph.nodes.insert(p.graph.nodes.begin() + static_cast<long>(i), n);
        for (const auto& [i, l] : links) p.graph.links.insert(p.graph.links.begin() + static_cast<long>(i), l);
        for (const auto& [id, pos] : positions) p.editor.nodePositions[id] = pos;
        p.editor.groups = groups;
    }
};


class AddNode final : public EditCommand, public CreatesNodes {
public:
    AddNode(std::string type, CanvasPoint at) : type_(std::move(type)), at_(at) {}
    Status apply(Preset& p) override {
        if (!findNodeDef(type_)) return Diagnostic::error(ErrorCode::UnknownNodeType, "unknown node type '" + type_ + "'");
        if (type_ == kOutputNodeType)
            for (const Node& n : p.graph.nodes)
                if (n.type == kOutputNodeType)
                    return Diagnostic::error(ErrorCode::Output, "the graph already has an output node (" + std::to_string(n.id) + ")");
        if (Status room = p.graph.roomFor(1); !room) return prefixed("cannot add a node: ", std::move(room).error());
        id_ = p.graph.addNode(type_);
        p.editor.nodePositions[id_] = at_;
        return {};
    }
    void revert(Preset& p) override {
        std::erase_if(p.graph.nodes, [&](const Node& n) { return n.id == id_; });
        p.editor.nodePositions.erase(id_);
    }
    std::string description() const override { return "Add " + titleOf(type_); }
    std::vector<NodeId> created() const override { return {id_}; }

private:
    std::string type_;
    CanvasPoint at_;
    NodeId id_ = 0;
};

class RemoveNodes final : public EditCommand {
public:
    explicit RemoveNodes(std::set<NodeId> ids) : ids_(std::move(ids)) {}
    Status apply(Preset& p) override {
        std::set<NodeId> present;
        for (NodeId id : ids_)
            if (p.graph.findNode(id)) present.insert(id);
        if (present.empty()) return Diagnostic::error(ErrorCode::Edit, "nothing to delete");
        removal_.take(p, present);
        return {};
    }
    void revert(Preset& p) override { removal_.restore(p); }
    std::string description() const override { return "Delete " + countNodes(ids_.size()); }

private:
    std::set<NodeId> ids_;
    Removal removal_;
};

class MoveNodes final : public EditCommand {
public:
    explicit MoveNodes(std::map<NodeId, CanvasPoint> to) : to_(std::move(to)) {}
    Status apply(Preset& p) override {
        for (const auto& [id, pos] : to_)
            if (!p.graph.findNode(id)) return Diagnostic::error(ErrorCode::Edit, "no node " + std::to_string(id));
        if (!recorded_) {
            for (const auto& [id, pos] : to_) {
                auto it = p.editor.nodePositions.find(id);
                from_[id] = it == p.editor.nodePositions.end() ? std::nullopt : std::optional<CanvasPoint>(it->second);
            }
            recorded_ = true;
        }
        for (const auto& [id, pos] : to_) p.editor.nodePositions[id] = pos;
        return {};
    }
    void revert(Preset& p) override {
        for (const auto& [id, pos] : from_) {
            if (pos) p.editor.nodePositions[id] = *pos;
            else p.editor.nodePositions.erase(id);
        }
    }
    std::string description() const override { return "Move " + countNodes(to_.size()); }
    std::string mergeKey() const override {
        std::string key = "move";
        for (const auto& [id, pos] : to_) key += ":" + std::to_string(id);
        return key;
    }
    void mergeFrom(const EditCommand& later) override { to_ = static_cast<const MoveNodes&>(later).to_; }

private:
    std::map<NodeId, CanvasPoint> to_;
    std::map<NodeId, std::optional<CanvasPoint>> from_;
    bool recorded_ = false;
};

class Connect final : public EditCommand {
public:
    explicit Connect(Link link) : link_(std::move(link)) {}
    Status apply(Preset& p) override {
        if (Status legal = linkRefusal(p.graph, link_.from, link_.to); !legal) return legal;
        auto& links = p.graph.links;
        auto it = std::find_if(links.begin(), links.end(), [&](const Link& l) { return l.to == link_.to; });
        if (it != links.end()) {
            if (*it == link_) return Diagnostic::error(ErrorCode::Edit, "already linked");
            replaced_ = *it;
            index_ = static_cast<std::size_t>(it - links.begin());
            *it = link_;  // the new link takes the old one's place, so the order stays stable
        } else {
            if (links.size() >= limits::kLinks)
                return Diagnostic::error(ErrorCode::Limit, "cannot link: the graph has " + std::to_string(links.size()) + " links, the limit");
            replaced_.reset();
            index_ = links.size();
            links.push_back(link_);
        }
        return {};
    }
    void revert(Preset& p) override {
        if (replaced_) p.graph.links[index_] = *replaced_;
        else p.graph.links.erase(p.graph.links.begin() + static_cast<long>(index_));
    }
    std::string description() const override {
        return "Link " + std::to_string(link_.from.node) + "." + link_.from.pin + " → " + std::to_string(link_.to.node) +
               "." + link_.to.pin;
    }

private:
    Link link_;
    std::optional<Link> replaced_;
    std::size_t index_ = 0;
};

class Disconnect final : public EditCommand {
public:
    explicit Disconnect(PinRef input) : input_(std::move(input)) {}
    Status apply(Preset& p) override {
        auto& links = p.graph.links;
        auto it = std::find_if(links.begin(), links.end(), [&](const Link& l) { return l.to == input_; });
        if (it == links.end())
            return Diagnostic::error(ErrorCode::Edit, "input " + std::to_string(input_.node) + "." + input_.pin + " is not linked");
        removed_ = *it;
        index_ = static_cast<std::size_t>(it - links.begin());
        links.erase(it);
        return {};
    }
    void revert(Preset& p) override { p.graph.links.insert(p.graph.links.begin() + static_cast<long>(index_), removed_); }
    std::string description() const override {
        return "Unlink " + std::to_string(input_.node) + "." + input_.pin;
    }

private:
    PinRef input_;
    Link removed_;
    std::size_t index_ = 0;
};

// Mutes or unmutes nodes (Blender's M): the graph bypasses a muted node (validate()).
class SetMuted final : public EditCommand {
public:
    SetMuted(std::set<NodeId> nodes, bool muted) : nodes_(std::move(nodes)), muted_(muted) {}
    Status apply(Preset& p) override {
        if (Status exist = nodesExist(p.graph, nodes_); !exist) return exist;
        was_.clear();
        for (NodeId id : nodes_) {
            Node* n = p.graph.findNode(id);
            was_[id] = n->muted;
            n->muted = muted_;
        }
        return {};
    }
    void revert(Preset& p) override {
        for (const auto& [id, muted] : was_)
            if (Node* n = p.graph.findNode(id)) n->muted = muted;
    }
    std::string description() const override {
        return std::string(muted_ ? "Mute " : "Unmute ") + nodesNamed(nodes_);
    }

private:
    std::set<NodeId> nodes_;
    bool muted_;
    std::map<NodeId, bool> was_;
};

class SetParam final : public EditCommand {
public:
    SetParam(NodeId node, std::string param, ParamValue value) : node_(node), param_(std::move(param)), to_(std::move(value)) {}
    Status apply(Preset& p) override {
        Node* n = p.graph.findNode(node_);
        if (!n) return Diagnostic::error(ErrorCode::Edit, "no node " + std::to_string(node_));
        const NodeDef* def = findNodeDef(n->type);
        const int index = def ? def->paramIndex(param_) : -1;
        if (index < 0) return Diagnostic::error(ErrorCode::UnknownParam, titleOf(n->type) + " has no parameter '" + param_ + "'");
        const ParamDef& pd = def->params[static_cast<std::size_t>(index)];
        if (to_.type != pd.type && componentCount(to_.type) == componentCount(pd.type) && pd.type != ParamType::String)
            to_.type = pd.type;  // e.g. a number given for an int, or a vec3 for a colour
        // Only what the file holds: components past the type's and a number type's text are dropped,
        // so the edited graph equals the one its saved file loads.
        for (std::size_t c = static_cast<std::size_t>(componentCount(to_.type)); c < to_.number.size(); ++c) to_.number[c] = 0.0;
        if (to_.type != ParamType::String) to_.text.clear();
        if (Status valid = checkParamValue(pd, to_); !valid) return prefixed(titleOf(n->type) + "." + param_ + ": ", std::move(valid).error());
        if (n->type == "parameter" && param_ == "value") {  // an exposed parameter stays inside the range its author gave it
            const double lo = p.graph.param(*n, "min").number[0], hi = p.graph.param(*n, "max").number[0];
            if (to_.number[0] < lo || to_.number[0] > hi)
                return Diagnostic::error(ErrorCode::ParamRange, "'" + p.graph.param(*n, "name").text + "': " + formatNumber(to_.number[0]) +
                                                                     " is outside its range [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
        }
        if (!recorded_) {
            auto it = n->params.find(param_);
            from_ = it == n->params.end() ? std::nullopt : std::optional<ParamValue>(it->second);
            recorded_ = true;
            type_ = n->type;
        }
        n->params[param_] = to_;
        return {};
    }
    void revert(Preset& p) override {
        Node* n = p.graph.findNode(node_);
        if (!n) return;
        if (from_) n->params[param_] = *from_;
        else n->params.erase(param_);
    }
    std::string description() const override { return "Set " + titleOf(type_) + " " + std::to_string(node_) + "." + param_; }
    std::string mergeKey() const override { return "param:" + std::to_string(node_) + ":" + param_; }
    void mergeFrom(const EditCommand& later) override { to_ = static_cast<const SetParam&>(later).to_; }

private:
    NodeId node_;
    std::string param_;
    ParamValue to_;
    std::optional<ParamValue> from_;
    std::string type_;
    bool recorded_ = false;
};

class SetSettings final : public EditCommand {
public:
    // `what` names a setting of core/settings_table.h (key or script name) for History and merging;
    // any other text is kept as it is.
    SetSettings(MaterialSettings s, std::string what) : to_(s), what_(std::move(what)) {
        if (const SettingDef* d = findSetting(what_)) {
            label_ = d->label;
            mergeKey_ = d->mergeKey;
        } else {
            label_ = mergeKey_ = what_;
        }
    }
    Status apply(Preset& p) override {
        // The loader's limits (core/settings_table.h), so an edit never makes a file it refuses:
        // out-of-range values are clamped as a widget would, impossible ones refused.
        MaterialSettings to = to_;
        if (Status conformed = conformSettings(to); !conformed) return prefixed("cannot set " + label_ + ": ", std::move(conformed).error());
        to_ = to;
        if (!recorded_) {
            from_ = p.graph.settings;
            recorded_ = true;
        }
        p.graph.settings = to_;
        return {};
    }
    void revert(Preset& p) override { p.graph.settings = from_; }
    std::string description() const override { return "Set " + label_; }
    std::string mergeKey() const override { return "settings:" + mergeKey_; }
    void mergeFrom(const EditCommand& later) override { to_ = static_cast<const SetSettings&>(later).to_; }

private:
    MaterialSettings to_, from_;
    std::string what_, label_, mergeKey_;
    bool recorded_ = false;
};

class Paste final : public EditCommand, public CreatesNodes {
public:
    Paste(std::string text, CanvasPoint at, std::string description)
        : text_(std::move(text)), at_(at), description_(std::move(description)) {}
    Status apply(Preset& p) override {
        Result<Preset> clip = parseClipboard(text_);
        if (!clip) return std::move(clip).error();
        bool hasOutput = false;
        for (const Node& n : p.graph.nodes) hasOutput |= n.type == kOutputNodeType;
        CanvasPoint minPos{1e300, 1e300};
        for (const Node& n : clip->graph.nodes) {
            auto it = clip->editor.nodePositions.find(n.id);
            if (it == clip->editor.nodePositions.end()) continue;
            minPos = {std::min(minPos[0], it->second[0]), std::min(minPos[1], it->second[1])};
        }
        if (minPos[0] > 1e299) minPos = {0, 0};
        // What pastes (an output only where the graph has none), checked against the loader's
        // limits before anything changes.
        std::vector<const Node*> pasted;
        for (const Node& n : clip->graph.nodes) {
            if (n.type == kOutputNodeType && hasOutput) continue;
            hasOutput |= n.type == kOutputNodeType;
            pasted.push_back(&n);
        }
        if (pasted.empty()) return Diagnostic::error(ErrorCode::Edit, "nothing to paste");
        if (Status room = p.graph.roomFor(pasted.size()); !room)
            return prefixed("cannot paste " + countNodes(pasted.size()) + ": ", std::move(room).error());
        const std::vector<NodeId> ids = p.graph.newIds(pasted.size());
        std::map<NodeId, NodeId> remap;
        for (std::size_t i = 0; i < pasted.size(); ++i) remap[pasted[i]->id] = ids[i];
        std::size_t newLinks = 0;
        for (const Link& l : clip->graph.links) newLinks += remap.count(l.from.node) && remap.count(l.to.node);
        if (p.graph.links.size() + newLinks > limits::kLinks)
            return Diagnostic::error(ErrorCode::Limit, "cannot paste: " + std::to_string(p.graph.links.size()) + " links and " +
                                                           std::to_string(newLinks) + " more would pass the limit of " +
                                                           std::to_string(limits::kLinks) + " links");
        created_.clear();
        for (const Node* source : pasted) {
            Node n = *source;
            const NodeId old = n.id;
            n.id = remap[old];
            auto pos = clip->editor.nodePositions.find(old);
            const CanvasPoint rel = pos == clip->editor.nodePositions.end() ? CanvasPoint{0, 0} : pos->second;
            p.editor.nodePositions[n.id] = {at_[0] + rel[0] - minPos[0], at_[1] + rel[1] - minPos[1]};
            created_.push_back(n.id);
            p.graph.nodes.push_back(std::move(n));
        }
        linkCount_ = 0;
        for (const Link& l : clip->graph.links) {
            if (!remap.count(l.from.node) || !remap.count(l.to.node)) continue;
            p.graph.links.push_back({{remap[l.from.node], l.from.pin}, {remap[l.to.node], l.to.pin}});
            ++linkCount_;
        }
        return {};
    }
    void revert(Preset& p) override {
        p.graph.links.resize(p.graph.links.size() - linkCount_);
        p.graph.nodes.resize(p.graph.nodes.size() - created_.size());
        for (NodeId id : created_) p.editor.nodePositions.erase(id);
    }
    std::string description() const override { return description_ + " " + countNodes(created_.size()); }
    std::vector<NodeId> created() const override { return created_; }

private:
    std::string text_;
    CanvasPoint at_;
    std::string description_;
    std::vector<NodeId> created_;
    std::size_t linkCount_ = 0;
};

class Group final : public EditCommand, public CreatesNodes {
public:
    Group(std::vector<std::unique_ptr<EditCommand>> commands, std::string description)
        : commands_(std::move(commands)), description_(std::move(description)) {}
    Status apply(Preset& p) override {
        for (std::size_t i = 0; i < commands_.size(); ++i) {
            Status applied = commands_[i]->apply(p);
            if (applied) continue;
            while (i > 0) commands_[--i]->revert(p);
            return applied;
        }
        return {};
    }
    void revert(Preset& p) override {
        for (auto it = commands_.rbegin(); it != commands_.rend(); ++it) (*it)->revert(p);
    }
    std::string description() const override { return description_; }
    std::vector<NodeId> created() const override {
        std::vector<NodeId> out;
        for (const auto& c : commands_) {
            auto more = createdNodes(*c);
            out.insert(out.end(), more.begin(), more.end());
        }
        return out;
    }

private:
    std::vector<std::unique_ptr<EditCommand>> commands_;
    std::string description_;
};

}  // namespace

std::unique_ptr<EditCommand> makeAddNode(std::string type, CanvasPoint at) { return std::make_unique<AddNode>(std::move(type), at); }
std::unique_ptr<EditCommand> makeRemoveNodes(std::set<NodeId> nodes) { return std::make_unique<RemoveNodes>(std::move(nodes)); }
std::unique_ptr<EditCommand> makeMoveNodes(std::map<NodeId, CanvasPoint> positions) {
    return std::make_unique<MoveNodes>(std::move(positions));
}
std::unique_ptr<EditCommand> makeConnect(Link link) { return std::make_unique<Connect>(std::move(link)); }
std::unique_ptr<EditCommand> makeDisconnect(PinRef input) { return std::make_unique<Disconnect>(std::move(input)); }
std::unique_ptr<EditCommand> makeSetMuted(std::set<NodeId> nodes, bool muted) { return std::make_unique<SetMuted>(std::move(nodes), muted); }
std::unique_ptr<EditCommand> makeSetParam(NodeId node, std::string param, ParamValue value) {
    return std::make_unique<SetParam>(node, std::move(param), std::move(value));
}
std::unique_ptr<EditCommand> makeSetSettings(MaterialSettings settings, std::string what) {
    return std::make_unique<SetSettings>(settings, std::move(what));
}
std::unique_ptr<EditCommand> makePaste(std::string clipboard, CanvasPoint at, std::string description) {
    return std::make_unique<Paste>(std::move(clipboard), at, std::move(description));
}
std::unique_ptr<EditCommand> makeGroup(std::vector<std::unique_ptr<EditCommand>> commands, std::string description) {
    return std::make_unique<Group>(std::move(commands), std::move(description));
}

std::vector<NodeId> createdNodes(const EditCommand& command) {
    if (auto c = dynamic_cast<const CreatesNodes*>(&command)) return c->created();
    return {};
}

// [SECTION] Clipboard
namespace {
constexpr const char* kClipboardTag = "relevo clipboard";
}

std::string copyNodes(const Preset& preset, const std::set<NodeId>& nodes) {
    Preset clip;
    clip.description = kClipboardTag;
    clip.graph.settings = preset.graph.settings;
    for (const Node& n : preset.graph.nodes)
        if (nodes.count(n.id)) clip.graph.nodes.push_back(n);
    for (const Link& l : preset.graph.links)
        if (nodes.count(l.from.node) && nodes.count(l.to.node)) clip.graph.links.push_back(l);
    for (NodeId id : nodes) {
        auto it = preset.editor.nodePositions.find(id);
        if (it != preset.editor.nodePositions.end() && clip.graph.findNode(id)) clip.editor.nodePositions[id] = it->second;
    }
    return serializePreset(clip);
}

Result<Preset> parseClipboard(const std::string& text) {
    PresetLoad load = parsePreset(text, "clipboard");
    if (load.preset) return std::move(*load.preset);
    // The first error's code, its formatted line quoted.
    for (const Diagnostic& d : load.diagnostics)
        if (d.severity == Severity::Error)
            return Diagnostic::error(d.code, "the clipboard does not hold Relevo nodes: " + formatDiagnostic(d));
    return Diagnostic::error(ErrorCode::Internal, "the clipboard does not hold Relevo nodes");
}

}  // namespace relevo
