// One generic checker over every form and convention: rotation -> numbers in form A ->
// rotation -> numbers in form B -> rotation, which must be the rotation we started from. Run
// on random rotations (fixed seeds) and on the hard cases: identity, the 24 rotations of the
// cube, pi about odd axes, pi - 1e-9, 1e-12 rad, and every gimbal lock at and 1e-9 away from
// its singular value.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "core/form.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::rotation_distance;

namespace {

struct Case {
  std::string what;
  Quaternion q;
};

std::vector<Case> hard_cases() {
  std::vector<Case> cases;
  cases.push_back({"identity", {1, 0, 0, 0}});
  // The 24 rotations of the cube: signed permutation matrices with determinant +1.
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      Matrix3 m{};
      for (int i = 0; i < 3; ++i) m[i][p[i]] = (signs >> i & 1) ? -1 : 1;
      if (determinant(m) > 0) cases.push_back({"cube", to_quaternion(m)});
    }
  std::mt19937_64 rng(11);
  std::vector<Vec3> axes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 1, 1}, {-0.3, 0.2, 0.9}, {1, -2, 3}};
  for (int n = 0; n < 10; ++n) {
    const Quaternion r = rotconv::test::random_quaternion(rng);
    axes.push_back(r.vec());
  }
  for (const Vec3& a : axes) {
    cases.push_back({"pi", *quaternion_from_axis_angle(a, 180, AngleUnit::Degrees)});
    cases.push_back({"pi - 1e-9", *quaternion_from_axis_angle(a, std::numbers::pi - 1e-9, AngleUnit::Radians)});
    cases.push_back({"1e-12 rad", *quaternion_from_axis_angle(a, 1e-12, AngleUnit::Radians)});
  }
  std::uniform_real_distribution<double> outer(-179, 179);
  for (const auto& name : rotconv::test::all_sequences()) {
    const EulerSequence s = *parse_euler_sequence(name);
    const std::vector<double> sing = s.proper() ? std::vector<double>{0, 180} : std::vector<double>{-90, 90};
    for (double b0 : sing)
      for (double off : {0.0, 1e-9, -1e-9}) {
        const double b = b0 + off;
        if (s.proper() ? (b < 0 || b > 180) : (b < -90 || b > 90)) continue;
        for (int n = 0; n < 3; ++n)
          cases.push_back({"gimbal " + name, quaternion_from_euler(s, {outer(rng), b, outer(rng)}, AngleUnit::Degrees)});
      }
  }
  return cases;
}

std::vector<Form> every_form() {
  std::vector<Form> forms;
  std::set<std::string> seen;
  for (const auto& spelling : form_spellings()) {
    const Form f = *parse_form(spelling);
    if (seen.insert(f.name()).second) forms.push_back(f);
  }
  return forms;
}

Rotation from_q(const Quaternion& q) { return {q, to_matrix(q), {0, 0, 0}}; }

Result<Rotation> through(const Form& f, const Rotation& r, AngleUnit unit) {
  FormMaker maker({f}, unit, false);
  FormNumbers n;
  maker.make(r, &n);
  if (n.failure) {  // a half turn's Gibbs vector, and nothing else
    CHECK(f.kind == FormKind::Gibbs);
    CHECK(r.q().w == 0);
    return Error{ErrorKind::Undefined, n.failure};
  }
  InputPolicy policy;
  policy.unit = unit;
  return rotation_from_numbers(f, n.v.data(), policy);
}

// Canonical outputs: quaternion sign, Euler ranges, axis-angle angle.
void check_canonical(const Form& f, const Rotation& r, AngleUnit unit) {
  FormMaker maker({f}, unit, false);
  FormNumbers n;
  maker.make(r, &n);
  const double half = unit == AngleUnit::Degrees ? 180 : std::numbers::pi;
  switch (f.kind) {
    case FormKind::Quaternion: {
      const double w = f.scalar_last ? n.v[3] : n.v[0];
      const double* v = f.scalar_last ? n.v.data() : n.v.data() + 1;
      CHECK(w >= 0);
      if (w == 0) CHECK((v[0] > 0 || (v[0] == 0 && (v[1] > 0 || (v[1] == 0 && v[2] > 0)))));
      break;
    }
    case FormKind::Euler: {
      if (f.alias == EulerAlias::Unreal) {
        // roll pitch yaw: pitch in [-90, 90], roll and yaw in (-180, 180] (a half turn is +180:
        // roll is minus ZYX's last angle, so its range is not simply the sequence's).
        CHECK(n.v[0] > -half);
        CHECK(n.v[0] <= half);
        CHECK(n.v[1] >= -half / 2);
        CHECK(n.v[1] <= half / 2);
        CHECK(n.v[2] > -half);
        CHECK(n.v[2] <= half);
        break;
      }
      // The sequence's first, middle and last angles (euler:unity lists them x y z: middle first).
      const double first = n.v[f.angle_number(0)], middle = n.v[f.angle_number(1)], last = n.v[f.angle_number(2)];
      CHECK(first > -half);
      CHECK(first <= half);
      CHECK(last > -half);
      CHECK(last <= half);
      if (f.sequence.proper()) {
        CHECK(middle >= 0);
        CHECK(middle <= half);
      } else {
        CHECK(middle >= -half / 2);
        CHECK(middle <= half / 2);
      }
      break;
    }
    case FormKind::AxisAngle:
      CHECK(n.v[3] >= 0);
      CHECK(n.v[3] <= half);
      break;
    default: break;
  }
}

}  // namespace

TEST_SUITE("roundtrip") {
  TEST_CASE("every form to every form and back, on hard and random rotations") {
    std::vector<Case> cases = hard_cases();
    std::mt19937_64 rng(12);
    for (int n = 0; n < 200; ++n) cases.push_back({"random", rotconv::test::random_quaternion(rng)});
    const std::vector<Form> forms = every_form();
    // quat x2, axisangle, rotvec, mrp, gibbs, matrix x2, matrix4 x2, rpy, ypr, euler:unity,
    // euler:unreal, 24 euler
    REQUIRE(forms.size() == 38);
    std::map<std::string, double> worst;  // per form pair
    double worst_all = 0;
    std::string worst_where;
    for (AngleUnit unit : {AngleUnit::Degrees, AngleUnit::Radians})
      for (const Case& c : cases) {
        const Rotation r0 = from_q(c.q);
        for (const Form& a : forms) {
          check_canonical(a, r0, unit);
          const auto r1 = through(a, r0, unit);
          if (!r1 && a.kind == FormKind::Gibbs) continue;  // a half turn (checked in through)
          REQUIRE(r1);
          for (const Form& b : forms) {
            const auto r2 = through(b, *r1, unit);
            if (!r2 && b.kind == FormKind::Gibbs) continue;
            REQUIRE(r2);
            const double err = std::max(rotation_distance(r2->q(), c.q),
                                        rotconv::test::max_abs_diff(r2->m(), to_matrix(c.q)));
            double& w = worst[a.name() + " -> " + b.name()];
            w = std::max(w, err);
            if (err > worst_all) {
              worst_all = err;
              worst_where = a.name() + " -> " + b.name() + " (" + c.what + ")";
            }
          }
        }
      }
    for (const auto& entry : worst) {
      INFO(entry.first);
      CHECK(entry.second < 2e-15);
    }
    MESSAGE("worst round-trip rotation error: " << worst_all << " at " << worst_where);
  }
}
