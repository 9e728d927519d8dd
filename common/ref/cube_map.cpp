// Cube map face selection, face coordinates and their derivatives (GL 2.1 section 3.8.6 table
// 3.21, GL 4.6 compatibility sections 8.13 and 8.14.1). See cube_map.hpp.
#include "cube_map.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace gt::ref {

namespace {

// One row of the table as linear functions of r: sc = sc_sign * r[sc_axis], and so on.
struct FaceRow {
    int ma_axis;
    int sc_axis;
    double sc_sign;
    int tc_axis;
    double tc_sign;
};

// GL 2.1 table 3.21 / GL 4.6 table 8.19, in face order +X, -X, +Y, -Y, +Z, -Z.
//   +rx: sc = -rz, tc = -ry    -rx: sc = +rz, tc = -ry
//   +ry: sc = +rx, tc = +rz    -ry: sc = +rx, tc = -rz
//   +rz: sc = +rx, tc = -ry    -rz: sc = -rx, tc = -ry        ma = the major component
constexpr FaceRow kFaceRows[6] = {
    {0, 2, -1, 1, -1}, {0, 2, +1, 1, -1}, {1, 0, +1, 2, +1},
    {1, 0, +1, 2, -1}, {2, 0, +1, 1, -1}, {2, 0, -1, 1, -1},
};

const FaceRow &row_of(int face) {
    if (face < 0 || face > 5)
        throw std::invalid_argument("cube face index " + std::to_string(face));
    return kFaceRows[face];
}

// The quotient rule for q = (c/|ma| + 1)/2 along one direction.
double face_coord_derivative(double c, double dc, double ma, double dma) {
    const double abs_ma = std::fabs(ma);
    const double dabs_ma = ma < 0 ? -dma : dma;
    return (dc * abs_ma - c * dabs_ma) / (2.0 * ma * ma);
}

} // namespace

CubeFaceCoord cube_face_coord(int face, glm::dvec3 r) {
    const FaceRow &row = row_of(face);
    CubeFaceCoord c;
    c.face = face;
    c.sc = row.sc_sign * r[row.sc_axis];
    c.tc = row.tc_sign * r[row.tc_axis];
    c.ma = r[row.ma_axis];
    const double abs_ma = std::fabs(c.ma);
    if (abs_ma == 0.0) {
        c.s = c.t = std::numeric_limits<double>::quiet_NaN();
    } else {
        c.s = (c.sc / abs_ma + 1.0) / 2.0;
        c.t = (c.tc / abs_ma + 1.0) / 2.0;
    }
    return c;
}

std::vector<int> cube_faces_within(glm::dvec3 r, glm::dvec3 error) {
    const glm::dvec3 m = glm::abs(r);
    const double major = std::fmax(m.x, std::fmax(m.y, m.z));
    const double worst = std::fmax(error.x, std::fmax(error.y, error.z));
    std::vector<int> faces;
    for (int axis = 0; axis < 3; ++axis) {
        // This axis is the major one for some r' within error of r only if it can reach the
        // largest magnitude: its own error up, the largest's down.
        if (m[axis] + error[axis] + worst < major) continue;
        // Either sign the component may take; a zero component of the tied magnitude 0 both.
        if (r[axis] + error[axis] >= 0) faces.push_back(2 * axis);
        if (r[axis] - error[axis] <= 0) faces.push_back(2 * axis + 1);
    }
    return faces;
}

std::vector<int> cube_face_candidates(glm::dvec3 r) {
    return cube_faces_within(r, glm::dvec3(0.0));
}

CubeFaceCoord select_cube_face(glm::dvec3 r) {
    return cube_face_coord(cube_face_candidates(r)[0], r);
}

CubeFaceDerivatives cube_face_derivatives(int face, glm::dvec3 r, glm::dvec3 dr_dx,
                                          glm::dvec3 dr_dy) {
    const CubeFaceCoord c = cube_face_coord(face, r);
    const CubeFaceCoord cx = cube_face_coord(face, dr_dx); // the table is linear in r
    const CubeFaceCoord cy = cube_face_coord(face, dr_dy);
    CubeFaceDerivatives d;
    d.d_dx = {face_coord_derivative(c.sc, cx.sc, c.ma, cx.ma),
              face_coord_derivative(c.tc, cx.tc, c.ma, cx.ma)};
    d.d_dy = {face_coord_derivative(c.sc, cy.sc, c.ma, cy.ma),
              face_coord_derivative(c.tc, cy.tc, c.ma, cy.ma)};
    return d;
}

} // namespace gt::ref
