// Worley/Voronoi noise, as core/voronoi.cpp: one feature point per integer cell, cell + jitter · r
// with h the cell's lattice hash (Perlin's table) and r three 10-bit fields of relevo_mix32(h), searched
// over the 27 (9 when planar) cells around the sample's. Only the hash reads the table: every texture
// fetch is code the driver compiles at each call site, and a cell loop of six of them made a graph of
// eight Voronoi nodes take 14 s to compile on llvmpipe. Features: 0 F1, 1 F2, 2 F2 − F1, 3 cell id, 4 distance to the
// nearest edge (Inigo Quilez's second pass, Euclidean); metrics: 0 Euclidean, 1 Manhattan, 2 Chebyshev.
#pragma relevo include "lib/lattice_hash.glsl"

const int RELEVO_VORONOI_DISTANCE_TO_EDGE = 4;

// lattice::mix32 (core/lattice_hash.h): Wellons' lowbias32.
uint relevo_mix32(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}
vec3 relevo_voronoiOffset(int h) {
    uint m = relevo_mix32(uint(h));
    return vec3(float(m & 1023u), float((m >> 10) & 1023u), float((m >> 20) & 1023u)) / 1023.0;
}
vec3 relevo_voronoiColor(int h) {
    uint m = relevo_mix32(uint(h) + 256u);
    return vec3(float(m & 255u), float((m >> 8) & 255u), float((m >> 16) & 255u)) / 255.0;
}
const float RELEVO_VORONOI_FAR = 3.0e38;

float relevo_voronoiDistance(vec3 d, int metric) {
    vec3 a = abs(d);
    return metric == 1 ? a.x + a.y + a.z : metric == 2 ? max(max(a.x, a.y), a.z) : length(d);
}
// ∂ distance(q − s) / ∂s, d = q − s: −d/|d| (0 at d = 0), −sign(d), or −sign(d_k) along the first
// axis k of the largest |d_k|.
vec3 relevo_voronoiGradient(vec3 d, int metric) {
    if (metric == 1) return -sign(d);
    if (metric == 2) {
        vec3 a = abs(d);
        if (a.z > max(a.x, a.y)) return vec3(0.0, 0.0, -sign(d.z));
        if (a.y > a.x) return vec3(0.0, -sign(d.y), 0.0);
        return vec3(-sign(d.x), 0.0, 0.0);
    }
    float l = length(d);
    return l > 0.0 ? -d / l : vec3(0.0);
}

// How many passes over the cells a feature needs: the interpreter passes 0 for other instructions.
int relevo_voronoiPasses(int feature) { return feature == RELEVO_VORONOI_DISTANCE_TO_EDGE ? 2 : 1; }

// The chosen feature at p (planar: p.z must be 0), its gradient in p and the nearest cell's colour.
// One loop of passes × cells iterations: the first pass finds F1 and F2, the second (distance to
// edge) the nearest bisector between the F1 point and another.
float relevo_voronoi(vec3 p, bool planar, float jitter, int feature, int metric, int passes, out vec3 gradient, out vec3 color) {
    vec3 cell = floor(p);
    ivec3 c = ivec3(cell) & 255;
    vec3 f = p - cell;
    int cells = planar ? 9 : 27;
    int firstMetric = feature == RELEVO_VORONOI_DISTANCE_TO_EDGE ? 0 : metric;
    float d1 = RELEVO_VORONOI_FAR, d2 = RELEVO_VORONOI_FAR, edge = RELEVO_VORONOI_FAR;
    vec3 v1 = vec3(0.0), v2 = vec3(0.0), normal = vec3(0.0);
    int h1 = 0;
    bool found = false;
    int count = clamp(passes, 0, 2) * cells;
    for (int i = 0; i < count; ++i) {
        int k = i < cells ? i : i - cells;
        ivec3 o = ivec3(k % 3 - 1, (k / 3) % 3 - 1, planar ? 0 : k / 9 - 1);
        int h = planar ? relevo_hash2(c.xy + o.xy) : relevo_hash3(c + o);
        vec3 r = relevo_voronoiOffset(h);
        if (planar) r.z = 0.0;
        vec3 d = vec3(o) + jitter * r - f;
        if (i < cells) {
            float dist = relevo_voronoiDistance(d, firstMetric);
            if (dist < d1) {
                d2 = d1;
                v2 = v1;
                d1 = dist;
                v1 = d;
                h1 = h;
            } else if (dist < d2) {
                d2 = dist;
                v2 = d;
            }
        } else {
            vec3 e = d - v1;
            float e2 = dot(e, e);
            if (e2 > 1e-10) {
                vec3 n = e / sqrt(e2);
                float dist = 0.5 * dot(v1 + d, n);
                if (dist < edge) {
                    edge = dist;
                    normal = n;
                    found = true;
                }
            }
        }
    }
    color = relevo_voronoiColor(h1);
    gradient = vec3(0.0);
    if (feature == 0) {
        gradient = relevo_voronoiGradient(v1, metric);
        return d1;
    }
    if (feature == 1) {
        gradient = relevo_voronoiGradient(v2, metric);
        return d2;
    }
    if (feature == 2) {
        gradient = relevo_voronoiGradient(v2, metric) - relevo_voronoiGradient(v1, metric);
        return d2 - d1;
    }
    if (feature == 3) return float(h1) / 256.0;
    gradient = -normal;
    return found ? edge : 0.0;
}

// F1 alone, Euclidean (the fractal's Voronoi basis): squared distances, no second point, no second
// pass — a leaner loop body for a search that runs once per octave. cells: 27, or 0 to skip.
float relevo_voronoiF1(vec3 p, float jitter, int cells, out vec3 gradient) {
    vec3 cell = floor(p);
    ivec3 c = ivec3(cell) & 255;
    vec3 f = p - cell;
    float best = RELEVO_VORONOI_FAR;
    vec3 nearest = vec3(0.0);
    for (int i = 0; i < cells; ++i) {
        ivec3 o = ivec3(i % 3 - 1, (i / 3) % 3 - 1, i / 9 - 1);
        vec3 d = vec3(o) + jitter * relevo_voronoiOffset(relevo_hash3(c + o)) - f;
        float d2 = dot(d, d);
        if (d2 < best) {
            best = d2;
            nearest = d;
        }
    }
    gradient = relevo_voronoiGradient(nearest, 0);
    return sqrt(best);
}
