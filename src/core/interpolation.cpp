#include "core/interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <type_traits>
#include <vector>

#include "core/axis_angle.hpp"
#include "core/jet.hpp"
#include "core/matrix.hpp"
#include "core/tolerances.hpp"

namespace rotconv::core {

namespace {

Quaternion from_rotvec(const Vec3& r) { return quaternion_from_rotation_vector(r, AngleUnit::Radians); }

// Quaternions of any number type T: double, or a Jet (core/jet.hpp), for the curves and their
// derivatives alike. Each operation is that of core/quaternion.cpp, in the same order, so that
// the value part of a jet is the double to the bit.
template <class T>
struct Quat {
  T w, x, y, z;
};

template <class T>
Quat<T> lift(const Quaternion& q) {
  return {T(q.w), T(q.x), T(q.y), T(q.z)};
}

inline Quaternion values(const Quat<double>& q) { return {q.w, q.x, q.y, q.z}; }
template <int N>
Quaternion values(const Quat<Jet<N>>& q) {
  return {q.w.d[0], q.x.d[0], q.y.d[0], q.z.d[0]};
}
// The k-th derivative of each component.
template <int N>
Quaternion derivatives(const Quat<Jet<N>>& q, int k) {
  return {q.w.d[k], q.x.d[k], q.y.d[k], q.z.d[k]};
}
template <int N>
void set_values(Quat<Jet<N>>& q, const Quaternion& v) {
  q.w.d[0] = v.w, q.x.d[0] = v.x, q.y.d[0] = v.y, q.z.d[0] = v.z;
}

template <class T>
Quat<T> product(const Quat<T>& a, const Quat<T>& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// The same product with a constant on the left (the fixed end of an arc): the same operations
// on the values, half the work on the derivatives.
template <class U>
Quat<U> product(const Quaternion& a, const Quat<U>& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

template <class T>
Quat<T> conjugated(const Quat<T>& q) {
  return {q.w, -q.x, -q.y, -q.z};
}

template <class T>
T inner(const Quat<T>& a, const Quat<T>& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

// a (a^-1 b)^g for unit a and b close together (a^-1 b = (w, v), w > 0, |v| below
// kSlerpSeriesBelow): the logarithm v atan(|v|/w)/|v| and the exponential (cos t, v sin t / t)
// by their series in the squared angles, smooth where the closed forms (the square root of a
// sum of squares at 0) are not. Used for the derivatives only.
template <int N>
Quat<Jet<N>> slerp_series(const Quat<Jet<N>>& a, const Quat<Jet<N>>& b, const Jet<N>& g) {
  using J = Jet<N>;
  const Quat<J> r = product(conjugated(a), b);
  const J y = (r.x * r.x + r.y * r.y + r.z * r.z) / (r.w * r.w);
  // atan(z)/z with z^2 = y, and its first terms left out below: y^5 / 11 < 1e-21.
  const J atan_ratio = 1.0 + y * (-1.0 / 3 + y * (1.0 / 5 + y * (-1.0 / 7 + y / 9.0)));
  const J k = g * atan_ratio / r.w;
  const J gx = k * r.x, gy = k * r.y, gz = k * r.z;  // g log(a^-1 b)
  const J t2 = gx * gx + gy * gy + gz * gz;
  const J c = 1.0 + t2 * (-1.0 / 2 + t2 * (1.0 / 24 + t2 * (-1.0 / 720 + t2 / 40320.0)));
  const J sinc = 1.0 + t2 * (-1.0 / 6 + t2 * (1.0 / 120 + t2 * (-1.0 / 5040 + t2 / 362880.0)));
  return product(a, Quat<J>{c, sinc * gx, sinc * gy, sinc * gz});
}

// Whether the derivatives of a slerp from a to b must come from slerp_series: a^-1 b has a
// small vector part (and w > 0: the short way).
inline bool series_slerp(const Quaternion& a, const Quaternion& b) {
  const Quaternion r = conjugate(a) * b;
  return r.w > 0 && r.x * r.x + r.y * r.y + r.z * r.z < kSlerpSeriesBelow * kSlerpSeriesBelow;
}

// slerp for two unit quaternions that are close (well under a right angle apart, as the points
// of de Casteljau's construction on one Bezier segment are), by Shoemake's formula
// (sin((1-u) t) p + sin(u t) q) / sin t, with sin t = |q - (p.q) p| and t = atan2(sin t, p.q):
// no quaternion products, and accurate for small t.
template <class T>
Quat<T> slerp_near(const Quat<T>& p, const Quat<T>& q, const T& u) {
  const T c = inner(p, q);
  const T ex = q.w - c * p.w, ey = q.x - c * p.x, ez = q.y - c * p.y, ew = q.z - c * p.z;
  using std::sqrt, std::atan, std::sin;
  const T s = sqrt(ex * ex + ey * ey + ez * ez + ew * ew);
  Quat<T> r = p;
  if (value(s) != 0) {
    const T t = value(c) > 0 ? atan(s / c) : std::numbers::pi / 2 - atan(c / s);
    const T a = sin((1 - u) * t) / s, b = sin(u * t) / s;
    r = {a * p.w + b * q.w, a * p.x + b * q.x, a * p.y + b * q.y, a * p.z + b * q.z};
  }
  if constexpr (!std::is_same_v<T, double>) {
    if (value(s) < kSlerpSeriesBelow && value(c) > 0) {
      Quat<T> d = slerp_series(p, q, u);
      set_values(d, values(r));
      return d;
    }
  }
  return r;
}

// A point on an arc: from (cos uh, n sin uh) (Arc::at), for a parameter u of any type.
template <class T, class U>
Quat<U> arc_at(const Quat<T>& from, const std::array<T, 3>& axis, const T& half_angle, const U& u) {
  const U h = u * half_angle;
  U c, s;
  sincos(h, s, c);
  const Quat<U> turn{c, axis[0] * s, axis[1] * s, axis[2] * s};
  if constexpr (std::is_same_v<T, double>) return product(values(from), turn);
  else return product(Quat<U>{from.w, from.x, from.y, from.z}, turn);
}

// The great arc from a to b (Arc's constructor), for quaternions of any type: the half angle
// and axis of a^-1 b.
template <class T>
struct ArcOf {
  Quat<T> from;
  std::array<T, 3> axis{T(0), T(0), T(0)};
  T half_angle = T(0);
};

template <class T>
ArcOf<T> arc_of(const Quat<T>& a, const Quat<T>& b) {
  ArcOf<T> arc{a};
  const Quat<T> r = product(conjugated(a), b);
  using std::sqrt, std::atan;
  const T s = sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  if (value(s) > 0) {
    // atan2(s, w), by way of atan, which costs half as much and is as accurate here: the
    // quotient's rounding moves atan by at most that rounding times 1/(1 + x^2) <= 1.
    arc.half_angle = value(r.w) > 0 ? atan(s / r.w) : std::numbers::pi / 2 - atan(r.w / s);
    const T inv = 1 / s;
    arc.axis = {r.x * inv, r.y * inv, r.z * inv};
  }
  return arc;
}

// slerp(a, b, g) from a (g = 0) to b (g = 1), both moving: the arc's point, and with jets its
// derivatives (by the series where a and b are close).
template <class T>
Quat<T> slerp_moving(const Quat<T>& a, const Quat<T>& b, const T& g) {
  const ArcOf<T> arc = arc_of(a, b);
  Quat<T> r = arc_at(arc.from, arc.axis, arc.half_angle, g);
  if constexpr (!std::is_same_v<T, double>) {
    if (series_slerp(values(a), values(b))) {
      Quat<T> d = slerp_series(a, b, g);
      set_values(d, values(r));
      return d;
    }
  }
  return r;
}

}  // namespace

Vec3 log(const Quaternion& q) { return scaled(to_rotation_vector(q), 0.5); }

Quaternion exp(const Vec3& v) { return from_rotvec(scaled(v, 2.0)); }

Arc::Arc(const Quaternion& a, const Quaternion& b) : from(a) {
  const ArcOf<double> arc = arc_of(lift<double>(a), lift<double>(b));
  axis = arc.axis;
  half_angle = arc.half_angle;
}

Quaternion Arc::at(double u) const { return values(arc_at(lift<double>(from), axis, half_angle, u)); }

Quaternion slerp(const Quaternion& a, const Quaternion& b, double u) {
  if (u == 0) return a;
  if (u == 1) return b;
  return Arc(a, b).at(u);
}

namespace {

// Squad's inner point s_i at an interior key (see the header).
Quaternion squad_inner(const Quaternion& before, const Quaternion& key, const Quaternion& after, double h0, double h1) {
  const Vec3 l0 = log(conjugate(before) * key);  // L_i-1, seen from q_i
  const Vec3 l1 = log(conjugate(key) * after);   // L_i
  const Vec3 x = scaled(sub(scaled(l0, h1), scaled(l1, h0)), 1 / (2 * (h0 + h1)));
  return key * exp(x);
}

// Bezier's control points at an interior key: a after it, b before it (see the header).
std::pair<Quaternion, Quaternion> bezier_controls(const Quaternion& before, const Quaternion& key, const Quaternion& after,
                                                  double h0, double h1) {
  auto doubled = [](const Quaternion& p, const Quaternion& q) {  // reflect p through q
    const double d = 2 * dot(p, q);
    return Quaternion{d * q.w - p.w, d * q.x - p.x, d * q.y - p.y, d * q.z - p.z};
  };
  auto bisect = [](const Quaternion& p, const Quaternion& q) {
    return *normalized({p.w + q.w, p.x + q.x, p.y + q.y, p.z + q.z});
  };
  const Quaternion a = bisect(doubled(before, key), after);
  // A third of the way towards a (and its reflection b), then scaled for uneven spacing.
  const Vec3 towards = scaled(log(conjugate(key) * a), 1.0 / 3);
  return {key * exp(scaled(towards, 2 * h1 / (h0 + h1))), key * exp(scaled(towards, -2 * h0 / (h0 + h1)))};
}

}  // namespace

Segment::Segment(Method method, const Quaternion* before, const Quaternion& from, const Quaternion& to,
                 const Quaternion* after, double h_before, double h, double h_after)
    : method_(method), from_(from), to_(to), inv_h_(1 / h) {
  switch (method) {
    case Method::Slerp: arcs_[0] = Arc(from, to); break;
    case Method::Nlerp: break;
    case Method::Squad: {
      arcs_[0] = Arc(from, to);
      const Quaternion s0 = before ? squad_inner(*before, from, to, h_before, h) : from;
      const Quaternion s1 = after ? squad_inner(from, to, *after, h, h_after) : to;
      arcs_[1] = Arc(s0, s1);
      break;
    }
    case Method::Bezier: {
      Quaternion a, b;
      if (!before && !after) {  // two keys: the great arc
        a = slerp(from, to, 1.0 / 3);
        b = slerp(from, to, 2.0 / 3);
      } else {
        // Natural ends: the end control point halfway to the neighbouring one.
        if (after) b = bezier_controls(from, to, *after, h, h_after).second;
        if (before) a = bezier_controls(*before, from, to, h_before, h).first;
        if (!before) a = slerp(from, b, 0.5);
        if (!after) b = slerp(to, a, 0.5);
      }
      arcs_ = {Arc(from, a), Arc(a, b), Arc(b, to)};
      break;
    }
    case Method::Cubic:
    case Method::CubicSymmetric:  // CubicSegment
    case Method::ChannelsLinear:
    case Method::ChannelsCubic: break;  // ChannelSegment
  }
}

namespace {

// Shoemake's Bezier segment at u from its first level of de Casteljau's construction (whose
// arcs are fixed per segment; the rest depend on u).
template <class T>
Quat<T> bezier_at(const std::array<Arc, 3>& arcs, const T& u) {
  auto point = [&](const Arc& arc) { return arc_at(lift<double>(arc.from), arc.axis, arc.half_angle, u); };
  const Quat<T> p01 = point(arcs[0]), p12 = point(arcs[1]), p23 = point(arcs[2]);
  return slerp_near(slerp_near(p01, p12, u), slerp_near(p12, p23, u), u);
}

}  // namespace

Quaternion Segment::at(double u) const {
  switch (method_) {
    case Method::Slerp: return arcs_[0].at(u);
    case Method::Nlerp: {
      const Quaternion& a = from_;
      const Quaternion& b = to_;
      const Quaternion m{(1 - u) * a.w + u * b.w, (1 - u) * a.x + u * b.x, (1 - u) * a.y + u * b.y,
                         (1 - u) * a.z + u * b.z};
      // A zero sum can only come from opposite keys with --long-way at u = 1/2.
      if (auto q = normalized(m)) return *q;
      return slerp(a, b, u);
    }
    case Method::Squad: return slerp(arcs_[0].at(u), arcs_[1].at(u), 2 * u * (1 - u));
    case Method::Bezier: return values(bezier_at(arcs_, u));
    case Method::Cubic:
    case Method::CubicSymmetric:
    case Method::ChannelsLinear:
    case Method::ChannelsCubic: break;
  }
  return from_;
}

namespace {

// The rates of a curve q(u) from its jet, u = (t - t_i) / h (inv_h = 1 / h): rates.hpp's
// formulas, d/dt = (1/h) d/du.
template <int N>
Rates rates_of(const Quat<Jet<N>>& q, double inv_h) {
  const Quaternion q0 = values(q), back = conjugate(q0);
  Rates r;
  const Quaternion d1 = derivatives(q, 1);
  r.velocity = scaled((d1 * back).vec(), 2 * inv_h);
  r.body_velocity = scaled((back * d1).vec(), 2 * inv_h);
  if constexpr (N >= 2) {
    const Quaternion d2 = derivatives(q, 2);
    r.acceleration = scaled((d2 * back).vec(), 2 * inv_h * inv_h);
    r.body_acceleration = scaled((back * d2).vec(), 2 * inv_h * inv_h);
  }
  return r;
}

}  // namespace

// Flattened: the jets' small functions inline into one body, their structs kept in registers.
template <int N>
[[gnu::flatten]] Quaternion Segment::motion(double u, Rates& rates) const {
  using J = Jet<N>;
  const J uj = J::variable(u);
  Quat<J> q;
  switch (method_) {
    case Method::Slerp: {
      // q = q_i exp(u h n): the body rate 2 h n / h_i is constant, the acceleration 0.
      const Quaternion v = arcs_[0].at(u);
      rates.body_velocity = scaled(arcs_[0].axis, 2 * arcs_[0].half_angle * inv_h_);
      rates.velocity = rotate(v, rates.body_velocity);
      return v;
    }
    case Method::Nlerp: {
      // q = m / n, m = (1 - u) a + u b, n = |m|, m' = d = b - a: with n' = q.d,
      // q' = (d - n' q) / n and q'' = -(2 n' q' + (q'.d) q) / n.
      const Quaternion v = at(u);
      const Quaternion& a = from_;
      const Quaternion& b = to_;
      const Quaternion m{(1 - u) * a.w + u * b.w, (1 - u) * a.x + u * b.x, (1 - u) * a.y + u * b.y,
                         (1 - u) * a.z + u * b.z};
      const double n = std::sqrt(dot(m, m));
      if (!(n > 0)) {  // opposite keys with --long-way at u = 1/2 (at() took the slerp)
        q = slerp_moving(lift<J>(a), lift<J>(b), uj);
        set_values(q, v);
        break;
      }
      const Quaternion d{b.w - a.w, b.x - a.x, b.y - a.y, b.z - a.z};
      const double inv = 1 / n, n1 = dot(v, d);
      const Quaternion q1{(d.w - n1 * v.w) * inv, (d.x - n1 * v.x) * inv, (d.y - n1 * v.y) * inv, (d.z - n1 * v.z) * inv};
      q = {J(v.w), J(v.x), J(v.y), J(v.z)};
      q.w.d[1] = q1.w, q.x.d[1] = q1.x, q.y.d[1] = q1.y, q.z.d[1] = q1.z;
      if constexpr (N >= 2) {
        const double n2 = dot(q1, d);
        q.w.d[2] = -(2 * n1 * q1.w + n2 * v.w) * inv, q.x.d[2] = -(2 * n1 * q1.x + n2 * v.x) * inv;
        q.y.d[2] = -(2 * n1 * q1.y + n2 * v.y) * inv, q.z.d[2] = -(2 * n1 * q1.z + n2 * v.z) * inv;
      }
      break;
    }
    case Method::Squad: {
      auto point = [&](const Arc& arc) { return arc_at(lift<double>(arc.from), arc.axis, arc.half_angle, uj); };
      q = slerp_moving(point(arcs_[0]), point(arcs_[1]), 2 * uj * (1.0 - uj));
      break;
    }
    case Method::Bezier: q = bezier_at(arcs_, uj); break;
    case Method::Cubic:
    case Method::CubicSymmetric:
    case Method::ChannelsLinear:
    case Method::ChannelsCubic: return from_;
  }
  rates = rates_of(q, inv_h_);
  return values(q);
}

Quaternion Segment::at(double u, RateOrder order, Rates& rates) const {
  rates = Rates{};
  switch (order) {
    case RateOrder::None: return at(u);
    case RateOrder::Velocity: return motion<1>(u, rates);
    case RateOrder::Acceleration: return motion<2>(u, rates);
  }
  return at(u);
}

namespace {

// For p = s r (s = -centre at a segment's start, 1 - centre at its end), with t = |p|: the
// constants of the right Jacobian J(p) = I - j1 [p]x + j2 [p]x^2 (the body rate of R exp(p(t))
// is J(p) p'), of its inverse A(p) = I + [p]x / 2 + a [p]x^2, and of the non-linear term
// n(p, p') of the angular acceleration J(p) p'' + n(p, p') (scipy's
// _angular_acceleration_nonlinear_term), applied by cross products. Series below
// kArcSeriesBelow, where the closed forms cancel.
struct ArcTerms {
  Vec3 p;
  double j1, j2, a, n1, n2, n3;
  bool zero;
};

ArcTerms arc_terms(const Vec3& r, double s) {
  ArcTerms e;
  e.zero = s == 0;
  if (e.zero) return e;  // J = A = I, n = 0
  e.p = scaled(r, s);
  // |p| <= 2 pi: no overflow for the plain formula.
  const double t = std::sqrt(dot(e.p, e.p)), t2 = t * t;
  if (t < kArcSeriesBelow) {
    e.j1 = 0.5 - t2 / 24 + t2 * t2 / 720;
    e.j2 = 1.0 / 6 - t2 / 120 + t2 * t2 / 5040;
    e.a = 1.0 / 12 + t2 / 720 + t2 * t2 / 30240;
    e.n1 = 1.0 / 12 - t2 / 180 + t2 * t2 / 6720;
    e.n2 = -1.0 / 60 + t2 / 1260 - t2 * t2 / 60480;
    e.n3 = 1.0 / 6 - t2 / 120 + t2 * t2 / 5040;
  } else {
    const double sn = std::sin(t), c = std::cos(t), i2 = 1 / t2, i3 = i2 / t;
    e.j1 = (1 - c) * i2;
    e.j2 = (t - sn) * i3;
    e.a = (1 - 0.5 * t / std::tan(0.5 * t)) * i2;
    e.n1 = (-t * sn - 2 * (c - 1)) * (i2 * i2);
    e.n2 = (-2 * t + 3 * sn - t * c) * (i2 * i3);
    e.n3 = e.j2;
  }
  return e;
}

// A(p) v = v + p x v / 2 + a p x (p x v): the rotation vector's derivative from the rate.
Vec3 apply_a(const ArcTerms& e, const Vec3& v) {
  if (e.zero) return v;
  const Vec3 c = cross(e.p, v), cc = cross(e.p, c);
  return {v[0] + 0.5 * c[0] + e.a * cc[0], v[1] + 0.5 * c[1] + e.a * cc[1], v[2] + 0.5 * c[2] + e.a * cc[2]};
}

// J(p) v = v - j1 p x v + j2 p x (p x v): the rate from the rotation vector's derivative.
Vec3 apply_j(const ArcTerms& e, const Vec3& v) {
  if (e.zero) return v;
  const Vec3 c = cross(e.p, v), cc = cross(e.p, c);
  return {v[0] - e.j1 * c[0] + e.j2 * cc[0], v[1] - e.j1 * c[1] + e.j2 * cc[1], v[2] - e.j1 * c[2] + e.j2 * cc[2]};
}

Vec3 nonlinear(const ArcTerms& e, const Vec3& pd) {
  if (e.zero) return {0, 0, 0};
  const Vec3& p = e.p;
  const double d = dot(p, pd);
  const Vec3 cp = cross(p, pd), ccp = cross(p, cp), dccp = cross(pd, cp);
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = d * (e.n1 * cp[i] + e.n2 * ccp[i]) + e.n3 * dccp[i];
  return r;
}

// 3x3 matrices as their columns.
using Mat3 = std::array<Vec3, 3>;

Vec3 times(const Mat3& m, const Vec3& v) {
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2];
  return r;
}

Mat3 times(const Mat3& a, const Mat3& b) { return {times(a, b[0]), times(a, b[1]), times(a, b[2])}; }

Mat3 times(double s, const Mat3& a) { return {scaled(a[0], s), scaled(a[1], s), scaled(a[2], s)}; }

// I + x [p]x + y [p]x^2, with [p]x^2 = p p^T - |p|^2 I.
Mat3 cross_matrix(const Vec3& p, double x, double y) {
  const double pp = dot(p, p);
  Mat3 m;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) m[j][i] = (i == j ? 1 - y * pp : 0) + y * p[i] * p[j];
  m[1][0] -= x * p[2], m[2][0] += x * p[1], m[0][1] += x * p[2], m[2][1] -= x * p[0], m[0][2] -= x * p[1], m[1][2] += x * p[0];
  return m;
}

// The matrices of A(p) and J(p) (apply_a, apply_j).
Mat3 a_matrix(const ArcTerms& e) { return e.zero ? cross_matrix({0, 0, 0}, 0, 0) : cross_matrix(e.p, 0.5, e.a); }
Mat3 j_matrix(const ArcTerms& e) { return e.zero ? cross_matrix({0, 0, 0}, 0, 0) : cross_matrix(e.p, -e.j1, e.j2); }

// The derivative of nonlinear(e, pd) in pd (it is quadratic in pd), as a matrix: along v it is
// (p.v)(n1 p x pd + n2 p x (p x pd)) + (p.pd)(n1 p x v + n2 p x (p x v))
//   + n3 (v x (p x pd) + pd x (p x v)).
Mat3 nonlinear_derivative(const ArcTerms& e, const Vec3& pd) {
  if (e.zero) return {};
  const Vec3& p = e.p;
  const double d = dot(p, pd);
  const Vec3 cp = cross(p, pd), ccp = cross(p, cp);
  Vec3 u;
  for (int i = 0; i < 3; ++i) u[i] = e.n1 * cp[i] + e.n2 * ccp[i];
  Mat3 m = cross_matrix(p, d * e.n1, d * e.n2);  // d (I + n1 [p]x + n2 [p]x^2), less d I below
  for (int j = 0; j < 3; ++j) {
    m[j][j] -= 1;
    Vec3 v{0, 0, 0};
    v[j] = 1;
    const Vec3 a = cross(v, cp), b = cross(pd, cross(p, v));
    for (int i = 0; i < 3; ++i) m[j][i] += u[i] * p[j] + e.n3 * (a[i] + b[i]);
  }
  return m;
}

// The inverse by the adjugate: the matrices inverted here are strongly diagonally dominant.
Mat3 inverse(const Mat3& m) {
  const Vec3 c0 = cross(m[1], m[2]), c1 = cross(m[2], m[0]), c2 = cross(m[0], m[1]);
  const double inv_det = 1 / dot(m[0], c0);
  // Rows of the inverse are the cross products over the determinant.
  return {Vec3{c0[0] * inv_det, c1[0] * inv_det, c2[0] * inv_det}, Vec3{c0[1] * inv_det, c1[1] * inv_det, c2[1] * inv_det},
          Vec3{c0[2] * inv_det, c1[2] * inv_det, c2[2] * inv_det}};
}

// Newton's method for the interior key rates w_1..w_n-1 (see cubic_rates for the equations):
// each pass takes the keys in blocks of kCubicNewtonBlock, solves the Jacobian's block-tridiagonal
// system (3x3 blocks, Thomas' algorithm) on the block widened by kCubicNewtonOverlap keys each
// side, with zero corrections beyond, and applies the corrections within the block; the next
// block's residuals are those of the rates so corrected. Only a window's factor is kept, never
// one per key. The residual is that of the Gauss-Seidel update (long double right side); the
// Jacobian only has to be near the true one for the step to converge, and the step from a far
// start (the initial rates) contracts fast: the passes stop when the rates are at their rounding
// noise (tolerances.hpp), or when a pass changed them by more than kCubicNewtonContraction times
// the pass before (Slow: the Gauss-Seidel sweeps carry on from there), or by no less than the
// pass before (Diverged, or not a number: they start again from the initial rates). A change
// is measured against |w| + scale (cubic_rates says which scale).
enum class Newton { Converged, Slow, Diverged };

template <class Terms>
Newton newton_rates(std::span<const Vec3> r, std::span<Vec3> w, const Terms& segment_terms, double scale) {
  using Long = long double;
  const std::size_t n = r.size();  // segments; the unknowns are w[1..n-1]
  using SegmentTerms = decltype(segment_terms(0));
  struct Row {
    Mat3 c;  // M_k^-1 U_k
    Vec3 y;  // M_k^-1 (R_k - L_k y_k-1)
  };
  std::vector<SegmentTerms> seg;
  std::vector<Row> rows;
  double previous = 1e300;
  for (int pass = 0; pass < kCubicNewtonMaxPasses; ++pass) {
    double step = 0;
    for (std::size_t first = 1; first < n; first += kCubicNewtonBlock) {
      const std::size_t last = std::min(n, first + kCubicNewtonBlock);  // the block: keys [first, last)
      const std::size_t a = first > kCubicNewtonOverlap ? first - kCubicNewtonOverlap : 1;
      const std::size_t b = std::min(n, last + kCubicNewtonOverlap);  // the window: keys [a, b)
      seg.clear();
      for (std::size_t k = a - 1; k < b; ++k) seg.push_back(segment_terms(k));
      rows.resize(b - a);
      for (std::size_t k = a; k < b; ++k) {
        const SegmentTerms& before = seg[k - a];
        const SegmentTerms& after = seg[k - a + 1];
        const Vec3 end_rate = apply_a(before.end, w[k]);
        const Vec3 start_rate = apply_a(after.start, w[k]);
        const Vec3 lower = apply_j(before.end, apply_a(before.start, w[k - 1]));
        const Vec3 upper = apply_j(after.start, apply_a(after.end, w[k + 1]));
        const Vec3 n_start = nonlinear(after.start, start_rate);
        const Vec3 n_end = nonlinear(before.end, end_rate);
        const double diag = 4 * (before.inv + after.inv);
        Vec3 res;
        for (int i = 0; i < 3; ++i) {
          const Long rhs = Long(r[k - 1][i]) * before.six + Long(r[k][i]) * after.six + n_start[i] - n_end[i] -
                           Long(before.two) * lower[i] - Long(after.two) * upper[i];
          res[i] = static_cast<double>(rhs - Long(diag) * w[k][i]);
        }
        // The Jacobian's blocks: L_k, M_k (with the non-linear term's derivative), U_k.
        // (A zero arc, each segment's start for scipy's cubic, has J = A = I and n = 0.)
        auto product = [](const ArcTerms& left, const ArcTerms& right) {
          return left.zero ? a_matrix(right) : right.zero ? j_matrix(left) : times(j_matrix(left), a_matrix(right));
        };
        const Mat3 lo = times(before.two, product(before.end, before.start));
        const Mat3 up = times(after.two, product(after.start, after.end));
        Mat3 m = times(nonlinear_derivative(before.end, end_rate), a_matrix(before.end));
        if (!after.start.zero) {
          const Mat3 dn_start = times(nonlinear_derivative(after.start, start_rate), a_matrix(after.start));
          for (int j = 0; j < 3; ++j) m[j] = sub(m[j], dn_start[j]);
        }
        for (int j = 0; j < 3; ++j) m[j][j] += diag;
        if (k > a) {
          const Row& p = rows[k - a - 1];
          const Mat3 lc = times(lo, p.c);
          for (int j = 0; j < 3; ++j) m[j] = sub(m[j], lc[j]);
          res = sub(res, times(lo, p.y));
        }
        const Mat3 inv = inverse(m);
        rows[k - a] = Row{times(inv, up), times(inv, res)};
      }
      Vec3 x{0, 0, 0};
      for (std::size_t k = b; k-- > a;) {
        const Row& row = rows[k - a];
        x = sub(row.y, times(row.c, x));
        if (k < first || k >= last) continue;
        for (int i = 0; i < 3; ++i) {
          const double next = w[k][i] + x[i];
          step = std::max(step, std::fabs(next - w[k][i]) / (scale + std::fabs(next)));
          w[k][i] = next;
        }
      }
    }
    // Converging at least as fast as this pass did, the next step would be below the noise.
    if (step <= kCubicNoise || (pass > 0 && step * (step / previous) <= kCubicNoise)) return Newton::Converged;
    if (!(step < previous)) return Newton::Diverged;
    if (step > kCubicNewtonContraction * previous) return Newton::Slow;
    previous = step;
  }
  return Newton::Slow;
}

}  // namespace

bool cubic_rates(std::span<const Vec3> r, std::span<const double> times, std::span<Vec3> w, double centre) {
  const std::size_t n = r.size();  // segments
  auto h = [&](std::size_t k) { return times[k + 1] - times[k]; };
  // Start: the end rates are those of the end segments' arcs, the others the mean of the two
  // arcs' (as scipy starts).
  auto start = [&] {
    w[0] = scaled(r[0], 1 / h(0));
    w[n] = scaled(r[n - 1], 1 / h(n - 1));
    for (std::size_t k = 1; k < n; ++k) w[k] = scaled(add(scaled(r[k - 1], 1 / h(k - 1)), scaled(r[k], 1 / h(k))), 0.5);
  };
  // Rates that are not finite, or sweeps that never reach the rounding noise, are no spline.
  auto finite = [&] {
    for (const Vec3& v : w)
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) return false;
    return true;
  };
  start();
  if (n < 2) return finite();
  // The changes of the rates are measured against |w| + scale, scale the largest chord rate
  // |r_k| / h_k rounded down to a power of two (1 if no key moves): so the iteration ends at the
  // same relative accuracy in any unit of time (the equations scale exactly: times T t give
  // rates w / T), where a fixed 1 would stop rates of 1e-9 rad/ns at their first digits; and keys
  // that turn a radian or so a second measure as with 1.
  double fastest = 0;
  for (std::size_t k = 0; k < n; ++k) fastest = std::max(fastest, norm(r[k]) / h(k));
  const double scale = fastest > 0 && std::isfinite(fastest) ? std::ldexp(1.0, std::ilogb(fastest)) : 1;
  // Continuity of the angular acceleration at interior key k (1..n-1):
  //   2 J(e_k-1) A(s_k-1) w_k-1 / h_k-1 + 4 (1/h_k-1 + 1/h_k) w_k + 2 J(s_k) A(e_k) w_k+1 / h_k
  //     = 6 (r_k-1 / h_k-1^2 + r_k / h_k^2) + n(s_k, A(s_k) w_k) - n(e_k-1, A(e_k-1) w_k)
  // with s_k = -centre r_k, e_k = (1 - centre) r_k (scipy's RotationSpline for centre 0).
  // Newton's method (newton_rates): the Jacobian is block tridiagonal, the non-linear term's
  // derivative only on its diagonal blocks, so a step is one block-tridiagonal solve; done on
  // overlapping windows of keys, it keeps no factorization of the whole: per key only r, t and
  // w. Where its steps do not shrink fast (keys near a half turn apart), Gauss-Seidel sweeps
  // carry on from there: each w_k in turn from its equation, its neighbours and its own
  // non-linear term as they stand. The diagonal dominates (the off-diagonal blocks have norm at
  // most pi/2 for keys less than a half turn apart), so the sweeps converge, linearly.
  // Each segment's terms and powers of 1/h, made once a sweep (or window) and kept for the next
  // key. The right side is summed in long double: its terms nearly cancel, and a double sum
  // would leave the rates a few ulps from those of the direct solve.
  struct SegmentTerms {
    ArcTerms start, end;
    double inv, two, six;  // 1/h, 2/h, 6/h^2
  };
  auto segment_terms = [&](std::size_t k) {
    const double hk = h(k);
    return SegmentTerms{arc_terms(r[k], -centre), arc_terms(r[k], 1 - centre), 1 / hk, 2 / hk, 6 / (hk * hk)};
  };
  switch (newton_rates(r, w, segment_terms, scale)) {
    case Newton::Converged: return finite();
    case Newton::Slow: break;
    case Newton::Diverged: start(); break;
  }
  // A key whose update changed nothing, next to keys that changed nothing since, would come out
  // the same again: it is skipped (one byte a key; most keys settle long before the last).
  std::vector<std::uint8_t> moved(n + 1, 1);
  moved[0] = moved[n] = 0;  // the end rates are fixed
  double best = 1e300;
  int stale = 0;
  for (int iteration = 0; iteration < kCubicMaxIterations; ++iteration) {
    double change = 0;
    SegmentTerms before;
    Vec3 end_rate{};              // A(e_k-1) w_k: m' at the end of segment k-1
    std::size_t made = 0;         // before and end_rate are for key `made` (0: none)
    for (std::size_t k = 1; k < n; ++k) {
      if (!moved[k - 1] && !moved[k] && !moved[k + 1]) continue;
      if (made != k) {
        before = segment_terms(k - 1);
        end_rate = apply_a(before.end, w[k]);
      }
      const SegmentTerms after = segment_terms(k);
      // A(e_k) w_k+1 is needed here and, with w_k+1 as it stands, at key k + 1.
      const Vec3 next_end_rate = apply_a(after.end, w[k + 1]);
      const Vec3 lower = apply_j(before.end, apply_a(before.start, w[k - 1]));
      const Vec3 upper = apply_j(after.start, next_end_rate);
      const Vec3 n_start = nonlinear(after.start, apply_a(after.start, w[k]));
      const Vec3 n_end = nonlinear(before.end, end_rate);
      using Long = long double;
      const Long inv_diag = 1 / Long(4 * (before.inv + after.inv));
      bool any = false;
      for (int i = 0; i < 3; ++i) {
        const Long rhs = Long(r[k - 1][i]) * before.six + Long(r[k][i]) * after.six + n_start[i] - n_end[i] -
                         Long(before.two) * lower[i] - Long(after.two) * upper[i];
        const double next = static_cast<double>(rhs * inv_diag);
        change = std::max(change, std::fabs(next - w[k][i]) / (scale + std::fabs(next)));
        any = any || next != w[k][i];
        w[k][i] = next;
      }
      moved[k] = any;
      before = after;
      end_rate = next_end_rate;
      made = k + 1;
    }
    if (change == 0) return finite();
    // Below kCubicNoise, sweeps that bring no new smallest change are at the rounding noise.
    if (change < best) {
      best = change;
      stale = 0;
    } else if (best <= kCubicNoise && ++stale >= kCubicStaleSweeps) {
      return finite();
    }
  }
  return best <= kCubicNoise && finite();
}

CubicSegment::CubicSegment(const Quaternion& q, const Vec3& r, double h, const Vec3& w0, const Vec3& w1, double centre) {
  const Vec3 d0 = apply_a(arc_terms(r, -centre), w0), d1 = apply_a(arc_terms(r, 1 - centre), w1);
  Vec3 c2, c3;
  for (int i = 0; i < 3; ++i) {
    c2[i] = (3 * r[i] - 2 * h * d0[i] - h * d1[i]) / (h * h);
    c3[i] = (-2 * r[i] + h * d0[i] + h * d1[i]) / (h * h * h);
  }
  middle = centre == 0 ? q : q * from_rotvec(scaled(r, centre));
  coeffs = {scaled(r, -centre), d0, c2, c3};
}

Quaternion CubicSegment::at(double tau) const {
  const auto& c = coeffs;
  Vec3 m;
  for (int k = 0; k < 3; ++k) m[k] = c[0][k] + tau * (c[1][k] + tau * (c[2][k] + tau * c[3][k]));
  return middle * from_rotvec(m);
}

Quaternion CubicSegment::at(double tau, RateOrder order, Rates& rates) const {
  rates = Rates{};
  const Quaternion q = at(tau);
  if (order == RateOrder::None) return q;
  // R = M exp([m]x): the body rate is J(m) m', the body acceleration J(m) m'' + n(m, m')
  // (scipy's _compute_angular_rate and _compute_angular_acceleration).
  const auto& c = coeffs;
  Vec3 m, d1, d2;
  for (int k = 0; k < 3; ++k) {
    m[k] = c[0][k] + tau * (c[1][k] + tau * (c[2][k] + tau * c[3][k]));
    d1[k] = c[1][k] + tau * (2 * c[2][k] + tau * 3 * c[3][k]);
    d2[k] = 2 * c[2][k] + tau * 6 * c[3][k];
  }
  const ArcTerms e = arc_terms(m, 1);
  const Vec3 body = apply_j(e, d1);
  const Vec3 body_acceleration = order == RateOrder::Acceleration ? add(apply_j(e, d2), nonlinear(e, d1)) : Vec3{0, 0, 0};
  rates = rates_from_body(q, body, body_acceleration);
  return q;
}

}  // namespace rotconv::core
