#version 110
// Perlin's improved noise (2002) and three textures built on it, per pixel: marble, wood and
// clouds (demos/procedural.c; the same formulas in C: textures/perlin.c; the reference:
// common/ref/procedural.hpp). The lattice is a 1D texture of 256 texels: alpha P[i] / 255,
// rgb the gradient G[i] stored as 0, 128, 255 for -1, 0, 1. GL_REPEAT takes indices mod 256.
uniform sampler1D lattice;
uniform int pattern; // 0 marble, 1 wood, 2 clouds
uniform int octaves;
uniform float scale; // lattice cells across the texture
uniform float z;     // the slice of the solid noise the square shows
uniform vec3 from, to; // the pattern's colours, mixed by its value v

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
    vec3 f = p - i, g = f - 1.0; // p relative to the cell's near and far corners
    float r0 = hash(i.x), r1 = hash(i.x + 1.0);
    float r00 = hash(r0 + i.y), r01 = hash(r0 + i.y + 1.0);
    float r10 = hash(r1 + i.y), r11 = hash(r1 + i.y + 1.0);
    vec3 w = fade(f);
    float x0 = mix(mix(corner(r00 + i.z, f), corner(r00 + i.z + 1.0, vec3(f.xy, g.z)), w.z),
                   mix(corner(r01 + i.z, vec3(f.x, g.y, f.z)),
                       corner(r01 + i.z + 1.0, vec3(f.x, g.yz)), w.z), w.y);
    float x1 = mix(mix(corner(r10 + i.z, vec3(g.x, f.yz)), corner(r10 + i.z + 1.0, vec3(g.x, f.y, g.z)), w.z),
                   mix(corner(r11 + i.z, vec3(g.xy, f.z)), corner(r11 + i.z + 1.0, g), w.z), w.y);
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
    vec3 p = vec3(st * scale, z);
    float v;
    if (pattern == 0) { // marble: veins bent by turbulence
        v = 0.5 + 0.5 * sin(p.x * 5.0 + 4.0 * fbm(p, true));
    } else if (pattern == 1) { // wood: rings around the centre, wobbled by noise
        v = fract(10.0 * length(st - 0.5) + fbm(p, false));
    } else { // clouds: the sum of octaves itself, clipped to sky and white
        v = clamp(0.5 + fbm(p, false), 0.0, 1.0);
    }
    gl_FragColor = vec4(mix(from, to, v), 1.0);
}
