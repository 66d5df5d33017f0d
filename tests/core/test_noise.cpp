// Rounding noise (core/noise.hpp; shared/CLI.md, "More of what people paste"): the rule at its
// boundaries, the groups of every row of the form table, and the canonical rules FormMaker
// applies after zeroing (the quaternion's sign at w = 0, gimbal lock of a proper Euler set).
// The whole path, --precision and --lossless through the Emitter, is in the golden cases
// (tests/cli/cases/noise_*).
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <numbers>
#include <string>

#include "core/form.hpp"
#include "core/noise.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::rotation_distance;

namespace {

FormNumbers made(const char* form, const Rotation& r, double noise, AngleUnit unit = AngleUnit::Degrees) {
  FormMaker maker({*parse_form(form)}, unit, false, noise);
  FormNumbers n;
  maker.make(r, &n);
  return n;
}

}  // namespace

TEST_SUITE("noise") {
  TEST_CASE("the ratio: 10^(1-p) below 17 digits, none at 17") {
    CHECK(noise_ratio(15) == 1e-14);
    CHECK(noise_ratio(1) == 1);
    CHECK(noise_ratio(6) == 1e-5);
    CHECK(noise_ratio(16) == 1e-15);
    CHECK(noise_ratio(17) == 0);
    for (int p = 1; p < 17; ++p) CHECK(noise_ratio(p) == doctest::Approx(std::pow(10.0, 1 - p)).epsilon(1e-15));
  }

  TEST_CASE("below the floor is 0; exactly at it is kept; never -0") {
    // 1e-14 of 30 is the product as a double, the floor itself: kept. Just below it: zeroed.
    const double floor = 1e-14 * 30;
    double v[3] = {30, floor, -std::nextafter(floor, 0.0)};
    zero_noise(v, 0b111, noise_ratio(15));
    CHECK(v[0] == 30);
    CHECK(v[1] == floor);
    CHECK(v[2] == 0);
    CHECK(!std::signbit(v[2]));  // -9e-16 is written 0, not -0
    // The numbers: rpy 30 30 from a quaternion of 17 digits.
    double rpy[3] = {29.999999999999993, 29.999999999999993, -9.181470507576426e-16};
    zero_noise(rpy, 0b111, noise_ratio(15));
    CHECK(rpy[2] == 0);
    CHECK(!std::signbit(rpy[2]));
    CHECK(rpy[0] == 29.999999999999993);  // the others as they are: the writer rounds them
    // At 17 digits (ratio 0) nothing is zeroed, however small.
    double exact[3] = {1, 1e-300, -5e-324};
    zero_noise(exact, 0b111, noise_ratio(17));
    CHECK(exact[1] == 1e-300);
    CHECK(exact[2] == -5e-324);
    // Fewer digits, a higher floor: 2.5e-7 beside 1 is noise at 6 digits, not at 8.
    double six[2] = {1, -2.5e-7};
    zero_noise(six, 0b11, noise_ratio(6));
    CHECK(six[1] == 0);
    double eight[2] = {1, -2.5e-7};
    zero_noise(eight, 0b11, noise_ratio(8));
    CHECK(eight[1] == -2.5e-7);
  }

  TEST_CASE("each group on its own: a translation is not noise beside its rotation") {
    // matrix4's row-major groups: the 3x3 and the translation (m03 m13 m23).
    const auto& row = parse_form("matrix4")->descriptor();
    double v[16] = {1, 1e-17, 0, 1e-20, 0, 1, 0, 1e-20, 0, 0, 1, 1e-20, 0, 0, 0, 1};
    zero_noise(v, row.noise, noise_ratio(15));
    CHECK(v[1] == 0);       // noise beside the 3x3's 1
    CHECK(v[3] == 1e-20);   // a translation of 1e-20 is all there is of it
    CHECK(v[15] == 1);
    // An axis apart from its angle: a tiny angle is never zeroed, and no axis number beside it.
    const auto& aa = parse_form("axisangle")->descriptor();
    double a[4] = {0, 0, 1, 1e-300};
    zero_noise(a, aa.noise, noise_ratio(15));
    CHECK(a[3] == 1e-300);
  }

  TEST_CASE("every row's groups: within its numbers, disjoint, angle and fixed numbers apart") {
    for (const FormDescriptor& d : form_table()) {
      const std::string row = d.name;
      CAPTURE(row);
      std::uint32_t seen = 0;
      for (std::uint32_t g : d.noise) {
        CHECK((g >> d.size) == 0u);
        CHECK((g & seen) == 0u);
        seen |= g;
        // A group is rotation numbers or translation numbers, never both.
        CHECK(((g & d.translation) == 0u || (g & d.translation) == g));
      }
      CHECK(seen != 0u);
      if (d.kind == FormKind::AxisAngle) CHECK((seen & d.angles) == 0u);  // never its angle
      else if (d.kind == FormKind::Matrix4) CHECK(std::popcount(seen) == 12);  // not the 0 0 0 1 row
      else CHECK(std::popcount(seen) == d.size);
      if (d.translation != 0) CHECK((d.noise[1] == d.translation || d.noise[0] == d.translation));
    }
  }

  TEST_CASE("a quaternion whose w is noise takes the sign of w = 0, and so do the forms made from it") {
    // A half turn about -x, off by a w of 1e-16 and a y of -1e-17 (a matrix read with noise).
    const Quaternion raw = *normalized(Quaternion{1e-16, -1, -1e-17, 0});
    const Rotation r = Rotation::from_quaternion(raw);
    // Without the rule w > 0 decides: x stays -1.
    CHECK(made("quat", r, 0).v[1] == -1);
    // With it, w is noise: the sign rule of w = 0 on x y z, the noise of y zeroed before it.
    const FormNumbers q = made("quat", r, noise_ratio(15));
    CHECK(q.v[0] > 0);  // |w|, as made; the Emitter writes it 0
    CHECK(q.v[1] == 1);
    CHECK(q.v[2] == 0);
    const FormNumbers aa = made("axisangle", r, noise_ratio(15));
    CHECK(aa.v[0] == 1);
    CHECK(aa.v[3] <= 180);  // in [0, 180] still
    CHECK(aa.v[3] == doctest::Approx(180));
    const FormNumbers mrp = made("mrp", r, noise_ratio(15));
    CHECK(mrp.v[0] > 0);
    CHECK(std::hypot(mrp.v[0], mrp.v[1], mrp.v[2]) <= 1);
    const FormNumbers g = made("gibbs", r, noise_ratio(15));
    CHECK(!g.failure);  // a Gibbs vector still: huge, on the same side
    CHECK(g.v[0] > 1e15);
    // Each is the same rotation, to the noise.
    CHECK(rotation_distance(Quaternion{q.v[0], q.v[1], q.v[2], q.v[3]}, raw) < 1e-15);
    // A w that is not noise keeps its sign rule: w > 0.
    const Quaternion small = *normalized(Quaternion{1e-10, -1, 0, 0});
    CHECK(made("quat", Rotation::from_quaternion(small), noise_ratio(15)).v[1] < 0);
    // But at fewer digits the same w is noise.
    CHECK(made("quat", Rotation::from_quaternion(small), noise_ratio(8)).v[1] > 0);
  }

  TEST_CASE("a proper Euler set whose middle angle is noise is at gimbal lock") {
    // euler:ZXZ (170, b, 20) with b = 1e-12 degrees: 1e-12 < 1e-14 * 170, noise at 15 digits,
    // yet 1.7e-14 rad from the lock, beyond kGimbalLockTolerance.
    const double b = 1e-12;
    const Form zxz = *parse_form("euler:ZXZ");
    InputPolicy policy;
    const double in[3] = {170, b, 20};
    const Rotation r = *rotation_from_numbers(zxz, in, policy);
    const FormNumbers plain = made("euler:ZXZ", r, 0);
    CHECK(!plain.gimbal_lock);
    CHECK(plain.v[1] > 0);
    const FormNumbers n = made("euler:ZXZ", r, noise_ratio(15));
    CHECK(n.gimbal_lock);
    CHECK(n.v[0] == doctest::Approx(-170));  // 170 + 20 = 190, in range: -170
    CHECK(n.v[1] == 0);
    CHECK(n.v[2] == 0);
    // Extrinsic: the same rule on the set as written (the third angle zeroed, the first the sum).
    const double ex[3] = {120, b, 30};
    const Rotation re = *rotation_from_numbers(*parse_form("euler:zxz"), ex, policy);
    const FormNumbers e = made("euler:zxz", re, noise_ratio(15));
    CHECK(e.gimbal_lock);
    CHECK(e.v[0] == doctest::Approx(150));
    CHECK(e.v[2] == 0);
    // Tait-Bryan: a middle angle of 0 is no lock; a tiny one is zeroed later, by the Emitter.
    const double tb[3] = {30, 1e-13, 20};
    const Rotation rt = *rotation_from_numbers(*parse_form("euler:ZYX"), tb, policy);
    CHECK(!made("euler:ZYX", rt, noise_ratio(15)).gimbal_lock);
    // In radians the same.
    const double rad[3] = {3, 2e-14, 0.5};  // 2e-14 rad: beyond the lock tolerance, noise beside 3
    policy.unit = AngleUnit::Radians;
    const Rotation rr = *rotation_from_numbers(zxz, rad, policy);
    const FormNumbers nr = made("euler:ZXZ", rr, noise_ratio(15), AngleUnit::Radians);
    CHECK(nr.gimbal_lock);
    CHECK(nr.v[0] == doctest::Approx(3.5 - 2 * std::numbers::pi));
  }
}
