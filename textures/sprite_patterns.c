#include "sprite_patterns.h"

#include <math.h>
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

void gt_sprite_tree(unsigned char *rgba, int size) {
    memset(rgba, 0, (size_t)size * size * 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            unsigned char *p = rgba + ((size_t)y * size + x) * 4;
            const double u = (x + 0.5) / size - 0.5, v = (y + 0.5) / size; /* u in [-1/2, 1/2] */
            /* Three stacked triangles, each narrower towards its top. */
            int leaf = 0;
            for (int k = 0; k < 3; ++k) {
                const double base = 0.22 + 0.22 * k, top = base + 0.36;
                if (v >= base && v < top && fabs(u) < 0.42 * (1 - 0.25 * k) * (top - v) / 0.36)
                    leaf = k + 1;
            }
            if (leaf) {
                p[0] = (unsigned char)(20 + 15 * leaf), p[1] = (unsigned char)(90 + 30 * leaf);
                p[2] = (unsigned char)(30 + 5 * leaf), p[3] = 255;
            } else if (v < 0.26 && fabs(u) < 0.07) {
                /* trunk, its root row darker: the wrap mode shows below it */
                p[0] = y ? 110 : 60, p[1] = y ? 70 : 40, p[2] = y ? 35 : 20, p[3] = 255;
            }
        }
}

void gt_sprite_cloud(unsigned char *rgba, int size) {
    /* Three overlapping round puffs: alpha is the largest puff's smooth falloff. */
    static const double puffs[3][3] = {{0.35, 0.45, 0.22}, {0.58, 0.52, 0.28}, {0.75, 0.42, 0.18}};
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            unsigned char *p = rgba + ((size_t)y * size + x) * 4;
            const double u = (x + 0.5) / size, v = (y + 0.5) / size;
            double a = 0;
            for (int k = 0; k < 3; ++k) {
                const double du = u - puffs[k][0], dv = v - puffs[k][1];
                const double t = 1 - sqrt(du * du + dv * dv) / puffs[k][2];
                if (t > a) a = t;
            }
            a = a < 0 ? 0 : a > 0.5 ? 1 : 2 * a; /* solid core, soft rim */
            p[0] = p[1] = (unsigned char)(235 + 20 * a), p[2] = 255;
            p[3] = (unsigned char)(240 * a + 0.5);
        }
}

void gt_sprite_glow(unsigned char *rgba, int size) {
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            unsigned char *p = rgba + ((size_t)y * size + x) * 4;
            const double u = (x + 0.5) * 2 / size - 1, v = (y + 0.5) * 2 / size - 1;
            const double r = sqrt(u * u + v * v), a = r < 1 ? (1 - r) * (1 - r) : 0;
            p[0] = p[1] = p[2] = 255;
            p[3] = (unsigned char)(255 * a + 0.5);
        }
}
