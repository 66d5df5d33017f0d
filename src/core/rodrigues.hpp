// Rodrigues parameters: modified (MRP) and classical (Gibbs vector).
//
// Convention: for the rotation by theta about the unit axis n, q = (w, v) = (cos(theta/2),
// n sin(theta/2)) (core/quaternion.hpp),
//
//     MRP     p = n tan(theta/4) = v / (1 + w)
//     Gibbs   g = n tan(theta/2) = v / w
//
// (Shuster, "A survey of attitude representations", J. Astronautical Sciences 41(4), 1993,
// sections 7 and 8; scipy's from_mrp/as_mrp.) q and -q give the MRPs p and its shadow
// -p/|p|^2, the same rotation; the one written is that of the quaternion with w >= 0, so that
// |p| <= 1 and theta <= 180 degrees, as scipy's as_mrp. A Gibbs vector is the same for q and -q
// and grows without bound towards the half turn, which has none.
#pragma once

#include "core/quaternion.hpp"
#include "core/result.hpp"

namespace rotconv::core {

// The MRPs of a unit quaternion, |p| <= 1: p = v / (1 + |w|) with v's sign flipped when w < 0
// (no cancellation anywhere: each component to about 2 ulps, tiny angles included). At the
// half turn (w = 0) both p and -p have norm 1: the one whose first non-zero component is
// positive, that of the canonical quaternion.
Vec3 to_mrp(const Quaternion& q);

// The unit quaternion of MRPs p of any finite size (a shadow set, |p| > 1, included):
// q = (1 - |p|^2, 2 p) / (1 + |p|^2), so w >= 0 exactly when |p| <= 1 (not canonicalised).
// 1 - |p|^2 is summed error-free, so w keeps its relative accuracy at the half turn |p| = 1
// (1 ulp; scipy's w is good to 1e-16 absolute only there); each component to 3 ulps. p beyond
// 1e150 (whose square would overflow) go through the shadow, up to 1e308.
Quaternion quaternion_from_mrp(const Vec3& p);

// The Gibbs vector of a unit quaternion, g = v / w (each component correctly rounded), or an
// error for a half turn (w = 0) or a quotient beyond the doubles.
Result<Vec3> to_gibbs(const Quaternion& q);

// The unit quaternion (1, g) / sqrt(1 + |g|^2), w > 0, of a finite Gibbs vector of any size.
Quaternion quaternion_from_gibbs(const Vec3& g);

}  // namespace rotconv::core
