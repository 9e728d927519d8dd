#version 110
// Perlin's improved noise (2002) and three textures built on it, per pixel: marble, wood and
// clouds (demos/procedural.c; the same formulas in C: textures/perlin.c; the reference:
// common/ref/procedural.hpp). The lattice is a 1D texture of 256 texels: alpha P[i] / 255,
// rgb the gradient G[i] stored as 0, 128, 255 for -1, 0, 1. GL_REPEAT takes indices mod 256.
uniform sampler1D lattice;
uniform int pattern; // 0 marble, 1 wood, 2 clouds
uniform int octaves;
uniform float scale; // lattice cells across the texture

float hash(float i) {
    return texture1D(lattice, (i + 0.5) / 256.0).a * 255.0;
}
// g . f for the gradient of lattice entry h (f: the position relative to the corner).
float corner(float h, vec3 f) {
    vec3 g = floor(texture1D(lattice, (h + 0.5) / 256.0).rgb * 2.0 + 0.5) - 1.0;
    return dot(g, f);
}
vec3 fade(vec3 t) {
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}
float noise(vec3 p) {
    vec3 i = floor(p);
    vec3 f = p - i;
    float r0 = hash(i.x), r1 = hash(i.x + 1.0);
    float r00 = hash(r0 + i.y), r01 = hash(r0 + i.y + 1.0);
    float r10 = hash(r1 + i.y), r11 = hash(r1 + i.y + 1.0);
    vec3 w = fade(f);
    float x0 = mix(mix(corner(r00 + i.z, f), corner(r00 + i.z + 1.0, f - vec3(0.0, 0.0, 1.0)), w.z),
                   mix(corner(r01 + i.z, f - vec3(0.0, 1.0, 0.0)),
                       corner(r01 + i.z + 1.0, f - vec3(0.0, 1.0, 1.0)), w.z), w.y);
    float x1 = mix(mix(corner(r10 + i.z, f - vec3(1.0, 0.0, 0.0)),
                       corner(r10 + i.z + 1.0, f - vec3(1.0, 0.0, 1.0)), w.z),
                   mix(corner(r11 + i.z, f - vec3(1.0, 1.0, 0.0)),
                       corner(r11 + i.z + 1.0, f - vec3(1.0, 1.0, 1.0)), w.z), w.y);
    return mix(x0, x1, w.x);
}
// sum_k noise(2^k p) / 2^k, or of |noise| (turbulence), over the octaves.
float fbm(vec3 p, bool absolute) {
    float sum = 0.0, amplitude = 1.0;
    for (int k = 0; k < octaves; ++k) {
        float n = noise(p);
        sum += (absolute ? abs(n) : n) * amplitude;
        p *= 2.0;
        amplitude *= 0.5;
    }
    return sum;
}

void main() {
    vec2 st = gl_TexCoord[0].st;
    vec3 p = vec3(st * scale, 0.5);
    float v;
    vec3 from, to;
    if (pattern == 0) { // marble: veins bent by turbulence
        v = 0.5 + 0.5 * sin(p.x * 5.0 + 4.0 * fbm(p, true));
        from = vec3(0.93, 0.91, 0.86), to = vec3(0.22, 0.20, 0.30);
    } else if (pattern == 1) { // wood: rings around the centre, wobbled by noise
        v = fract(10.0 * length(st - 0.5) + fbm(p, false));
        from = vec3(0.86, 0.62, 0.36), to = vec3(0.45, 0.24, 0.10);
    } else { // clouds: the sum of octaves itself
        v = clamp(0.5 + 0.5 * fbm(p, false), 0.0, 1.0);
        from = vec3(0.25, 0.45, 0.85), to = vec3(1.0, 1.0, 1.0);
    }
    gl_FragColor = vec4(mix(from, to, v), 1.0);
}
