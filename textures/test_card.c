#include "test_card.h"

#include <string.h>

int gt_test_card(long tick, gt_card_rect r[GT_CARD_RECTS]) {
    static const unsigned char bar[8][4] = {
        {255, 255, 255, 255}, {255, 255, 0, 255}, {0, 255, 255, 255}, {0, 255, 0, 255},
        {255, 0, 255, 255},   {255, 0, 0, 255},   {0, 0, 255, 255},   {0, 0, 0, 255}};
    const gt_card_rect back = {0, 0, GT_CARD_SIZE, GT_CARD_SIZE, {20, 40, 120, 255}};
    r[0] = back;
    for (int b = 0; b < 8; ++b) {
        const gt_card_rect bar_rect = {
            8 * b, 32, 8 * b + 8, 64, {bar[b][0], bar[b][1], bar[b][2], bar[b][3]}};
        r[1 + b] = bar_rect;
    }
    const int x = 8 * (int)(tick / 8 % 7); /* whole 8-texel cells, a step every 8 ticks */
    const gt_card_rect square = {x, 8, x + 8, 16, {255, 255, 255, 255}};
    r[9] = square;
    return GT_CARD_RECTS;
}

void gt_test_card_texels(const gt_card_rect *r, int count,
                         unsigned char rgba[GT_CARD_SIZE * GT_CARD_SIZE * 4]) {
    for (int i = 0; i < count; ++i)
        for (int y = r[i].y0; y < r[i].y1; ++y)
            for (int x = r[i].x0; x < r[i].x1; ++x)
                memcpy(rgba + ((size_t)y * GT_CARD_SIZE + x) * 4, r[i].rgba, 4);
}
