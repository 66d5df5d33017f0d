// Poses in SE(3) (core/pose.hpp): exp, log and screw interpolation against 60-digit values of
// the closed formulas (tests/data/pose.txt, made by gen_pose.py), at tiny angles, either side
// of the series' switch, and up to the half turn; products, inverses and dual quaternions by
// their identities.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/pose.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::num;
using rotconv::test::random_quaternion;
using rotconv::test::read_table;

namespace {

struct Numbers {
  const std::vector<std::string>& row;
  std::size_t at;
  double operator[](std::size_t k) const { return num(row[at + k]); }
};

Quaternion quat(const Numbers& n, std::size_t k) { return {n[k], n[k + 1], n[k + 2], n[k + 3]}; }
Vec3 vec(const Numbers& n, std::size_t k) { return {n[k], n[k + 1], n[k + 2]}; }

// The largest difference of two vectors over the larger norm (or 1 below it).
double vec_error(const Vec3& a, const Vec3& b) {
  double e = 0;
  for (int k = 0; k < 3; ++k) e = std::max(e, std::fabs(a[k] - b[k]));
  return e / std::max({1.0, norm(a), norm(b)});
}
// The same for quaternions, either sign.
double quat_error(const Quaternion& a, const Quaternion& b) {
  const double s = dot(a, b) < 0 ? -1 : 1;
  return std::max({std::fabs(a.w - s * b.w), std::fabs(a.x - s * b.x), std::fabs(a.y - s * b.y), std::fabs(a.z - s * b.z)});
}

Pose random_pose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> d(-10, 10);
  return {random_quaternion(rng), {d(rng), d(rng), d(rng)}};
}

}  // namespace

TEST_SUITE("pose") {
  TEST_CASE("exp, log and sclerp against 60-digit closed forms: tiny angles, the series' switch at 0.1, up to pi") {
    const auto rows = read_table("pose.txt");
    double worst_q = 0, worst_t = 0, worst_w = 0, worst_v = 0;
    int exps = 0, logs = 0, sclerps = 0;
    for (const auto& row : rows) {
      const Numbers n{row, 1};
      INFO(row[0] << " " << row[1] << " " << row[2] << " " << row[3] << " " << row[4]);
      if (row[0] == "exp") {
        ++exps;
        const Pose p = exp_twist({vec(n, 0), vec(n, 3)});
        worst_q = std::max(worst_q, quat_error(p.r, quat(n, 6)));
        worst_t = std::max(worst_t, vec_error(p.t, vec(n, 10)));
        CHECK(quat_error(p.r, quat(n, 6)) <= 4e-16);
        CHECK(vec_error(p.t, vec(n, 10)) <= 1e-15);
      } else if (row[0] == "log") {
        ++logs;
        const Twist x = log_pose({quat(n, 0), vec(n, 4)});
        worst_w = std::max(worst_w, vec_error(x.omega, vec(n, 7)));
        worst_v = std::max(worst_v, vec_error(x.v, vec(n, 10)));
        CHECK(vec_error(x.omega, vec(n, 7)) <= 1e-15);
        CHECK(vec_error(x.v, vec(n, 10)) <= 1e-15);
      } else if (row[0] == "sclerp") {
        ++sclerps;
        const double u = n[0];
        const Pose s = sclerp({quat(n, 1), vec(n, 5)}, {quat(n, 8), vec(n, 12)}, u);
        CHECK(quat_error(s.r, quat(n, 15)) <= 1e-15);
        CHECK(vec_error(s.t, vec(n, 19)) <= 4e-15);
      }
    }
    CHECK(exps > 100);
    CHECK(logs > 100);
    CHECK(sclerps > 30);
    MESSAGE("worst: exp q " << worst_q << ", t " << worst_t << "; log omega " << worst_w << ", v " << worst_v);
  }

  TEST_CASE("log inverts exp and exp inverts log; sclerp's ends are its poses") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> d(-1, 1);
    for (int i = 0; i < 2000; ++i) {
      // Angles up to just below pi, and tiny ones.
      const double scale = i % 4 == 0 ? 1e-7 : i % 4 == 1 ? 0.1 : 1.8;
      const Twist x{{scale * d(rng), scale * d(rng), scale * d(rng)}, {5 * d(rng), 5 * d(rng), 5 * d(rng)}};
      const Twist back = log_pose(exp_twist(x));
      CHECK(vec_error(back.omega, x.omega) <= 4e-16);
      CHECK(vec_error(back.v, x.v) <= 4e-15);
      const Pose a = random_pose(rng), b = random_pose(rng);
      const Pose p = exp_twist(log_pose(a));
      CHECK(quat_error(p.r, a.r) <= 1e-15);
      CHECK(vec_error(p.t, a.t) <= 4e-15);
      CHECK(quat_error(sclerp(a, b, 0).r, a.r) <= 1e-15);
      CHECK(vec_error(sclerp(a, b, 0).t, a.t) <= 1e-15);
      CHECK(quat_error(sclerp(a, b, 1).r, b.r) <= 2e-15);
      CHECK(vec_error(sclerp(a, b, 1).t, b.t) <= 1e-14);
    }
  }

  TEST_CASE("compose, inverse and relative by their identities") {
    std::mt19937_64 rng(8);
    for (int i = 0; i < 1000; ++i) {
      const Pose a = random_pose(rng), b = random_pose(rng), c = random_pose(rng);
      const Vec3 p{1.5, -2, 0.25};
      // (a b) p = a (b p); a^-1 a = I; relative(a, b) = a^-1 b; a relative(a, b) = b.
      CHECK(vec_error(transform_point(compose(a, b), p), transform_point(a, transform_point(b, p))) <= 4e-15);
      const Pose e = compose(inverse(a), a);
      CHECK(quat_error(e.r, Quaternion{}) <= 1e-15);  // w = |q|^2 of a q unit to rounding
      CHECK(vec_error(e.t, {0, 0, 0}) <= 4e-15);
      const Pose r = relative(a, b), ab = compose(inverse(a), b);
      CHECK(quat_error(r.r, ab.r) <= 4e-16);
      CHECK(vec_error(r.t, ab.t) <= 4e-15);
      CHECK(vec_error(compose(a, r).t, b.t) <= 4e-15);
      // Associativity.
      CHECK(vec_error(compose(compose(a, b), c).t, compose(a, compose(b, c)).t) <= 1e-14);
    }
  }

  TEST_CASE("dual quaternions: dual = 1/2 (0, t) r, real w >= 0, and back") {
    std::mt19937_64 rng(9);
    for (int i = 0; i < 1000; ++i) {
      const Pose a = random_pose(rng);
      const DualQuaternion d = to_dual_quaternion(a);
      CHECK(d.real.w >= 0);
      CHECK(std::fabs(dot(d.real, d.dual)) <= 1e-15 * norm(a.t));
      // The same pose after scaling both parts (a dual quaternion read is normalized).
      const DualQuaternion twice{{2 * d.real.w, 2 * d.real.x, 2 * d.real.y, 2 * d.real.z},
                                 {2 * d.dual.w, 2 * d.dual.x, 2 * d.dual.y, 2 * d.dual.z}};
      const auto back = from_dual_quaternion(twice, 1e-6);
      REQUIRE(back);
      CHECK(quat_error(back->r, a.r) <= 4e-16);
      CHECK(vec_error(back->t, a.t) <= 4e-15);
    }
    // Known: a quarter turn about z, then 1 2 3: real (c, 0, 0, c), dual 1/2 (0, t) r with
    // (0, t) r = (-t . v_r, w_r t + t x v_r) = (-3c, c (1, 2, 3) + (2c, -c, 0)) = c (-3, 3, 1, 3).
    const double c = std::sqrt(0.5);
    const DualQuaternion k = to_dual_quaternion({{c, 0, 0, c}, {1, 2, 3}});
    CHECK(k.dual.w == doctest::Approx(-1.5 * c).epsilon(1e-15));
    CHECK(k.dual.x == doctest::Approx(1.5 * c).epsilon(1e-15));
    CHECK(k.dual.y == doctest::Approx(0.5 * c).epsilon(1e-15));
    CHECK(k.dual.z == doctest::Approx(1.5 * c).epsilon(1e-15));
    // A negative real w flips both parts; the pose is the same.
    const DualQuaternion neg = to_dual_quaternion({{-c, 0, 0, -c}, {1, 2, 3}});
    CHECK(neg.real.w > 0);
    CHECK(neg.dual.x == doctest::Approx(k.dual.x));
  }

  TEST_CASE("bad dual quaternions: a zero real part, parts not orthogonal, not finite") {
    const auto zero = from_dual_quaternion({{0, 0, 0, 0}, {0, 1, 0, 0}}, 1e-6);
    REQUIRE(!zero);
    CHECK(zero.error().kind == ErrorKind::ZeroVector);
    const auto skew = from_dual_quaternion({{1, 0, 0, 0}, {0.5, 0, 0, 0}}, 1e-6);
    REQUIRE(!skew);
    CHECK(skew.error().kind == ErrorKind::NotRotation);
    CHECK(skew.error().limit == 1e-6);
    // Within the tolerance: accepted.
    CHECK(from_dual_quaternion({{1, 0, 0, 0}, {1e-7, 1, 0, 0}}, 1e-6));
    const auto inf = from_dual_quaternion({{INFINITY, 0, 0, 0}, {0, 0, 0, 0}}, 1e-6);
    REQUIRE(!inf);
    CHECK(inf.error().kind == ErrorKind::NotFinite);
  }
}
