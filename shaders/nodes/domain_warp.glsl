// Node 'domain_warp': p + strength · (fbm(p + o₁), fbm(p + o₂), fbm(p + o₃)), Perlin fBm with gain ½, lacunarity 2
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/fractal.glsl"

// kWarpOffsets of core/nodes/gradient_noise_nodes.cpp (o₁ = 0).
const vec3 RELEVO_WARP_OFFSET_2 = vec3(5.2, 1.3, 2.8), RELEVO_WARP_OFFSET_3 = vec3(1.7, 9.2, 4.4);

void node_domain_warp(vec3 p, float strength, float frequency, int octaves, out vec3 out_) {
    RelevoOctaves a = relevo_octavesBegin(frequency, 1.0), b = a, c = a;
    for (int i = 0; i < RELEVO_MAX_OCTAVES; ++i) {
        if (i >= octaves) break;
        relevo_fbmOctave(p, a);
        relevo_fbmOctave(p + RELEVO_WARP_OFFSET_2, b);
        relevo_fbmOctave(p + RELEVO_WARP_OFFSET_3, c);
        relevo_octaveAdvance(a, 2.0, 0.5);
        relevo_octaveAdvance(b, 2.0, 0.5);
        relevo_octaveAdvance(c, 2.0, 0.5);
    }
    out_ = p + strength * vec3(a.sum, b.sum, c.sum);
}

// Its jet: the Jacobian maps each tangent d to d + strength · (∇n₁·d, ∇n₂·d, ∇n₃·d).
void node_domain_warp_jet(mat3 p, float strength, float frequency, int octaves, out mat3 out_) {
    RelevoOctaveJets a = relevo_octaveJetsBegin(frequency, 1.0), b = a, c = a;
    mat3 p2 = mat3(p[0] + RELEVO_WARP_OFFSET_2, p[1], p[2]), p3 = mat3(p[0] + RELEVO_WARP_OFFSET_3, p[1], p[2]);
    for (int i = 0; i < RELEVO_MAX_OCTAVES; ++i) {
        if (i >= octaves) break;
        relevo_fbmOctave(p, a);
        relevo_fbmOctave(p2, b);
        relevo_fbmOctave(p3, c);
        relevo_octaveAdvance(a, 2.0, 0.5);
        relevo_octaveAdvance(b, 2.0, 0.5);
        relevo_octaveAdvance(c, 2.0, 0.5);
    }
    // Jet rows per component: a.sum = (n₁, n₁', n₁''), so column j of the warp is (a.sum[j], b.sum[j], c.sum[j]).
    out_ = p + strength * mat3(vec3(a.sum.x, b.sum.x, c.sum.x), vec3(a.sum.y, b.sum.y, c.sum.y), vec3(a.sum.z, b.sum.z, c.sum.z));
}
