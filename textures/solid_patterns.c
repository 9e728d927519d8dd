#include "solid_patterns.h"

#include <math.h>

static unsigned char to_byte(double v) {
    return (unsigned char)(v <= 0 ? 0 : v >= 1 ? 255 : (int)(v * 255 + 0.5));
}

/* The trunk: through (-0.15, 0, 0.3), along (0.18, 1, 0.1) normalized. */
static const double trunk_origin[3] = {-0.15, 0.0, 0.3};
static const double trunk_axis[3] = {0.176301, 0.979451, 0.097945};
#define RINGS_PER_UNIT 11.0

double gt_solid_wood_ring(const double p[3]) {
    double q[3], h = 0, r2 = 0;
    for (int c = 0; c < 3; ++c) {
        q[c] = p[c] - trunk_origin[c];
        h += q[c] * trunk_axis[c];
    }
    for (int c = 0; c < 3; ++c) {
        q[c] -= h * trunk_axis[c];
        r2 += q[c] * q[c];
    }
    /* Rings are not circles: a slow wobble around the trunk and along it. */
    const double wobble = 0.012 * sin(6.0 * atan2(q[2], q[0]) + 9.0 * h) + 0.006 * sin(31.0 * h);
    const double phase = (sqrt(r2) + wobble) * RINGS_PER_UNIT;
    return phase - floor(phase);
}

/* A faint per-texel grain, -6 .. 6. */
static int grain(int i, int j, int k) {
    unsigned h = (unsigned)i * 73856093u ^ (unsigned)j * 19349663u ^ (unsigned)k * 83492791u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return (int)(h % 13u) - 6;
}

void gt_solid_wood(unsigned char *rgb, int size) {
    static const double early[3] = {222, 176, 118}, late[3] = {118, 70, 34};
    for (int k = 0; k < size; ++k)
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const double p[3] = {(i + 0.5) / size, (j + 0.5) / size, (k + 0.5) / size};
                const double ring = gt_solid_wood_ring(p), v = ring * ring * ring;
                unsigned char *texel = rgb + 3 * (((long)k * size + j) * size + i);
                for (int c = 0; c < 3; ++c)
                    texel[c] =
                        to_byte((early[c] + v * (late[c] - early[c]) + grain(i, j, k)) / 255);
            }
}

static double smoothstep(double e0, double e1, double x) {
    const double t = x <= e0 ? 0 : x >= e1 ? 1 : (x - e0) / (e1 - e0);
    return t * t * (3 - 2 * t);
}

void gt_solid_light_at(const double p[3], const double lamp[3], const double ball[4],
                       double rgb[3]) {
    static const double ambient[3] = {0.2, 0.21, 0.25}, warm[3] = {1.0, 0.88, 0.68};
    double to_lamp[3], to_ball[3], dd = 0, along = 0;
    for (int c = 0; c < 3; ++c) {
        to_lamp[c] = lamp[c] - p[c];
        to_ball[c] = ball[c] - p[c];
        dd += to_lamp[c] * to_lamp[c];
        along += to_ball[c] * to_lamp[c];
    }
    /* The ball's distance from the segment p .. lamp: below its radius, p is in its shadow. */
    const double u = dd > 0 ? fmin(fmax(along / dd, 0), 1) : 0;
    double miss = 0;
    for (int c = 0; c < 3; ++c) {
        const double e = to_ball[c] - u * to_lamp[c];
        miss += e * e;
    }
    const double visible = smoothstep(ball[3] - 0.04, ball[3] + 0.04, sqrt(miss));
    const double falloff = 1 / (1 + dd / (2.2 * 2.2));
    for (int c = 0; c < 3; ++c)
        rgb[c] = fmin(ambient[c] + warm[c] * falloff * visible, 1);
}

void gt_solid_room_light(unsigned char *rgb, int size, const double room_min[3],
                         const double room_max[3], const double lamp[3], const double ball[4]) {
    for (int k = 0; k < size; ++k)
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const int ijk[3] = {i, j, k};
                double p[3], light[3];
                for (int c = 0; c < 3; ++c)
                    p[c] = room_min[c] + (ijk[c] + 0.5) / size * (room_max[c] - room_min[c]);
                gt_solid_light_at(p, lamp, ball, light);
                unsigned char *texel = rgb + 3 * (((long)k * size + j) * size + i);
                for (int c = 0; c < 3; ++c)
                    texel[c] = to_byte(light[c]);
            }
}
