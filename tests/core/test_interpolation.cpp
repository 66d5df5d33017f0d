// Interpolation: slerp against scipy's Slerp, and for every method the properties that make it
// fit for animation: keys hit exactly, continuity across interior keys with uneven key times
// (angular velocity; and acceleration for cubic), symmetry under reversal, and a rotation about
// one axis staying on it.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/axis_angle.hpp"
#include "core/frame.hpp"
#include "core/curve.hpp"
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

// ------------------------------------------------------------------------------------- rates

namespace {

Vec3 sub3(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

// World and body rates of the curve by central differences of the curve's own rotations:
// q' = (q(t+e) - q(t-e)) / 2e and q'' = (q(t+e) - 2 q(t) + q(t-e)) / e^2, then rates.hpp's
// formulas. Errors O(e^2), and the rounding of q over e (e^2 for q'').
Rates finite_rates(const Interpolator& f, double t, double e1, double e2) {
  const Quaternion q = f.at(t), back = conjugate(q);
  const Quaternion a = f.at(t - e1), b = f.at(t + e1);
  const Quaternion d1{(b.w - a.w) / (2 * e1), (b.x - a.x) / (2 * e1), (b.y - a.y) / (2 * e1), (b.z - a.z) / (2 * e1)};
  const Quaternion c = f.at(t - e2), d = f.at(t + e2);
  const double k = 1 / (e2 * e2);
  const Quaternion d2{(d.w - 2 * q.w + c.w) * k, (d.x - 2 * q.x + c.x) * k, (d.y - 2 * q.y + c.y) * k,
                      (d.z - 2 * q.z + c.z) * k};
  Rates r;
  r.velocity = scaled((d1 * back).vec(), 2);
  r.body_velocity = scaled((back * d1).vec(), 2);
  r.acceleration = scaled((d2 * back).vec(), 2);
  r.body_acceleration = scaled((back * d2).vec(), 2);
  return r;
}

double norm3(const Vec3& v) { return std::hypot(v[0], v[1], v[2]); }

// |a - b| relative to the larger of |b| and 1 rad per time unit (the rates here are about 0.1
// to 10; slerp's acceleration is 0).
double relative(const Vec3& a, const Vec3& b) { return norm3(sub3(a, b)) / std::max(1.0, norm3(b)); }

}  // namespace

TEST_SUITE("rates") {
  TEST_CASE("every method's rates are its curve's: central differences at random times, uneven keys") {
    std::mt19937_64 rng(31);
    double worst_v[kMethodCount] = {}, worst_a[kMethodCount] = {};
    for (int trial = 0; trial < 8; ++trial) {
      const KeySet s = random_keys(rng, 2 + trial);  // 2 to 9 keys: the end segments too
      for (int mi = 0; mi < kMethodCount; ++mi) {
        const Interpolator f(s.keys, s.times, kMethods[mi], false);
        std::uniform_real_distribution<double> where(0.02, 0.98);
        for (std::size_t k = 0; k + 1 < s.keys.size(); ++k)
          for (int j = 0; j < 5; ++j) {
            const double t = s.times[k] + where(rng) * (s.times[k + 1] - s.times[k]);
            Rates r;
            const Quaternion q = f.at(t, RateOrder::Acceleration, r);
            CHECK(q == f.at(t));  // the same rotation, to the bit
            const Rates d = finite_rates(f, t, 1e-5, 1e-4);
            worst_v[mi] = std::max({worst_v[mi], relative(r.velocity, d.velocity), relative(r.body_velocity, d.body_velocity)});
            worst_a[mi] = std::max({worst_a[mi], relative(r.acceleration, d.acceleration),
                                    relative(r.body_acceleration, d.body_acceleration)});
            // Velocity alone: the same numbers, the acceleration left 0.
            Rates v;
            CHECK(f.at(t, RateOrder::Velocity, v) == q);
            CHECK(v.velocity == r.velocity);
            CHECK(v.acceleration == Vec3{0, 0, 0});
          }
      }
    }
    for (int mi = 0; mi < kMethodCount; ++mi) {
      MESSAGE(std::string(kNames[mi]) << ": rates against central differences, worst relative velocity " << worst_v[mi]
                         << ", acceleration " << worst_a[mi]);
      CHECK(worst_v[mi] < 1e-6);
      CHECK(worst_a[mi] < 1e-3);
    }
  }

  TEST_CASE("body rates are the world ones turned back: W = R^T w, dW = R^T dw") {
    std::mt19937_64 rng(32);
    const KeySet s = random_keys(rng, 6);
    for (Method m : kMethods) {
      const Interpolator f(s.keys, s.times, m, false);
      for (int j = 0; j <= 40; ++j) {
        const double t = s.times.front() + (s.times.back() - s.times.front()) * j / 40;
        Rates r;
        const Quaternion q = f.at(t, RateOrder::Acceleration, r);
        CHECK(relative(rotate(conjugate(q), r.velocity), r.body_velocity) < 1e-13);
        CHECK(relative(rotate(conjugate(q), r.acceleration), r.body_acceleration) < 1e-13);
      }
    }
  }

  TEST_CASE("cubic's body rates are scipy's RotationSpline(t, 1) and (t, 2)") {
    double worst_v = 0, worst_a = 0;
    for (const char* file : {"rates_spline.txt", "spline.txt"})
      for (const KeySet& s : read_sets(file)) {
        const Interpolator f(s.keys, s.times, Method::Cubic, false);
        for (std::size_t k = 0; k < s.query_times.size(); ++k) {
          Rates r;
          f.at(s.query_times[k], RateOrder::Acceleration, r);
          const auto& e = s.derivatives[k];
          worst_v = std::max(worst_v, relative(r.body_velocity, {e[0], e[1], e[2]}));
          worst_a = std::max(worst_a, relative(r.body_acceleration, {e[3], e[4], e[5]}));
        }
      }
    MESSAGE("cubic vs scipy RotationSpline: worst relative body velocity " << worst_v << ", acceleration " << worst_a);
    CHECK(worst_v < 1e-8);
    CHECK(worst_a < 1e-6);
  }

  TEST_CASE("any unit of time: times T t give the same curve and rates w / T (the cubic's iteration too)") {
    // resample --time-unit ns hands the curve nanoseconds: rates of 1e-9 rad per unit, which a
    // change measured against 1 + |w| would stop at its first digits (1e-6 off, measured).
    std::mt19937_64 rng(71);
    std::uniform_real_distribution<double> at(0, 1);
    double worst_q = 0, worst_v = 0, worst_a = 0;
    for (int set = 0; set < 6; ++set) {
      const KeySet s = random_keys(rng, 4 + 3 * set);
      for (const double scale : {1e9, 1e6, 1e3, 1e-3}) {
        std::vector<double> scaled;
        for (double t : s.times) scaled.push_back(t * scale);
        for (const Method m : kMethods) {
          const Interpolator f(s.keys, s.times, m, false), g(s.keys, scaled, m, false);
          for (int k = 0; k < 40; ++k) {
            const double t = s.times.front() + at(rng) * (s.times.back() - s.times.front());
            Rates a, b;
            const Quaternion qa = f.at(t, RateOrder::Acceleration, a);
            const Quaternion qb = g.at(t * scale, RateOrder::Acceleration, b);
            worst_q = std::max(worst_q, rotation_distance(qa, qb));
            const Vec3 v = {b.velocity[0] * scale, b.velocity[1] * scale, b.velocity[2] * scale};
            const double s2 = scale * scale;
            const Vec3 acc = {b.acceleration[0] * s2, b.acceleration[1] * s2, b.acceleration[2] * s2};
            worst_v = std::max(worst_v, relative(v, a.velocity));
            worst_a = std::max(worst_a, relative(acc, a.acceleration));
          }
        }
      }
    }
    MESSAGE("times scaled by 1e9 .. 1e-3: worst rotation " << worst_q << " rad, velocity " << worst_v
                                                          << ", acceleration " << worst_a << " (relative)");
    CHECK(worst_q < 1e-12);
    CHECK(worst_v < 1e-11);
    CHECK(worst_a < 1e-10);
  }

  TEST_CASE("at a key: the segment that starts there, at the last key the one that ends there") {
    std::mt19937_64 rng(33);
    const KeySet s = random_keys(rng, 5);
    for (Method m : kMethods) {
      INFO(std::string(kNames[static_cast<int>(m)]));
      const Interpolator f(s.keys, s.times, m, false);
      for (std::size_t k = 0; k < s.keys.size(); ++k) {
        Rates at, near;
        long key = -2;
        CHECK(f.at(s.times[k], RateOrder::Acceleration, at, &key) == f.at(s.times[k]));
        CHECK(key == static_cast<long>(k));
        const double side = k + 1 < s.keys.size() ? 1 : -1;  // just inside that segment
        f.at(s.times[k] + side * 1e-9, RateOrder::Acceleration, near);
        CHECK(relative(at.velocity, near.velocity) < 1e-7);
        CHECK(relative(at.acceleration, near.acceleration) < 1e-5);
      }
      // Outside (--clamp holds the end key): no motion.
      Rates out;
      f.at(s.times.back() + 1, RateOrder::Acceleration, out);
      CHECK(out.velocity == Vec3{0, 0, 0});
    }
  }

  TEST_CASE("slerp: constant rates on a segment, the keys' arc over its duration") {
    const Quaternion a{1, 0, 0, 0};
    const Quaternion b = *quaternion_from_axis_angle({0, 0, 1}, 90, AngleUnit::Degrees);
    const Interpolator f({a, b}, {1, 3}, Method::Slerp, false);
    for (double t : {1.0, 1.7, 3.0}) {
      Rates r;
      f.at(t, RateOrder::Acceleration, r);
      CHECK(r.velocity[2] == doctest::Approx(std::numbers::pi / 4));  // 90 degrees in 2 s
      CHECK(r.body_velocity[2] == doctest::Approx(std::numbers::pi / 4));
      CHECK(norm3(r.acceleration) == 0);
    }
  }

  TEST_CASE("points that meet: squad of two keys, keys on one arc, held keys give finite rates") {
    const Vec3 axis = {0.48, -0.6, 0.64};
    std::vector<Quaternion> arc, held;
    for (double a : {0.0, 30.0, 60.0, 90.0}) arc.push_back(*quaternion_from_axis_angle(axis, a, AngleUnit::Degrees));
    for (double a : {0.0, 30.0, 30.0, 30.0, 60.0}) held.push_back(*quaternion_from_axis_angle(axis, a, AngleUnit::Degrees));
    const std::vector<double> even = {0, 1, 2, 3}, times = {0, 1, 2, 3, 4};
    for (Method m : kMethods) {
      INFO(std::string(kNames[static_cast<int>(m)]));
      for (const auto& [keys, ts] : {std::pair{arc, even}, std::pair{held, times}}) {
        const Interpolator f(keys, ts, m, false);
        for (int j = 0; j <= 60; ++j) {
          const double t = ts.back() * j / 60;
          Rates r;
          f.at(t, RateOrder::Acceleration, r);
          for (const Vec3& v : {r.velocity, r.body_velocity, r.acceleration, r.body_acceleration})
            CHECK((std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])));
          // About the one axis.
          CHECK(norm3(cross(r.velocity, axis)) < 1e-12);
          if (j % 7 == 3 && std::fabs(t - std::round(t)) > 0.01) {  // away from the keys (at whole times)
            const Rates d = finite_rates(f, t, 1e-5, 1e-4);
            CHECK(relative(r.velocity, d.velocity) < 1e-6);
            CHECK(relative(r.acceleration, d.acceleration) < 1e-3);
          }
        }
      }
    }
  }

  TEST_CASE("frames map the rates as pseudovectors: w -> det(M_w) M_w w, W -> det(M_b) M_b W") {
    std::mt19937_64 rng(34);
    const KeySet s = random_keys(rng, 6);
    // Right-handed to left-handed (Unity's RUF, Unreal's FRU), world and body apart.
    for (const auto& frames : {std::pair{"flu", "unity"}, std::pair{"enu/flu", "unity/unreal"},
                               std::pair{"enu/flu", "ned/frd"}}) {
      const char* in = frames.first;
      const char* out = frames.second;
      INFO(std::string(in) << " -> " << out);
      const FrameChange change = *frame_change(*parse_frame_spec(in), *parse_frame_spec(out));
      std::vector<Quaternion> mapped;
      for (const Quaternion& q : s.keys) mapped.push_back(change.apply(q));
      for (Method m : kMethods) {
        const Interpolator f(s.keys, s.times, m, false), g(mapped, s.times, m, false);
        for (int j = 1; j < 30; ++j) {
          const double t = s.times.front() + (s.times.back() - s.times.front()) * j / 30;
          Rates r, expected;
          f.at(t, RateOrder::Acceleration, r);
          g.at(t, RateOrder::Acceleration, expected);
          const Rates mr = change.apply_to_rates(r);
          CHECK(relative(mr.velocity, expected.velocity) < 1e-12);
          CHECK(relative(mr.body_velocity, expected.body_velocity) < 1e-12);
          CHECK(relative(mr.acceleration, expected.acceleration) < 1e-10);
          CHECK(relative(mr.body_acceleration, expected.body_acceleration) < 1e-10);
        }
      }
    }
  }
  TEST_CASE("the one sampler: streamed through a window of keys it gives the samples it gives holding them all") {
    std::mt19937_64 rng(25);
    for (Method m : {Method::Slerp, Method::Nlerp, Method::Squad, Method::Bezier}) {
      const KeySet s = random_keys(rng, 200);  // past the window's moves (every 64 keys)
      CurveSampler held(m, false, true), window(m, false, true);
      auto key_of = [&](CurveSampler& c, std::size_t k) {
        const Quaternion q = c.curve().sign_key(k > 0 ? &c.key(k - 1).curve.q : nullptr, s.keys[k]);
        const double t = static_cast<double>(k);  // a matrix4's translation: (k, -k, 2k)
        c.push({q, {}, s.times[k]}, Rotation::from_quaternion(q, {t, -t, 2 * t}), {});
      };
      for (std::size_t k = 0; k < s.keys.size(); ++k) key_of(held, k);
      std::size_t next = 0;
      auto segment = [&](std::size_t i) {
        for (double f : {0.0, 0.25, 0.5, 0.999}) {
          const double tau = f * (s.times[i + 1] - s.times[i]);
          const SamplePoint a = window.between(i, tau, RateOrder::None);
          const SamplePoint b = f == 0 ? held.at_key(i, RateOrder::None) : held.between(i, tau, RateOrder::None);
          if (f == 0) {  // at the key: the key as read, from either
            CHECK(window.at_key(i, RateOrder::None).rotation.q() == b.rotation.q());
            CHECK(b.key == static_cast<long>(i));
            continue;
          }
          CHECK(b.key == -1);
          CHECK(a.rotation.q() == b.rotation.q());
          // At that time, held finds the segment (t_i + tau - t_i is tau give or take an ulp).
          const SamplePoint c = held.at(s.times[i] + tau, RateOrder::None);
          CHECK(c.key == -1);
          CHECK(rotation_distance(c.rotation.q(), a.rotation.q()) < 1e-12);
          for (int c = 0; c < 3; ++c) CHECK(a.rotation.translation[c] == b.rotation.translation[c]);
          // The translation moves linearly from key to key.
          CHECK(a.rotation.translation[0] == doctest::Approx(static_cast<double>(i) + tau / (s.times[i + 1] - s.times[i])));
        }
        window.forget_before(i);
      };
      for (std::size_t k = 0; k < s.keys.size(); ++k) {
        key_of(window, k);
        while (next + window.curve().lookahead() < window.size()) segment(next++);
      }
      while (next + 1 < window.size()) segment(next++);
      CHECK(next == s.keys.size() - 1);
      // The last key: the key itself, from either.
      CHECK(window.at_key(next, RateOrder::None).rotation.q() == held.at(s.times.back(), RateOrder::None).rotation.q());
    }
  }
}
