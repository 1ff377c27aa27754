// Node 'stripes': t = ½ + ½ sin(2π · frequency · x); t² − ½ (the thesis's stripes)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
const float RELEVO_PI = 3.14159265358979;

void node_stripes(float x, float frequency, out float result) {
    float t = 0.5 + 0.5 * sin(frequency * x * 2.0 * RELEVO_PI);
    result = t * t - 0.5;
}
