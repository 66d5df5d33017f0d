#include "core/angles.hpp"

#include <cmath>

namespace rotconv::core {

namespace {

SinCos sincos_degrees(double degrees) {
  // Reduce to x in [-45, 45] and a quadrant, exactly. Below 1e15 the nearest multiple of 90 is
  // exact and so is the subtraction (Sterbenz: both have the same sign and are within a factor
  // 2 of each other, or the result is the angle itself); larger angles go through fmod, which
  // is exact too, first.
  const double r = std::fabs(degrees) < 1e15 ? degrees : std::fmod(degrees, 360.0);
  const double quadrant = std::nearbyint(r / 90.0);
  const double x = r - 90.0 * quadrant;  // in [-45, 45]
  double s = 0, c = 1;
  const double ax = std::fabs(x);
  if (x == 0) {
    s = 0;
    c = 1;
  } else if (ax == 45) {
    s = std::copysign(std::numbers::sqrt2 / 2, x);
    c = std::numbers::sqrt2 / 2;
  } else if (ax == 30) {
    s = std::copysign(0.5, x);
    c = std::numbers::sqrt3 / 2;
  } else {
    const double rad = x * kRadiansPerDegree;
    s = std::sin(rad);
    c = std::cos(rad);
  }
  // quadrant is in -4..4; rotate (s, c) by quadrant * 90 degrees.
  // Adding 0.0 turns a -0 (from negating an exact 0) into +0.
  switch (static_cast<long long>(quadrant) & 3) {
    case 0: return {s + 0.0, c + 0.0};
    case 1: return {c + 0.0, -s + 0.0};
    case 2: return {-s + 0.0, -c + 0.0};
    default: return {-c + 0.0, s + 0.0};
  }
}

}  // namespace

SinCos sincos(double angle, AngleUnit unit) {
  if (unit == AngleUnit::Degrees) return sincos_degrees(angle);
  return {std::sin(angle), std::cos(angle)};
}

}  // namespace rotconv::core
