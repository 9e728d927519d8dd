// Cube map face selection and face coordinates (GL 2.1 section 3.8.6 table 3.21, GL 4.6
// compatibility section 8.13 table 8.19; the slide "Cube mapping": "largest abs-value of
// component determines which cube face"), and the derivatives of the face coordinates that
// the level of detail (GL 4.6 section 8.14.1) needs for a cube map's face.
//
// Faces are indices 0..5 = token - GL_TEXTURE_CUBE_MAP_POSITIVE_X: +X, -X, +Y, -Y, +Z, -Z,
// the order of Texture::faces.
#pragma once

#include <glm/glm.hpp>

#include <vector>

namespace gt::ref {

// One row of the table applied to r: sc, tc, ma and s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2.
struct CubeFaceCoord {
    int face = 0;
    double sc = 0, tc = 0, ma = 0;
    double s = 0, t = 0;
};

// The table's row for face, whether or not face is r's major axis (a seam or a quad's other
// pixels may need it). s and t are NaN when ma = 0 (r has no component along the face's axis).
CubeFaceCoord cube_face_coord(int face, glm::dvec3 r);

// Every face whose axis carries the largest |component| of r, with the component's sign. The
// spec: "If two or more coordinates have the identical magnitude, the implementation may define
// the rule to disambiguate this situation. The rule must be deterministic and depend only on
// (rx ry rz)." So a bound must accept each candidate. Mesa's two rules differ: softpipe
// (sp_tex_sample.c) prefers x over y over z, llvmpipe (lp_bld_sample.c, lp_build_cube_lookup)
// z over y over x. A zero component of the tied magnitude 0 (r = 0) offers both signs, so r = 0
// gives all six faces (and NaN coordinates).
std::vector<int> cube_face_candidates(glm::dvec3 r);

// The faces that r' may select for any r' within error (per component) of r: every face whose
// axis can reach the largest magnitude, with each sign the component can take (the spec's ties
// widened by the coordinates' error). With error 0, cube_face_candidates; r within error of 0
// gives all six (their face coordinates are NaN where ma = 0: sample_lod_range's hull).
std::vector<int> cube_faces_within(glm::dvec3 r, glm::dvec3 error);

// The first candidate (x over y over z, as softpipe): the reference's one deterministic choice.
CubeFaceCoord select_cube_face(glm::dvec3 r);

// The derivatives of a face's (s, t) in window x and y, from those of r, by the quotient rule
// on s = (sc/|ma| + 1)/2 with the face held fixed:
//   ds/dx = (dsc/dx |ma| - sc d|ma|/dx) / (2 ma^2),   d|ma|/dx = sign(ma) dma/dx,
// and likewise for t and y. rho is then formed from these times the face size, as for a 2D
// texture (the text of GL 4.6 section 8.14.1 on cube maps could not be read here: this is the
// exact derivative, and the one llvmpipe's lp_build_cube_lookup uses). llvmpipe computes
// dx.s = 0.5 (dx.sc - sc dx.ma/ma)/ma with signed ma, which is sign(ma) times this: the same
// magnitude, so the same rho. ma = 0 divides by zero (inf or NaN).
struct CubeFaceDerivatives {
    glm::dvec2 d_dx; // (ds/dx, dt/dx)
    glm::dvec2 d_dy; // (ds/dy, dt/dy)
};
CubeFaceDerivatives cube_face_derivatives(int face, glm::dvec3 r, glm::dvec3 dr_dx,
                                          glm::dvec3 dr_dy);

} // namespace gt::ref
