// Angular velocity and acceleration of a rotation that moves with time.
//
// Convention: R(t) is a rotation (v' = R v, core/matrix.hpp), orientations mapping body
// coordinates to world ones. In radians per time unit (and per time unit squared):
//
//   world velocity  w:   dR/dt R^T = [w]x          body velocity  W:   R^T dR/dt = [W]x,  W = R^T w
//   world acceleration   dw = dw/dt                 body acceleration   dW = dW/dt = R^T dw
//
// ([a]x b = a x b.) The body acceleration is the world one turned back because
// d(R^T w)/dt = R^T dw/dt + (dR^T/dt) w = R^T dw - R^T [w]x w, and w x w = 0.
// For a unit quaternion curve q(t) (v' = q v q^-1, core/quaternion.hpp), with (0, v) for a pure
// quaternion: (0, w) = 2 q' q^-1, (0, W) = 2 q^-1 q', (0, dw) = 2 q'' q^-1 and
// (0, dW) = 2 q^-1 q'' (the other terms, 2 q' (q')^-1 |q|^2 and its like, are real: they add to
// the scalar part alone, which is 0 for a unit q). q and -q give the same rates.
//
// A change of frames R_out = M_w R M_b^T (core/frame.hpp) maps the rates as the pseudovectors
// they are: w_out = det(M_w) M_w w, W_out = det(M_b) M_b W, and the accelerations alike
// (FrameChange::apply_to_rates).
#pragma once

#include "core/quaternion.hpp"

namespace rotconv::core {

// How many derivatives of a curve are wanted: none, the velocity, or velocity and acceleration.
enum class RateOrder { None = 0, Velocity = 1, Acceleration = 2 };

struct Rates {
  Vec3 velocity{0, 0, 0};           // w, world frame
  Vec3 body_velocity{0, 0, 0};      // W, body frame
  Vec3 acceleration{0, 0, 0};       // dw, world frame
  Vec3 body_acceleration{0, 0, 0};  // dW, body frame
};

// The four from the body ones and the rotation q (unit): w = R W, dw = R dW.
inline Rates rates_from_body(const Quaternion& q, const Vec3& body_velocity, const Vec3& body_acceleration) {
  return {rotate(q, body_velocity), body_velocity, rotate(q, body_acceleration), body_acceleration};
}

}  // namespace rotconv::core
