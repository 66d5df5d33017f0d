// Jets: a number with its first N derivatives (N = 0, 1, 2) in one parameter, carried through
// arithmetic by the rules of differentiation (forward automatic differentiation, truncated at
// the second derivative). The curves of core/interpolation.cpp are written once over a number
// type T, double or Jet<N>: the value part of a Jet is computed by the same operations, in the
// same order, as the double, so a curve's rotation is the same to the bit with or without its
// rates. Derivatives are exact (to rounding) wherever the functions composed are smooth; at a
// point where one is not (sqrt at 0), the caller takes another formula for the derivatives.
#pragma once

#include <array>
#include <cmath>

namespace rotconv::core {

template <int N>
struct Jet {
  static_assert(N >= 0 && N <= 2);
  std::array<double, N + 1> d{};  // d[0] the value, d[k] the k-th derivative

  Jet() = default;
  Jet(double value) { d[0] = value; }  // a constant  // NOLINT(google-explicit-constructor)
  // The parameter itself, at `value`.
  static Jet variable(double value) {
    Jet j(value);
    if constexpr (N >= 1) j.d[1] = 1;
    return j;
  }
};

inline double value(double x) { return x; }
template <int N>
double value(const Jet<N>& x) { return x.d[0]; }

// f(x) from f(x0), f'(x0), f''(x0): the chain rule.
template <int N>
Jet<N> chain(const Jet<N>& x, double f0, double f1, double f2) {
  Jet<N> r(f0);
  if constexpr (N >= 1) r.d[1] = f1 * x.d[1];
  if constexpr (N >= 2) r.d[2] = f2 * x.d[1] * x.d[1] + f1 * x.d[2];
  (void)f1, (void)f2;
  return r;
}

template <int N>
Jet<N> operator+(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r;
  for (int k = 0; k <= N; ++k) r.d[k] = a.d[k] + b.d[k];
  return r;
}
template <int N>
Jet<N> operator-(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r;
  for (int k = 0; k <= N; ++k) r.d[k] = a.d[k] - b.d[k];
  return r;
}
template <int N>
Jet<N> operator-(const Jet<N>& a) {
  Jet<N> r;
  for (int k = 0; k <= N; ++k) r.d[k] = -a.d[k];
  return r;
}
template <int N>
Jet<N> operator+(const Jet<N>& a, double b) {
  Jet<N> r = a;
  r.d[0] = a.d[0] + b;
  return r;
}
template <int N>
Jet<N> operator+(double a, const Jet<N>& b) {
  Jet<N> r = b;
  r.d[0] = a + b.d[0];
  return r;
}
template <int N>
Jet<N> operator-(const Jet<N>& a, double b) {
  Jet<N> r = a;
  r.d[0] = a.d[0] - b;
  return r;
}
template <int N>
Jet<N> operator-(double a, const Jet<N>& b) {
  Jet<N> r = -b;
  r.d[0] = a - b.d[0];
  return r;
}
template <int N>
Jet<N> operator*(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r(a.d[0] * b.d[0]);
  if constexpr (N >= 1) r.d[1] = a.d[1] * b.d[0] + a.d[0] * b.d[1];
  if constexpr (N >= 2) r.d[2] = a.d[2] * b.d[0] + 2 * a.d[1] * b.d[1] + a.d[0] * b.d[2];
  return r;
}
template <int N>
Jet<N> operator*(double a, const Jet<N>& b) {
  Jet<N> r;
  for (int k = 0; k <= N; ++k) r.d[k] = a * b.d[k];
  return r;
}
template <int N>
Jet<N> operator*(const Jet<N>& a, double b) {
  Jet<N> r;
  for (int k = 0; k <= N; ++k) r.d[k] = a.d[k] * b;
  return r;
}
template <int N>
Jet<N> operator/(const Jet<N>& a, const Jet<N>& b) {
  // r = a / b, so a = r b: each derivative of r from those of a and b.
  Jet<N> r(a.d[0] / b.d[0]);
  if constexpr (N >= 1) r.d[1] = (a.d[1] - r.d[0] * b.d[1]) / b.d[0];
  if constexpr (N >= 2) r.d[2] = (a.d[2] - 2 * r.d[1] * b.d[1] - r.d[0] * b.d[2]) / b.d[0];
  return r;
}
template <int N>
Jet<N> operator/(const Jet<N>& a, double b) {
  Jet<N> r;
  for (int k = 0; k <= N; ++k) r.d[k] = a.d[k] / b;
  return r;
}
template <int N>
Jet<N> operator/(double a, const Jet<N>& b) {
  return Jet<N>(a) / b;
}

template <int N>
Jet<N> sqrt(const Jet<N>& x) {
  const double s = std::sqrt(x.d[0]);
  // At 0 the derivative is infinite: 0 is returned there, and callers do not use it.
  const double f1 = s > 0 ? 0.5 / s : 0;
  return chain(x, s, f1, s > 0 ? -f1 / (2 * x.d[0]) : 0);
}
template <int N>
Jet<N> sin(const Jet<N>& x) {
  const double s = std::sin(x.d[0]);
  if constexpr (N == 0) return Jet<N>(s);
  else return chain(x, s, std::cos(x.d[0]), -s);
}
template <int N>
Jet<N> cos(const Jet<N>& x) {
  const double c = std::cos(x.d[0]);
  if constexpr (N == 0) return Jet<N>(c);
  else return chain(x, c, -std::sin(x.d[0]), -c);
}
// sin x and cos x together (each jet needs the other's value).
inline void sincos(double x, double& s, double& c) {
  s = std::sin(x);
  c = std::cos(x);
}
template <int N>
void sincos(const Jet<N>& x, Jet<N>& s, Jet<N>& c) {
  const double sv = std::sin(x.d[0]), cv = std::cos(x.d[0]);
  s = chain(x, sv, cv, -sv);
  c = chain(x, cv, -sv, -cv);
}
template <int N>
Jet<N> atan(const Jet<N>& x) {
  const double g = 1 / (1 + x.d[0] * x.d[0]);
  return chain(x, std::atan(x.d[0]), g, -2 * x.d[0] * g * g);
}

}  // namespace rotconv::core
