// A small fluent helper for building graphs in code (the thesis's materials, tests).
#pragma once
#include <string>

#include "core/graph.h"

namespace relevo {

class GraphBuilder {
public:
    explicit GraphBuilder(Graph& graph) : graph_(graph) {}
    NodeId add(const std::string& type) { return graph_.addNode(type); }
    GraphBuilder& set(NodeId node, const std::string& param, ParamValue value) {
        graph_.findNode(node)->params[param] = std::move(value);
        return *this;
    }
    GraphBuilder& link(NodeId from, const std::string& fromPin, NodeId to, const std::string& toPin) {
        graph_.links.push_back({{from, fromPin}, {to, toPin}});
        return *this;
    }
    NodeId constant(double value) {
        const NodeId id = add("constant");
        set(id, "value", ParamValue::makeFloat(value));
        return id;
    }

private:
    Graph& graph_;
};

// The thesis's procedural materials (Listing 6), built from nodes exactly.
Graph thesisLumpy();
Graph thesisMarble();
Graph thesisRidge();

}  // namespace relevo
