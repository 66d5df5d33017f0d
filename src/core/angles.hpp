// Angle units and trigonometry that is exact where it can be.
#pragma once

#include <numbers>

namespace rotconv::core {

enum class AngleUnit { Degrees, Radians };

inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

inline double to_radians(double angle, AngleUnit unit) {
  return unit == AngleUnit::Degrees ? angle * kRadiansPerDegree : angle;
}
inline double from_radians(double radians, AngleUnit unit) {
  return unit == AngleUnit::Degrees ? radians * kDegreesPerRadian : radians;
}

struct SinCos {
  double sin;
  double cos;
};

// sin and cos of an angle in the given unit. In degrees the angle is first reduced exactly
// (fmod by 360, then by quadrant to [-45, 45]), so multiples of 90 give exact 0 and +-1, and
// 30, 45, 60, ... give the correctly rounded 0.5, sqrt(1/2), sqrt(3)/2: the usual sind/cosd.
SinCos sincos(double angle, AngleUnit unit);

}  // namespace rotconv::core
