#include "core/rodrigues.hpp"

#include <cmath>

namespace rotconv::core {
namespace {

// 1 - |p|^2 within about one rounding of the exact value (for |p| <= 1e150): each square split
// error-free by fma into hi + lo, the seven terms summed by Sum2 (TwoSum with the errors
// gathered; Ogita, Rump and Oishi, SIAM J. Sci. Comput. 26(6), 2005). Near the half turn
// |p| = 1 the plain 1 - p.p would leave w only its absolute accuracy of 1e-16.
double one_minus_norm2(const Vec3& p) {
  double s = 1, err = 0;
  auto add = [&](double t) {
    const double sum = s + t;
    const double bb = sum - s;
    err += (s - (sum - bb)) + (t - bb);
    s = sum;
  };
  for (double c : p) {
    const double hi = c * c;
    const double lo = std::fma(c, c, -hi);
    add(-hi);
    add(-lo);
  }
  return s + err;
}

// Above this |p|, |p|^2 could overflow (three squares of 1e150 are 3e300): the shadow route.
constexpr double kLargeMrp = 1e150;

}  // namespace

Vec3 to_mrp(const Quaternion& q) {
  // Of q and -q, the one with w >= 0: p = v / (1 + |w|), the denominator in [1, 2].
  bool negate = q.w < 0;
  if (q.w == 0) {
    // The half turn: p and -p are both of norm 1; take the canonical quaternion's.
    const double first = q.x != 0 ? q.x : q.y != 0 ? q.y : q.z;
    negate = first < 0;
  }
  const double d = 1 + std::fabs(q.w);
  return negate ? Vec3{-q.x / d, -q.y / d, -q.z / d} : Vec3{q.x / d, q.y / d, q.z / d};
}

Quaternion quaternion_from_mrp(const Vec3& p) {
  const double n = norm(p);
  if (n > kLargeMrp) {
    // Through the shadow's size 1/n, so that |p|^2 never overflows: with u = p/n and r = 1/n,
    // q = (r^2 - 1, 2 r u) / (1 + r^2), and r^2 (below 1e-300) is lost against 1: w = -1.
    const double r = 1 / n;
    const Vec3 u = divided(p, n);
    return {-1, 2 * r * u[0], 2 * r * u[1], 2 * r * u[2]};
  }
  const double den = 1 + dot(p, p);
  return {one_minus_norm2(p) / den, 2 * p[0] / den, 2 * p[1] / den, 2 * p[2] / den};
}

Result<Vec3> to_gibbs(const Quaternion& q) {
  if (q.w == 0) return Error{ErrorKind::Undefined, "a half turn has no Gibbs vector (g = n tan(theta/2) is infinite)"};
  const Vec3 g = divided(q.vec(), q.w);
  if (!std::isfinite(g[0]) || !std::isfinite(g[1]) || !std::isfinite(g[2]))
    return Error{ErrorKind::Undefined, "the rotation is too close to a half turn for a Gibbs vector (beyond 1e308)"};
  return g;
}

Quaternion quaternion_from_gibbs(const Vec3& g) {
  const double n = norm(g);
  if (n > 1) {
    // (1, g) / sqrt(1 + n^2) = (r, g/n) / sqrt(1 + r^2) with r = 1/n: no overflow for any g.
    const double r = 1 / n, d = std::sqrt(1 + r * r);
    const Vec3 u = divided(g, n);
    return {r / d, u[0] / d, u[1] / d, u[2] / d};
  }
  const double d = std::sqrt(1 + dot(g, g));
  return {1 / d, g[0] / d, g[1] / d, g[2] / d};
}

}  // namespace rotconv::core
