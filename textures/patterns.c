#include "patterns.h"

void gt_pattern_ramps(unsigned char *rgb, int size) {
    for (int j = 0; j < size; ++j) {
        for (int i = 0; i < size; ++i) {
            unsigned char *p = rgb + 3 * (j * size + i);
            p[0] = (unsigned char)((255 * (2 * i + 1)) / (2 * size));
            p[1] = (unsigned char)((255 * (2 * j + 1)) / (2 * size));
            p[2] = ((i + j) & 1) ? 200 : 40;
        }
    }
}

void gt_pattern_palette4(unsigned char rgb[4 * 4 * 3]) {
    static const unsigned char palette[16][3] = {
        {255, 0, 0},     {255, 255, 0},   {0, 255, 0},     {0, 255, 255},
        {0, 0, 255},     {255, 0, 255},   {255, 255, 255}, {0, 0, 0},
        {128, 128, 128}, {255, 128, 0},   {0, 128, 255},   {128, 0, 255},
        {64, 64, 64},    {192, 192, 192}, {0, 96, 0},      {255, 192, 203},
    };
    for (int k = 0; k < 16; ++k)
        for (int c = 0; c < 3; ++c)
            rgb[3 * k + c] = palette[k][c];
}

static const unsigned char cream[3] = {240, 228, 196}, slate[3] = {44, 70, 140};

void gt_pattern_tiles(unsigned char *rgb, int width, int height, int tile) {
    static const unsigned char grout_color[3] = {60, 40, 30};
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const int grout = i % tile == tile - 1 || j % tile == tile - 1;
            const unsigned char *color = grout                       ? grout_color
                                         : (i / tile + j / tile) & 1 ? slate
                                                                     : cream;
            for (int c = 0; c < 3; ++c)
                rgb[3 * (j * width + i) + c] = color[c];
        }
}

void gt_pattern_stripes(unsigned char *rgb, int size, int stripe) {
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            for (int c = 0; c < 3; ++c)
                rgb[3 * (j * size + i) + c] = (i / stripe) & 1 ? slate[c] : cream[c];
}

void gt_pattern_grid(unsigned char *rgb, int width, int height, int cell) {
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            unsigned char *p = rgb + 3 * (j * width + i);
            const int line = i % cell == 0 || j % cell == 0;
            p[0] = line ? 20 : (unsigned char)(255 * i / (width - 1));
            p[1] = line ? 20 : (unsigned char)(255 * j / (height - 1));
            p[2] = line ? 20 : 160;
        }
}
