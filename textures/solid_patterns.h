/* Solid textures for the 3D-texture demo (texture3d): size x size x size RGB texels, i fastest
 * (s), then j (t, rows bottom-up), then k (r, slices), tightly packed, as glTexImage3D takes
 * them with GL_UNPACK_ALIGNMENT 1. Texel (i, j, k) holds the value at its centre
 * ((i + 1/2) / size, (j + 1/2) / size, (k + 1/2) / size) of the unit cube it spans. */
#ifndef GT_SOLID_PATTERNS_H
#define GT_SOLID_PATTERNS_H

#ifdef __cplusplus
extern "C" {
#endif

/* A block of wood: growth rings around a trunk whose axis runs through the block, slightly
 * tilted from t and off its centre, the rings wobbled by a few sines so they are not perfect
 * circles, and a faint grain (a hash of the texel) so that every mip level differs from the
 * one above. Light earlywood, a dark latewood edge on each ring. */
void gt_solid_wood(unsigned char *rgb, int size);

/* The wood's ring phase at a point of the unit cube, in [0, 1): 0 where a ring starts (light),
 * rising to the dark latewood edge just below 1. The unit tests check the texels against it. */
double gt_solid_wood_ring(const double p[3]);

/* The light stored in a room: the box room_min .. room_max (world units) sampled at each
 * texel's centre, lit by a point lamp at lamp and shadowed by a ball (centre, radius): an
 * ambient 0.2 plus 0.8 lamp / (1 + (d / 1.5)^2) at distance d, times the ball's visibility
 * (a soft edge 0.08 units wide around the shadow's boundary), coloured by a warm lamp and
 * clamped to 1. Texel (i, j, k) is at room_min + (i + 1/2, j + 1/2, k + 1/2) / size times the
 * room's extent, so texture coordinate (s, t, r) is the point room_min + (s, t, r) extent. */
void gt_solid_room_light(unsigned char *rgb, int size, const double room_min[3],
                         const double room_max[3], const double lamp[3], const double ball[4]);

/* The lamp's light at a world point (the value a texel centre gets, before the byte rounding):
 * rgb in [0, 1]. */
void gt_solid_light_at(const double p[3], const double lamp[3], const double ball[4],
                       double rgb[3]);

#ifdef __cplusplus
}
#endif
#endif
