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

#ifdef __cplusplus
}
#endif
#endif
