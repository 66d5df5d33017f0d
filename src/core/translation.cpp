#include "core/translation.hpp"

namespace rotconv::core {

void catmull_rom_tangents(std::span<const double> times, std::span<const Vec3> values, std::span<Vec3> tangents) {
  const std::size_t n = values.size() - 1;
  for (std::size_t k = 0; k <= n; ++k) {
    const std::size_t lo = k == 0 ? 0 : k - 1, hi = k == n ? n : k + 1;
    const double dt = times[hi] - times[lo];
    for (int i = 0; i < 3; ++i) tangents[k][i] = (values[hi][i] - values[lo][i]) / dt;
  }
}

ChannelPoint HermiteSegment::at(double tau) const {
  ChannelPoint p;
  if (tau == 0) {  // the key itself, exactly
    p.value = from_;
  } else if (tau == h_) {
    p.value = to_;
  }
  const double s = tau / h_, s2 = s * s, s3 = s2 * s;
  // The basis, its derivatives in s (d/dt = d/ds / h).
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  const double e00 = 12 * s - 6, e10 = 6 * s - 4, e01 = -12 * s + 6, e11 = 6 * s - 2;
  for (int i = 0; i < 3; ++i) {
    if (tau != 0 && tau != h_) p.value[i] = h00 * from_[i] + h10 * h_ * m_from_[i] + h01 * to_[i] + h11 * h_ * m_to_[i];
    p.rate[i] = (d00 * from_[i] + d01 * to_[i]) / h_ + d10 * m_from_[i] + d11 * m_to_[i];
    p.acceleration[i] = ((e00 * from_[i] + e01 * to_[i]) / h_ + e10 * m_from_[i] + e11 * m_to_[i]) / h_;
  }
  return p;
}

}  // namespace rotconv::core
