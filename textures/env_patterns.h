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
 * 2 pi, t = 2 * (latitude + pi/2) / pi, counter-clockwise seen from outside. Planar quads (two vertices on each of two latitude circles),
 * so the polyhedron is convex. */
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

#ifdef __cplusplus
}
#endif
#endif
