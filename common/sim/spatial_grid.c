#include "spatial_grid.h"

static int clampi(int v, int lo, int hi) {
    return v < lo ? lo : v > hi ? hi : v;
}

int gt_grid_cell_of(const gt_grid *g, const double p[2]) {
    const int c = clampi((int)(p[0] / g->cell), 0, g->cols - 1),
              r = clampi((int)(p[1] / g->cell), 0, g->rows - 1);
    return r * g->cols + c;
}

int gt_grid_build(gt_grid *g, double width, double height, double cell, const double (*xy)[2],
                  int count) {
    g->cell = cell;
    g->cols = (int)(width / cell) + 1;
    g->rows = (int)(height / cell) + 1;
    g->count = count;
    const int cells = g->cols * g->rows;
    if (cells > GT_GRID_MAX_CELLS || count > GT_GRID_MAX_POINTS || count < 0) return 0;
    for (int c = 0; c <= cells; ++c)
        g->start[c] = 0;
    for (int i = 0; i < count; ++i)
        ++g->start[gt_grid_cell_of(g, xy[i]) + 1];
    for (int c = 0; c < cells; ++c)
        g->start[c + 1] += g->start[c];
    int fill[GT_GRID_MAX_CELLS];
    for (int c = 0; c < cells; ++c)
        fill[c] = g->start[c];
    for (int i = 0; i < count; ++i) /* ascending i: index order within each cell */
        g->order[fill[gt_grid_cell_of(g, xy[i])]++] = i;
    return 1;
}

void gt_grid_neighbours(const gt_grid *g, const double (*xy)[2], int i, double r,
                        void (*visit)(int j, void *data), void *data) {
    const int home = gt_grid_cell_of(g, xy[i]), hc = home % g->cols, hr = home / g->cols;
    for (int row = hr - 1; row <= hr + 1; ++row)
        for (int col = hc - 1; col <= hc + 1; ++col) {
            if (row < 0 || col < 0 || row >= g->rows || col >= g->cols) continue;
            const int c = row * g->cols + col;
            for (int k = g->start[c]; k < g->start[c + 1]; ++k) {
                const int j = g->order[k];
                const double dx = xy[j][0] - xy[i][0], dy = xy[j][1] - xy[i][1];
                if (j != i && dx * dx + dy * dy < r * r) visit(j, data);
            }
        }
}
