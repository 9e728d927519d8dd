#include "env_patterns.h"

#include <math.h>
#include <stdlib.h>

static const double kPi = 3.14159265358979323846;

void gt_env_tiles(unsigned char *texels, int size, int components) {
    static const unsigned char colors[8][3] = {{230, 80, 60},  {240, 200, 70}, {90, 180, 90},
                                               {70, 150, 220}, {180, 90, 200}, {250, 250, 240},
                                               {60, 60, 70},   {200, 140, 90}};
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            unsigned char *p = texels + components * (j * size + i);
            const int tile = ((i / 8) * 3 + (j / 8) * 5) % 8;
            const int grout = i % 8 == 0 || j % 8 == 0;
            for (int c = 0; c < 3; ++c)
                p[c] = grout ? 30 : colors[tile][c];
            /* A triangle wave along s, 255 at the edges and 0 in the middle: continuous
             * under GL_REPEAT, so no seam where the texture repeats. */
            const int d = 2 * i + 1 - size; /* -(size - 1) .. size - 1 */
            if (components == 4) p[3] = (unsigned char)((255 * (d < 0 ? -d : d)) / (size - 1));
        }
}

static gt_env_vertex *put(gt_env_vertex *v, const double p[3], const double n[3], double s,
                          double t) {
    for (int c = 0; c < 3; ++c) {
        v->position[c] = p[c];
        v->normal[c] = n[c];
    }
    v->texcoord[0] = s;
    v->texcoord[1] = t;
    return v + 1;
}

/* Vertex (i, j) of a (u, v) grid, its position, normal and texcoord from a surface function. */
typedef void (*surface_fn)(const void *params, int i, int j, double p[3], double n[3],
                           double st[2]);

static gt_env_mesh grid_mesh(surface_fn f, const void *params, int rows, int columns,
                             int drop_degenerate) {
    gt_env_mesh m = {0, malloc(sizeof(gt_env_vertex) * 6 * (size_t)rows * (size_t)columns)};
    gt_env_vertex *v = m.vertices;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            double p[4][3], n[4][3], st[4][2];
            const int corner[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
            for (int k = 0; k < 4; ++k)
                f(params, corner[k][0], corner[k][1], p[k], n[k], st[k]);
            const int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
            for (int t = 0; t < 2; ++t) {
                /* At a sphere's pole two corners coincide: that triangle has no area. */
                if (drop_degenerate && ((j == 0 && t == 0) || (j == rows - 1 && t == 1)))
                    continue;
                for (int k = 0; k < 3; ++k) {
                    const int c = tris[t][k];
                    v = put(v, p[c], n[c], st[c][0], st[c][1]);
                }
                ++m.triangle_count;
            }
        }
    return m;
}

typedef struct sphere_params {
    int rings, segments;
} sphere_params;

static void sphere_point(const void *params, int i, int j, double p[3], double n[3],
                         double st[2]) {
    const sphere_params *sp = params;
    /* j = 0 at the south pole: the corners (i, j), (i + 1, j), (i + 1, j + 1) turn
     * counter-clockwise seen from outside (east, then north). */
    const double phi = 2 * kPi * i / sp->segments, theta = kPi * (sp->rings - j) / sp->rings;
    n[0] = sin(theta) * cos(phi);
    n[1] = sin(theta) * sin(phi);
    n[2] = cos(theta);
    for (int c = 0; c < 3; ++c)
        p[c] = n[c];
    st[0] = 4.0 * i / sp->segments;
    st[1] = 2.0 * j / sp->rings;
}

gt_env_mesh gt_env_sphere(int rings, int segments) {
    const sphere_params sp = {rings, segments};
    return grid_mesh(sphere_point, &sp, rings, segments, 1);
}

typedef struct torus_params {
    double ring_radius, tube_radius;
    int rings, segments;
} torus_params;

static void torus_point(const void *params, int i, int j, double p[3], double n[3],
                        double st[2]) {
    const torus_params *tp = params;
    const double u = 2 * kPi * i / tp->rings, v = 2 * kPi * j / tp->segments;
    n[0] = cos(v) * cos(u);
    n[1] = cos(v) * sin(u);
    n[2] = sin(v);
    p[0] = (tp->ring_radius + tp->tube_radius * cos(v)) * cos(u);
    p[1] = (tp->ring_radius + tp->tube_radius * cos(v)) * sin(u);
    p[2] = tp->tube_radius * sin(v);
    st[0] = 2.0 * i / tp->rings;
    st[1] = (double)j / tp->segments;
}

gt_env_mesh gt_env_torus(double ring_radius, double tube_radius, int rings, int segments) {
    const torus_params tp = {ring_radius, tube_radius, rings, segments};
    return grid_mesh(torus_point, &tp, segments, rings, 0);
}

void gt_env_mesh_free(gt_env_mesh *mesh) {
    free(mesh->vertices);
    mesh->vertices = NULL;
    mesh->triangle_count = 0;
}

/* Eye-space position of a vertex: modelview (column-major) times (p, 1). */
static void to_eye(const double m[16], const double p[3], double e[3]) {
    for (int r = 0; r < 3; ++r)
        e[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
}

typedef struct depth_key {
    double z; /* the nearest vertex's eye z (larger is nearer) */
    int index;
} depth_key;

static int farthest_first(const void *a, const void *b) {
    const depth_key *x = a, *y = b;
    if (x->z != y->z) return x->z < y->z ? -1 : 1;
    return x->index - y->index; /* a total order: the same list on every platform */
}

int gt_env_front_triangles(const gt_env_mesh *mesh, const double modelview[16], int *order) {
    depth_key *keys = malloc(sizeof(depth_key) * (size_t)(mesh->triangle_count + 1));
    int count = 0;
    for (int t = 0; t < mesh->triangle_count; ++t) {
        double e[3][3];
        for (int k = 0; k < 3; ++k)
            to_eye(modelview, mesh->vertices[3 * t + k].position, e[k]);
        const double a[3] = {e[1][0] - e[0][0], e[1][1] - e[0][1], e[1][2] - e[0][2]};
        const double b[3] = {e[2][0] - e[0][0], e[2][1] - e[0][1], e[2][2] - e[0][2]};
        const double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                             a[0] * b[1] - a[1] * b[0]};
        /* Facing the eye at the origin: the face normal points towards it. */
        if (-(n[0] * e[0][0] + n[1] * e[0][1] + n[2] * e[0][2]) <= 0) continue;
        double z = e[0][2];
        for (int k = 1; k < 3; ++k)
            if (e[k][2] > z) z = e[k][2];
        keys[count].z = z;
        keys[count].index = t;
        ++count;
    }
    qsort(keys, (size_t)count, sizeof(depth_key), farthest_first);
    for (int k = 0; k < count; ++k)
        order[k] = keys[k].index;
    free(keys);
    return count;
}
