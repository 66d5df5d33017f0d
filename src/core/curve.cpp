#include "core/curve.hpp"

#include <algorithm>
#include <utility>

#include "core/axis_angle.hpp"
#include "core/matrix.hpp"

namespace rotconv::core {

Curve make_curve(Method method, bool long_way) {
  Curve c;
  c.method_ = method;
  c.long_way_ = long_way;
  switch (method) {
    case Method::Slerp:
    case Method::Nlerp:
    case Method::ChannelsLinear: c.lookahead_ = 1; break;
    case Method::Squad:
    case Method::Bezier: c.lookahead_ = 2; break;
    case Method::Cubic: c.lookahead_ = 0; break;
    case Method::CubicSymmetric:
      c.lookahead_ = 0;
      c.centre_ = 0.5;
      break;
    case Method::ChannelsCubic: c.lookahead_ = 0; break;
  }
  return c;
}

Quaternion Curve::sign_key(const Quaternion* before, const Quaternion& q, bool* half_turn, bool* negated) const {
  if (half_turn) *half_turn = false;
  if (negated) *negated = false;
  if (!before || channels()) return q;
  const double d = dot(*before, q);
  if (half_turn) *half_turn = d == 0;
  const bool flip = long_way_ ? d > 0 : d < 0;
  if (negated) *negated = flip;
  return flip ? -q : q;
}

bool Curve::solve(std::size_t n, const std::function<CurveKey(std::size_t)>& key) {
  std::vector<double> times(n);
  if (method_ == Method::ChannelsCubic) {
    std::vector<Angles3> values(n);
    for (std::size_t k = 0; k < n; ++k) {
      const CurveKey a = key(k);
      times[k] = a.time;
      values[k] = a.channels;
    }
    moments_.resize(n);
    natural_spline_moments(times, values, moments_);
    return true;
  }
  if (method_ != Method::Cubic && method_ != Method::CubicSymmetric) return true;
  r_.resize(n - 1);
  w_.resize(n);
  Quaternion before;
  for (std::size_t k = 0; k < n; ++k) {
    const CurveKey a = key(k);
    times[k] = a.time;
    if (k > 0) r_[k - 1] = to_rotation_vector(conjugate(before) * a.q);
    before = a.q;
  }
  return cubic_rates(r_, times, w_, centre_);
}

CurveSegment Curve::segment(std::size_t i, const CurveKey* before, const CurveKey& from, const CurveKey& to,
                            const CurveKey* after) const {
  CurveSegment s;
  s.h_ = to.time - from.time;
  switch (method_) {
    case Method::ChannelsLinear:
    case Method::ChannelsCubic:
      s.kind_ = CurveSegment::Kind::Channels;
      s.channel_ = moments_.empty() ? ChannelSegment(from.channels, to.channels, s.h_)
                                    : ChannelSegment(from.channels, to.channels, s.h_, moments_[i], moments_[i + 1]);
      break;
    case Method::Cubic:
    case Method::CubicSymmetric:
      s.kind_ = CurveSegment::Kind::Cubic;
      s.cubic_ = CubicSegment(from.q, r_[i], s.h_, w_[i], w_[i + 1], centre_);
      break;
    case Method::Slerp:
    case Method::Nlerp:
    case Method::Squad:
    case Method::Bezier:
      s.arc_ = Segment(method_, before ? &before->q : nullptr, from.q, to.q, after ? &after->q : nullptr,
                       before ? from.time - before->time : 0, s.h_, after ? after->time - to.time : 0);
      break;
  }
  return s;
}

Rotation sample_rotation(const Quaternion& q, const Rotation& a, const Rotation& b, double u, bool translated) {
  Rotation r{q, to_matrix(q), {0, 0, 0}};
  if (translated)
    for (int k = 0; k < 3; ++k) r.translation[k] = (1 - u) * a.translation[k] + u * b.translation[k];
  return r;
}

CurvePoint CurveSegment::at(double tau, RateOrder order) const {
  CurvePoint p;
  switch (kind_) {
    case Kind::Arc: p.q = arc_.at(tau / h_, order, p.rates); break;
    case Kind::Cubic: p.q = cubic_.at(tau, order, p.rates); break;
    case Kind::Channels: p.channels = channel_.at(tau); break;
  }
  return p;
}

Interpolator::Interpolator(std::vector<Quaternion> keys, std::vector<double> times, Method method, bool long_way,
                           std::vector<Angles3> channels)
    : curve_(make_curve(method, long_way)) {
  keys_.resize(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    bool half_turn = false;
    keys_[i].q = curve_.sign_key(i > 0 ? &keys_[i - 1].q : nullptr, keys[i], &half_turn);
    keys_[i].time = times[i];
    if (i < channels.size()) keys_[i].channels = channels[i];
    if (half_turn) half_turns_.push_back(i);
  }
  if (curve_.lookahead() == 0) solved_ = curve_.solve(keys_.size(), [&](std::size_t k) { return keys_[k]; });
}

const CurveSegment& Interpolator::segment(std::size_t i) const {
  if (made_segment_ != i) {
    const std::size_t n = keys_.size();
    segment_ = curve_.segment(i, i > 0 ? &keys_[i - 1] : nullptr, keys_[i], keys_[i + 1], i + 2 < n ? &keys_[i + 2] : nullptr);
    made_segment_ = i;
  }
  return segment_;
}

std::size_t Interpolator::find(double t) const {
  // Samples mostly come in order: try the last segment (and the next) before searching.
  const std::size_t n = keys_.size();
  auto time = [&](std::size_t k) { return keys_[k].time; };
  std::size_t i = last_segment_;
  if (!(i + 1 < n && time(i) <= t && t < time(i + 1))) {
    if (i + 2 < n && time(i + 1) <= t && t < time(i + 2)) {
      ++i;
    } else {
      const auto it = std::upper_bound(keys_.begin(), keys_.end(), t, [](double x, const CurveKey& k) { return x < k.time; });
      i = static_cast<std::size_t>(it - keys_.begin()) - 1;
    }
    last_segment_ = i;
  }
  return i;
}

Quaternion Interpolator::at(double t, long* key) const {
  if (key) *key = -1;
  const std::size_t n = keys_.size();
  if (t <= keys_[0].time || t >= keys_[n - 1].time) {
    const std::size_t k = t <= keys_[0].time ? 0 : n - 1;
    if (key) *key = static_cast<long>(k);
    return keys_[k].q;
  }
  const std::size_t i = find(t);
  if (t == keys_[i].time) {
    if (key) *key = static_cast<long>(i);
    return keys_[i].q;
  }
  return segment(i).at(t - keys_[i].time, RateOrder::None).q;
}

Quaternion Interpolator::at(double t, RateOrder order, Rates& rates, long* key) const {
  rates = Rates{};
  const std::size_t n = keys_.size();
  const double last = keys_[n - 1].time;
  // Outside the keys' times the end key is held: no motion.
  if (order == RateOrder::None || t < keys_[0].time || t > last) return at(t, key);
  // At a key: the key itself, and the rates of the segment that starts there (at the last key,
  // of the one that ends there). Elsewhere the segment's rotation, the same as at()'s.
  const std::size_t i = t >= last ? n - 2 : find(t);
  const bool on_key = t == keys_[i].time || t >= last;
  if (key) *key = on_key ? static_cast<long>(t >= last ? n - 1 : i) : -1;
  const CurveSegment& s = segment(i);
  const CurvePoint p = s.at(std::min(t - keys_[i].time, s.duration()), order);
  rates = p.rates;
  return on_key ? keys_[t >= last ? n - 1 : i].q : p.q;
}

ChannelPoint Interpolator::channels_at(double t, long* key) const {
  const std::size_t n = keys_.size();
  // The segment that starts at or before t (the last one for t at or past the last key).
  const std::size_t i = t <= keys_[0].time ? 0 : std::min(find(t), n - 2);
  const CurveSegment& s = segment(i);
  if (key) *key = -1;
  if (t >= keys_[n - 1].time) {
    if (key) *key = static_cast<long>(n - 1);
    ChannelPoint p = s.at(keys_[n - 1].time - keys_[i].time, RateOrder::None).channels;
    p.value = keys_[n - 1].channels;
    return p;
  }
  const double tau = std::max(0.0, t - keys_[i].time);
  if (tau == 0 && key) *key = static_cast<long>(i);
  return s.at(tau, RateOrder::None).channels;
}

}  // namespace rotconv::core
