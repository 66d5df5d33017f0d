// Quaternions.
//
// Convention: q = w + x i + y j + z k, stored scalar first. A unit quaternion represents the
// rotation by angle theta about the unit axis n as q = (cos(theta/2), n sin(theta/2)); it
// rotates a vector v (a pure quaternion) actively as v' = q v q^-1 in a right-handed frame.
// q and -q are the same rotation. Products compose like matrices: (q1 q2) v = q1 (q2 v).
#pragma once

#include <optional>

#include "core/vector.hpp"

namespace rotconv::core {

struct Quaternion {
  double w = 1, x = 0, y = 0, z = 0;

  Vec3 vec() const { return {x, y, z}; }
  Quaternion operator-() const { return {-w, -x, -y, -z}; }
  friend bool operator==(const Quaternion&, const Quaternion&) = default;
};

// Hamilton product.
Quaternion operator*(const Quaternion& a, const Quaternion& b);

inline Quaternion conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }

inline double dot(const Quaternion& a, const Quaternion& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

// conj(a) b, the rotation from a to b (a^-1 b for a unit a), computed as
// conj(a) (a + d) with d = b - a for the b of the sign nearer a (the result signed back):
// vector part a.w d.v - d.w a.v - a.v x d.v, scalar part a . b. It is exactly (|a|^2, 0, 0, 0)
// when b = a or b = -a bit for bit (the plain product leaves rounding of its order-1 terms,
// 5.55e-17, in the vector part), and for close rotations the small vector part comes from
// the small d, to its last bits, instead of from the cancellation of order-1 products.
Quaternion conjugate_product(const Quaternion& a, const Quaternion& b);

// Norm without overflow or underflow (components from 1e-320 to 1e300 are fine).
double norm(const Quaternion& q);

// q / |q|, or nothing for the zero quaternion (and where a component is infinite).
std::optional<Quaternion> normalized(const Quaternion& q);

// Inverse of a non-zero quaternion: conj(q) / |q|^2.
Quaternion inverse(const Quaternion& q);

// The sign-canonical representative of q's rotation: w >= 0, and when w == 0 the first
// non-zero of x, y, z is positive. No -0 components.
Quaternion canonical(const Quaternion& q);

// v' = q v q^-1 for a unit quaternion q.
Vec3 rotate(const Quaternion& q, const Vec3& v);

}  // namespace rotconv::core
