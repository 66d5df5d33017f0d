// 3x3 rotation matrices.
//
// Convention: m[row][col]. A rotation matrix acts on column vectors, v' = R v, and has
// orthonormal columns with determinant +1. Row-major or column-major storage is a question of
// the text layout only (core/form.hpp); here a matrix is always indexed [row][col].
#pragma once

#include <array>
#include <optional>

#include "core/quaternion.hpp"

namespace rotconv::core {

using Matrix3 = std::array<std::array<double, 3>, 3>;

inline constexpr Matrix3 kIdentity3 = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

Matrix3 operator*(const Matrix3& a, const Matrix3& b);
Matrix3 transpose(const Matrix3& m);
double determinant(const Matrix3& m);
// a^T b for rotation matrices, the rotation from a to b (a^-1 b), computed as I + a^T (b - a):
// exactly I when b = a bit for bit, and for close rotations the small off-diagonal entries come
// from the small b - a rather than from the cancellation of order-1 products. (For matrices
// only within the tolerance of orthonormal it differs from a^T b by I - a^T a, the same order.)
Matrix3 transpose_product(const Matrix3& a, const Matrix3& b);
// By cofactors: adj(m) / det(m) (m must not be singular).
Matrix3 inverse(const Matrix3& m);
Vec3 operator*(const Matrix3& m, const Vec3& v);

// The rotation matrix of a non-zero quaternion, from the homogeneous form
// (w^2 + x^2 - y^2 - z^2, 2(xy - wz), ...) / |q|^2: no normalisation is needed first, and
// where components are equal in magnitude (the rotations of the cube) the entries come out
// exactly 0 and +-1.
Matrix3 to_matrix(const Quaternion& q);

// The unit quaternion of a rotation matrix (Shepperd 1978; Markley, "Unit quaternion from
// rotation matrix", J. Guidance Control Dynamics 31(2), 2008): the largest of the trace and
// the three diagonal entries picks the component computed from the diagonal, the others come
// from sums and differences of the off-diagonal pairs, then the result is normalised. Stable
// for every rotation, including those by pi. The sign is not canonicalised.
Quaternion to_quaternion(const Matrix3& m);

// Largest entry of |R^T R - I|: how far the matrix is from orthonormal.
double orthonormality_error(const Matrix3& m);

// The rotation nearest to m in the Frobenius norm: the orthogonal factor U V^T of the polar
// decomposition m = U H, by Newton's iteration with Higham's scaling (Higham, "Computing the
// polar decomposition", SIAM J. Sci. Stat. Comput. 7(4), 1986). Needs det(m) > 0; nothing
// for a singular matrix or a reflection.
std::optional<Matrix3> nearest_rotation(const Matrix3& m);

}  // namespace rotconv::core
