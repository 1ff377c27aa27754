// Interval analysis of a graph: the surfaces' domains, and the node rules run in the evaluator's order.
#include "core/bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/eval.h"
#include "core/graph.h"
#include "core/image.h"
#include "core/material_images.h"
#include "core/surface.h"
#include "core/validate.h"

namespace relevo {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 1 / x for a length, infinite at 0.
double inverse(double length) { return length > 0.0 ? 1.0 / length : kInf; }

ValueBounds vectorBounds(PinType type, const Interval* components, double rate) {
    ValueBounds v;
    v.type = type;
    for (int i = 0; i < dimension(type); ++i) v[i] = components[i];
    v.rate = rate;
    return v;
}

// What an unlinked input reads (Evaluator::fallbackValue).
ValueBounds fallbackBounds(const PinDef& pin, PinType type, const BoundsDomain& domain, std::span<const ParamValue> params) {
    switch (pin.fallback) {
        case InputDefault::Position: return vectorBounds(PinType::Vec3, domain.position.data(), 1.0);
        case InputDefault::Normal: return vectorBounds(PinType::Vec3, domain.normal.data(), domain.normalRate);
        case InputDefault::Uv: return vectorBounds(PinType::Vec2, domain.uv.data(), domain.uvRate);
        case InputDefault::Constant:
        case InputDefault::Required: break;
    }
    return constantBounds(type, constantInputValue(pin, params));
}

// Nothing known: a rule's answer that came out NaN, or a node type without a rule.
void sanitize(ValueBounds& v) {
    for (Interval& c : v.c)
        if (std::isnan(c.lo) || std::isnan(c.hi) || c.lo > c.hi) c = Interval::entire();
    if (!(v.rate >= 0.0)) v.rate = kInf;
    if (!(v.frequency >= 0.0)) v.frequency = kInf;
}

}  // namespace

double ValueBounds::magnitude() const {
    double m = 0.0;
    for (int i = 0; i < dimension(type); ++i) m = std::max(m, (*this)[i].magnitude());
    return m;
}

bool ValueBounds::bounded() const {
    for (int i = 0; i < dimension(type); ++i)
        if (!(*this)[i].bounded()) return false;
    return true;
}

ValueBounds constantBounds(PinType type, const std::array<double, 3>& value) {
    ValueBounds v;
    v.type = type;
    for (int i = 0; i < dimension(type); ++i) v[i] = Interval::point(value[static_cast<std::size_t>(i)]);
    return v;
}

ValueBounds convertBounds(const ValueBounds& value, PinType to) {
    if (value.type == to) return value;
    ValueBounds out = value;  // the only non-identity rule is splat
    out.type = to;
    for (int i = 0; i < 3; ++i) out[i] = i < dimension(to) ? value[0] : Interval{};
    out.rate = rateProduct(std::sqrt(double(dimension(to))), value.rate);
    return out;
}

double rateProduct(double a, double b) { return a == 0.0 || b == 0.0 ? 0.0 : a * b; }

ImageBounds imageBounds(const ImagePixels& pixels) {
    ImageBounds b;
    b.width = pixels.width;
    b.height = pixels.height;
    const std::size_t texels = static_cast<std::size_t>(std::max(pixels.width, 0)) * std::max(pixels.height, 0);
    if (texels == 0 || pixels.channels <= 0) return b;  // samples as 0
    if (pixels.data.size() < texels * pixels.channels) {
        b.channels.fill(Interval::entire());  // not a well-formed image: nothing known
        return b;
    }
    for (int c = 0; c < 4; ++c) {
        // ImageSampler::sample clamps the channel to the image's last.
        const std::size_t channel = static_cast<std::size_t>(std::min(c, pixels.channels - 1));
        double lo = kInf, hi = -kInf;
        bool finite = true;
        for (std::size_t t = 0; t < texels; ++t) {
            const double x = pixels.data[t * pixels.channels + channel];
            finite = finite && std::isfinite(x);
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
        b.channels[static_cast<std::size_t>(c)] = finite ? Interval{lo, hi} : Interval::entire();
    }
    return b;
}

BoundsDomain surfaceDomain(SurfaceKind kind, const SurfaceShape& shape) {
    // Each box holds every evaluateSurface() value, rounding included: the positions are products of
    // sizes and sines/cosines (never above 1 in magnitude), or size · (u − ½) with |u − ½| ≤ ½ exactly.
    BoundsDomain d;
    d.uv = {Interval{0.0, 1.0}, Interval{0.0, 1.0}};
    const Interval unit{-1.0, 1.0}, zero{0.0, 0.0};
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    switch (kind) {
        case SurfaceKind::Sphere: {
            const double r = std::abs(shape.radius);
            d.position = {Interval{-r, r}, Interval{-r, r}, Interval{-r, r}};
            d.normal = {unit, unit, unit};
            d.uvRate = kInf;  // |Sv| = 2πr sin πu vanishes at the poles
            d.normalRate = inverse(r);
            break;
        }
        case SurfaceKind::Cylinder: {
            const double r = std::abs(shape.radius), h = 0.5 * std::abs(shape.cylinderHeight);
            d.position = {Interval{-r, r}, Interval{-r, r}, Interval{-h, h}};
            d.normal = {unit, unit, zero};
            d.uvRate = std::max(inverse(kTwoPi * r), inverse(2.0 * h));
            d.normalRate = inverse(r);
            break;
        }
        case SurfaceKind::Torus: {
            const double big = std::abs(shape.torusMajor), small = std::abs(shape.torusMinor);
            const double outer = big + small;
            d.position = {Interval{-outer, outer}, Interval{-outer, outer}, Interval{-small, small}};
            d.normal = {unit, unit, unit};
            // |Su| = 2π (R + r cos t) is smallest on the inner equator; the principal curvatures are
            // 1/r and cos t / (R + r cos t), the latter largest there too: 1 / (R − r).
            const double inner = big > small ? big - small : 0.0;
            d.uvRate = std::max(inverse(kTwoPi * inner), inverse(kTwoPi * small));
            d.normalRate = std::max(inverse(small), inverse(inner));
            break;
        }
        case SurfaceKind::Plane: {
            const double s = 0.5 * std::abs(shape.planeSize);
            d.position = {Interval{-s, s}, Interval{-s, s}, zero};
            d.normal = {zero, zero, Interval{1.0, 1.0}};
            d.uvRate = inverse(2.0 * s);
            d.normalRate = 0.0;
            break;
        }
    }
    return d;
}

GraphBounds graphBounds(const Graph& graph, const ValidatedGraph& validated, const BoundsDomain& domain,
                        ImageLoader* images, const std::string& baseDir) {
    GraphBounds result;
    result.height = Interval::entire();
    result.maxFrequency = result.rate = kInf;
    if (!validated.ok) return result;

    // An image that cannot be read (or the material's images over budget) leaves its node unbounded.
    const MaterialImages loaded = loadMaterialImages(graph, imageNodes(graph), images, baseDir, result.diagnostics);
    std::map<PinRef, ValueBounds> outputOf;
    for (NodeId id : validated.order) {
        const Node& node = *graph.findNode(id);
        const NodeDef* def = findNodeDef(node.type);
        std::vector<ParamValue> params;
        for (const ParamDef& p : def->params) params.push_back(graph.param(node, p.name));
        std::vector<ValueBounds> inputs;
        for (const PinDef& pin : def->inputs) {
            const PinType type = validated.pinType(node, pin);
            auto src = validated.sourceOf.find({id, pin.name});
            inputs.push_back(src == validated.sourceOf.end() ? fallbackBounds(pin, type, domain, params)
                                                             : convertBounds(outputOf.at(src->second), type));
        }
        std::optional<ImageBounds> image;
        if (auto it = loaded.byNode.find(id); it != loaded.byNode.end()) image = imageBounds(it->second->pixels());

        std::vector<ValueBounds> outputs(def->outputs.size());
        if (def->bounds) {
            const NodeBoundsContext context{domain, inputs, params, validated.genericTypes.at(id), image ? &*image : nullptr};
            def->bounds(context, outputs);
        } else {
            for (ValueBounds& o : outputs) o.c = {Interval::entire(), Interval::entire(), Interval::entire()};
        }
        for (std::size_t o = 0; o < outputs.size(); ++o) {
            sanitize(outputs[o]);
            outputOf[{id, def->outputs[o].name}] = outputs[o];
        }
        result.nodes[id] = std::move(outputs);

        if (id == validated.outputNode) {
            // The output node has no outputs; its displacement input is h.
            const ValueBounds& h = inputs.at(static_cast<std::size_t>(def->inputIndex("displacement")));
            result.height = h[0];
            result.maxFrequency = h.frequency;
            result.rate = h.rate;
        }
    }
    return result;
}

}  // namespace relevo
