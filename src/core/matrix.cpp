#include "core/matrix.hpp"

#include <algorithm>
#include <cmath>

#include "core/tolerances.hpp"

namespace rotconv::core {

Matrix3 operator*(const Matrix3& a, const Matrix3& b) {
  Matrix3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}

Vec3 operator*(const Matrix3& m, const Vec3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
          m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

Matrix3 transpose(const Matrix3& m) {
  Matrix3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = m[j][i];
  return t;
}

Matrix3 transpose_product(const Matrix3& a, const Matrix3& b) {
  Matrix3 d{};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) d[k][j] = b[k][j] - a[k][j];
  Matrix3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = (i == j ? 1.0 : 0.0) + (a[0][i] * d[0][j] + a[1][i] * d[1][j] + a[2][i] * d[2][j]);
  return r;
}

Matrix3 inverse(const Matrix3& m) {
  const double det = determinant(m);
  Matrix3 inv{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      // inv[i][j] is the cofactor of m[j][i], over the determinant.
      const int r1 = (j + 1) % 3, r2 = (j + 2) % 3, c1 = (i + 1) % 3, c2 = (i + 2) % 3;
      inv[i][j] = (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) / det;
    }
  return inv;
}

double determinant(const Matrix3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

Matrix3 to_matrix(const Quaternion& q) {
  const double ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  const double n2 = (ww + xx) + (yy + zz);
  // Divide each entry (rather than multiply by 1/n2) so that A / A is exactly 1.
  return {{{((ww + xx) - (yy + zz)) / n2, 2 * (xy - wz) / n2, 2 * (xz + wy) / n2},
           {2 * (xy + wz) / n2, ((ww + yy) - (xx + zz)) / n2, 2 * (yz - wx) / n2},
           {2 * (xz - wy) / n2, 2 * (yz + wx) / n2, ((ww + zz) - (xx + yy)) / n2}}};
}

Quaternion to_quaternion(const Matrix3& m) {
  const double trace = m[0][0] + m[1][1] + m[2][2];
  // Pick the largest of m00, m11, m22 and the trace; ties go to the first (as scipy does).
  int choice = 0;
  double best = m[0][0];
  if (m[1][1] > best) { choice = 1; best = m[1][1]; }
  if (m[2][2] > best) { choice = 2; best = m[2][2]; }
  if (trace > best) choice = 3;
  double v[3];
  double w;
  if (choice == 3) {
    v[0] = m[2][1] - m[1][2];
    v[1] = m[0][2] - m[2][0];
    v[2] = m[1][0] - m[0][1];
    w = 1 + trace;
  } else {
    const int i = choice, j = (i + 1) % 3, k = (j + 1) % 3;
    v[i] = 1 - trace + 2 * m[i][i];
    v[j] = m[j][i] + m[i][j];
    v[k] = m[k][i] + m[i][k];
    w = m[k][j] - m[j][k];
  }
  const double n = std::sqrt(w * w + v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {w / n, v[0] / n, v[1] / n, v[2] / n};
}

double orthonormality_error(const Matrix3& m) {
  double worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      const double d = m[0][i] * m[0][j] + m[1][i] * m[1][j] + m[2][i] * m[2][j] - (i == j ? 1 : 0);
      if (!(std::fabs(d) <= worst)) worst = std::fabs(d);  // also lets a NaN through
    }
  return worst;
}

namespace {

double frobenius(const Matrix3& m) {
  double s = 0;
  for (const auto& row : m)
    for (double v : row) s += v * v;
  return std::sqrt(s);
}

}  // namespace

std::optional<Matrix3> nearest_rotation(const Matrix3& m) {
  if (orthonormality_error(m) <= kOrthonormalEnough && determinant(m) > 0) return m;
  // The polar factor does not change with the scale: divide by the largest entry first, so
  // that neither the determinant nor the iteration overflows or underflows (1e-200 I is fine).
  double largest = 0;
  for (const auto& row : m)
    for (double v : row) largest = std::max(largest, std::fabs(v));
  if (!(largest > 0) || !std::isfinite(largest)) return std::nullopt;
  Matrix3 x = m;
  for (auto& row : x)
    for (double& v : row) v /= largest;
  double det = determinant(x);
  if (!(det > 0) || !std::isfinite(det)) return std::nullopt;
  for (int iter = 0; iter < kPolarMaxIterations; ++iter) {
    const Matrix3 y = transpose(inverse(x));
    // Higham's scaling speeds up the first steps for a badly scaled matrix; near convergence
    // it is 1 to rounding and is dropped so the iteration ends at the fixed point.
    double g = std::sqrt(frobenius(y) / frobenius(x));
    if (std::fabs(g - 1) < kPolarScalingOff) g = 1;
    Matrix3 next{};
    double change = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        next[i][j] = 0.5 * (g * x[i][j] + y[i][j] / g);
        change = std::max(change, std::fabs(next[i][j] - x[i][j]));
      }
    x = next;
    det = determinant(x);
    if (!(det > 0)) return std::nullopt;
    if (change <= kPolarConvergence) break;
  }
  return x;
}

}  // namespace rotconv::core
