/* Texture images the project makes itself (no asset is downloaded). Rows bottom-up, RGB,
 * tightly packed (GL_UNPACK_ALIGNMENT 1). */
#ifndef GT_PATTERNS_H
#define GT_PATTERNS_H

#ifdef __cplusplus
extern "C" {
#endif

/* size x size: red ramps up along s, green along t, blue alternates like a checkerboard.
 * Every texel differs, and the ramps show direction: repeat reads as a sawtooth, mirrored
 * repeat as a triangle wave, clamp as a plateau. */
void gt_pattern_ramps(unsigned char *rgb, int size);

/* 4x4 texels of strongly different colors (primaries, secondaries, grays): blown up, NEAREST
 * shows blocks and LINEAR shows the tent filter's gradients. */
void gt_pattern_palette4(unsigned char rgb[4 * 4 * 3]);

/* width x height: square tiles of tile x tile texels, cream and slate blue in a checkerboard
 * (a cream one at the origin), each with a one-texel dark grout line along its top and right.
 * Minified without mipmaps the grout aliases into moire; the grout is detail at the scale of
 * one texel, so every mip level differs from the one above it; every channel differs between
 * the colours, so a swapped component order (GL_BGR) or a one-channel format shows. */
void gt_pattern_tiles(unsigned char *rgb, int width, int height, int tile);

/* size x size: stripes stripe texels wide, cream and slate blue, across s only (every row is
 * the same). On a floor they run towards the horizon: along the direction a grazing view
 * squeezes there is no detail, so an anisotropic filter keeps them sharp where an isotropic
 * one, sized by the squeezed direction, blurs them to grey. */
void gt_pattern_stripes(unsigned char *rgb, int size, int stripe);

/* width x height (any size, a non-power-of-two one too): red ramps up along s, green along t,
 * over blue 160, with a dark one-texel grid line every cell texels. Resampled to another size
 * (gluBuild2DMipmaps' power of two) the lines smear unevenly; kept, they stay one texel. */
void gt_pattern_grid(unsigned char *rgb, int width, int height, int cell);

#ifdef __cplusplus
}
#endif
#endif
