#include "core/interpolation.hpp"

#include <algorithm>
#include <cmath>

#include "core/axis_angle.hpp"
#include "core/matrix.hpp"
#include "core/tolerances.hpp"

namespace rotconv::core {

namespace {

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

Quaternion from_rotvec(const Vec3& r) { return quaternion_from_rotation_vector(r, AngleUnit::Radians); }

Matrix3 skew(const Vec3& v) { return {{{0, -v[2], v[1]}, {v[2], 0, -v[0]}, {-v[1], v[0], 0}}}; }

Matrix3 combine(double a, const Matrix3& s, double b, const Matrix3& s2) {
  Matrix3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = (i == j ? 1.0 : 0.0) + a * s[i][j] + b * s2[i][j];
  return m;
}

// The right Jacobian J(p): the body angular rate of R exp(p(t)) is J(p) p'. Series below
// 1e-2 rad, where the closed forms cancel.
Matrix3 rate_from_rotvec_dot(const Vec3& p) {
  const double t = norm(p), t2 = t * t;
  double k1, k2;
  if (t < 1e-2) {
    k1 = 0.5 - t2 / 24 + t2 * t2 / 720;
    k2 = 1.0 / 6 - t2 / 120 + t2 * t2 / 5040;
  } else {
    k1 = (1 - std::cos(t)) / t2;
    k2 = (t - std::sin(t)) / (t2 * t);
  }
  const Matrix3 s = skew(p);
  return combine(-k1, s, k2, s * s);
}

// Its inverse: the rotation vector's derivative from the body angular rate.
Matrix3 rotvec_dot_from_rate(const Vec3& p) {
  const double t = norm(p), t2 = t * t;
  double k;
  if (t < 1e-2) {
    k = 1.0 / 12 + t2 / 720 + t2 * t2 / 30240;
  } else {
    k = (1 - 0.5 * t / std::tan(0.5 * t)) / t2;
  }
  const Matrix3 s = skew(p);
  return combine(0.5, s, k, s * s);
}

// The angular acceleration of R exp(p(t)) is J(p) p'' + n(p, p'): this is n (as scipy's
// _angular_acceleration_nonlinear_term).
Vec3 acceleration_term(const Vec3& p, const Vec3& pd) {
  const double t = norm(p), t2 = t * t;
  double k1, k2, k3;
  if (t < 1e-2) {
    k1 = 1.0 / 12 - t2 / 180 + t2 * t2 / 6720;
    k2 = -1.0 / 60 + t2 / 1260 - t2 * t2 / 60480;
    k3 = 1.0 / 6 - t2 / 120 + t2 * t2 / 5040;
  } else {
    const double s = std::sin(t), c = std::cos(t);
    k1 = (-t * s - 2 * (c - 1)) / (t2 * t2);
    k2 = (-2 * t + 3 * s - t * c) / (t2 * t2 * t);
    k3 = (t - s) / (t2 * t);
  }
  const double d = dot(p, pd);
  const Vec3 cp = cross(p, pd), ccp = cross(p, cp), dccp = cross(pd, cp);
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = d * (k1 * cp[i] + k2 * ccp[i]) + k3 * dccp[i];
  return r;
}


Matrix3 scaled(const Matrix3& m, double s) {
  Matrix3 r = m;
  for (auto& row : r)
    for (double& v : row) v *= s;
  return r;
}

Matrix3 minus(const Matrix3& a, const Matrix3& b) {
  Matrix3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[i][j] - b[i][j];
  return r;
}

// slerp for two unit quaternions that are close (well under a right angle apart, as the points
// of de Casteljau's construction on one Bezier segment are), by Shoemake's formula
// (sin((1-u) t) p + sin(u t) q) / sin t, with sin t = |q - (p.q) p| and t = atan2(sin t, p.q):
// no quaternion products, and accurate for small t.
Quaternion slerp_near(const Quaternion& p, const Quaternion& q, double u) {
  const double c = dot(p, q);
  const double ex = q.w - c * p.w, ey = q.x - c * p.x, ez = q.y - c * p.y, ew = q.z - c * p.z;
  const double s = std::sqrt(ex * ex + ey * ey + ez * ez + ew * ew);
  if (s == 0) return p;
  const double t = c > 0 ? std::atan(s / c) : std::numbers::pi / 2 - std::atan(c / s);
  const double a = std::sin((1 - u) * t) / s, b = std::sin(u * t) / s;
  return {a * p.w + b * q.w, a * p.x + b * q.x, a * p.y + b * q.y, a * p.z + b * q.z};
}

}  // namespace

Vec3 log(const Quaternion& q) { return scaled(to_rotation_vector(q), 0.5); }

Quaternion exp(const Vec3& v) { return from_rotvec(scaled(v, 2.0)); }

Arc::Arc(const Quaternion& a, const Quaternion& b) : from(a) {
  const Quaternion r = conjugate(a) * b;
  const double s = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  if (s > 0) {
    // atan2(s, w), by way of atan, which costs half as much and is as accurate here: the
    // quotient's rounding moves atan by at most that rounding times 1/(1 + x^2) <= 1.
    half_angle = r.w > 0 ? std::atan(s / r.w) : std::numbers::pi / 2 - std::atan(r.w / s);
    const double inv = 1 / s;
    axis = {r.x * inv, r.y * inv, r.z * inv};
  }
}

Quaternion Arc::at(double u) const {
  const double h = u * half_angle;
  const double c = std::cos(h), s = std::sin(h);
  return from * Quaternion{c, axis[0] * s, axis[1] * s, axis[2] * s};
}

Quaternion slerp(const Quaternion& a, const Quaternion& b, double u) {
  if (u == 0) return a;
  if (u == 1) return b;
  return Arc(a, b).at(u);
}

Interpolator::Interpolator(std::vector<Quaternion> keys, std::vector<double> times, Method method, bool long_way)
    : keys_(std::move(keys)), times_(std::move(times)), method_(method) {
  for (std::size_t i = 1; i < keys_.size(); ++i) {
    const double d = dot(keys_[i - 1], keys_[i]);
    if (long_way ? d > 0 : d < 0) keys_[i] = -keys_[i];
  }
  if (method_ == Method::Slerp || method_ == Method::Squad)
    for (std::size_t i = 0; i + 1 < keys_.size(); ++i) arcs_.emplace_back(keys_[i], keys_[i + 1]);
  if (method_ == Method::Squad) prepare_squad();
  if (method_ == Method::Bezier) prepare_bezier();
  if (method_ == Method::Cubic) prepare_cubic(0);
  if (method_ == Method::CubicSymmetric) prepare_cubic(0.5);
}

void Interpolator::prepare_squad() {
  const std::size_t n = keys_.size();
  std::vector<Quaternion> inner = keys_;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec3 before = log(conjugate(keys_[i - 1]) * keys_[i]);  // L_i-1, seen from q_i
    const Vec3 after = log(conjugate(keys_[i]) * keys_[i + 1]);   // L_i
    const double h0 = times_[i] - times_[i - 1], h1 = times_[i + 1] - times_[i];
    const Vec3 x = scaled(sub(scaled(before, h1), scaled(after, h0)), 1 / (2 * (h0 + h1)));
    inner[i] = keys_[i] * exp(x);
  }
  for (std::size_t i = 0; i + 1 < n; ++i) inner_arcs_.emplace_back(inner[i], inner[i + 1]);
}

void Interpolator::prepare_bezier() {
  const std::size_t n = keys_.size();
  const std::size_t segments = n - 1;
  // The two control points of each segment: a after its first key, b before its second.
  std::vector<Quaternion> a_points(segments), b_points(segments);
  if (n == 2) {
    a_points[0] = slerp(keys_[0], keys_[1], 1.0 / 3);
    b_points[0] = slerp(keys_[0], keys_[1], 2.0 / 3);
    make_bezier_arcs(a_points, b_points);
    return;
  }
  auto doubled = [](const Quaternion& p, const Quaternion& q) {  // reflect p through q
    const double d = 2 * dot(p, q);
    return Quaternion{d * q.w - p.w, d * q.x - p.x, d * q.y - p.y, d * q.z - p.z};
  };
  auto bisect = [](const Quaternion& p, const Quaternion& q) {
    return *normalized({p.w + q.w, p.x + q.x, p.y + q.y, p.z + q.z});
  };
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Quaternion a = bisect(doubled(keys_[i - 1], keys_[i]), keys_[i + 1]);
    // A third of the way towards a (and its reflection b), then scaled for uneven spacing.
    const Vec3 towards = scaled(log(conjugate(keys_[i]) * a), 1.0 / 3);
    const double h0 = times_[i] - times_[i - 1], h1 = times_[i + 1] - times_[i];
    a_points[i] = keys_[i] * exp(scaled(towards, 2 * h1 / (h0 + h1)));
    b_points[i - 1] = keys_[i] * exp(scaled(towards, -2 * h0 / (h0 + h1)));
  }
  // Natural ends: the end control point halfway to the neighbouring one.
  a_points[0] = slerp(keys_[0], b_points[0], 0.5);
  b_points[segments - 1] = slerp(keys_[n - 1], a_points[segments - 1], 0.5);
  make_bezier_arcs(a_points, b_points);
}

void Interpolator::make_bezier_arcs(const std::vector<Quaternion>& a_points, const std::vector<Quaternion>& b_points) {
  for (std::size_t i = 0; i + 1 < keys_.size(); ++i)
    bezier_arcs_.push_back({Arc(keys_[i], a_points[i]), Arc(a_points[i], b_points[i]),
                            Arc(b_points[i], keys_[i + 1])});
}

void Interpolator::prepare_cubic(double centre) {
  const std::size_t n = keys_.size() - 1;  // segments
  std::vector<Vec3> r(n);
  std::vector<double> h(n);
  middle_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    r[k] = to_rotation_vector(conjugate(keys_[k]) * keys_[k + 1]);
    h[k] = times_[k + 1] - times_[k];
    middle_[k] = centre == 0 ? keys_[k] : keys_[k] * from_rotvec(scaled(r[k], centre));
  }
  // Angular rates at the keys; the end ones are those of the end segments' arcs.
  std::vector<Vec3> w(n + 1);
  w[0] = scaled(r[0], 1 / h[0]);
  w[n] = scaled(r[n - 1], 1 / h[n - 1]);
  for (std::size_t k = 1; k < n; ++k) w[k] = scaled(add(scaled(r[k - 1], 1 / h[k - 1]), scaled(r[k], 1 / h[k])), 0.5);
  // Rotation-vector derivatives at the segment ends: m' = A(+-r/2) w.
  std::vector<Matrix3> a_start(n), a_end(n);
  for (std::size_t k = 0; k < n; ++k) {
    a_start[k] = rotvec_dot_from_rate(scaled(r[k], -centre));
    a_end[k] = rotvec_dot_from_rate(scaled(r[k], 1 - centre));
  }
  if (n >= 2) {
    // Continuity of the angular acceleration at interior key k (1..n-1):
    //   2 D_k-1 w_k-1 / h_k-1 + 4 (1/h_k-1 + 1/h_k) w_k + 2 C_k w_k+1 / h_k
    //     = 6 (r_k-1 / h_k-1^2 + r_k / h_k^2) + n(-r_k/2, m'_k(0)) - n(r_k-1/2, m'_k-1(h))
    // with C_k = J(-r_k/2) A(r_k/2), D_k = J(r_k/2) A(-r_k/2). Block-tridiagonal; factor once.
    const std::size_t m = n - 1;
    std::vector<Matrix3> lower(m), upper(m), pivot_inv(m), w_factor(m);
    for (std::size_t e = 0; e < m; ++e) {
      const std::size_t k = e + 1;
      lower[e] = scaled(rate_from_rotvec_dot(scaled(r[k - 1], 1 - centre)) * a_start[k - 1], 2 / h[k - 1]);
      upper[e] = scaled(rate_from_rotvec_dot(scaled(r[k], -centre)) * a_end[k], 2 / h[k]);
    }
    for (std::size_t e = 0; e < m; ++e) {
      const std::size_t k = e + 1;
      Matrix3 diag = scaled(kIdentity3, 4 * (1 / h[k - 1] + 1 / h[k]));
      if (e > 0) {
        w_factor[e] = lower[e] * pivot_inv[e - 1];
        diag = minus(diag, w_factor[e] * upper[e - 1]);
      }
      pivot_inv[e] = inverse(diag);
    }
    std::vector<Vec3> d(m);
    for (int iteration = 0; iteration < kCubicMaxIterations; ++iteration) {
      for (std::size_t e = 0; e < m; ++e) {
        const std::size_t k = e + 1;
        Vec3 rhs = add(scaled(r[k - 1], 6 / (h[k - 1] * h[k - 1])), scaled(r[k], 6 / (h[k] * h[k])));
        rhs = add(rhs, acceleration_term(scaled(r[k], -centre), a_start[k] * w[k]));
        rhs = sub(rhs, acceleration_term(scaled(r[k - 1], 1 - centre), a_end[k - 1] * w[k]));
        if (e == 0) rhs = sub(rhs, lower[0] * w[0]);
        if (e == m - 1) rhs = sub(rhs, upper[m - 1] * w[n]);
        d[e] = rhs;
      }
      for (std::size_t e = 1; e < m; ++e) d[e] = sub(d[e], w_factor[e] * d[e - 1]);
      double change = 0;
      Vec3 next = pivot_inv[m - 1] * d[m - 1];
      for (std::size_t e = m; e-- > 0;) {
        if (e < m - 1) next = pivot_inv[e] * sub(d[e], upper[e] * w[e + 2]);
        for (int i = 0; i < 3; ++i) change = std::max(change, std::fabs(next[i] - w[e + 1][i]) / (1 + std::fabs(next[i])));
        w[e + 1] = next;
      }
      if (change <= kCubicConvergence) break;
    }
  }
  cubic_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 d0 = a_start[k] * w[k], d1 = a_end[k] * w[k + 1];
    const double hk = h[k];
    Vec3 c2, c3;
    for (int i = 0; i < 3; ++i) {
      c2[i] = (3 * r[k][i] - 2 * hk * d0[i] - hk * d1[i]) / (hk * hk);
      c3[i] = (-2 * r[k][i] + hk * d0[i] + hk * d1[i]) / (hk * hk * hk);
    }
    cubic_[k] = {scaled(r[k], -centre), d0, c2, c3};
  }
}

Quaternion Interpolator::at(double t, long* key) const {
  if (key) *key = -1;
  const std::size_t n = keys_.size();
  if (t <= times_[0] || t >= times_[n - 1]) {
    const std::size_t k = t <= times_[0] ? 0 : n - 1;
    if (key) *key = static_cast<long>(k);
    return keys_[k];
  }
  // Samples mostly come in order: try the last segment (and the next) before searching.
  std::size_t i = last_segment_;
  if (!(i + 1 < n && times_[i] <= t && t < times_[i + 1])) {
    if (i + 2 < n && times_[i + 1] <= t && t < times_[i + 2]) {
      ++i;
    } else {
      const auto it = std::upper_bound(times_.begin(), times_.end(), t);
      i = static_cast<std::size_t>(it - times_.begin()) - 1;
    }
    last_segment_ = i;
  }
  if (t == times_[i]) {
    if (key) *key = static_cast<long>(i);
    return keys_[i];
  }
  const double h = times_[i + 1] - times_[i];
  const double tau = t - times_[i];
  const double u = tau / h;
  const Quaternion& a = keys_[i];
  const Quaternion& b = keys_[i + 1];
  switch (method_) {
    case Method::Slerp: return arcs_[i].at(u);
    case Method::Nlerp: {
      const Quaternion m{(1 - u) * a.w + u * b.w, (1 - u) * a.x + u * b.x, (1 - u) * a.y + u * b.y,
                         (1 - u) * a.z + u * b.z};
      // A zero sum can only come from opposite keys with --long-way at u = 1/2.
      if (auto q = normalized(m)) return *q;
      return slerp(a, b, u);
    }
    case Method::Squad:
      return slerp(arcs_[i].at(u), inner_arcs_[i].at(u), 2 * u * (1 - u));
    case Method::Bezier: {
      // de Casteljau: the first level's arcs are fixed per segment; the rest depend on u.
      const auto& arcs = bezier_arcs_[i];
      const Quaternion p01 = arcs[0].at(u), p12 = arcs[1].at(u), p23 = arcs[2].at(u);
      return slerp_near(slerp_near(p01, p12, u), slerp_near(p12, p23, u), u);
    }
    case Method::Cubic:
    case Method::CubicSymmetric: {
      const auto& c = cubic_[i];
      Vec3 m;
      for (int k = 0; k < 3; ++k) m[k] = c[0][k] + tau * (c[1][k] + tau * (c[2][k] + tau * c[3][k]));
      return middle_[i] * from_rotvec(m);
    }
  }
  return a;
}

}  // namespace rotconv::core
