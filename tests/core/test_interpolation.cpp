// Interpolation: slerp against scipy's Slerp, and for every method the properties that make it
// fit for animation: keys hit exactly, continuity across interior keys with uneven key times
// (angular velocity; and acceleration for cubic), symmetry under reversal, and a rotation about
// one axis staying on it.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/axis_angle.hpp"
#include "core/interpolation.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::num;
using rotconv::test::rotation_distance;

namespace {

struct KeySet {
  std::vector<Quaternion> keys;
  std::vector<double> times;
  std::vector<double> query_times;
  std::vector<Quaternion> expected;
  std::vector<std::array<double, 6>> derivatives;  // spline.txt: rate and acceleration
};

std::vector<KeySet> read_sets(const std::string& name) {
  const auto rows = rotconv::test::read_table(name);
  std::vector<KeySet> sets;
  std::size_t i = 0;
  while (i < rows.size()) {
    KeySet s;
    REQUIRE(rows[i][0] == "keys");
    const std::size_t n = std::stoul(rows[i][1]);
    for (std::size_t k = 0; k < n; ++k) {
      const auto& r = rows[i + 1 + k];
      s.times.push_back(num(r[0]));
      s.keys.push_back({num(r[1]), num(r[2]), num(r[3]), num(r[4])});
    }
    i += n + 1;
    REQUIRE(rows[i][0] == "queries");
    const std::size_t m = std::stoul(rows[i][1]);
    for (std::size_t k = 0; k < m; ++k) {
      const auto& r = rows[i + 1 + k];
      s.query_times.push_back(num(r[0]));
      s.expected.push_back({num(r[1]), num(r[2]), num(r[3]), num(r[4])});
      if (r.size() >= 11) s.derivatives.push_back({num(r[5]), num(r[6]), num(r[7]), num(r[8]), num(r[9]), num(r[10])});
    }
    i += m + 1;
    sets.push_back(s);
  }
  return sets;
}

// Random keys: a walk of 20 to 80 degree steps, with uneven times and some signs flipped.
KeySet random_keys(std::mt19937_64& rng, int n) {
  KeySet s;
  std::uniform_real_distribution<double> dt(0.2, 2.5), step(20, 80);
  std::normal_distribution<double> g;
  Quaternion q = rotconv::test::random_quaternion(rng);
  double t = dt(rng);
  for (int k = 0; k < n; ++k) {
    s.keys.push_back(k % 3 == 2 ? -q : q);
    s.times.push_back(t);
    Vec3 axis = {g(rng), g(rng), g(rng)};
    q = q * *quaternion_from_axis_angle(axis, step(rng), AngleUnit::Degrees);
    t += dt(rng);
  }
  return s;
}

// Body angular velocity by a central difference: 2 log(q(t-e)^-1 q(t+e)) / (2e).
Vec3 velocity(const Interpolator& f, double t, double e) {
  const Vec3 l = log(conjugate(f.at(t - e)) * f.at(t + e));
  return {l[0] / e, l[1] / e, l[2] / e};
}

// One-sided velocity at t (side +1: from the right, -1: from the left), by Richardson
// extrapolation of 2 log(q(t)^-1 q(t + side e)) / e, so that the result is the derivative of
// that side's segment at the key (error O(e^2)).
Vec3 one_sided_velocity(const Interpolator& f, double t, int side, double e) {
  auto d = [&](double h) {
    const Vec3 l = log(conjugate(f.at(t)) * f.at(t + side * h));
    return Vec3{2 * l[0] / (side * h), 2 * l[1] / (side * h), 2 * l[2] / (side * h)};
  };
  const Vec3 a = d(e), b = d(e / 2);
  return {2 * b[0] - a[0], 2 * b[1] - a[1], 2 * b[2] - a[2]};
}

// One-sided angular acceleration at t, from velocities on that side (three-point formula).
Vec3 one_sided_acceleration(const Interpolator& f, double t, int side, double e) {
  const Vec3 v0 = one_sided_velocity(f, t, side, 1e-6);
  const Vec3 v1 = velocity(f, t + side * e, 1e-6), v2 = velocity(f, t + 2 * side * e, 1e-6);
  Vec3 a;
  for (int i = 0; i < 3; ++i) a[i] = side * (-3 * v0[i] + 4 * v1[i] - v2[i]) / (2 * e);
  return a;
}

double vdist(const Vec3& a, const Vec3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

const Method kMethods[] = {Method::Slerp, Method::Nlerp, Method::Squad, Method::Bezier, Method::Cubic,
                           Method::CubicSymmetric};
const char* const kNames[] = {"slerp", "nlerp", "squad", "bezier", "cubic", "cubic:symmetric"};
constexpr int kMethodCount = 6;

}  // namespace

TEST_SUITE("interpolation") {
  TEST_CASE("slerp agrees with scipy's Slerp on uneven keys, signs flipped and 179 degrees apart") {
    double worst = 0;
    for (const KeySet& s : read_sets("slerp.txt")) {
      const Interpolator f(s.keys, s.times, Method::Slerp, false);
      for (std::size_t k = 0; k < s.query_times.size(); ++k)
        worst = std::max(worst, rotation_distance(f.at(s.query_times[k]), s.expected[k]));
    }
    CHECK(worst < 2e-15);
    MESSAGE("slerp vs scipy Slerp: worst " << worst << " rad");
  }

  TEST_CASE("cubic is scipy's RotationSpline (scipy stops its iteration at 1e-9)") {
    double worst = 0, worst_symmetric = 0;
    for (const KeySet& s : read_sets("spline.txt")) {
      const Interpolator f(s.keys, s.times, Method::Cubic, false);
      const Interpolator g(s.keys, s.times, Method::CubicSymmetric, false);
      for (std::size_t k = 0; k < s.query_times.size(); ++k) {
        worst = std::max(worst, rotation_distance(f.at(s.query_times[k]), s.expected[k]));
        worst_symmetric = std::max(worst_symmetric, rotation_distance(g.at(s.query_times[k]), s.expected[k]));
      }
    }
    CHECK(worst < 1e-9);   // scipy's own stopping point
    CHECK(worst < 1e-11);  // measured 3.6e-12: both iterate to about the same rates
    // cubic:symmetric is another curve through the same keys with the same end rates: near
    // scipy's (measured 0.036 rad on these keys 20 to 80 degrees apart), but not the same.
    CHECK(worst_symmetric > 1e-4);
    CHECK(worst_symmetric < 0.1);
    MESSAGE("cubic vs scipy RotationSpline: worst " << worst << " rad; cubic:symmetric differs by up to "
                                                    << worst_symmetric << " rad");
  }

  TEST_CASE("every method returns each key exactly at its own time") {
    std::mt19937_64 rng(21);
    const KeySet s = random_keys(rng, 7);
    for (Method m : kMethods) {
      const Interpolator f(s.keys, s.times, m, false);
      for (std::size_t k = 0; k < s.keys.size(); ++k) {
        long key = -2;
        const Quaternion q = f.at(s.times[k], &key);
        CHECK(key == static_cast<long>(k));
        CHECK(rotation_distance(q, s.keys[k]) == 0);
      }
      long key = -2;
      f.at((s.times[1] + s.times[2]) / 2, &key);
      CHECK(key == -1);
    }
  }

  TEST_CASE("continuity across interior keys with uneven times (finite differences)") {
    std::mt19937_64 rng(22);
    double worst_jump[kMethodCount] = {};
    double worst_accel_jump = 0;
    for (int trial = 0; trial < 10; ++trial) {
      const KeySet s = random_keys(rng, 6);
      for (int mi = 0; mi < kMethodCount; ++mi) {
        const Interpolator f(s.keys, s.times, kMethods[mi], false);
        for (std::size_t k = 1; k + 1 < s.keys.size(); ++k) {
          const double t = s.times[k];
          const Vec3 before = one_sided_velocity(f, t, -1, 1e-5), after = one_sided_velocity(f, t, +1, 1e-5);
          const double scale = std::max(1.0, std::hypot(after[0], after[1], after[2]));
          worst_jump[mi] = std::max(worst_jump[mi], vdist(before, after) / scale);
          if (kMethods[mi] == Method::Cubic || kMethods[mi] == Method::CubicSymmetric) {
            const Vec3 a0 = one_sided_acceleration(f, t, -1, 1e-3), a1 = one_sided_acceleration(f, t, +1, 1e-3);
            worst_accel_jump = std::max(worst_accel_jump, vdist(a0, a1) / std::max(1.0, std::hypot(a1[0], a1[1], a1[2])));
          }
        }
      }
    }
    for (int mi = 0; mi < kMethodCount; ++mi)
      MESSAGE(std::string(kNames[mi]) << ": largest relative jump of angular velocity at keys " << worst_jump[mi]);
    MESSAGE("cubic: largest relative jump of angular acceleration at keys " << worst_accel_jump);
    // slerp and nlerp turn at the keys; the others are smooth there.
    CHECK(worst_jump[0] > 0.1);
    CHECK(worst_jump[1] > 0.1);
    CHECK(worst_jump[2] < 1e-6);
    CHECK(worst_jump[3] < 1e-6);
    CHECK(worst_jump[4] < 1e-6);
    CHECK(worst_jump[5] < 1e-6);
    CHECK(worst_accel_jump < 1e-4);
  }

  TEST_CASE("cubic's acceleration really is continuous: a control without the solve is not") {
    // The same check on slerp finds a jump in velocity; on squad one in acceleration.
    std::mt19937_64 rng(23);
    const KeySet s = random_keys(rng, 5);
    const Interpolator squad(s.keys, s.times, Method::Squad, false);
    const double t = s.times[2];
    const Vec3 a0 = one_sided_acceleration(squad, t, -1, 1e-3), a1 = one_sided_acceleration(squad, t, +1, 1e-3);
    CHECK(vdist(a0, a1) > 0.05);
  }

  TEST_CASE("reversing the keys reverses the curve (all but scipy's cubic, which is measured)") {
    std::mt19937_64 rng(24);
    double scipy_asymmetry = 0;
    for (int trial = 0; trial < 5; ++trial) {
      const KeySet s = random_keys(rng, 6);
      KeySet r;
      for (std::size_t k = s.keys.size(); k-- > 0;) {
        r.keys.push_back(s.keys[k]);
        r.times.push_back(-s.times[k]);
      }
      for (int mi = 0; mi < kMethodCount; ++mi) {
        const Interpolator f(s.keys, s.times, kMethods[mi], false);
        const Interpolator g(r.keys, r.times, kMethods[mi], false);
        double worst = 0;
        for (int j = 0; j <= 200; ++j) {
          const double t = s.times.front() + (s.times.back() - s.times.front()) * j / 200;
          worst = std::max(worst, rotation_distance(f.at(t), g.at(-t)));
        }
        INFO(std::string(kNames[mi]));
        if (kMethods[mi] == Method::Cubic) {
          scipy_asymmetry = std::max(scipy_asymmetry, worst);
        } else {
          CHECK(worst < 1e-12);
        }
      }
    }
    CHECK(scipy_asymmetry > 1e-4);  // the reason cubic:symmetric exists
    MESSAGE("cubic (scipy's): reversed keys give a curve up to " << scipy_asymmetry << " rad away");
  }

  TEST_CASE("a rotation about one axis stays on that axis") {
    const Vec3 axis = {0.48, -0.6, 0.64};
    const double angles[] = {0, 40, 55, 170, 200, 215};
    const double times[] = {0, 0.3, 1.9, 2.2, 4, 4.5};
    std::vector<Quaternion> keys;
    for (double a : angles) keys.push_back(*quaternion_from_axis_angle(axis, a, AngleUnit::Degrees));
    for (int mi = 0; mi < kMethodCount; ++mi) {
      const Interpolator f(keys, std::vector<double>(times, times + 6), kMethods[mi], false);
      double worst = 0;
      for (int j = 0; j <= 300; ++j) {
        const Quaternion q = f.at(4.5 * j / 300);
        const Vec3 v = q.vec();
        const Vec3 off = cross(v, axis);
        worst = std::max(worst, std::hypot(off[0], off[1], off[2]));
      }
      INFO(std::string(kNames[mi]));
      CHECK(worst < 1e-14);
    }
  }

  TEST_CASE("two keys: every method is the great arc, nlerp only re-timed") {
    const std::vector<Quaternion> keys = {{1, 0, 0, 0}, *quaternion_from_axis_angle({1, 2, 3}, 100, AngleUnit::Degrees)};
    const std::vector<double> times = {0, 2};
    const Interpolator slerp_f(keys, times, Method::Slerp, false);
    for (Method m : {Method::Squad, Method::Bezier, Method::Cubic}) {
      const Interpolator f(keys, times, m, false);
      for (double t = 0; t <= 2; t += 0.125) CHECK(rotation_distance(f.at(t), slerp_f.at(t)) < 1e-14);
    }
    const Interpolator n(keys, times, Method::Nlerp, false);
    const Quaternion mid = n.at(1);
    CHECK(rotation_distance(mid, slerp_f.at(1)) < 1e-15);  // symmetric, so the middle agrees
    CHECK(rotation_distance(n.at(0.5), slerp_f.at(0.5)) > 1e-3);
  }

  TEST_CASE("shorter way by default, the long way on request; nearly equal keys are safe") {
    const Quaternion a{1, 0, 0, 0};
    const Quaternion b = -*quaternion_from_axis_angle({0, 0, 1}, 90, AngleUnit::Degrees);  // given as -q
    const Interpolator shorter({a, b}, {0, 1}, Method::Slerp, false);
    const Interpolator longer({a, b}, {0, 1}, Method::Slerp, true);
    const AxisAngle s = to_axis_angle(canonical(shorter.at(0.5)));
    CHECK(s.angle == doctest::Approx(std::numbers::pi / 4));
    const AxisAngle l = to_axis_angle(canonical(longer.at(0.5)));
    CHECK(l.angle == doctest::Approx(3 * std::numbers::pi / 4));
    const Quaternion c = *quaternion_from_axis_angle({0, 1, 0}, 1e-14, AngleUnit::Radians);
    const Interpolator tiny({a, c}, {0, 1}, Method::Slerp, false);
    const Quaternion half = tiny.at(0.5);
    CHECK(std::fabs(half.y - 2.5e-15) < 1e-28);
  }
}
