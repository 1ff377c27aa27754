// The CPU reference evaluator: a flat list of steps in topological order writing into value slots.
#include "core/eval.h"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "core/material_images.h"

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

    // Every image node's file, headers and budget checked before any decode (core/material_images.h).
    const MaterialImages loaded = loadMaterialImages(graph, imageNodes(graph), images, baseDir, diagnostics);
    if (!loaded.ok) return std::nullopt;
    std::map<PinRef, int> slotOf;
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
        if (def->readsImage) step.image = loaded.byNode.at(id);
        if (node.type == kOutputNodeType) e.outputStep_ = static_cast<int>(e.steps_.size());
        e.steps_.push_back(std::move(step));
    }
    return e;
}

Value Evaluator::fallbackValue(const PinDef& pin, PinType type, const SurfacePoint& point, std::span<const ParamValue> params) {
    switch (pin.fallback) {
        case InputDefault::Position: return Value::vec3(point.position[0], point.position[1], point.position[2]);
        case InputDefault::Normal: return Value::vec3(point.normal[0], point.normal[1], point.normal[2]);
        case InputDefault::Uv: return Value::vec2(point.uv[0], point.uv[1]);
        case InputDefault::Constant:
        case InputDefault::Required: break;
    }
    return {type, constantInputValue(pin, params)};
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
                                       : fallbackValue(pin, step.inputTypes[i], point, step.params));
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
    const Value d = inputValue(out, 0, slots, point), c = inputValue(out, 1, slots, point);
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

// [SECTION] Forward-mode derivatives

std::vector<SurfaceTangent> partialTangents(bool withUv) {
    std::vector<SurfaceTangent> tangents(withUv ? 5 : 3);
    for (std::size_t axis = 0; axis < 3; ++axis) tangents[axis].position[axis] = 1.0;
    if (withUv) {
        tangents[3].uv[0] = 1.0;
        tangents[4].uv[1] = 1.0;
    }
    return tangents;
}

// An unlinked pin's fallback moves with the surface point it reads; constants do not.
Value Evaluator::fallbackTangent(const PinDef& pin, PinType type, const SurfaceTangent& tangent) {
    switch (pin.fallback) {
        case InputDefault::Position: return Value::vec3(tangent.position[0], tangent.position[1], tangent.position[2]);
        case InputDefault::Normal: return Value::vec3(tangent.normal[0], tangent.normal[1], tangent.normal[2]);
        case InputDefault::Uv: return Value::vec2(tangent.uv[0], tangent.uv[1]);
        case InputDefault::Constant:
        case InputDefault::Required: break;
    }
    return {type, {0.0, 0.0, 0.0}};
}

Value Evaluator::inputValue(const Step& step, std::size_t i, const std::vector<Value>& values,
                            const SurfacePoint& point) const {
    const int slot = step.inputSlots[i];
    return slot >= 0 ? convertValue(values[static_cast<std::size_t>(slot)], step.inputTypes[i])
                     : fallbackValue(step.def->inputs[i], step.inputTypes[i], point, step.params);
}

// The conversions are linear (identity, splat), so a derivative converts as its value does.
void Evaluator::inputTangents(const Step& step, std::size_t i, const JetSlots& slots,
                              std::span<const SurfaceTangent> tangents, std::span<Value> out) const {
    const int slot = step.inputSlots[i];
    for (std::size_t k = 0; k < tangents.size(); ++k)
        out[k] = slot >= 0 ? convertValue(slots.tangents[static_cast<std::size_t>(slot) * tangents.size() + k],
                                          step.inputTypes[i])
                           : fallbackTangent(step.def->inputs[i], step.inputTypes[i], tangents[k]);
}

void Evaluator::runJet(const SurfacePoint& point, std::span<const SurfaceTangent> tangents, JetSlots& slots,
                       std::size_t stepCount) const {
    const std::size_t count = tangents.size();
    slots.values.assign(static_cast<std::size_t>(slotCount_), Value{});
    slots.tangents.assign(static_cast<std::size_t>(slotCount_) * count, Value{});
    std::vector<Value> inputs, inputDerivatives;
    for (std::size_t s = 0; s < stepCount; ++s) {
        const Step& step = steps_[s];
        const std::size_t inputCount = step.inputSlots.size(), outputCount = step.def->outputs.size();
        inputs.clear();
        for (std::size_t i = 0; i < inputCount; ++i) inputs.push_back(inputValue(step, i, slots.values, point));
        inputDerivatives.assign(inputCount * count, Value{});
        for (std::size_t i = 0; i < inputCount; ++i)
            inputTangents(step, i, slots, tangents, std::span<Value>(inputDerivatives.data() + i * count, count));

        NodeEvalContext context{point, inputs, step.params, step.genericType, step.image.get()};
        const auto first = static_cast<std::size_t>(step.firstOutputSlot);
        std::span<Value> outputs(slots.values.data() + first, outputCount);
        step.def->evaluate(context, outputs);

        std::span<Value> outputDerivatives(slots.tangents.data() + first * count, outputCount * count);
        for (std::size_t o = 0; o < outputCount; ++o)
            for (std::size_t k = 0; k < count; ++k) outputDerivatives[o * count + k] = Value{outputs[o].type, {0, 0, 0}};
        if (step.def->tangent) {
            step.def->tangent(NodeTangentContext{context, outputs, tangents, inputDerivatives}, outputDerivatives);
        } else {
            // A node type without a rule (a test fails for it): its derivatives are unknown, never 0.
            for (Value& d : outputDerivatives) d.v.fill(std::numeric_limits<double>::quiet_NaN());
        }
    }
}

MaterialJet Evaluator::evaluateJet(const SurfacePoint& point, std::span<const SurfaceTangent> tangents) const {
    tangents = tangents.first(std::min(tangents.size(), static_cast<std::size_t>(kMaxTangents)));
    JetSlots slots;
    runJet(point, tangents, slots, steps_.size());
    // The output node has no outputs; read what is linked into its displacement input.
    const Step& out = steps_[static_cast<std::size_t>(outputStep_)];
    std::vector<Value> derivatives(tangents.size());
    inputTangents(out, 0, slots, tangents, derivatives);
    MaterialJet jet;
    jet.displacement = inputValue(out, 0, slots.values, point)[0];
    for (const Value& d : derivatives) jet.derivatives.push_back(d[0]);
    return jet;
}

std::vector<ValueJet> Evaluator::evaluateNodeJet(const SurfacePoint& point, std::span<const SurfaceTangent> tangents,
                                                 NodeId node) const {
    tangents = tangents.first(std::min(tangents.size(), static_cast<std::size_t>(kMaxTangents)));
    for (std::size_t s = 0; s < steps_.size(); ++s) {
        if (steps_[s].id != node) continue;
        JetSlots slots;
        runJet(point, tangents, slots, s + 1);
        std::vector<ValueJet> jets;
        for (std::size_t o = 0; o < steps_[s].def->outputs.size(); ++o) {
            const std::size_t slot = static_cast<std::size_t>(steps_[s].firstOutputSlot) + o;
            const auto first = slots.tangents.begin() + static_cast<long>(slot * tangents.size());
            jets.push_back({slots.values[slot], {first, first + static_cast<long>(tangents.size())}});
        }
        return jets;
    }
    return {};
}

}  // namespace relevo
