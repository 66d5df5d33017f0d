// Quaternions, matrices, axis-angle and rotation vectors.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/axis_angle.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::rotation_distance;

TEST_SUITE("quaternion_matrix") {
  TEST_CASE("rotation of a vector as q v q^-1 agrees with the matrix") {
    std::mt19937_64 rng(1);
    for (int n = 0; n < 200; ++n) {
      const Quaternion q = rotconv::test::random_quaternion(rng);
      const Vec3 v = {0.3, -1.2, 2.5};
      const Vec3 a = rotate(q, v);
      const Vec3 b = to_matrix(q) * v;
      // The pure quaternion product, spelled out.
      const Quaternion p = q * Quaternion{0, v[0], v[1], v[2]} * inverse(q);
      for (int i = 0; i < 3; ++i) {
        CHECK(std::fabs(a[i] - b[i]) < 4e-15);
        CHECK(std::fabs(a[i] - (i == 0 ? p.x : i == 1 ? p.y : p.z)) < 4e-15);
      }
      CHECK(std::fabs(p.w) < 1e-15);
    }
  }

  TEST_CASE("a^-1 b from b - a: exact for b = +-a, accurate for close rotations") {
    std::mt19937_64 rng(20);
    std::normal_distribution<double> normal;
    double worst_new = 0, worst_plain = 0;
    for (int n = 0; n < 2000; ++n) {
      const Quaternion a = rotconv::test::random_quaternion(rng);
      // The identity bit for bit (the plain product leaves 5.55e-17 and the like).
      const Quaternion same = conjugate_product(a, a);
      CHECK(same.x == 0);
      CHECK(same.y == 0);
      CHECK(same.z == 0);
      CHECK(*normalized(same) == Quaternion{1, 0, 0, 0});
      const Quaternion opposite = conjugate_product(a, -a);
      CHECK((opposite.x == 0 && opposite.y == 0 && opposite.z == 0));
      CHECK(transpose_product(to_matrix(a), to_matrix(a)) == kIdentity3);
      // b a tiny turn from a (the doubles of b are the data): the vector part against the same
      // product in __float128 (113-bit mantissa: exact enough at 1e-11 of order-1 terms, which
      // long double is not), relative to its own size.
      const double angle = std::pow(10.0, -4 - n % 8);  // 1e-4 to 1e-11 rad
      const Vec3 axis = *unit(Vec3{normal(rng), normal(rng), normal(rng)});
      const Quaternion turn{std::cos(angle / 2), axis[0] * std::sin(angle / 2), axis[1] * std::sin(angle / 2),
                            axis[2] * std::sin(angle / 2)};
      const Quaternion b = (n % 2 ? a : -a) * turn;  // either sign
      using Q = __float128;
      const Q aw = a.w, ax = a.x, ay = a.y, az = a.z, bw = b.w, bx = b.x, by = b.y, bz = b.z;
      const Q ref[3] = {aw * bx - ax * bw - ay * bz + az * by, aw * by + ax * bz - ay * bw - az * bx,
                        aw * bz - ax * by + ay * bx - az * bw};
      const double size = std::sqrt(static_cast<double>(ref[0] * ref[0] + ref[1] * ref[1] + ref[2] * ref[2]));
      const Quaternion d = conjugate_product(a, b), p = conjugate(a) * b;
      const double got[3] = {d.x, d.y, d.z}, plain[3] = {p.x, p.y, p.z};
      for (int i = 0; i < 3; ++i) {
        const double e_new = static_cast<double>(got[i] - ref[i]), e_plain = static_cast<double>(plain[i] - ref[i]);
        worst_new = std::max(worst_new, std::fabs(e_new) / size);
        worst_plain = std::max(worst_plain, std::fabs(e_plain) / size);
      }
      CHECK(std::fabs(d.w - static_cast<double>(aw * bw + ax * bx + ay * by + az * bz)) < 3e-16);
    }
    MESSAGE("relative error of a^-1 b's vector part: from b - a ", worst_new, ", plain product ", worst_plain);
    CHECK(worst_new < 1e-14);
    CHECK(worst_plain > 1e-8);  // what the plain product loses at 1e-11 rad (this test can tell)
  }

  TEST_CASE("products compose like matrices") {
    std::mt19937_64 rng(2);
    for (int n = 0; n < 100; ++n) {
      const Quaternion a = rotconv::test::random_quaternion(rng), b = rotconv::test::random_quaternion(rng);
      CHECK(rotconv::test::max_abs_diff(to_matrix(a * b), to_matrix(a) * to_matrix(b)) < 4e-15);
    }
  }

  TEST_CASE("normalisation survives tiny, subnormal and huge quaternions") {
    for (double s : {1e-300, 5e-324, 1e300, 1.0}) {
      const auto q = normalized({s, s, 0, -s});
      REQUIRE(q);
      CHECK(std::fabs(norm(*q) - 1) < 1e-15);
      CHECK(q->w == -q->z);
    }
    CHECK_FALSE(normalized({0, 0, 0, 0}));
    CHECK_FALSE(normalized({0, INFINITY, 0, 0}));
  }

  TEST_CASE("canonical sign: w >= 0, else the first non-zero of x, y, z positive; never -0") {
    CHECK(canonical({-1, 0, 0, 0}) == Quaternion{1, 0, 0, 0});
    CHECK(canonical({0, -1, 0, 0}) == Quaternion{0, 1, 0, 0});
    CHECK(canonical({0, 0, -0.6, 0.8}) == Quaternion{0, 0, 0.6, -0.8});
    CHECK(canonical({-0.0, 0, 0, -1}) == Quaternion{0, 0, 0, 1});
    const Quaternion c = canonical({-0.5, 0.0, 0.5, 0.5});
    CHECK(!std::signbit(c.x));
  }

  TEST_CASE("quaternion to matrix is exact for the rotations of the cube") {
    const double h = std::sqrt(0.5);
    const Matrix3 rz90 = to_matrix({h, 0, 0, h});
    const Matrix3 expect = {{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
    CHECK(rz90 == expect);
    const Matrix3 m = to_matrix({0.5, 0.5, 0.5, 0.5});
    const Matrix3 cyc = {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}};
    CHECK(m == cyc);
    // A quaternion typed with 15 digits is not unit, and still gives exact entries.
    CHECK(to_matrix({0.707106781186548, 0, 0.707106781186548, 0}) ==
          Matrix3{{{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}});
  }

  TEST_CASE("matrix to quaternion at pi and near it") {
    for (const Vec3& axis : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}, Vec3{1, 1, 1}, Vec3{-0.3, 0.2, 0.9}}) {
      for (double angle : {std::numbers::pi, std::numbers::pi - 1e-9, 1e-12, 2.0}) {
        const Quaternion q = *quaternion_from_axis_angle(axis, angle, AngleUnit::Radians);
        const Quaternion back = to_quaternion(to_matrix(q));
        CHECK(rotation_distance(q, back) < 2e-15);
      }
    }
  }

  TEST_CASE("orthonormality error and the nearest rotation") {
    const Matrix3 r = to_matrix(*normalized({0.3, -0.1, 0.8, 0.2}));
    CHECK(orthonormality_error(r) < 1e-15);
    Matrix3 bent = r;
    bent[0][0] += 1e-3;
    bent[2][1] -= 2e-3;
    CHECK(orthonormality_error(bent) > 1e-4);
    const auto near = nearest_rotation(bent);
    REQUIRE(near);
    CHECK(orthonormality_error(*near) < 1e-15);
    CHECK(determinant(*near) > 0);
    // The nearest rotation is within the perturbation of the original.
    CHECK(rotconv::test::max_abs_diff(*near, r) < 3e-3);
    // A scaled rotation's nearest rotation is the rotation.
    Matrix3 scaled = r;
    for (auto& row : scaled)
      for (double& v : row) v *= 7;
    CHECK(rotconv::test::max_abs_diff(*nearest_rotation(scaled), r) < 1e-15);
    // Exact rotations stay exactly as they are.
    const Matrix3 perm = {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}};
    CHECK(*nearest_rotation(perm) == perm);
    // No nearest rotation for a reflection or a singular matrix.
    CHECK_FALSE(nearest_rotation({{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}));
    CHECK_FALSE(nearest_rotation({{{1, 0, 0}, {0, 1, 0}, {0, 0, 0}}}));
  }

  TEST_CASE("nearest rotation agrees with the polar factor found by brute force") {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    for (int n = 0; n < 50; ++n) {
      Matrix3 m = to_matrix(rotconv::test::random_quaternion(rng));
      for (auto& row : m)
        for (double& v : row) v += u(rng);
      const auto r = nearest_rotation(m);
      REQUIRE(r);
      // Optimality: no small rotation of r gets closer to m in the Frobenius norm.
      auto dist = [&](const Matrix3& a) {
        double s = 0;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) s += (a[i][j] - m[i][j]) * (a[i][j] - m[i][j]);
        return s;
      };
      const double best = dist(*r);
      for (int axis = 0; axis < 3; ++axis)
        for (double eps : {1e-4, -1e-4}) {
          Vec3 rv{0, 0, 0};
          rv[axis] = eps;
          CHECK(dist(matrix_from_rotation_vector(rv, AngleUnit::Radians) * *r) >= best);
        }
    }
  }

  TEST_CASE("axis-angle and rotation vectors near 0 and pi") {
    // Tiny angles keep their digits.
    const Quaternion tiny = quaternion_from_rotation_vector({1e-12, 0, 0}, AngleUnit::Radians);
    CHECK(tiny.x == doctest::Approx(5e-13).epsilon(1e-15));
    const Vec3 back = to_rotation_vector(tiny);
    CHECK(std::fabs(back[0] - 1e-12) <= 1e-27);
    // pi: the angle is exact and the axis unit.
    const AxisAngle aa = to_axis_angle(canonical(quaternion_from_rotation_vector({0, 0, 180}, AngleUnit::Degrees)));
    CHECK(aa.angle == std::numbers::pi);
    CHECK(aa.axis == Vec3{0, 0, 1});
    // The identity's axis is x.
    const AxisAngle id = to_axis_angle({1, 0, 0, 0});
    CHECK(id.angle == 0);
    CHECK(id.axis == Vec3{1, 0, 0});
    // A zero axis is a rotation only with a zero angle.
    CHECK(quaternion_from_axis_angle({0, 0, 0}, 0, AngleUnit::Degrees));
    CHECK_FALSE(quaternion_from_axis_angle({0, 0, 0}, 10, AngleUnit::Degrees));
    // Rodrigues with exact degree trigonometry: 90 about z is exact.
    const Matrix3 m = *matrix_from_axis_angle({0, 0, 2}, 90, AngleUnit::Degrees);
    CHECK(m == Matrix3{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}});
    // A subnormal rotation vector still has a direction.
    const Quaternion sub = quaternion_from_rotation_vector({0, 1e-310, 0}, AngleUnit::Radians);
    CHECK(sub.y > 0);
    CHECK(sub.w == 1);
  }
}
