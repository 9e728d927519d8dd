/* Perlin's improved noise and the procedural textures (perlin.h). */
#include "perlin.h"

#include <math.h>

const signed char gt_perlin_gradients[12][3] = {{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0},
                                                {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
                                                {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}};

const float gt_procedural_colors[3][2][3] = {
    {{0.93f, 0.91f, 0.86f}, {0.22f, 0.20f, 0.30f}}, /* marble: stone, vein */
    {{0.86f, 0.62f, 0.36f}, {0.45f, 0.24f, 0.10f}}, /* wood: light, dark */
    {{0.25f, 0.45f, 0.85f}, {1.00f, 1.00f, 1.00f}}, /* clouds: sky, white */
};

/* Numerical Recipes' 32-bit LCG; the high bits pick (the low ones have short periods). */
static unsigned next(unsigned *state) {
    *state = *state * 1664525u + 1013904223u;
    return *state >> 8;
}

void gt_perlin_lattice_make(gt_perlin_lattice *lattice, unsigned seed) {
    unsigned state = seed;
    for (int i = 0; i < 256; ++i)
        lattice->permutation[i] = (unsigned char)i;
    for (int i = 255; i > 0; --i) { /* Fisher-Yates */
        const int j = (int)(next(&state) % (unsigned)(i + 1));
        const unsigned char t = lattice->permutation[i];
        lattice->permutation[i] = lattice->permutation[j];
        lattice->permutation[j] = t;
    }
    for (int i = 0; i < 256; ++i)
        lattice->gradient[i] = (unsigned char)(next(&state) % 12u);
}

static double fade(double t) {
    return t * t * t * (t * (t * 6 - 15) + 10);
}
static double mix(double a, double b, double t) {
    return a * (1 - t) + b * t;
}
static int wrap256(double i) { /* i an integer */
    const double m = fmod(i, 256.0);
    return (int)(m < 0 ? m + 256 : m);
}

/* g . (f - corner) for the gradient of lattice entry h. */
static double corner(const gt_perlin_lattice *l, int h, double fx, double fy, double fz) {
    const signed char *g = gt_perlin_gradients[l->gradient[h & 255]];
    return g[0] * fx + g[1] * fy + g[2] * fz;
}

double gt_perlin_noise3(const gt_perlin_lattice *l, double x, double y, double z) {
    const double ix = floor(x), iy = floor(y), iz = floor(z);
    const double fx = x - ix, fy = y - iy, fz = z - iz;
    const int X = wrap256(ix), Y = wrap256(iy), Z = wrap256(iz);
    const int r0 = l->permutation[X], r1 = l->permutation[(X + 1) & 255];
    const int r00 = l->permutation[(r0 + Y) & 255], r01 = l->permutation[(r0 + Y + 1) & 255];
    const int r10 = l->permutation[(r1 + Y) & 255], r11 = l->permutation[(r1 + Y + 1) & 255];
    const double n000 = corner(l, r00 + Z, fx, fy, fz),
                 n001 = corner(l, r00 + Z + 1, fx, fy, fz - 1);
    const double n010 = corner(l, r01 + Z, fx, fy - 1, fz);
    const double n011 = corner(l, r01 + Z + 1, fx, fy - 1, fz - 1);
    const double n100 = corner(l, r10 + Z, fx - 1, fy, fz);
    const double n101 = corner(l, r10 + Z + 1, fx - 1, fy, fz - 1);
    const double n110 = corner(l, r11 + Z, fx - 1, fy - 1, fz);
    const double n111 = corner(l, r11 + Z + 1, fx - 1, fy - 1, fz - 1);
    const double u = fade(fx), v = fade(fy), w = fade(fz);
    return mix(mix(mix(n000, n001, w), mix(n010, n011, w), v),
               mix(mix(n100, n101, w), mix(n110, n111, w), v), u);
}

static double octaves_sum(const gt_perlin_lattice *l, const double p[3], int octaves,
                          int absolute) {
    double sum = 0, amplitude = 1, q[3] = {p[0], p[1], p[2]};
    for (int k = 0; k < octaves; ++k) {
        const double n = gt_perlin_noise3(l, q[0], q[1], q[2]);
        sum += (absolute ? fabs(n) : n) * amplitude;
        for (int c = 0; c < 3; ++c)
            q[c] *= 2;
        amplitude *= 0.5;
    }
    return sum;
}
double gt_perlin_fbm(const gt_perlin_lattice *l, const double p[3], int octaves) {
    return octaves_sum(l, p, octaves, 0);
}
double gt_perlin_turbulence(const gt_perlin_lattice *l, const double p[3], int octaves) {
    return octaves_sum(l, p, octaves, 1);
}

double gt_procedural_value(const gt_perlin_lattice *l, int pattern, int octaves, double scale,
                           double s, double t) {
    const double p[3] = {s * scale, t * scale, GT_PROCEDURAL_Z};
    if (pattern == GT_PROCEDURAL_MARBLE)
        return 0.5 + 0.5 * sin(p[0] * 5 + 4 * gt_perlin_turbulence(l, p, octaves));
    if (pattern == GT_PROCEDURAL_WOOD) {
        const double r =
            10 * sqrt((s - 0.5) * (s - 0.5) + (t - 0.5) * (t - 0.5)) + gt_perlin_fbm(l, p, octaves);
        return r - floor(r);
    }
    const double v = 0.5 + gt_perlin_fbm(l, p, octaves);
    return v < 0 ? 0 : v > 1 ? 1 : v;
}

void gt_procedural_color(const gt_perlin_lattice *l, int pattern, int octaves, double scale,
                         double s, double t, double rgb[3]) {
    const double v = gt_procedural_value(l, pattern, octaves, scale, s, t);
    for (int c = 0; c < 3; ++c)
        rgb[c] = mix(gt_procedural_colors[pattern][0][c], gt_procedural_colors[pattern][1][c], v);
}

void gt_procedural_bake(const gt_perlin_lattice *l, int pattern, int octaves, double scale,
                        int size, unsigned char *rgb) {
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            double c[3];
            gt_procedural_color(l, pattern, octaves, scale, (i + 0.5) / size, (j + 0.5) / size, c);
            for (int k = 0; k < 3; ++k)
                rgb[(j * size + i) * 3 + k] = (unsigned char)floor(c[k] * 255 + 0.5);
        }
}

void gt_perlin_lattice_texels(const gt_perlin_lattice *l, unsigned char rgba[256 * 4]) {
    for (int i = 0; i < 256; ++i) {
        const signed char *g = gt_perlin_gradients[l->gradient[i]];
        for (int c = 0; c < 3; ++c)
            rgba[4 * i + c] = (unsigned char)(g[c] < 0 ? 0 : g[c] == 0 ? 128 : 255);
        rgba[4 * i + 3] = l->permutation[i];
    }
}
