// The thesis's lumpy, marble and ridge functions as node graphs.
#include "core/graph_builder.h"

namespace relevo {

// lumpy(p) = 0.2 · noise(2p)
Graph thesisLumpy() {
    Graph g;
    GraphBuilder b(g);
    const NodeId noise = b.add("noise");
    b.set(noise, "frequency", ParamValue::makeFloat(2.0)).set(noise, "amplitude", ParamValue::makeFloat(0.2));
    const NodeId out = b.add("output");
    b.link(noise, "out", out, "displacement");
    return g;
}

// marble(p) = 0.04 · stripes(p.x + 2 · turbulence(p), 1.6), turbulence(p) = −0.5 + Σ_{f=1,2,4,8} |noise(f p)| / f
Graph thesisMarble() {
    Graph g;
    GraphBuilder b(g);
    const NodeId position = b.add("position");
    const NodeId split = b.add("split");
    const NodeId turbulence = b.add("turbulence");  // defaults: frequency 1, amplitude 1, 4 octaves, lacunarity 2, gain ½
    const NodeId half = b.constant(-0.5);
    const NodeId centred = b.add("add");
    const NodeId two = b.constant(2.0);
    const NodeId doubled = b.add("multiply");
    const NodeId x = b.add("add");
    const NodeId stripes = b.add("stripes");
    b.set(stripes, "frequency", ParamValue::makeFloat(1.6));
    const NodeId scale = b.constant(0.04);
    const NodeId scaled = b.add("multiply");
    const NodeId out = b.add("output");
    b.link(position, "out", split, "v")
        .link(half, "out", centred, "a")
        .link(turbulence, "out", centred, "b")
        .link(two, "out", doubled, "a")
        .link(centred, "out", doubled, "b")
        .link(split, "x", x, "a")
        .link(doubled, "out", x, "b")
        .link(x, "out", stripes, "x")
        .link(scale, "out", scaled, "a")
        .link(stripes, "out", scaled, "b")
        .link(scaled, "out", out, "displacement");
    return g;
}

// ridge(p) = ridgedmf(p, 8 octaves, lacunarity 2, gain ½, offset 1, starting at frequency 2, amplitude ½)
Graph thesisRidge() {
    Graph g;
    GraphBuilder b(g);
    const NodeId ridged = b.add("ridged_multifractal");  // its defaults are the thesis's
    const NodeId out = b.add("output");
    b.link(ridged, "out", out, "displacement");
    return g;
}

}  // namespace relevo
