// Euler channel curves (--method channels:linear and channels:cubic) and the Euler kinematics
// that give their rates.
//
// Channels. Each of the three numbers of an Euler form is a channel y(t), interpolated through
// its key values y_0..y_n at the key times t_0 < ... < t_n as a number of its own, as animation
// programs do with Euler F-curves: never wrapped, so keys 0, 270, 540 about one axis turn a turn
// and a half. On segment k (t_k <= t <= t_k+1), h_k = t_k+1 - t_k, u = (t - t_k) / h_k:
//
//   linear  y(t) = (1 - u) y_k + u y_k+1
//   cubic   the natural cubic spline (C2, y'' = 0 at both end keys; scipy's
//           CubicSpline(t, y, bc_type="natural")). With the second derivatives M_k = y''(t_k),
//             y(t) = A y_k + B y_k+1 + ((A^3 - A) M_k + (B^3 - B) M_k+1) h_k^2 / 6,  A = 1 - u, B = u,
//           where M_0 = M_n = 0 and, for 0 < k < n (continuity of y'),
//             h_k-1 M_k-1 + 2 (h_k-1 + h_k) M_k + h_k M_k+1 = 6 ((y_k+1 - y_k) / h_k - (y_k - y_k-1) / h_k-1)
//           (Press et al., Numerical Recipes, 3rd ed., 3.3), a strictly diagonally dominant
//           tridiagonal system solved by Thomas' algorithm. Two keys give the line.
//
// Both return each key's values exactly at its own time (u = 0: A = 1, B = 0).
//
// Kinematics. For a sequence with axes a0 a1 a2 and angles t0 t1 t2, write R as the product
// R = R_b0(s0) R_b1(s1) R_b2(s2) in the order the matrices multiply: (b, s) = (a, t) for an
// intrinsic sequence, and the same reversed, (a2, t2), (a1, t1), (a0, t0), for an extrinsic
// one (core/euler.hpp). The world axis of the k-th factor is u_k = P_k e_bk, with P_0 = I,
// P_1 = R_b0(s0), P_2 = R_b0(s0) R_b1(s1). Then, with dots the time derivatives,
//   world angular velocity      w = sum_k s'_k u_k                     (dR/dt R^T = [w]x)
//   world angular acceleration  dw/dt = sum_k s''_k u_k + sum_k s'_k w_k x u_k, w_k = sum_{j<k} s'_j u_j
//                                                                   (du_k/dt = w_k x u_k)
//   body velocity               W = R^T w                              (R^T dR/dt = [W]x)
//   body acceleration           dW/dt = R^T dw/dt                      (the term -W x W is zero)
// valid at every angle, gimbal lock included (where the angle rates that give a velocity are not
// unique, but each set still has its one velocity).
#pragma once

#include <span>
#include <vector>

#include "core/euler.hpp"
#include "core/form.hpp"
#include "core/vector.hpp"

namespace rotconv::core {

// The natural spline's second derivatives M_k of each channel (see above): times and values of
// the n + 1 keys (n >= 1), moments n + 1 values, written. Channels are independent.
void natural_spline_moments(std::span<const double> times, std::span<const Angles3> values, std::span<Angles3> moments);

// A channel curve's value and its first and second derivatives in time at one time.
struct ChannelPoint {
  Angles3 value{}, rate{}, acceleration{};
};

// One segment of the channels, key k to key k + 1: linear without moments (zero moments give
// the line too), cubic with the keys' M_k and M_k+1.
class ChannelSegment {
 public:
  ChannelSegment() = default;
  ChannelSegment(const Angles3& from, const Angles3& to, double h, const Angles3& m_from = {}, const Angles3& m_to = {})
      : from_(from), to_(to), m_from_(m_from), m_to_(m_to), h_(h) {}
  // At tau = t - t_k, 0 <= tau <= h (tau = 0 gives the first key's values exactly).
  ChannelPoint at(double tau) const;

 private:
  Angles3 from_{}, to_{}, m_from_{}, m_to_{};
  double h_ = 1;
};

// World velocity w, body velocity W, world acceleration dw/dt, body acceleration dW/dt, in
// radians per unit of time (and per unit squared); the members of the rates branch's core::Rates.
struct EulerRates {
  Vec3 velocity{}, body_velocity{}, acceleration{}, body_acceleration{};
};

// The rates of R(t) = matrix_from_euler(seq, angles(t)) from the angles (radians, in the order
// of the sequence) and their first and second derivatives in time (radians per unit of time).
EulerRates euler_rates(const EulerSequence& seq, const Angles3& angles, const Angles3& rates, const Angles3& accelerations);

// The rates of channels of an Euler form (its numbers in the form's order, in `unit`, per unit of
// time): euler_rates with the numbers put in the sequence's order and sign (form.angle_number and
// angle_sign: euler:unity lists x y z for the sequence z x y, euler:unreal roll pitch yaw for ZYX's
// yaw, -pitch, -roll) and in radians. The results are in radians per unit of time.
EulerRates channel_rates(const Form& form, const ChannelPoint& channels, AngleUnit unit);

}  // namespace rotconv::core
