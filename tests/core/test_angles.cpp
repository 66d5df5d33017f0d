// Exact degree trigonometry.
#include <doctest/doctest.h>

#include <cmath>

#include "core/angles.hpp"

using namespace rotconv::core;

TEST_SUITE("angles") {
  TEST_CASE("multiples of 90 degrees are exact, at any size and sign") {
    for (int k = -12; k <= 12; ++k) {
      const double a = 90.0 * k;
      const SinCos t = sincos(a, AngleUnit::Degrees);
      const int q = ((k % 4) + 4) % 4;
      const double s[] = {0, 1, 0, -1}, c[] = {1, 0, -1, 0};
      CHECK(t.sin == s[q]);
      CHECK(t.cos == c[q]);
      if (t.sin == 0) CHECK(!std::signbit(t.sin));  // never -0
      if (t.cos == 0) CHECK(!std::signbit(t.cos));
    }
    // Huge multiples of 360 and of 90 (fmod is exact whatever the size).
    CHECK(sincos(std::ldexp(360.0, 60), AngleUnit::Degrees).cos == 1);
    CHECK(sincos(std::ldexp(90.0, 60), AngleUnit::Degrees).sin == 0);
  }

  TEST_CASE("30, 45 and 60 degrees give the correctly rounded values") {
    CHECK(sincos(30, AngleUnit::Degrees).sin == 0.5);
    CHECK(sincos(150, AngleUnit::Degrees).sin == 0.5);
    CHECK(sincos(-30, AngleUnit::Degrees).sin == -0.5);
    CHECK(sincos(60, AngleUnit::Degrees).cos == 0.5);
    CHECK(sincos(120, AngleUnit::Degrees).cos == -0.5);
    CHECK(sincos(60, AngleUnit::Degrees).sin == std::sqrt(3.0) / 2);
    const SinCos h = sincos(45, AngleUnit::Degrees);
    CHECK(h.sin == h.cos);
    CHECK(h.sin == std::sqrt(0.5));
    CHECK(sincos(-135, AngleUnit::Degrees).sin == -std::sqrt(0.5));
  }

  TEST_CASE("other angles agree with sin and cos to an ulp or two") {
    for (double a = -1000; a <= 1000; a += 0.37) {
      const SinCos t = sincos(a, AngleUnit::Degrees);
      const long double r = static_cast<long double>(a) * 3.14159265358979323846264338327950288L / 180;
      CHECK(std::fabs(t.sin - static_cast<double>(std::sin(r))) <= 4e-16);
      CHECK(std::fabs(t.cos - static_cast<double>(std::cos(r))) <= 4e-16);
    }
  }

  TEST_CASE("radians are passed to sin and cos") {
    const SinCos t = sincos(1.25, AngleUnit::Radians);
    CHECK(t.sin == std::sin(1.25));
    CHECK(t.cos == std::cos(1.25));
  }
}
