/* Images and meshes the lighting and environment-mapping demos share (texenv_modes, texgen,
 * light_map, cube_map, sphere_map, bump_mapping): each is made here, by code, so init() uploads
 * and reference() describes the same bytes. Rows bottom-up, tightly packed (GL_UNPACK_ALIGNMENT
 * 1). textures/patterns.h has the filtering demos' images. */
#ifndef GT_ENV_PATTERNS_H
#define GT_ENV_PATTERNS_H

#ifdef __cplusplus
extern "C" {
#endif

/* size x size tiles, 8 texels each with a one-texel grout line, every tile its own colour.
 * components 3 (RGB) or 4 (RGBA: alpha falls from 255 at s = 0 to 0 at s = 1/2 and rises
 * again, so DECAL and the alpha of MODULATE show it, seamless under GL_REPEAT). */
void gt_env_tiles(unsigned char *texels, int size, int components);

/* size x size RGB plaid: coloured bands along s, darker bands along t, so a generated s and t
 * both show (texgen's linear modes). */
void gt_env_plaid(unsigned char *rgb, int size);

/* The environment the reflective objects reflect, infinitely far away, as a function of the
 * direction d (any length; y is up): a sky from the horizon's haze to a deep blue zenith with
 * a sun, over a checkered ground plane. Writes RGB bytes. */
void gt_env_sky(const double d[3], unsigned char rgb[3]);
/* Face f (0..5: +X, -X, +Y, -Y, +Z, -Z) of a cube map of gt_env_sky, size x size RGB, texel
 * (i, j) at the direction GL 2.1 table 3.21 maps to its centre s = (i + 1/2) / size,
 * t = (j + 1/2) / size: +X (1, -tc, -sc), -X (-1, -tc, sc), +Y (sc, 1, tc), -Y (sc, -1, -tc),
 * +Z (sc, -tc, 1), -Z (-sc, -tc, -1) with sc = 2s - 1, tc = 2t - 1. */
void gt_env_cube_face(int face, int size, unsigned char *rgb);
/* A sphere map of gt_env_sky, size x size RGB, made by ray tracing: texel (s, t) sees the unit
 * sphere's point n = (x, y, sqrt(1 - x^2 - y^2)), x = 2s - 1, y = 2t - 1, from a viewer far
 * along +z, and shows the environment in the reflected direction r = (2 nx nz, 2 ny nz,
 * 2 nz^2 - 1) (the inverse of GL_SPHERE_MAP's s = rx / m + 1/2: m = 4 nz). Outside the disc:
 * the environment behind the sphere, d = (0, 0, -1) (the singular direction's colour). */
void gt_env_sphere_map_traced(int size, unsigned char *rgb);
/* The same sphere map resampled from a cube map (faces[0..5], face_size square, as
 * gt_env_cube_face makes them): each texel's r looked up bilinearly (CLAMP_TO_EDGE) on the face
 * its largest component picks. */
void gt_env_sphere_map_from_cube(int size, const unsigned char *const faces[6], int face_size,
                                 unsigned char *rgb);

/* size x size RGBA bricks (16 x 8 texels each, every other row shifted by half a brick, each
 * brick its own shade of red-brown) in a grey mortar whose alpha is 1/2 (DECAL shows it:
 * Cf (1 - As) + Cs As); the bricks' alpha is 1. size a multiple of 16. */
void gt_env_bricks(unsigned char *rgba, int size);
/* size x size RGB light map: a dim ambient 0.25 plus a warm spot at (0.5, 0.62) in (s, t),
 * falling off smoothly (every value at most 1, so a product only darkens). */
void gt_env_light_map(unsigned char *rgb, int size);

/* A room for a cube map drawn by GL itself (render to texture): face f (0..5, +X .. -Z) of
 * GT_ENV_ROOM x GT_ENV_ROOM texels is its wall colour with a few axis-aligned rectangles on it
 * (a window, a door, floor tiles, a lamp), every edge on a texel boundary and every colour a
 * byte, so GL's glClear and glRecti in an orthographic 0..size view write exactly these
 * bytes. gt_env_room returns face f's wall colour and rectangles (x0, y0 inclusive, x1, y1
 * exclusive, in texels); gt_env_room_face draws the same into rgb. */
#define GT_ENV_ROOM 64
typedef struct gt_env_rect {
    int x0, y0, x1, y1;
    unsigned char rgb[3];
} gt_env_rect;
int gt_env_room(int face, unsigned char wall[3], const gt_env_rect **rects);
void gt_env_room_face(int face, unsigned char *rgb);

/* size x size heights in [0, 1] for gt_env_bricks' layout: bricks raised to 1 with bevelled
 * edges (three texels), mortar at 0, a gentle bulge on each brick. Periodic. */
void gt_env_brick_heights(double *height, int size);
/* The slide's normal map of a height map: n = normalize(-k dh/ds, -k dh/dt, 1) by central
 * differences (periodic, in texels), stored as (n + 1) / 2 * 255 rounded, RGB. */
void gt_env_normal_map(const double *height, int size, double k, unsigned char *rgb);

/* A mesh as a triangle list: 3 * triangle_count vertices of position (object space), unit
 * normal and texture coordinate (s, t). */
typedef struct gt_env_vertex {
    double position[3], normal[3], texcoord[2];
} gt_env_vertex;

typedef struct gt_env_mesh {
    int triangle_count;
    gt_env_vertex *vertices; /* 3 * triangle_count */
} gt_env_mesh;

/* A unit sphere, rings x segments quads split in two (poles: triangles), s = 4 * longitude /
 * 2 pi, t = 2 * (latitude + pi/2) / pi, counter-clockwise seen from outside. Planar quads (two
 * vertices on each of two latitude circles), so the polyhedron is convex. */
gt_env_mesh gt_env_sphere(int rings, int segments);
/* A torus about the z axis: tube radius r, ring radius R, s = 2 * ring angle / 2 pi,
 * t = tube angle / 2 pi. */
gt_env_mesh gt_env_torus(double ring_radius, double tube_radius, int rings, int segments);
void gt_env_mesh_free(gt_env_mesh *mesh);

/* The triangles GL would keep with back faces culled, in the order to draw them without a
 * depth buffer: those whose face (in eye space under modelview, the eye at the origin) faces
 * the eye, farthest first (by their nearest vertex). Writes their indices, returns how many.
 * draw() and reference() draw the same list, so neither needs a depth test: for a convex mesh
 * the front faces never overlap; for a torus the order paints nearer parts last. */
int gt_env_front_triangles(const gt_env_mesh *mesh, const double modelview[16], int *order);

/* The displacement demo's terrain: four round hills over the unit square, periodic in s and t
 * (seamless under GL_REPEAT), h = (1 - cos 4 pi s)(1 - cos 4 pi t) / 4 in [0, 1]. Writes h at
 * (s, t) and its gradient (dh/ds, dh/dt). */
void gt_env_hills(double s, double t, double *h, double gradient[2]);
/* gt_env_hills at the texel centres of a size x size GL_LUMINANCE image, 255 h rounded. */
void gt_env_hill_map(unsigned char *luminance, int size);
/* The flat grid the displacement demo displaces: grid x grid cells over [-1, 1]^2 at z = 0, two
 * triangles each, texture coordinates ((i + 1/2) / grid, (j + 1/2) / grid) at vertex (i, j) (two
 * vertices per texel of a grid / 2 texel map, a quarter texel either side of its centre), and
 * the normal of the hills displaced by depth, (-depth dh/ds / 2, -depth dh/dt / 2, 1), not
 * normalized (the shader does). The triangles come in an order that needs no depth buffer for a
 * camera in front (y < -1) at x = 0 looking at the grid: a ray's ground track moves away from
 * it in x and y, so rows go far to near, each row's cells from the outside in, and each cell is
 * split across the ray's direction, its far triangle first. */
gt_env_mesh gt_env_hill_grid(int grid, double depth);

#ifdef __cplusplus
}
#endif
#endif
