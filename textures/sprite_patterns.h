/* Sprite images the project makes itself (no asset is downloaded): RGBA, rows bottom-up,
 * tightly packed. */
#ifndef GT_SPRITE_PATTERNS_H
#define GT_SPRITE_PATTERNS_H

#ifdef __cplusplus
extern "C" {
#endif

/* An animation map: GT_SHEET_FRAMES frames of a walking figure side by side, each
 * GT_SHEET_FRAME x GT_SHEET_FRAME texels, in one image GT_SHEET_FRAMES * GT_SHEET_FRAME wide.
 * Transparent background (alpha 0), opaque figure, a half-transparent shadow (alpha 96) under
 * its feet so blending shows. Every frame differs from the others (legs and arms swing). */
#define GT_SHEET_FRAME 16
#define GT_SHEET_FRAMES 4
void gt_sprite_sheet_walk(unsigned char *rgba); /* GT_SHEET_FRAMES * FRAME * FRAME * 4 bytes */

/* A tree for billboards, size x size RGBA: a brown trunk and a layered green canopy, opaque
 * (alpha 255) on a transparent background (alpha 0), hard edges. */
void gt_sprite_tree(unsigned char *rgba, int size);
/* A cloud, size x size RGBA: white, alpha falling off smoothly from 240 in the middle to 0,
 * so blending shows it soft and an alpha test cuts it at its ref. */
void gt_sprite_cloud(unsigned char *rgba, int size);

/* A particle's glow, size x size RGBA: white, alpha 255 * (1 - r)^2 of the distance r from
 * the centre in units of half the size, 0 outside: round and soft. */
void gt_sprite_glow(unsigned char *rgba, int size);

#ifdef __cplusplus
}
#endif
#endif
