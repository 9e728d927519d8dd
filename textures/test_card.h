/* The test card render_to_texture draws into its texture: GT_CARD_SIZE x GT_CARD_SIZE texels
 * of flat rectangles, a background, 8 colour bars in the top half and a white square that steps
 * along. Every edge lies on a multiple of 8 texels, so each texel is exactly one colour and
 * levels 1..3 of a mipmap chain average equal texels: exact however a driver rounds. */
#ifndef GT_TEST_CARD_H
#define GT_TEST_CARD_H

#ifdef __cplusplus
extern "C" {
#endif

#define GT_CARD_SIZE 64
#define GT_CARD_RECTS 10

/* x0, y0, x1, y1 in texels, a colour in bytes (exact in 8 bits). */
typedef struct gt_card_rect {
    int x0, y0, x1, y1;
    unsigned char rgba[4];
} gt_card_rect;

/* The card at animation tick `tick`, in drawing order: the square moves one 8-texel cell every
 * 8 ticks, through 7 cells. Returns the count (GT_CARD_RECTS). */
int gt_test_card(long tick, gt_card_rect rects[GT_CARD_RECTS]);
/* The RGBA texels (rows bottom-up) that drawing the count rectangles in order fills. */
void gt_test_card_texels(const gt_card_rect *rects, int count,
                         unsigned char rgba[GT_CARD_SIZE * GT_CARD_SIZE * 4]);

#ifdef __cplusplus
}
#endif
#endif
