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

void gt_env_plaid(unsigned char *rgb, int size) {
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            unsigned char *p = rgb + 3 * (j * size + i);
            const int band = (4 * i) / size, dark = ((4 * j) / size) % 2;
            static const unsigned char colors[4][3] = {
                {240, 90, 60}, {250, 220, 120}, {70, 170, 120}, {80, 120, 230}};
            for (int c = 0; c < 3; ++c)
                p[c] = (unsigned char)(dark ? colors[band][c] / 2 : colors[band][c]);
        }
}

static unsigned char to_byte(double v) {
    return (unsigned char)(v <= 0 ? 0 : v >= 1 ? 255 : (int)(v * 255 + 0.5));
}

void gt_env_sky(const double d[3], unsigned char rgb[3]) {
    const double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double x = d[0] / len, y = d[1] / len, z = d[2] / len;
    double c[3];
    if (y >= 0) { /* haze at the horizon to deep blue, and a sun up and to the right */
        const double h = pow(y, 0.6);
        c[0] = 0.85 - 0.7 * h, c[1] = 0.9 - 0.55 * h, c[2] = 0.95 - 0.2 * h;
        const double sun[3] = {0.48, 0.6, 0.64}; /* unit */
        const double cosine = x * sun[0] + y * sun[1] + z * sun[2];
        const double glow = cosine > 0.97 ? 1 : cosine > 0.9 ? (cosine - 0.9) / 0.07 : 0;
        for (int k = 0; k < 3; ++k)
            c[k] += glow * (1.0 - c[k]) * (k == 2 ? 0.8 : 1.0);
    } else { /* a checkerboard on the plane y = -1, fading into the haze far away */
        const double u = x / -y, v = z / -y;
        const int check = ((int)floor(u) + (int)floor(v)) & 1;
        const double fade = 1 - exp(8 * y);
        const double g[3] = {check ? 0.75 : 0.25, check ? 0.55 : 0.3, check ? 0.35 : 0.2};
        const double haze[3] = {0.85, 0.9, 0.95};
        for (int k = 0; k < 3; ++k)
            c[k] = haze[k] + (g[k] - haze[k]) * fade;
    }
    for (int k = 0; k < 3; ++k)
        rgb[k] = to_byte(c[k]);
}

/* The direction of face f at (sc, tc) in [-1, 1] (GL 2.1 table 3.21, inverted). */
static void face_direction(int face, double sc, double tc, double d[3]) {
    switch (face) {
    case 0:
        d[0] = 1, d[1] = -tc, d[2] = -sc;
        break;
    case 1:
        d[0] = -1, d[1] = -tc, d[2] = sc;
        break;
    case 2:
        d[0] = sc, d[1] = 1, d[2] = tc;
        break;
    case 3:
        d[0] = sc, d[1] = -1, d[2] = -tc;
        break;
    case 4:
        d[0] = sc, d[1] = -tc, d[2] = 1;
        break;
    default:
        d[0] = -sc, d[1] = -tc, d[2] = -1;
        break;
    }
}

void gt_env_cube_face(int face, int size, unsigned char *rgb) {
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            double d[3];
            face_direction(face, 2.0 * (i + 0.5) / size - 1, 2.0 * (j + 0.5) / size - 1, d);
            gt_env_sky(d, rgb + 3 * (j * size + i));
        }
}

/* The reflected direction seen at sphere-map texel centre (i, j); 0 outside the disc. */
static int sphere_map_direction(int size, int i, int j, double r[3]) {
    const double x = 2.0 * (i + 0.5) / size - 1, y = 2.0 * (j + 0.5) / size - 1;
    const double zz = 1 - x * x - y * y;
    if (zz <= 0) {
        r[0] = 0, r[1] = 0, r[2] = -1;
        return 0;
    }
    const double z = sqrt(zz);
    r[0] = 2 * x * z, r[1] = 2 * y * z, r[2] = 2 * z * z - 1;
    return 1;
}

void gt_env_sphere_map_traced(int size, unsigned char *rgb) {
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            double r[3];
            sphere_map_direction(size, i, j, r);
            gt_env_sky(r, rgb + 3 * (j * size + i));
        }
}

void gt_env_sphere_map_from_cube(int size, const unsigned char *const faces[6], int face_size,
                                 unsigned char *rgb) {
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            double r[3];
            sphere_map_direction(size, i, j, r);
            /* The face of the largest |component| (x, then y, then z on ties), and its (s, t). */
            const double ax = fabs(r[0]), ay = fabs(r[1]), az = fabs(r[2]);
            int face;
            double sc, tc, ma;
            if (ax >= ay && ax >= az) {
                face = r[0] > 0 ? 0 : 1, ma = ax, sc = r[0] > 0 ? -r[2] : r[2], tc = -r[1];
            } else if (ay >= az) {
                face = r[1] > 0 ? 2 : 3, ma = ay, sc = r[0], tc = r[1] > 0 ? r[2] : -r[2];
            } else {
                face = r[2] > 0 ? 4 : 5, ma = az, sc = r[2] > 0 ? r[0] : -r[0], tc = -r[1];
            }
            /* Bilinear at texel space (s * size - 1/2), clamped to the face's edge texels. */
            const double u = ((sc / ma + 1) / 2) * face_size - 0.5,
                         v = ((tc / ma + 1) / 2) * face_size - 0.5;
            const int i0 = (int)floor(u), j0 = (int)floor(v);
            const double a = u - i0, b = v - j0;
            for (int c = 0; c < 3; ++c) {
                double sum = 0;
                for (int k = 0; k < 4; ++k) {
                    int ii = i0 + (k & 1), jj = j0 + (k >> 1);
                    ii = ii < 0 ? 0 : ii >= face_size ? face_size - 1 : ii;
                    jj = jj < 0 ? 0 : jj >= face_size ? face_size - 1 : jj;
                    const double w = ((k & 1) ? a : 1 - a) * ((k >> 1) ? b : 1 - b);
                    sum += w * faces[face][3 * (jj * face_size + ii) + c];
                }
                rgb[3 * (j * size + i) + c] = (unsigned char)(sum + 0.5);
            }
        }
}

void gt_env_bricks(unsigned char *rgba, int size) {
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            unsigned char *p = rgba + 4 * (j * size + i);
            const int row = j / 8, shifted = (i + (row % 2) * 8) % size;
            const int brick = (shifted / 16) + 7 * row;
            if (j % 8 == 0 || shifted % 16 == 0) { /* mortar */
                p[0] = p[1] = 150, p[2] = 140, p[3] = 128;
                continue;
            }
            const int shade = (brick * 37) % 40; /* each brick its own shade */
            p[0] = (unsigned char)(150 + shade + (i * j) % 7);
            p[1] = (unsigned char)(60 + shade / 2);
            p[2] = (unsigned char)(40 + shade / 3);
            p[3] = 255;
        }
}

void gt_env_light_map(unsigned char *rgb, int size) {
    static const double warm[3] = {1.0, 0.85, 0.6};
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const double s = (i + 0.5) / size - 0.5, t = (j + 0.5) / size - 0.62;
            const double spot = exp(-(s * s + t * t) / 0.05);
            for (int c = 0; c < 3; ++c)
                rgb[3 * (j * size + i) + c] = to_byte(0.25 + 0.75 * warm[c] * spot);
        }
}

/* Side walls show a window (sky blue, a bar across it) and a dark skirting; the floor (-Y)
 * tiles; the ceiling (+Y) a lamp. */
static const gt_env_rect side_rects[] = {{0, 0, 64, 6, {60, 40, 30}},
                                         {20, 28, 44, 52, {150, 200, 250}},
                                         {20, 39, 44, 41, {240, 240, 235}},
                                         {31, 28, 33, 52, {240, 240, 235}}};
static const gt_env_rect floor_rects[] = {{0, 0, 32, 32, {200, 190, 170}},
                                          {32, 32, 64, 64, {200, 190, 170}},
                                          {0, 32, 32, 64, {90, 70, 60}},
                                          {32, 0, 64, 32, {90, 70, 60}}};
static const gt_env_rect ceiling_rects[] = {{24, 24, 40, 40, {255, 250, 200}}};

int gt_env_room(int face, unsigned char wall[3], const gt_env_rect **rects) {
    static const unsigned char walls[6][3] = {{200, 90, 80}, {80, 170, 110}, {230, 230, 220},
                                              {0, 0, 0},     {90, 120, 200}, {210, 180, 70}};
    for (int c = 0; c < 3; ++c)
        wall[c] = walls[face][c];
    if (face == 2) {
        *rects = ceiling_rects;
        return (int)(sizeof ceiling_rects / sizeof ceiling_rects[0]);
    }
    if (face == 3) {
        *rects = floor_rects;
        return (int)(sizeof floor_rects / sizeof floor_rects[0]);
    }
    *rects = side_rects;
    return (int)(sizeof side_rects / sizeof side_rects[0]);
}

void gt_env_room_face(int face, unsigned char *rgb) {
    unsigned char wall[3];
    const gt_env_rect *rects;
    const int n = gt_env_room(face, wall, &rects);
    for (int j = 0; j < GT_ENV_ROOM; ++j)
        for (int i = 0; i < GT_ENV_ROOM; ++i) {
            const unsigned char *c = wall;
            for (int k = 0; k < n; ++k) /* later rectangles over earlier ones, as drawn */
                if (i >= rects[k].x0 && i < rects[k].x1 && j >= rects[k].y0 && j < rects[k].y1)
                    c = rects[k].rgb;
            for (int k = 0; k < 3; ++k)
                rgb[3 * (j * GT_ENV_ROOM + i) + k] = c[k];
        }
}

void gt_env_brick_heights(double *height, int size) {
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const int row = j / 8, shifted = (i + (row % 2) * 8) % size;
            const int u = shifted % 16, v = j % 8; /* 0 is mortar */
            const int edge_u = u < 16 - u ? u : 16 - u, edge_v = v < 8 - v ? v : 8 - v;
            const int edge = edge_u < edge_v ? edge_u : edge_v; /* texels to the mortar */
            const double bevel = edge >= 3 ? 1.0 : edge / 3.0;
            const double bulge = sin(kPi * u / 16.0) * sin(kPi * v / 8.0);
            height[j * size + i] = bevel * (0.85 + 0.15 * bulge);
        }
}

void gt_env_normal_map(const double *height, int size, double k, unsigned char *rgb) {
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const int l = (i + size - 1) % size, r = (i + 1) % size;
            const int d = (j + size - 1) % size, u = (j + 1) % size;
            const double ds = (height[j * size + r] - height[j * size + l]) / 2;
            const double dt = (height[u * size + i] - height[d * size + i]) / 2;
            double n[3] = {-k * ds, -k * dt, 1};
            const double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            for (int c = 0; c < 3; ++c) {
                const double stored = (n[c] / len + 1) / 2 * 255;
                rgb[3 * (j * size + i) + c] = (unsigned char)(stored + 0.5);
            }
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
                if (drop_degenerate && ((j == 0 && t == 0) || (j == rows - 1 && t == 1))) continue;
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

static void sphere_point(const void *params, int i, int j, double p[3], double n[3], double st[2]) {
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

static void torus_point(const void *params, int i, int j, double p[3], double n[3], double st[2]) {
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

void gt_env_hills(double s, double t, double *h, double gradient[2]) {
    const double a = 4 * kPi, us = 1 - cos(a * s), ut = 1 - cos(a * t);
    *h = us * ut / 4;
    gradient[0] = a * sin(a * s) * ut / 4;
    gradient[1] = us * a * sin(a * t) / 4;
}

void gt_env_hill_map(unsigned char *luminance, int size) {
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            double h, gradient[2];
            gt_env_hills((i + 0.5) / size, (j + 0.5) / size, &h, gradient);
            luminance[j * size + i] = (unsigned char)(255 * h + 0.5);
        }
}

/* Corner k of triangle n of gt_env_hill_grid, in its drawing order. */
static void hill_grid_corner(int grid, int n, int k, int *i, int *j) {
    const int cell = n / 2, far = n % 2 == 0, step = cell % grid;
    const int right = step % 2, ci = right ? grid - 1 - step / 2 : step / 2;
    static const int di[2][2][3] = {{{0, 1, 0}, {0, 1, 1}}, {{1, 1, 0}, {0, 1, 0}}};
    static const int dj[2][2][3] = {{{0, 1, 1}, {0, 0, 1}}, {{0, 1, 1}, {0, 0, 1}}};
    *i = ci + di[right][!far][k];
    *j = grid - 1 - cell / grid + dj[right][!far][k];
}

gt_env_mesh gt_env_hill_grid(int grid, double depth) {
    gt_env_mesh mesh = {2 * grid * grid,
                        malloc(sizeof(gt_env_vertex) * 6 * (size_t)grid * (size_t)grid)};
    for (int n = 0; n < 2 * grid * grid; ++n)
        for (int k = 0; k < 3; ++k) {
            int i, j;
            hill_grid_corner(grid, n, k, &i, &j);
            gt_env_vertex *v = &mesh.vertices[3 * n + k];
            double h, dh[2]; /* the hills' own normal, per object unit (x = 2 s - 1) */
            v->position[0] = -1 + 2.0 * i / grid, v->position[1] = -1 + 2.0 * j / grid;
            v->position[2] = 0;
            v->texcoord[0] = (i + 0.5) / grid, v->texcoord[1] = (j + 0.5) / grid;
            gt_env_hills(v->texcoord[0], v->texcoord[1], &h, dh);
            v->normal[0] = -depth * dh[0] / 2, v->normal[1] = -depth * dh[1] / 2, v->normal[2] = 1;
        }
    return mesh;
}
