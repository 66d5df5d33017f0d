// Euler and Tait-Bryan angles: the 12 axis sequences, intrinsic or extrinsic (24 conventions).
//
// A sequence names three axes a0 a1 a2 (x, y or z, no axis equal to the next) and the angles
// t0 t1 t2 go with them in that order:
//   intrinsic (rotating axes; written upper case, "ZYX"):  R = R_a0(t0) R_a1(t1) R_a2(t2)
//   extrinsic (fixed axes; written lower case, "xyz"):     R = R_a2(t2) R_a1(t1) R_a0(t0)
// so intrinsic ZYX (t0, t1, t2) is extrinsic xyz (t2, t1, t0), as in scipy.spatial.transform.
// R_a(t) is the active, right-handed rotation by t about axis a. The transforms3d spelling is
// accepted too: "rzyx" (rotating) = "ZYX", "sxyz" (static) = "xyz".
//
// Tait-Bryan sequences have three different axes (xyz xzy yxz yzx zxy zyx); proper Euler
// sequences repeat the first axis last (xyx xzx yxy yzy zxz zyz).
//
// Canonical ranges of euler_from_matrix (scipy's): t0 and t2 in (-pi, pi]; t1 in [-pi/2, pi/2]
// (Tait-Bryan) or [0, pi] (proper). Gimbal lock is where t1 is at a singular value (+-pi/2, or
// 0 and pi) so that only a combination t0 + s t2 (s = +-1) is determined: it is declared within
// kGimbalLockTolerance of the singularity, and then t2 = 0 (the third angle, in the order
// given, as scipy does) and t1 is exactly singular.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "core/angles.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"
#include "core/result.hpp"

namespace rotconv::core {

using Angles3 = std::array<double, 3>;

// The 12 axis sequences, Tait-Bryan first, in lower case.
inline constexpr const char* kAxisSequences[12] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                                   "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

struct EulerSequence {
  std::array<int, 3> axes{2, 1, 0};  // 0 = x, 1 = y, 2 = z
  bool intrinsic = true;

  bool proper() const { return axes[0] == axes[2]; }
  // "ZYX" for intrinsic, "zyx" for extrinsic.
  std::string name() const;
  friend bool operator==(const EulerSequence&, const EulerSequence&) = default;
};

// "ZYX", "zyx", or the transforms3d "rzyx" / "szyx". Mixed case, letters other than x y z,
// and an axis repeated next to itself are errors that say so.
Result<EulerSequence> parse_euler_sequence(std::string_view text);

// R_axis(t), the active right-handed rotation about x (0), y (1) or z (2) by the angle of t.
Matrix3 elementary_matrix(int axis, const SinCos& t);

Matrix3 matrix_from_euler(const EulerSequence& seq, const Angles3& angles, AngleUnit unit);
Quaternion quaternion_from_euler(const EulerSequence& seq, const Angles3& angles, AngleUnit unit);

struct EulerAngles {
  Angles3 angles{};          // radians, in the canonical ranges
  bool gimbal_lock = false;
  int lock_sign = 1;         // at gimbal lock, only t0 + lock_sign * t2 is determined
};

// Angles of a rotation matrix. The middle angle is atan2 of an entry and the hypot of two
// others (never asin/acos, which lose digits near the singularities); the first angle is an
// atan2 of two entries, and the third is taken from the matrix with the first rotation undone
// (as Eigen's EulerAngles does), so that even near gimbal lock, where the first angle is
// ill-determined, the three angles reproduce the rotation exactly.
EulerAngles euler_from_matrix(const EulerSequence& seq, const Matrix3& m);

// Continuity for sequences (Blender's compatible_eul, Maya's Euler filter): of the angle sets
// equivalent to `current` (2 pi wraps of each angle, and the other solution of the sequence:
// (t0 + pi, pi - t1, t2 + pi) for Tait-Bryan, (t0 + pi, -t1, t2 + pi) for proper), the one
// nearest `previous`. At gimbal lock, where t0 + s t2 is all that is known, the split nearest
// `previous` is taken, so locked samples do not jump. Angles in `unit`, whose full turn is
// then exactly 360 or 2 pi.
Angles3 unwrap_euler(const EulerSequence& seq, const Angles3& current, const EulerAngles& info,
                     const Angles3& previous, AngleUnit unit);

}  // namespace rotconv::core
