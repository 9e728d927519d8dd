/* Slide "Particle systems: boids": a flock steering by the three rules, separation,
 * alignment and cohesion, around three obstacles (common/sim/boids.h has the formulas).
 *
 *   v_i += dt (w_s sum d / |d|^2  +  w_a (mean v_j - v_i)  +  w_c (mean p_j - p_i)  + obstacles)
 *
 * The neighbours j of boid i are found with a uniform grid of cells as wide as the
 * neighbourhood (common/sim/spatial_grid.h): only the 3 x 3 cells around it are searched.
 * Seed 1986, dt = 1/60 s: frame N is exactly 120 + N - 1 steps. Each boid is a triangle
 * along its velocity. View "grid" shades each cell by how many boids it holds.
 * Keys: G view, Space pauses, R restarts. --set view=flock|grid   Try: build/demos/boids --set
 * view=grid */
#include "boids.h"
#include "fixed_step.h"
#include "gt_demo.h"
#include "gt_draw.h"

#include <GL/gl.h>
#include <math.h>
#include <string.h>

enum { VIEW };
enum { FLOCK, GRID };
static const gt_choice views[] = {{"flock", FLOCK}, {"grid", GRID}};
static const gt_option options[] = {{"view", 'g', "what is drawn", GT_TOKENS(views)}};

#define BOIDS 160
#define WARMUP 120
#define SIDES 16 /* an obstacle: a 16-gon of triangles */
#define PI 3.14159265358979323846
static const float water[4] = {0.08f, 0.16f, 0.24f, 1.0f};
static const double boid_colour[4] = {1.0, 0.85, 0.3, 1.0}, rock[4] = {0.45, 0.45, 0.5, 1.0};
static gt_flock flock;

/* Frame N: the seed, WARMUP steps, then N - 1 steps of 1/60 s (fixed_step.h). */
static void reset(void) {
    gt_demo_clock_reset();
    gt_flock_init(&flock, BOIDS, 1986);
    for (int i = 0; i < WARMUP; ++i)
        gt_flock_step(&flock, GT_STEP);
}
static void update(double dt) {
    for (int n = gt_clock_advance(&gt_demo_clock, dt); n > 0; --n)
        gt_flock_step(&flock, GT_STEP);
}

/* The geometry, in the box's units, shared by draw() and reference(): GL draws the very
 * vertices the reference is given (gt_draw.h). */
static gt_ref_vertex vertices[3 * (2 * GT_GRID_MAX_CELLS + GT_BOIDS_OBSTACLES * SIDES + BOIDS)];
static int count;
static void emit(const double p[3][2], const double colour[4]) {
    for (int k = 0; k < 3; ++k, ++count) {
        vertices[count] = gt_ref_vertex_at(p[k][0], p[k][1], 0, 1);
        memcpy(vertices[count].color, colour, sizeof vertices[count].color);
    }
}
static int scene(int view) {
    count = 0;
    if (view == GRID) { /* each cell: two triangles, brighter the more boids it holds */
        static gt_grid grid;
        const gt_grid *g = &grid;
        gt_grid_build(&grid, flock.width, flock.height, flock.radius,
                      (const double(*)[2])flock.position, flock.count);
        for (int c = 0; c < g->cols * g->rows; ++c) {
            const double n = g->start[c + 1] - g->start[c], x = c % g->cols * g->cell,
                         y = c / g->cols * g->cell, k = n > 6 ? 1 : n / 6;
            const double shade[4] = {water[0] + 0.5 * k, water[1] + 0.3 * k, water[2] + 0.1 * k, 1};
            const double a[3][2] = {{x, y}, {x + g->cell, y}, {x + g->cell, y + g->cell}},
                         b[3][2] = {{x, y}, {x + g->cell, y + g->cell}, {x, y + g->cell}};
            emit(a, shade), emit(b, shade);
        }
    }
    for (int k = 0; k < GT_BOIDS_OBSTACLES; ++k)
        for (int s = 0; s < SIDES; ++s) {
            const double *o = flock.obstacle[k], a0 = 2 * PI * s / SIDES,
                         a1 = 2 * PI * (s + 1) / SIDES;
            const double t[3][2] = {{o[0], o[1]},
                                    {o[0] + o[2] * cos(a0), o[1] + o[2] * sin(a0)},
                                    {o[0] + o[2] * cos(a1), o[1] + o[2] * sin(a1)}};
            emit(t, rock);
        }
    for (int i = 0; i < flock.count; ++i) {
        const double *p = flock.position[i], *v = flock.velocity[i], s = hypot(v[0], v[1]);
        const double f[2] = {v[0] / s, v[1] / s}, n[2] = {-f[1], f[0]};
        const double t[3][2] = {{p[0] + 0.28 * f[0], p[1] + 0.28 * f[1]},
                                {p[0] - 0.14 * f[0] - 0.1 * n[0], p[1] - 0.14 * f[1] - 0.1 * n[1]},
                                {p[0] - 0.14 * f[0] + 0.1 * n[0], p[1] - 0.14 * f[1] + 0.1 * n[1]}};
        emit(t, boid_colour);
    }
    return count;
}
static void matrices(double projection[16], double modelview[16]) {
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_ortho(projection, 0, flock.width, 0, flock.height, -1, 1);
    gt_ref_matrix_identity(modelview);
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    double projection[16], modelview[16];
    matrices(projection, modelview);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(modelview);
    glClearColor(water[0], water[1], water[2], water[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    gt_draw_vertices(GL_TRIANGLES, vertices, scene(opt[VIEW].gl));
    glColor4d(1, 1, 1, 1);
}

/* The same triangles in the same order, untextured (common/ref/scene.hpp). */
static void reference(const gt_value *opt, gt_expect *expect) {
    double projection[16], modelview[16];
    matrices(projection, modelview);
    gt_ref_scene *s = gt_ref_scene_begin(expect, water, projection, modelview);
    for (int u = 0; u < 3; ++u)
        gt_ref_scene_disable_unit(s, u);
    const int n = scene(opt[VIEW].gl);
    for (int k = 0; k < n; k += 3)
        gt_ref_scene_triangle(s, &vertices[k]);
    gt_ref_scene_end(s);
}

GT_DEMO(.name = "boids", .title = "Boids: separation, alignment, cohesion, with a spatial grid",
        GT_OPTIONS(options), .width = 320, .height = 200, .gl_version = "1.4", .draw = draw,
        .update = update, .reset = reset, .reference = reference)
