// Node 'stripes': t = ½ + ½ sin(2π · frequency · x); t² − ½ (the thesis's stripes)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
const float RELEVO_PI = 3.14159265358979;

void node_stripes(float x, float frequency, out float out_) {
    float t = 0.5 + 0.5 * sin(frequency * x * 2.0 * RELEVO_PI);
    out_ = t * t - 0.5;
}

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_stripes_jet(vec3 x, float frequency, out vec3 out_) {
    float angle = frequency * x.x * 2.0 * RELEVO_PI;
    float t = 0.5 + 0.5 * sin(angle);
    out_ = relevo_jetChain(x, t * t - 0.5, 2.0 * RELEVO_PI * frequency * t * cos(angle));
}
