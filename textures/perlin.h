/* Perlin's improved noise (Perlin 2002, "Improving Noise") and the procedural textures built
 * on it: marble, wood and clouds. The same formulas run in shaders/procedural.frag and, in
 * double, in the reference (common/ref/procedural.hpp); this C code bakes them into textures.
 *
 * The lattice: 256 entries, each a permutation value P[i] (0..255) and a gradient index G[i]
 * (0..11, one of the 12 edge midpoints of a cube, (+-1, +-1, 0) and permutations). A lattice
 * point (X, Y, Z) hashes to h = (P[(P[X mod 256] + Y) mod 256] + Z) mod 256, and its gradient
 * is gradient G[h]. Inside a cell, f = p - floor(p), the 8 corners' g . (f - corner) are
 * blended with the weights fade(f) = 6f^5 - 15f^4 + 10f^3 along each axis. */
#ifndef GT_PERLIN_H
#define GT_PERLIN_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct gt_perlin_lattice {
    unsigned char permutation[256]; /* P */
    unsigned char gradient[256];    /* G, 0..11 */
} gt_perlin_lattice;

/* The 12 gradients, indexed by G: x y z each -1, 0 or 1. */
extern const signed char gt_perlin_gradients[12][3];

/* The project's lattice: P a shuffle of 0..255 and G a value 0..11 per entry, both from a
 * fixed linear congruential sequence started at seed (the same seed, the same lattice). */
void gt_perlin_lattice_make(gt_perlin_lattice *lattice, unsigned seed);

/* noise(x, y, z) in about [-1, 1]; 0 at every lattice point. */
double gt_perlin_noise3(const gt_perlin_lattice *lattice, double x, double y, double z);

/* The three patterns; p = (s * scale, t * scale, GT_PROCEDURAL_Z) for texture coordinates
 * (s, t), octaves sums of noise at frequencies 1, 2, 4 ... with amplitudes 1, 1/2, 1/4 ...:
 *   fbm(p) = sum_k noise(2^k p) / 2^k     turbulence(p) = sum_k |noise(2^k p)| / 2^k
 *   marble: v = 1/2 + 1/2 sin(5 p.x + 4 turbulence(p)), stone to vein
 *   wood:   v = fract(10 |(s, t) - (1/2, 1/2)| + fbm(p)), light to dark rings
 *   clouds: v = clamp(1/2 + fbm(p), 0, 1), sky to white
 * and the colour is mix(from, to, v) = from (1 - v) + to v per channel. */
enum { GT_PROCEDURAL_MARBLE, GT_PROCEDURAL_WOOD, GT_PROCEDURAL_CLOUDS };
/* The slice of the solid noise the plane shows: 2^k z is never an integer, so every octave
 * blends all 8 corners of its cells (at an integer z half of them would weigh 0). */
#define GT_PROCEDURAL_Z 0.3
extern const float gt_procedural_colors[3][2][3]; /* per pattern: from, to (RGB) */

double gt_perlin_fbm(const gt_perlin_lattice *lattice, const double p[3], int octaves);
double gt_perlin_turbulence(const gt_perlin_lattice *lattice, const double p[3], int octaves);
/* The pattern's v at (s, t), and its colour (RGB in [0, 1]). */
double gt_procedural_value(const gt_perlin_lattice *lattice, int pattern, int octaves, double scale,
                           double s, double t);
void gt_procedural_color(const gt_perlin_lattice *lattice, int pattern, int octaves, double scale,
                         double s, double t, double rgb[3]);

/* Bakes the pattern into size x size RGB texels (rows bottom-up), texel (i, j) at its centre
 * ((i + 1/2) / size, (j + 1/2) / size), each channel rounded to the nearest byte. */
void gt_procedural_bake(const gt_perlin_lattice *lattice, int pattern, int octaves, double scale,
                        int size, unsigned char *rgb);

/* The lattice as the 256 texels of a GL_RGBA 1D texture: alpha P[i], rgb the gradient G[i]
 * with -1, 0, 1 stored as 0, 128, 255 (the shader decodes floor(2 c + 1/2) - 1, exact). */
void gt_perlin_lattice_texels(const gt_perlin_lattice *lattice, unsigned char rgba[256 * 4]);

#ifdef __cplusplus
}
#endif
#endif
