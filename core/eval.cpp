// The CPU reference evaluator: a flat list of steps in topological order writing into value slots.
#include "core/eval.h"

#include <filesystem>

namespace relevo {

std::string resolvePath(const std::string& baseDir, const std::string& path) {
    const std::filesystem::path p(path);
    if (p.is_absolute() || baseDir.empty()) return path;
    return (std::filesystem::path(baseDir) / p).lexically_normal().string();
}

std::optional<Evaluator> Evaluator::create(const Graph& graph, Diagnostics& diagnostics, ImageLoader* images,
                                           const std::string& baseDir) {
    Evaluator e;
    e.validated_ = validate(graph);
    diagnostics.insert(diagnostics.end(), e.validated_.diagnostics.begin(), e.validated_.diagnostics.end());
    if (!e.validated_.ok) return std::nullopt;

    std::map<PinRef, int> slotOf;
    bool imagesOk = true;
    for (NodeId id : e.validated_.order) {
        const Node& node = *graph.findNode(id);
        const NodeDef* def = findNodeDef(node.type);
        Step step{id, def, {}, {}, {}, e.slotCount_, e.validated_.genericTypes.at(id), nullptr};
        for (const ParamDef& p : def->params) step.params.push_back(graph.param(node, p.name));
        for (const PinDef& pin : def->inputs) {
            auto src = e.validated_.sourceOf.find({id, pin.name});
            step.inputSlots.push_back(src == e.validated_.sourceOf.end() ? -1 : slotOf.at(src->second));
            step.inputTypes.push_back(e.validated_.pinType(node, pin));
        }
        for (const PinDef& pin : def->outputs) slotOf[{id, pin.name}] = e.slotCount_++;
        if (def->readsImage) {
            const std::string path = graph.param(node, "path").text;
            std::string error;
            if (path.empty())
                error = "no image file chosen";
            else if (!images)
                error = "cannot read image '" + path + "': no image loader available";
            else
                step.image = images->load(resolvePath(baseDir, path), error);
            if (!step.image) {
                diagnostics.push_back({Severity::Error, error, {}, {}, id, 0, 0});
                imagesOk = false;
            }
        }
        if (node.type == kOutputNodeType) e.outputStep_ = static_cast<int>(e.steps_.size());
        e.steps_.push_back(std::move(step));
    }
    if (!imagesOk) return std::nullopt;
    return e;
}

Value Evaluator::fallbackValue(const PinDef& pin, PinType type, const SurfacePoint& point) const {
    switch (pin.fallback) {
        case InputDefault::Position: return Value::vec3(point.position[0], point.position[1], point.position[2]);
        case InputDefault::Normal: return Value::vec3(point.normal[0], point.normal[1], point.normal[2]);
        case InputDefault::Uv: return Value::vec2(point.uv[0], point.uv[1]);
        case InputDefault::Constant:
        case InputDefault::Required: break;
    }
    return {type, pin.constant};
}

void Evaluator::run(const SurfacePoint& point, std::vector<Value>& slots, std::size_t stepCount) const {
    slots.assign(static_cast<std::size_t>(slotCount_), Value{});
    std::vector<Value> inputs;
    for (std::size_t s = 0; s < stepCount; ++s) {
        const Step& step = steps_[s];
        inputs.clear();
        for (std::size_t i = 0; i < step.inputSlots.size(); ++i) {
            const int slot = step.inputSlots[i];
            const PinDef& pin = step.def->inputs[i];
            inputs.push_back(slot >= 0 ? convertValue(slots[static_cast<std::size_t>(slot)], step.inputTypes[i])
                                       : fallbackValue(pin, step.inputTypes[i], point));
        }
        NodeEvalContext context{point, inputs, step.params, step.genericType, step.image.get()};
        std::span<Value> outputs(slots.data() + step.firstOutputSlot, step.def->outputs.size());
        step.def->evaluate(context, outputs);
    }
}

MaterialSample Evaluator::evaluate(const SurfacePoint& point) const {
    std::vector<Value> slots;
    run(point, slots, steps_.size());
    // The output node has no outputs; read what is linked into it.
    const Step& out = steps_[static_cast<std::size_t>(outputStep_)];
    auto inputValue = [&](std::size_t i) {
        const int slot = out.inputSlots[i];
        return slot >= 0 ? convertValue(slots[static_cast<std::size_t>(slot)], out.inputTypes[i])
                         : fallbackValue(out.def->inputs[i], out.inputTypes[i], point);
    };
    const Value d = inputValue(0), c = inputValue(1);
    return {d[0], {c[0], c[1], c[2]}};
}

std::vector<Value> Evaluator::evaluateNode(const SurfacePoint& point, NodeId node) const {
    for (std::size_t s = 0; s < steps_.size(); ++s) {
        if (steps_[s].id != node) continue;
        std::vector<Value> slots;
        run(point, slots, s + 1);
        const auto first = slots.begin() + steps_[s].firstOutputSlot;
        return {first, first + static_cast<long>(steps_[s].def->outputs.size())};
    }
    return {};
}

}  // namespace relevo
