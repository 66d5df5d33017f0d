// Axis-angle and rotation vectors.
//
// Convention: the rotation by angle theta about the axis n (right-hand rule: counter-clockwise
// looking down the axis towards the origin). The rotation vector is r = theta n. Angles are in
// the AngleUnit given (degrees or radians); results are in radians.
#pragma once

#include <optional>

#include "core/angles.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"

namespace rotconv::core {

struct AxisAngle {
  Vec3 axis;     // unit length
  double angle;  // radians
};

// Rotation about `axis` (any non-zero length) by `angle`. Nothing if the axis is zero, unless
// the angle is zero too (the identity).
std::optional<Quaternion> quaternion_from_axis_angle(const Vec3& axis, double angle, AngleUnit unit);
std::optional<Matrix3> matrix_from_axis_angle(const Vec3& axis, double angle, AngleUnit unit);

// The rotation vector r (its length is the angle, in `unit`).
Quaternion quaternion_from_rotation_vector(const Vec3& r, AngleUnit unit);
Matrix3 matrix_from_rotation_vector(const Vec3& r, AngleUnit unit);

// Axis and angle of a unit quaternion: angle = 2 atan2(|v|, w), which is accurate at 0 and at
// pi alike (acos(w) is not). For w >= 0 the angle is in [0, pi]; a quaternion with w < 0 (kept
// for sign continuity) gives an angle in (pi, 2 pi]. The identity's axis is (1, 0, 0).
AxisAngle to_axis_angle(const Quaternion& q);

// The rotation vector of a unit quaternion, in radians: v * (angle / |v|). No series is needed
// near 0: atan2(s, w) / s is accurate for tiny s.
Vec3 to_rotation_vector(const Quaternion& q);

}  // namespace rotconv::core
