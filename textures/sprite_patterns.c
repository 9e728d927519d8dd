#include "sprite_patterns.h"

#include <string.h>

enum { SHEET_W = GT_SHEET_FRAMES * GT_SHEET_FRAME };

static void put(unsigned char *rgba, int frame, int x, int y, const unsigned char c[4]) {
    if (x < 0 || y < 0 || x >= GT_SHEET_FRAME || y >= GT_SHEET_FRAME) return;
    memcpy(rgba + ((size_t)y * SHEET_W + frame * GT_SHEET_FRAME + x) * 4, c, 4);
}

/* A limb as the integer line from (x0, y0) to (x1, y1), one texel per row. */
static void limb(unsigned char *rgba, int frame, int x0, int y0, int x1, int y1,
                 const unsigned char c[4]) {
    const int rows = y0 > y1 ? y0 - y1 : y1 - y0;
    for (int k = 0; k <= rows; ++k) {
        const int y = y0 + (y1 > y0 ? k : -k);
        const int x = x0 + ((x1 - x0) * k + (x1 > x0 ? rows / 2 : -rows / 2)) / (rows ? rows : 1);
        put(rgba, frame, x, y, c);
    }
}

void gt_sprite_sheet_walk(unsigned char *rgba) {
    static const unsigned char shadow[4] = {0, 0, 0, 96}, gi[4] = {235, 235, 225, 255},
                               skin[4] = {230, 180, 130, 255}, band[4] = {210, 20, 30, 255},
                               belt[4] = {40, 30, 20, 255}, hair[4] = {50, 30, 20, 255};
    /* Foot and hand offsets per frame: the stride, never the same twice. */
    static const int leg[GT_SHEET_FRAMES] = {-3, -1, 3, 1}, arm[GT_SHEET_FRAMES] = {2, 1, -2, -1};
    memset(rgba, 0, (size_t)SHEET_W * GT_SHEET_FRAME * 4);
    for (int f = 0; f < GT_SHEET_FRAMES; ++f) {
        for (int x = 3; x <= 12; ++x) /* shadow, two rows, rounded ends */
            for (int y = 0; y <= 1; ++y)
                if (!((x == 3 || x == 12) && y == 1)) put(rgba, f, x, y, shadow);
        limb(rgba, f, 7, 6, 7 + leg[f], 1, gi); /* legs swing opposite ways */
        limb(rgba, f, 8, 6, 8 - leg[f], 1, gi);
        for (int y = 6; y <= 10; ++y) /* torso */
            for (int x = 6; x <= 9; ++x)
                put(rgba, f, x, y, y == 6 ? belt : gi);
        limb(rgba, f, 5, 10, 5 - arm[f], 7, skin);
        limb(rgba, f, 10, 10, 10 + arm[f], 7, skin);
        for (int y = 11; y <= 14; ++y) /* head: skin, headband, hair */
            for (int x = 6; x <= 9; ++x)
                put(rgba, f, x, y, y == 13 ? band : y == 14 ? hair : skin);
        put(rgba, f, 10 + (f & 1), 13, band); /* the headband's tail flutters */
    }
}
