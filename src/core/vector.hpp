// Small fixed-size vectors.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

namespace rotconv::core {

using Vec3 = std::array<double, 3>;

// v as m s, with m the largest |component| and s = v / m: the squares of s sum to [1, N], so
// that |v| = m |s| neither overflows nor underflows, however large or tiny the components
// (1e-320 to 1e300 are fine). norm and unit below are both built on it (quaternions too).
template <std::size_t N>
struct MaxScaled {
  double largest;            // m: 0 for the zero vector, not finite where a component is infinite
  std::array<double, N> s;   // v / m, only where m is positive and finite
  double length;             // |s| in [1, sqrt N] there, else 0
};

template <std::size_t N>
MaxScaled<N> max_scaled(const std::array<double, N>& v) {
  MaxScaled<N> r{std::fabs(v[0]), {}, 0};
  for (std::size_t i = 1; i < N; ++i) r.largest = std::fmax(r.largest, std::fabs(v[i]));
  if (r.largest == 0 || !std::isfinite(r.largest)) return r;
  double sum = 0;
  for (std::size_t i = 0; i < N; ++i) {
    r.s[i] = v[i] / r.largest;
    sum += r.s[i] * r.s[i];
  }
  r.length = std::sqrt(sum);
  return r;
}

// Euclidean norm without overflow or underflow.
template <std::size_t N>
double norm(const std::array<double, N>& v) {
  const MaxScaled<N> m = max_scaled(v);
  return m.length == 0 ? m.largest : m.largest * m.length;
}

// v / |v|, or nothing for the zero vector and where a component is infinite.
template <std::size_t N>
std::optional<std::array<double, N>> unit(const std::array<double, N>& v) {
  const MaxScaled<N> m = max_scaled(v);
  if (m.length == 0) return std::nullopt;
  std::array<double, N> u;
  for (std::size_t i = 0; i < N; ++i) u[i] = m.s[i] / m.length;
  return u;
}

inline Vec3 scaled(const Vec3& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

// v / s, dividing each component (1 / s would overflow for a subnormal s).
inline Vec3 divided(const Vec3& v, double s) { return {v[0] / s, v[1] / s, v[2] / s}; }

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace rotconv::core
