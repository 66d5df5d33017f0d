// Poses: a rotation with a translation, T = (R, t), mapping body points to world points:
// p_world = R p_body + t (shared/CLI.md, "Poses"). The maths of SE(3) that the pose forms and
// the commands use: products, inverse, the relative pose, unit dual quaternions, the
// exponential coordinates (the se(3) logarithm) and screw linear interpolation.
//
// References (shared/REFERENCES.md): Lynch and Park, "Modern Robotics" (2017), ch. 3, and Solà,
// Deray and Atchuthan, "A micro Lie theory for state estimation in robotics" (2018), appendix
// on SE(3), for exp and log; Kavan et al. (2008) and Daniilidis (1999) for dual quaternions.
#pragma once

#include "core/quaternion.hpp"
#include "core/result.hpp"
#include "core/vector.hpp"

namespace rotconv::core {

struct Pose {
  Quaternion r;        // the rotation, unit
  Vec3 t{0, 0, 0};     // the translation
};

// T_a T_b: r = r_a r_b, t = t_a + R_a t_b.
Pose compose(const Pose& a, const Pose& b);
// T^-1 = (R^T, -R^T t).
Pose inverse(const Pose& a);
// T_a^-1 T_b, the pose of b in a's body axes (trajectory evaluation's relative pose).
Pose relative(const Pose& a, const Pose& b);
// R p + t.
Vec3 transform_point(const Pose& a, const Vec3& p);

// A unit dual quaternion real + eps dual, dual = 1/2 (0, t) real.
struct DualQuaternion {
  Quaternion real;
  Quaternion dual{0, 0, 0, 0};
};

// The pose's dual quaternion, its real part with the canonical sign of a quaternion written
// (w >= 0; for w = 0 the first non-zero part positive), the dual part signed alike.
DualQuaternion to_dual_quaternion(const Pose& a);

// The pose of a dual quaternion read: both parts divided by the real part's norm (a zero real
// part is ZeroVector), then |real . dual| must be at most tolerance * max(1, |dual|)
// (NotRotation, limit = tolerance), and t = 2 vec(dual real*).
Result<Pose> from_dual_quaternion(const DualQuaternion& d, double tolerance);

// Exponential coordinates (a twist): the rotation vector omega (radians) and the translation
// part v, with T = exp([omega, v]): R = exp([omega]x), t = V(omega) v,
// V = I + (1 - cos th)/th^2 [omega]x + (th - sin th)/th^3 [omega]x^2 (th = |omega|).
struct Twist {
  Vec3 omega{0, 0, 0};
  Vec3 v{0, 0, 0};
};

Pose exp_twist(const Twist& x);
// The logarithm: omega of the rotation's angle in [0, pi] (the shorter way; at exactly pi the
// rotation vector as to_rotation_vector gives it), v = V(omega)^-1 t with
// V^-1 = I - 1/2 [omega]x + (1 - (th/2) cot(th/2))/th^2 [omega]x^2. Near th = 0 both use
// their Taylor series.
Twist log_pose(const Pose& a);

// Screw linear interpolation: a exp(u log(a^-1 b)), a constant twist from a (u = 0) to b
// (u = 1), the shorter way round.
Pose sclerp(const Pose& a, const Pose& b, double u);

}  // namespace rotconv::core
