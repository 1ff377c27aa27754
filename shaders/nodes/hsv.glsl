// Node 'hsv': Blender's Hue/Saturation/Value after Cycles' svm_node_hsv (C++ twin: core/nodes/color_nodes.cpp, hsvAdjust).
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
void node_hsv_jet(mat3 color, vec3 fac, float hue, float saturation, float value, out mat3 color_) {
    vec3 one = vec3(1.0, 0.0, 0.0);
    vec3 r = relevo_jetAt(color, 0), g = relevo_jetAt(color, 1), b = relevo_jetAt(color, 2);
    vec3 cmax = relevo_jetMax(r, relevo_jetMax(g, b)), cmin = relevo_jetMin(r, relevo_jetMin(g, b));
    vec3 delta = cmax - cmin;
    vec3 h = vec3(0.0), s = vec3(0.0);
    if (cmax.x != 0.0) s = relevo_jetDiv(delta, cmax);
    if (s.x != 0.0) {
        vec3 cr = relevo_jetDiv(cmax - r, delta), cg = relevo_jetDiv(cmax - g, delta), cb = relevo_jetDiv(cmax - b, delta);
        if (r.x == cmax.x) h = cb - cg;
        else if (g.x == cmax.x) h = 2.0 * one + cr - cb;
        else h = 4.0 * one + cg - cr;
        h = h / 6.0;
        if (h.x < 0.0) h += one;
    }
    h = h + hue * one + 0.5 * one;
    h = h - relevo_jetFloor(h);
    s = relevo_jetClamp(s * saturation, 0.0, 1.0);
    vec3 v = cmax * value;
    vec3 o0 = v, o1 = v, o2 = v;
    if (s.x != 0.0) {
        if (h.x == 1.0) h = vec3(0.0);
        h = h * 6.0;
        float sector = floor(h.x);
        vec3 f = h - sector * one;
        vec3 p = relevo_jetMul(v, one - s), q = relevo_jetMul(v, one - relevo_jetMul(s, f));
        vec3 t = relevo_jetMul(v, one - relevo_jetMul(s, one - f));
        if (sector == 0.0) { o0 = v; o1 = t; o2 = p; }
        else if (sector == 1.0) { o0 = q; o1 = v; o2 = p; }
        else if (sector == 2.0) { o0 = p; o1 = v; o2 = t; }
        else if (sector == 3.0) { o0 = p; o1 = q; o2 = v; }
        else if (sector == 4.0) { o0 = t; o1 = p; o2 = v; }
        else { o0 = v; o1 = p; o2 = q; }
    }
    o0 = relevo_jetMax(relevo_jetMul(fac, o0) + relevo_jetMul(one - fac, r), vec3(0.0));
    o1 = relevo_jetMax(relevo_jetMul(fac, o1) + relevo_jetMul(one - fac, g), vec3(0.0));
    o2 = relevo_jetMax(relevo_jetMul(fac, o2) + relevo_jetMul(one - fac, b), vec3(0.0));
    color_ = relevo_jetVec3(o0, o1, o2);
}
// The values alone (the same branches as the jet).
void node_hsv(vec3 color, float fac, float hue, float saturation, float value, out vec3 color_) {
    float cmax = max(color.r, max(color.g, color.b)), cmin = min(color.r, min(color.g, color.b));
    float delta = cmax - cmin;
    float h = 0.0, s = 0.0;
    if (cmax != 0.0) s = delta / cmax;
    if (s != 0.0) {
        vec3 c = (cmax - color) / delta;
        if (color.r == cmax) h = c.b - c.g;
        else if (color.g == cmax) h = 2.0 + c.r - c.b;
        else h = 4.0 + c.g - c.r;
        h = h / 6.0;
        if (h < 0.0) h += 1.0;
    }
    h = h + hue + 0.5;
    h = h - floor(h);
    s = clamp(s * saturation, 0.0, 1.0);
    float v = cmax * value;
    vec3 o = vec3(v);
    if (s != 0.0) {
        if (h == 1.0) h = 0.0;
        h = h * 6.0;
        float sector = floor(h);
        float f = h - sector;
        float p = v * (1.0 - s), q = v * (1.0 - s * f), t = v * (1.0 - s * (1.0 - f));
        if (sector == 0.0) o = vec3(v, t, p);
        else if (sector == 1.0) o = vec3(q, v, p);
        else if (sector == 2.0) o = vec3(p, v, t);
        else if (sector == 3.0) o = vec3(p, q, v);
        else if (sector == 4.0) o = vec3(t, p, v);
        else o = vec3(v, p, q);
    }
    color_ = max(fac * o + (1.0 - fac) * color, vec3(0.0));
}
