// Small fixed-size vectors.
#pragma once

#include <array>
#include <cmath>

namespace rotconv::core {

using Vec3 = std::array<double, 3>;

// Euclidean norm without overflow or underflow, however large or tiny the components.
inline double norm(const Vec3& v) {
  const double m = std::fmax(std::fabs(v[0]), std::fmax(std::fabs(v[1]), std::fabs(v[2])));
  if (m == 0 || !std::isfinite(m)) return m;
  const double a = v[0] / m, b = v[1] / m, c = v[2] / m;
  return m * std::sqrt(a * a + b * b + c * c);
}

inline Vec3 scaled(const Vec3& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }

// v / s, dividing each component (1 / s would overflow for a subnormal s).
inline Vec3 divided(const Vec3& v, double s) { return {v[0] / s, v[1] / s, v[2] / s}; }

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace rotconv::core
