// Agreement with independent reference values: scipy 1.10 (tests/data, made by
// gen_reference.py) where it is trustworthy, known angles near gimbal lock, and Epic's
// FRotator::Quaternion() for euler:unreal (unreal.txt, made by gen_unreal.py).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "core/form.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::num;
using rotconv::test::read_table;
using rotconv::test::rotation_distance;

namespace {

Quaternion quat_at(const std::vector<std::string>& row, std::size_t i) {
  return {num(row[i]), num(row[i + 1]), num(row[i + 2]), num(row[i + 3])};
}

Rotation rotation_of(const char* form, const double* v, AngleUnit unit = AngleUnit::Degrees) {
  InputPolicy p;
  p.unit = unit;
  auto r = rotation_from_numbers(*parse_form(form), v, p);
  REQUIRE(r);
  return *r;
}

FormNumbers numbers_of(const std::string& form, const Rotation& r, AngleUnit unit = AngleUnit::Degrees) {
  FormMaker maker({*parse_form(form)}, unit, false);
  FormNumbers n;
  maker.make(r, &n);
  return n;
}

// Components equal to about an ulp; a w within rounding of 0 may come out with either sign.
void check_quat(const Quaternion& got, const Quaternion& want) {
  Quaternion w = want;
  if (std::fabs(want.w) < 1e-15 && dot(got, want) < 0) w = -want;
  CHECK(std::fabs(got.w - w.w) < 1e-15);
  CHECK(std::fabs(got.x - w.x) < 1e-15);
  CHECK(std::fabs(got.y - w.y) < 1e-15);
  CHECK(std::fabs(got.z - w.z) < 1e-15);
}

}  // namespace

TEST_SUITE("reference") {
  TEST_CASE("euler to quaternion and matrix, all 24 conventions (scipy from_euler)") {
    const auto rows = read_table("euler_to_quat.txt");
    REQUIRE(rows.size() > 4000);
    double worst_q = 0, worst_m = 0;
    for (const auto& row : rows) {
      const double angles[3] = {num(row[1]), num(row[2]), num(row[3])};
      const Rotation r = rotation_of(("euler:" + row[0]).c_str(), angles);
      const FormNumbers q = numbers_of("quat", r);
      check_quat({q.v[0], q.v[1], q.v[2], q.v[3]}, quat_at(row, 4));
      worst_q = std::max(worst_q, rotation_distance({q.v[0], q.v[1], q.v[2], q.v[3]}, quat_at(row, 4)));
      const FormNumbers m = numbers_of("matrix", r);
      for (int i = 0; i < 9; ++i) worst_m = std::max(worst_m, std::fabs(m.v[i] - num(row[8 + i])));
    }
    CHECK(worst_m < 1e-15);
    MESSAGE("euler -> quat: worst rotation distance " << worst_q << "; euler -> matrix: worst entry " << worst_m);
  }

  TEST_CASE("quaternion to euler away from gimbal lock (scipy as_euler)") {
    const auto rows = read_table("quat_to_euler.txt");
    REQUIRE(rows.size() > 1900);
    double worst = 0;
    for (const auto& row : rows) {
      const Quaternion q = quat_at(row, 1);
      const double v[4] = {q.w, q.x, q.y, q.z};
      const FormNumbers e = numbers_of("euler:" + row[0], rotation_of("quat", v));
      for (int k = 0; k < 3; ++k) {
        const double d = std::fabs(std::remainder(e.v[k] - num(row[5 + k]), 360));
        worst = std::max(worst, d);
      }
      CHECK_FALSE(e.gimbal_lock);
    }
    CHECK(worst < 1e-11);  // degrees; scipy itself is good to about 3e-13 here
    MESSAGE("quat -> euler: worst angle difference " << worst << " deg");
  }

  TEST_CASE("matrix to quaternion, including pi and tiny rotations (scipy from_matrix)") {
    const auto rows = read_table("matrix_to_quat.txt");
    REQUIRE(rows.size() > 400);
    double worst = 0;
    for (const auto& row : rows) {
      double m[9];
      for (int i = 0; i < 9; ++i) m[i] = num(row[static_cast<std::size_t>(i)]);
      const FormNumbers q = numbers_of("quat", rotation_of("matrix", m));
      const Quaternion got{q.v[0], q.v[1], q.v[2], q.v[3]};
      worst = std::max(worst, rotation_distance(got, quat_at(row, 9)));
    }
    CHECK(worst < 2e-15);
    MESSAGE("matrix -> quat: worst rotation distance " << worst);
  }

  TEST_CASE("rotation vectors both ways, near 0 and pi (scipy from_rotvec)") {
    const auto rows = read_table("rotvec.txt");
    REQUIRE(rows.size() > 350);
    double worst_q = 0, worst_r = 0;
    for (const auto& row : rows) {
      const double r[3] = {num(row[0]), num(row[1]), num(row[2])};
      const Quaternion want = quat_at(row, 3);
      const FormNumbers q = numbers_of("quat", rotation_of("rotvec", r, AngleUnit::Radians), AngleUnit::Radians);
      worst_q = std::max(worst_q, rotation_distance({q.v[0], q.v[1], q.v[2], q.v[3]}, want));
      // And back: the rotation vector of the reference quaternion.
      const double qv[4] = {want.w, want.x, want.y, want.z};
      const FormNumbers back = numbers_of("rotvec", rotation_of("quat", qv), AngleUnit::Radians);
      const double len = std::hypot(r[0], r[1], r[2]);
      if (len < std::numbers::pi - 1e-6) {
        for (int k = 0; k < 3; ++k)
          worst_r = std::max(worst_r, std::fabs(back.v[k] - r[k]) / std::max(len, 1e-300));
      }
    }
    CHECK(worst_q < 2e-15);
    CHECK(worst_r < 4e-15);
    MESSAGE("rotvec -> quat: worst " << worst_q << "; quat -> rotvec: worst relative " << worst_r);
  }

  TEST_CASE("known angles at and near gimbal lock, all 24 conventions") {
    const auto rows = read_table("gimbal.txt");
    REQUIRE(rows.size() > 1400);
    double worst_rotation = 0;
    for (const auto& row : rows) {
      const std::string& seq = row[0];
      const std::string& kind = row[1];
      const double known[3] = {num(row[2]), num(row[3]), num(row[4])};
      const Quaternion q = quat_at(row, 5);
      const double qv[4] = {q.w, q.x, q.y, q.z};
      const FormNumbers e = numbers_of("euler:" + seq, rotation_of("quat", qv));
      // Whatever the angles, they are the rotation.
      const Rotation back = rotation_of(("euler:" + seq).c_str(), e.v.data());
      const double err = rotation_distance(back.q(), q);
      worst_rotation = std::max(worst_rotation, err);
      INFO(seq, " ", kind, " ", known[0], " ", known[1], " ", known[2]);
      CHECK(err < 2e-15);
      if (kind == "exact") {
        CHECK(e.gimbal_lock);
        CHECK(e.v[2] == 0);
        CHECK(e.v[1] == known[1]);
      } else {
        CHECK_FALSE(e.gimbal_lock);
        CHECK(std::fabs(e.v[1] - known[1]) < 1e-12);
        // The outer angles are only as determined as the quaternion's digits allow: about
        // 1e-16 over the distance from lock (in radians).
        const double distance = std::fabs(kind[1] == '1' && kind.size() == 5 && kind[4] == '9' ? 1e-9 : 1e-6) *
                                kRadiansPerDegree;
        const double tol = 4e-16 / distance * kDegreesPerRadian;
        CHECK(std::fabs(std::remainder(e.v[0] - known[0], 360)) < tol);
        CHECK(std::fabs(std::remainder(e.v[2] - known[2], 360)) < tol);
      }
    }
    MESSAGE("gimbal cases: worst rotation error " << worst_rotation);
  }
}

TEST_SUITE("reference") {
  // tests/data/unreal.txt (gen_unreal.py): Epic's FRotator::Quaternion() of roll pitch yaw,
  // evaluated in 50 digits and rounded once, over random angles, angles beyond the ranges, the
  // grid of multiples of 90, and pitch at and near +-90.
  TEST_CASE("euler:unreal both ways against Epic's FRotator::Quaternion()") {
    const auto rows = read_table("unreal.txt");
    REQUIRE(rows.size() > 500);
    double worst_in = 0, worst_back = 0, worst_angles = 0;
    int locks = 0;
    for (const auto& row : rows) {
      const std::string& kind = row[0];
      const double known[3] = {num(row[1]), num(row[2]), num(row[3])};  // roll pitch yaw
      const Quaternion epic = quat_at(row, 4);
      INFO(kind, " ", known[0], " ", known[1], " ", known[2]);
      // euler:unreal -> quaternion, by the quaternion route and by the matrix route.
      const Rotation r = rotation_of("euler:unreal", known);
      const FormNumbers q = numbers_of("quat", r);
      check_quat({q.v[0], q.v[1], q.v[2], q.v[3]}, epic);
      worst_in = std::max(worst_in, rotation_distance(r.q(), epic));
      InputPolicy by_matrix;
      by_matrix.need_quaternion = false;
      const Rotation rm = *rotation_from_numbers(*parse_form("euler:unreal"), known, by_matrix);
      CHECK(rotation_distance(to_quaternion(rm.m()), epic) < 2e-15);
      // In radians: the same rotation.
      const double rad[3] = {known[0] * kRadiansPerDegree, known[1] * kRadiansPerDegree, known[2] * kRadiansPerDegree};
      CHECK(rotation_distance(rotation_of("euler:unreal", rad, AngleUnit::Radians).q(), epic) < 2e-15);

      // quaternion -> euler:unreal -> quaternion, in the output ranges.
      const double qv[4] = {epic.w, epic.x, epic.y, epic.z};
      const FormNumbers e = numbers_of("euler:unreal", rotation_of("quat", qv));
      const double roll = e.v[0], pitch = e.v[1], yaw = e.v[2];
      CHECK(pitch >= -90);
      CHECK(pitch <= 90);
      CHECK(roll > -180);
      CHECK(roll <= 180);
      CHECK(yaw > -180);
      CHECK(yaw <= 180);
      const double err = rotation_distance(rotation_of("euler:unreal", e.v.data()).q(), epic);
      worst_back = std::max(worst_back, err);
      CHECK(err < 2e-15);
      if (kind == "lock") {
        // At gimbal lock: pitch exactly +-90, roll (ZYX's third angle) 0.
        ++locks;
        CHECK(e.gimbal_lock);
        CHECK(roll == 0);
        CHECK(pitch == known[1]);
      } else if (kind == "random" || kind.starts_with("near")) {
        // In the ranges and off the lock: the same angles come back, the outer ones as well as
        // the quaternion's digits determine them (about 1e-16 over the distance from lock).
        CHECK_FALSE(e.gimbal_lock);
        const double distance = kind == "random" ? 1 : std::stod(kind.substr(4)) * kRadiansPerDegree;
        const double tol = std::max(1e-12, 4e-16 / distance * kDegreesPerRadian);
        const double off = std::max({std::fabs(roll - known[0]), std::fabs(pitch - known[1]), std::fabs(yaw - known[2])});
        if (kind == "random") worst_angles = std::max(worst_angles, off);
        CHECK(std::fabs(pitch - known[1]) < 1e-12);
        CHECK(std::fabs(roll - known[0]) < tol);
        CHECK(std::fabs(yaw - known[2]) < tol);
      }
    }
    CHECK(locks == 16);
    MESSAGE("euler:unreal -> quat: worst " << worst_in << " rad; quat -> euler:unreal -> quat: worst " << worst_back
                                           << " rad; random angles back within " << worst_angles << " deg");
  }

  TEST_CASE("euler:unreal: a half turn of roll or yaw is written 180, never -180, also in radians") {
    // (-180, 180]: Unreal's own FRotator::Normalize() range for roll and yaw.
    for (AngleUnit unit : {AngleUnit::Degrees, AngleUnit::Radians}) {
      const double h = unit == AngleUnit::Degrees ? 180 : std::numbers::pi;
      for (const auto& a : {std::array<double, 3>{-h, 0, 0}, {0, 0, -h}, {-h, 0, -h}, {h, 0, h}, {-h, h / 6, -h}}) {
        const FormNumbers e = numbers_of("euler:unreal", rotation_of("euler:unreal", a.data(), unit), unit);
        INFO(a[0], " ", a[1], " ", a[2]);
        // The same rotation again, with -180 written 180.
        CHECK(e.v[0] == (a[0] == 0 ? 0 : h));
        CHECK(std::fabs(e.v[1] - a[1]) < 1e-13);
        CHECK(e.v[2] == (a[2] == 0 ? 0 : h));
      }
    }
  }
}
