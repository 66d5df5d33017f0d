#include "core/axis_angle.hpp"

#include <cmath>

#include "core/tolerances.hpp"

namespace rotconv::core {

namespace {

Quaternion quaternion_about(const Vec3& n, double angle, AngleUnit unit) {
  const SinCos h = sincos(angle / 2, unit);
  return {h.cos, h.sin * n[0], h.sin * n[1], h.sin * n[2]};
}

// Rodrigues: R = cos t I + sin t [n]x + (1 - cos t) n n^T. 1 - cos t is taken as
// 2 sin^2(t/2) when cos t > kVersineHalfAngle, where the subtraction would lose the small
// versine's digits.
Matrix3 matrix_about(const Vec3& n, double angle, AngleUnit unit) {
  const SinCos f = sincos(angle, unit);
  double vers;
  if (f.cos > kVersineHalfAngle) {
    const double h = sincos(angle / 2, unit).sin;
    vers = 2 * h * h;
  } else {
    vers = 1 - f.cos;
  }
  const double x = n[0], y = n[1], z = n[2];
  return {{{f.cos + vers * x * x, vers * x * y - f.sin * z, vers * x * z + f.sin * y},
           {vers * x * y + f.sin * z, f.cos + vers * y * y, vers * y * z - f.sin * x},
           {vers * x * z - f.sin * y, vers * y * z + f.sin * x, f.cos + vers * z * z}}};
}

}  // namespace

std::optional<Quaternion> quaternion_from_axis_angle(const Vec3& axis, double angle, AngleUnit unit) {
  const auto n = core::unit(axis);
  if (!n) {
    if (angle == 0) return Quaternion{};
    return std::nullopt;
  }
  return quaternion_about(*n, angle, unit);
}

std::optional<Matrix3> matrix_from_axis_angle(const Vec3& axis, double angle, AngleUnit unit) {
  const auto n = core::unit(axis);
  if (!n) {
    if (angle == 0) return kIdentity3;
    return std::nullopt;
  }
  return matrix_about(*n, angle, unit);
}

Quaternion quaternion_from_rotation_vector(const Vec3& r, AngleUnit unit) {
  const double angle = norm(r);
  if (angle == 0) return {};
  return quaternion_about(divided(r, angle), angle, unit);
}

Matrix3 matrix_from_rotation_vector(const Vec3& r, AngleUnit unit) {
  const double angle = norm(r);
  if (angle == 0) return kIdentity3;
  return matrix_about(divided(r, angle), angle, unit);
}

AxisAngle to_axis_angle(const Quaternion& q) {
  const Vec3 v = q.vec();
  const double s = norm(v);
  if (s == 0) return {{1, 0, 0}, q.w < 0 ? 2 * std::numbers::pi : 0.0};
  return {divided(v, s), 2 * std::atan2(s, q.w)};
}

Vec3 to_rotation_vector(const Quaternion& q) {
  const Vec3 v = q.vec();
  const double s = norm(v);
  if (s == 0) return {0, 0, 0};
  return scaled(v, 2 * std::atan2(s, q.w) / s);
}

}  // namespace rotconv::core
