// The translation's curves of a pose sequence (shared/CLI.md, "Poses": interp and resample of
// poses): linear for slerp and nlerp, Catmull-Rom in time for squad and bezier, the natural C2
// cubic spline for cubic and channels:cubic. The linear and natural cubic curves are those of
// the Euler channels (core/channels.hpp: ChannelSegment, natural_spline_moments), three numbers
// each; Catmull-Rom is here.
//
// Catmull-Rom in time: a cubic Hermite curve through the keys p_k at times t_k with tangents
//   m_k = (p_k+1 - p_k-1) / (t_k+1 - t_k-1)   inside,
//   m_0 = (p_1 - p_0) / (t_1 - t_0),  m_n = (p_n - p_n-1) / (t_n - t_n-1)   at the ends,
// so C1 through the keys; on segment k, h = t_k+1 - t_k, s = tau / h:
//   p = (2s^3 - 3s^2 + 1) p_k + (s^3 - 2s^2 + s) h m_k + (-2s^3 + 3s^2) p_k+1 + (s^3 - s^2) h m_k+1
// (scipy's CubicHermiteSpline(t, p, m)).
#pragma once

#include <span>

#include "core/channels.hpp"
#include "core/vector.hpp"

namespace rotconv::core {

// The tangents m_k of n + 1 keys (n >= 1), written to `tangents` (n + 1 of them).
void catmull_rom_tangents(std::span<const double> times, std::span<const Vec3> values, std::span<Vec3> tangents);

// One segment of a cubic Hermite curve: value, first and second derivative in time.
class HermiteSegment {
 public:
  HermiteSegment() = default;
  HermiteSegment(const Vec3& from, const Vec3& to, const Vec3& m_from, const Vec3& m_to, double h)
      : from_(from), to_(to), m_from_(m_from), m_to_(m_to), h_(h) {}
  // At tau = t - t_k, 0 <= tau <= h (tau = 0 gives the first key exactly, tau = h the second).
  ChannelPoint at(double tau) const;

 private:
  Vec3 from_{}, to_{}, m_from_{}, m_to_{};
  double h_ = 1;
};

}  // namespace rotconv::core
