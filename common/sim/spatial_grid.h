/* A uniform grid over [0, width) x [0, height) for neighbour queries: cells of side `cell`,
 * points binned by counting sort (index order within a cell), so a query visits the 3 x 3
 * cells around a point and finds every other point within `cell` of it, in one fixed order,
 * in O(n) per step for a bounded density instead of all O(n^2) pairs. Points outside the box
 * go to the nearest edge cell. */
#ifndef GT_SIM_SPATIAL_GRID_H
#define GT_SIM_SPATIAL_GRID_H

#ifdef __cplusplus
extern "C" {
#endif

#define GT_GRID_MAX_POINTS 8192
#define GT_GRID_MAX_CELLS 4096

typedef struct gt_grid {
    double cell;
    int cols, rows, count;
    int start[GT_GRID_MAX_CELLS + 1]; /* cell c holds order[start[c] .. start[c + 1]) */
    int order[GT_GRID_MAX_POINTS];
} gt_grid;

/* Returns 0 if the grid would need more cells or points than the limits. */
int gt_grid_build(gt_grid *g, double width, double height, double cell, const double (*xy)[2],
                  int count);
int gt_grid_cell_of(const gt_grid *g, const double p[2]);
/* Calls visit(j, data) for every point j != i within distance r <= cell of point i, cells
 * in row-major order, points in index order within a cell. */
void gt_grid_neighbours(const gt_grid *g, const double (*xy)[2], int i, double r,
                        void (*visit)(int j, void *data), void *data);

#ifdef __cplusplus
}
#endif
#endif
