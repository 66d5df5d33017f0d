// Interpolation of rotations between keys at increasing times.
//
// Keys are unit quaternions q_0..q_n at times t_0 < ... < t_n; a sample at time t in
// [t_0, t_n] lies on segment i (t_i <= t <= t_i+1) at u = (t - t_i) / h_i, h_i = t_i+1 - t_i.
// Before anything else each key's sign is chosen so that consecutive keys have q_i . q_i+1 >= 0
// (the shorter way, Shoemake 1985), or <= 0 with long_way. Every method returns each key itself
// at its own time. Logarithms are of unit quaternions: log q = (theta/2) n, a 3-vector.
//
//   slerp   q_i (q_i^-1 q_i+1)^u: the great arc at constant angular speed. Keys 180 degrees apart
//           (q_i . q_i+1 = 0) have two arcs of equal length; the keys' own signs choose one.
//   nlerp   normalise((1 - u) q_i + u q_i+1): the same arc, faster in the middle of a segment.
//   squad   Shoemake's spherical quadrangle, squad = slerp(slerp(q_i, q_i+1, u),
//           slerp(s_i, s_i+1, u), 2u(1 - u)), with inner points s_i = q_i exp(X_i). For even
//           spacing X_i = -(log(q_i^-1 q_i+1) + log(q_i^-1 q_i-1)) / 4 (Shoemake 1987); for uneven
//           spacing X_i = (h_i L_i-1 - h_i-1 L_i) / (2 (h_i-1 + h_i)), L_i = log(q_i^-1 q_i+1),
//           the one choice that makes the angular velocity continuous in time at q_i (it is then
//           (L_i-1 + L_i) / (h_i-1 + h_i), times 2). End keys have s = q.
//   bezier  Shoemake's quaternion Bezier curves (SIGGRAPH 1985): a_i = Bisect(Double(q_i-1, q_i),
//           q_i+1), b_i = Double(a_i, q_i), both a third of the way from q_i; each segment is
//           the cubic Bezier q_i, a_i, b_i+1, q_i+1 evaluated by de Casteljau's construction with
//           slerp. For uneven spacing the two control points' distances from q_i are scaled by
//           2 h_i / (h_i-1 + h_i) and 2 h_i-1 / (h_i-1 + h_i), so the velocity is continuous in
//           time. End keys aim at the neighbouring control point (a natural end); two keys give
//           slerp.
//   cubic   scipy's RotationSpline: a C2 rotation spline (angular velocity and acceleration
//           continuous). On each segment the rotation is q_i exp(m_i(t)) with m_i a cubic in
//           time (a rotation vector, m_i(t_i) = 0), and the key angular rates solve a
//           block-tridiagonal system with a non-linear term of the acceleration, solved here by
//           Newton's method to the rounding noise, each step a block-tridiagonal solve on
//           overlapping windows of keys, Gauss-Seidel sweeps where it does not converge fast
//           (scipy solves the linear part directly and iterates the non-linear term to 1e-9;
//           the fixed point is the same). End rates are those of the end
//           segments' arcs; two keys give slerp. Writing each cubic about the segment's start
//           makes the curve depend on the direction: reversed keys give a slightly different
//           curve (by up to a few degrees for keys 60 degrees apart).
//   cubic:symmetric
//           The same, but each cubic is written about the segment's midpoint rotation
//           M_i = q_i (q_i^-1 q_i+1)^(1/2), m_i(t_i) = -r_i/2, m_i(t_i+1) = r_i/2: reversing the
//           keys reverses the curve.
//
// Rates (core/rates.hpp), from the curve itself: slerp turns at the constant body rate
// 2 log(q_i^-1 q_i+1) / h_i, with no acceleration; nlerp by the derivatives of m / |m|; squad and
// bezier by jets (core/jet.hpp) carried through the slerps and de Casteljau's construction that
// make them; the cubic as scipy's RotationSpline(t, 1) and (t, 2): W = J(m) m' and
// dW = J(m) m'' + n(m, m'), J the right Jacobian of the rotation vector m.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "core/quaternion.hpp"
#include "core/rates.hpp"

namespace rotconv::core {

// The methods (core/curve.hpp makes a curve of each). ChannelsLinear and ChannelsCubic
// interpolate the numbers of an Euler form, not quaternions (core/channels.hpp): Segment does
// not take them.
enum class Method { Slerp, Nlerp, Squad, Bezier, Cubic, CubicSymmetric, ChannelsLinear, ChannelsCubic };

inline bool channels(Method m) { return m == Method::ChannelsLinear || m == Method::ChannelsCubic; }

// log and exp of unit quaternions (half-angle vectors); log of a quaternion with w < 0 has
// |log| > pi/2 (the rotation the long way round).
Vec3 log(const Quaternion& q);
Quaternion exp(const Vec3& half_angle_vector);

// The great-arc interpolation from a (u = 0) to b (u = 1), as given (no sign flip).
Quaternion slerp(const Quaternion& a, const Quaternion& b, double u);

// A great arc, prepared once so that each point on it costs one sincos and one product:
// a^-1 b = (cos h, n sin h) with h = atan2(|v|, w) (accurate near 0 and near pi alike), and
// slerp(a, b, u) = a (cos uh, n sin uh).
struct Arc {
  Quaternion from;
  Vec3 axis{0, 0, 0};
  double half_angle = 0;

  Arc() = default;
  Arc(const Quaternion& a, const Quaternion& b);
  Quaternion at(double u) const;
};

// One segment (key i to key i+1) of slerp, nlerp, squad or bezier, made from the keys around
// it alone, so that a long sequence can be interpolated from a window of four keys:
// before = q_i-1 (null at the first key), from = q_i, to = q_i+1, after = q_i+2 (null at the
// last key), signs already chosen; h_before, h, h_after the durations of the segments
// i-1, i, i+1 (those of missing keys are not used).
class Segment {
 public:
  Segment() = default;
  Segment(Method method, const Quaternion* before, const Quaternion& from, const Quaternion& to, const Quaternion* after,
          double h_before, double h, double h_after);
  // The rotation at u = (t - t_i) / h_i, 0 < u < 1.
  Quaternion at(double u) const;
  // The same rotation, to the bit, at u in [0, 1], and its rates (core/rates.hpp) up to `order`
  // (the others 0), in radians per time unit: differentiated analytically (jets, core/jet.hpp,
  // through the very operations that make the rotation).
  Quaternion at(double u, RateOrder order, Rates& rates) const;

 private:
  template <int N>
  Quaternion motion(double u, Rates& rates) const;

  Method method_ = Method::Slerp;
  Quaternion from_, to_;
  double inv_h_ = 1;  // 1 / h_i
  std::array<Arc, 3> arcs_;  // slerp: the key arc; squad: the key arc and the inner one; bezier: de Casteljau's first level
};

// The cubic spline's key rates (rad per time unit, body frame): r[k] is the rotation vector of
// q_k^-1 q_k+1 (k < n), times[k] the key times (n + 1 of them), w the n + 1 rates, solved in
// place. centre: 0 is scipy's cubic, 1/2 cubic:symmetric. False if they
// do not settle (large rotations between keys whose time steps differ by orders of magnitude
// can make the iteration diverge): then there is no spline to sample.
[[nodiscard]] bool cubic_rates(std::span<const Vec3> r, std::span<const double> times, std::span<Vec3> w, double centre);

// One cubic segment from its start key q_k (sign chosen), r_k, h_k and the rates at its ends.
struct CubicSegment {
  Quaternion middle;           // the rotation each cubic is written about
  std::array<Vec3, 4> coeffs;  // m(tau) = c0 + c1 tau + c2 tau^2 + c3 tau^3, tau = t - t_k
  CubicSegment() = default;
  CubicSegment(const Quaternion& q, const Vec3& r, double h, const Vec3& w0, const Vec3& w1, double centre);
  Quaternion at(double tau) const;
  // The same rotation and its rates up to `order` (the others 0), radians per time unit.
  Quaternion at(double tau, RateOrder order, Rates& rates) const;
};

}  // namespace rotconv::core
