#include "core/pose.hpp"

#include <cmath>

#include "core/axis_angle.hpp"

namespace rotconv::core {

namespace {

// sin(x) / x, 1 at 0 (accurate for tiny x as it stands: sin x is, to its last bit).
double sinc(double x) { return x == 0 ? 1 : std::sin(x) / x; }

// Below this angle the coefficients with a cancellation come from their Taylor series (their
// next term is below 1e-19 of the first there); above it the closed forms lose at most
// eps / th^2 of a coefficient whose term is th^2 times smaller than the leading one: eps of the
// result.
constexpr double kSeriesBelow = 0.1;

// (th - sin th) / th^3 = 1/6 - th^2/120 + th^4/5040 - ...
double v_coefficient(double th) {
  if (th < kSeriesBelow) {
    const double s = th * th;
    return 1.0 / 6 - s * (1.0 / 120 - s * (1.0 / 5040 - s * (1.0 / 362880 - s * (1.0 / 39916800 - s / 6227020800.0))));
  }
  return (th - std::sin(th)) / (th * th * th);
}

// (1 - (th/2) cot(th/2)) / th^2 = 1/12 + th^2/720 + th^4/30240 + th^6/1209600 + th^8/47900160
// + 691 th^10/1307674368000 + ... (from x cot x = sum (-1)^n B_2n (2x)^2n / (2n)!).
double inverse_v_coefficient(double th) {
  if (th < kSeriesBelow) {
    const double s = th * th;
    return 1.0 / 12 +
           s * (1.0 / 720 + s * (1.0 / 30240 + s * (1.0 / 1209600 + s * (1.0 / 47900160 + s * (691.0 / 1307674368000.0)))));
  }
  const double half = th / 2;
  return (1 - half * std::cos(half) / std::sin(half)) / (th * th);
}

Quaternion times(const Quaternion& q, double s) { return {q.w * s, q.x * s, q.y * s, q.z * s}; }

}  // namespace

Pose compose(const Pose& a, const Pose& b) { return {a.r * b.r, add(a.t, rotate(a.r, b.t))}; }

Pose inverse(const Pose& a) {
  const Quaternion c = conjugate(a.r);
  const Vec3 t = rotate(c, a.t);
  return {c, {-t[0], -t[1], -t[2]}};
}

Pose relative(const Pose& a, const Pose& b) {
  return {conjugate_product(a.r, b.r), rotate(conjugate(a.r), sub(b.t, a.t))};
}

Vec3 transform_point(const Pose& a, const Vec3& p) { return add(rotate(a.r, p), a.t); }

DualQuaternion to_dual_quaternion(const Pose& a) {
  const Quaternion real = canonical(a.r);
  const Quaternion dual = times(Quaternion{0, a.t[0], a.t[1], a.t[2]} * real, 0.5);
  return {real, {dual.w + 0.0, dual.x + 0.0, dual.y + 0.0, dual.z + 0.0}};
}

Result<Pose> from_dual_quaternion(const DualQuaternion& d, double tolerance) {
  const double n = norm(d.real);
  if (!std::isfinite(n)) return Error{ErrorKind::NotFinite, "a dual quaternion's real part is not finite"};
  if (n == 0) return Error{ErrorKind::ZeroVector, "a dual quaternion's real part is zero: it gives no rotation"};
  const Quaternion real{d.real.w / n, d.real.x / n, d.real.y / n, d.real.z / n};
  const Quaternion dual{d.dual.w / n, d.dual.x / n, d.dual.y / n, d.dual.z / n};
  const double along = std::fabs(dot(real, dual));
  if (!(along <= tolerance * std::fmax(1.0, norm(dual)))) {
    Error e{ErrorKind::NotRotation,
            "a dual quaternion's parts are not orthogonal (|real . dual| = " + message_number(along) +
                " after normalizing): it is not a rigid motion"};
    e.limit = tolerance;
    return e;
  }
  const Quaternion t = dual * conjugate(real);
  return Pose{real, {2 * t.x, 2 * t.y, 2 * t.z}};
}

Pose exp_twist(const Twist& x) {
  const double th = norm(x.omega);
  const double half_sinc = sinc(th / 2);
  const double a = 0.5 * half_sinc * half_sinc;  // (1 - cos th) / th^2, without the cancellation
  const double b = v_coefficient(th);
  const Vec3 wv = cross(x.omega, x.v);
  const Vec3 wwv = cross(x.omega, wv);
  const Vec3 t = {x.v[0] + a * wv[0] + b * wwv[0], x.v[1] + a * wv[1] + b * wwv[1], x.v[2] + a * wv[2] + b * wwv[2]};
  return {quaternion_from_rotation_vector(x.omega, AngleUnit::Radians), t};
}

Twist log_pose(const Pose& a) {
  const Vec3 omega = to_rotation_vector(canonical(a.r));
  const double th = norm(omega);
  const double c = inverse_v_coefficient(th);
  const Vec3 wt = cross(omega, a.t);
  const Vec3 wwt = cross(omega, wt);
  return {omega,
          {a.t[0] - 0.5 * wt[0] + c * wwt[0], a.t[1] - 0.5 * wt[1] + c * wwt[1], a.t[2] - 0.5 * wt[2] + c * wwt[2]}};
}

Pose sclerp(const Pose& a, const Pose& b, double u) {
  const Twist x = log_pose(relative(a, b));
  return compose(a, exp_twist({scaled(x.omega, u), scaled(x.v, u)}));
}

}  // namespace rotconv::core
