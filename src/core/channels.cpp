#include "core/channels.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/matrix.hpp"

namespace rotconv::core {

void natural_spline_moments(std::span<const double> times, std::span<const Angles3> values, std::span<Angles3> moments) {
  const std::size_t n = values.size() - 1;  // segments
  for (Angles3& m : moments) m = {0, 0, 0};
  if (n < 2) return;
  // Thomas' algorithm on the interior keys 1..n-1: forward elimination, keeping each row's
  // upper coefficient over its pivot (c) and right side over its pivot (moments), then back
  // substitution. The pivots stay above h_k-1 + h_k, so nothing grows.
  std::vector<double> c(n);
  auto h = [&](std::size_t k) { return times[k + 1] - times[k]; };
  for (std::size_t k = 1; k < n; ++k) {
    const double lower = h(k - 1), upper = h(k);
    const double pivot = 2 * (lower + upper) - (k > 1 ? lower * c[k - 1] : 0);
    c[k] = upper / pivot;
    for (int i = 0; i < 3; ++i) {
      const double rhs = 6 * ((values[k + 1][i] - values[k][i]) / upper - (values[k][i] - values[k - 1][i]) / lower);
      moments[k][i] = (rhs - (k > 1 ? lower * moments[k - 1][i] : 0)) / pivot;
    }
  }
  for (std::size_t k = n - 1; k-- > 1;)
    for (int i = 0; i < 3; ++i) moments[k][i] -= c[k] * moments[k + 1][i];
}

ChannelPoint ChannelSegment::at(double tau) const {
  ChannelPoint p;
  if (tau == 0) {  // the key itself, exactly
    p.value = from_;
    for (int i = 0; i < 3; ++i) {
      p.rate[i] = (to_[i] - from_[i]) / h_ - h_ * (2 * m_from_[i] + m_to_[i]) / 6;
      p.acceleration[i] = m_from_[i];
    }
    return p;
  }
  const double b = tau / h_, a = 1 - b;
  for (int i = 0; i < 3; ++i) {
    p.value[i] = a * from_[i] + b * to_[i] + ((a * a * a - a) * m_from_[i] + (b * b * b - b) * m_to_[i]) * (h_ * h_) / 6;
    p.rate[i] = (to_[i] - from_[i]) / h_ - (3 * a * a - 1) * h_ / 6 * m_from_[i] + (3 * b * b - 1) * h_ / 6 * m_to_[i];
    p.acceleration[i] = a * m_from_[i] + b * m_to_[i];
  }
  return p;
}

EulerRates euler_rates(const EulerSequence& seq, const Angles3& angles, const Angles3& rates,
                       const Angles3& accelerations) {
  // The factors in the order they multiply (see the header).
  int axis[3];
  double s[3], ds[3], dds[3];
  for (int k = 0; k < 3; ++k) {
    const int j = seq.intrinsic ? k : 2 - k;
    axis[k] = seq.axes[j];
    s[k] = angles[j];
    ds[k] = rates[j];
    dds[k] = accelerations[j];
  }
  Matrix3 p = kIdentity3;  // P_k
  EulerRates r;
  Vec3 w{0, 0, 0};         // w_k: the velocity of the factors before k
  for (int k = 0; k < 3; ++k) {
    const Vec3 u{p[0][axis[k]], p[1][axis[k]], p[2][axis[k]]};  // P_k e_bk: a column of P_k
    const Vec3 turn = cross(w, u);
    for (int i = 0; i < 3; ++i) {
      r.acceleration[i] += dds[k] * u[i] + ds[k] * turn[i];
      w[i] += ds[k] * u[i];
    }
    p = p * elementary_matrix(axis[k], SinCos{std::sin(s[k]), std::cos(s[k])});
  }
  r.velocity = w;
  const Matrix3 rt = transpose(p);  // p is R now
  r.body_velocity = rt * r.velocity;
  r.body_acceleration = rt * r.acceleration;
  return r;
}

EulerRates channel_rates(const Form& form, const ChannelPoint& channels, AngleUnit unit) {
  Angles3 angles, rates, accelerations;
  for (int k = 0; k < 3; ++k) {
    const int n = form.angle_number(k);
    const double sign = form.angle_sign(k);
    angles[k] = sign * to_radians(channels.value[n], unit);
    rates[k] = sign * to_radians(channels.rate[n], unit);
    accelerations[k] = sign * to_radians(channels.acceleration[n], unit);
  }
  return euler_rates(form.sequence, angles, rates, accelerations);
}

}  // namespace rotconv::core
