// The 24 Euler conventions: parsing, composition, extraction at and near gimbal lock, and
// unwrapping.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/euler.hpp"
#include "core/form.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::rotation_distance;

namespace {

EulerSequence seq(const std::string& s) { return *parse_euler_sequence(s); }

// The singular middle values of a sequence, in degrees.
std::vector<double> singular(const EulerSequence& s) {
  if (s.proper()) return {0, 180};
  return {-90, 90};
}

// Whether a middle angle (degrees) lies in the canonical range.
bool in_range(const EulerSequence& s, double b) {
  return s.proper() ? (b >= 0 && b <= 180) : (b >= -90 && b <= 90);
}

}  // namespace

TEST_SUITE("euler") {
  TEST_CASE("sequence names: scipy and transforms3d spellings, and the errors") {
    CHECK(seq("ZYX") == EulerSequence{{2, 1, 0}, true});
    CHECK(seq("xyz") == EulerSequence{{0, 1, 2}, false});
    CHECK(seq("rzyx") == seq("ZYX"));
    CHECK(seq("sxyz") == seq("xyz"));
    CHECK(seq("zxz").proper());
    CHECK(seq("ZYX").name() == "ZYX");
    CHECK(seq("sxyz").name() == "xyz");
    CHECK(parse_euler_sequence("ZyX").error().message.find("mixes upper and lower case") != std::string::npos);
    CHECK(parse_euler_sequence("ZZX").error().message.find("may not follow itself") != std::string::npos);
    CHECK_FALSE(parse_euler_sequence("XYW"));
    CHECK_FALSE(parse_euler_sequence("XY"));
    CHECK_FALSE(parse_euler_sequence("rZYX"));
  }

  TEST_CASE("intrinsic is extrinsic reversed, and composition follows the definition") {
    const Angles3 a = {30, 20, 10};
    CHECK(rotconv::test::max_abs_diff(matrix_from_euler(seq("ZYX"), a, AngleUnit::Degrees),
                                      matrix_from_euler(seq("xyz"), {10, 20, 30}, AngleUnit::Degrees)) < 1e-16);
    // ZYX(30, 20, 10) = Rz(30) Ry(20) Rx(10), about the rotating axes.
    const Quaternion qz = *quaternion_from_axis_angle({0, 0, 1}, 30, AngleUnit::Degrees);
    const Quaternion qy = *quaternion_from_axis_angle({0, 1, 0}, 20, AngleUnit::Degrees);
    const Quaternion qx = *quaternion_from_axis_angle({1, 0, 0}, 10, AngleUnit::Degrees);
    CHECK(rotation_distance(quaternion_from_euler(seq("ZYX"), a, AngleUnit::Degrees), qz * qy * qx) < 1e-16);
    CHECK(rotation_distance(quaternion_from_euler(seq("zyx"), a, AngleUnit::Degrees), qx * qy * qz) < 1e-16);
  }

  TEST_CASE("matrices from multiples of 90 degrees are exact") {
    const Matrix3 m = matrix_from_euler(seq("ZYX"), {90, 0, 0}, AngleUnit::Degrees);
    CHECK(m == Matrix3{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}});
    for (const auto& name : rotconv::test::all_sequences())
      for (double a : {-180.0, -90.0, 0.0, 90.0, 180.0})
        for (double b : {-90.0, 0.0, 90.0, 180.0}) {
          const Matrix3 r = matrix_from_euler(seq(name), {a, b, 90}, AngleUnit::Degrees);
          for (const auto& row : r)
            for (double v : row) CHECK((v == 0 || v == 1 || v == -1));
        }
  }

  TEST_CASE("extraction in the canonical ranges, exact on the cube") {
    for (const auto& name : rotconv::test::all_sequences()) {
      const EulerSequence s = seq(name);
      for (double a : {-90.0, 0.0, 90.0, 180.0})
        for (double b : {0.0, 90.0})
          for (double c : {-90.0, 90.0}) {
            const Matrix3 m = matrix_from_euler(s, {a, b, c}, AngleUnit::Degrees);
            const EulerAngles e = euler_from_matrix(s, m);
            for (double v : e.angles) {
              const double deg = v * kDegreesPerRadian;
              CHECK(deg == std::nearbyint(deg));  // exact multiples of 90
            }
            CHECK(e.angles[0] > -std::numbers::pi);
            CHECK(e.angles[2] > -std::numbers::pi);
            const Angles3 deg = {e.angles[0] * kDegreesPerRadian, e.angles[1] * kDegreesPerRadian,
                                 e.angles[2] * kDegreesPerRadian};
            CHECK(matrix_from_euler(s, deg, AngleUnit::Degrees) == m);
          }
    }
  }

  TEST_CASE("sweep through every singularity of every sequence (as Eigen's EulerAngles test)") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> outer(-179, 179);
    double worst_rotation = 0, worst_angle_near = 0;
    for (const auto& name : rotconv::test::all_sequences()) {
      const EulerSequence s = seq(name);
      for (double sing : singular(s))
        for (double offset : {0.0, 1e-12, -1e-12, 1e-9, -1e-9, 1e-6, -1e-6, 1e-3, -1e-3}) {
          const double b = sing + offset;
          if (!in_range(s, b)) continue;
          for (int n = 0; n < 20; ++n) {
            const Angles3 in = {outer(rng), b, outer(rng)};
            const Quaternion truth = quaternion_from_euler(s, in, AngleUnit::Degrees);
            // Two routes in: the exact matrix of the angles, and the matrix of the quaternion.
            for (const Matrix3& m : {matrix_from_euler(s, in, AngleUnit::Degrees), to_matrix(truth)}) {
              const EulerAngles e = euler_from_matrix(s, m);
              const double err = rotation_distance(quaternion_from_euler(s, e.angles, AngleUnit::Radians), truth);
              worst_rotation = std::max(worst_rotation, err);
              CHECK(err < 2e-15);
              CHECK(in_range(s, e.angles[1] * kDegreesPerRadian));
              if (offset == 0) {
                CHECK(e.gimbal_lock);
                CHECK(e.angles[2] == 0);
                CHECK(e.angles[1] * kDegreesPerRadian == sing);
              } else if (std::fabs(offset) >= 1e-9) {
                CHECK_FALSE(e.gimbal_lock);
              }
            }
            // From the exact matrix the known angles come back, lock or not, to digits that
            // the quaternion alone could not keep.
            if (offset != 0) {
              const EulerAngles e = euler_from_matrix(s, matrix_from_euler(s, in, AngleUnit::Degrees));
              for (int k = 0; k < 3; ++k) {
                const double d = std::fabs(e.angles[k] * kDegreesPerRadian - in[k]);
                if (std::fabs(offset) >= 1e-9) worst_angle_near = std::max(worst_angle_near, d);
                if (std::fabs(offset) >= 1e-9) CHECK(d < 1e-6);
              }
            }
          }
        }
    }
    MESSAGE("worst rotation error through the singularities: " << worst_rotation << " rad");
    MESSAGE("worst angle error 1e-9 deg or more from lock (exact matrix): " << worst_angle_near << " deg");
  }

  TEST_CASE("gimbal lock survives a round trip through 15 significant digits") {
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> outer(-179, 179);
    for (const auto& name : rotconv::test::all_sequences()) {
      const EulerSequence s = seq(name);
      for (double sing : singular(s))
        for (int n = 0; n < 50; ++n) {
          const Angles3 in = {outer(rng), sing, outer(rng)};
          const Quaternion q = canonical(quaternion_from_euler(s, in, AngleUnit::Degrees));
          double c[4] = {q.w, q.x, q.y, q.z};
          for (double& v : c) {
            char buf[40];
            std::snprintf(buf, sizeof buf, "%.15g", v);
            v = std::strtod(buf, nullptr);
          }
          const Quaternion typed = *normalized({c[0], c[1], c[2], c[3]});
          const EulerAngles e = euler_from_matrix(s, to_matrix(typed));
          CHECK(e.gimbal_lock);
          CHECK(e.angles[2] == 0);
        }
    }
  }

  TEST_CASE("lock_sign: at lock only t0 + s t2 matters") {
    for (const auto& name : rotconv::test::all_sequences()) {
      const EulerSequence s = seq(name);
      for (double sing : singular(s)) {
        const Matrix3 m = matrix_from_euler(s, {40, sing, 25}, AngleUnit::Degrees);
        const EulerAngles e = euler_from_matrix(s, m);
        REQUIRE(e.gimbal_lock);
        const double k = e.angles[0] * kDegreesPerRadian;
        CHECK(std::fabs(std::remainder(k - (40 + e.lock_sign * 25), 360)) < 1e-12);
      }
    }
  }

  TEST_CASE("unwrap: no jumps across +-180, through the other solution, or at lock") {
    const EulerSequence zyx = seq("ZYX");
    // Yaw running past 180.
    Angles3 prev = {170, 10, -20};
    for (double yaw = 170; yaw < 400; yaw += 7) {
      const Matrix3 m = matrix_from_euler(zyx, {yaw, 10, -20}, AngleUnit::Degrees);
      const EulerAngles e = euler_from_matrix(zyx, m);
      const Angles3 deg = {e.angles[0] * kDegreesPerRadian, e.angles[1] * kDegreesPerRadian, e.angles[2] * kDegreesPerRadian};
      const Angles3 u = unwrap_euler(zyx, deg, e, prev, AngleUnit::Degrees);
      CHECK(u[0] == doctest::Approx(yaw).epsilon(1e-12));
      CHECK(u[1] == doctest::Approx(10));
      CHECK(u[2] == doctest::Approx(-20));
      prev = u;
    }
    // Pitch running over 90 (the canonical set flips to the other solution).
    prev = {30, 80, 10};
    for (double pitch = 80; pitch < 120; pitch += 3) {
      const Matrix3 m = matrix_from_euler(zyx, {30, pitch, 10}, AngleUnit::Degrees);
      const EulerAngles e = euler_from_matrix(zyx, m);
      const Angles3 deg = {e.angles[0] * kDegreesPerRadian, e.angles[1] * kDegreesPerRadian, e.angles[2] * kDegreesPerRadian};
      const Angles3 u = unwrap_euler(zyx, deg, e, prev, AngleUnit::Degrees);
      CHECK(u[0] == doctest::Approx(30));
      CHECK(u[1] == doctest::Approx(pitch));
      CHECK(u[2] == doctest::Approx(10));
      prev = u;
    }
    // Exactly at lock: the split of t0 + s t2 nearest the previous record.
    const Matrix3 locked = matrix_from_euler(zyx, {33, 90, 11}, AngleUnit::Degrees);
    const EulerAngles e = euler_from_matrix(zyx, locked);
    REQUIRE(e.gimbal_lock);
    const Angles3 deg = {e.angles[0] * kDegreesPerRadian, 90, 0};
    // ZYX at +90 fixes t0 - t2 = 22; from (30, 12) the nearest split is (32, 10).
    CHECK(e.lock_sign == -1);
    const Angles3 u = unwrap_euler(zyx, deg, e, {30, 89.9, 12}, AngleUnit::Degrees);
    CHECK(u[0] == doctest::Approx(32));
    CHECK(u[2] == doctest::Approx(10));
    CHECK(rotation_distance(quaternion_from_euler(zyx, u, AngleUnit::Degrees),
                            quaternion_from_euler(zyx, {33, 90, 11}, AngleUnit::Degrees)) < 1e-15);
  }
}
