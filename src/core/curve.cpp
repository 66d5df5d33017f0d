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

CurveSampler::CurveSampler(Method method, bool long_way, bool translated)
    : curve_(make_curve(method, long_way)), translated_(translated) {}

void CurveSampler::forget_before(std::size_t k) {
  forgotten_ = std::max(forgotten_, std::min(k - std::min(k, base_), keys_.size()));
  // The few keys still needed move to the front once many are forgotten.
  if (forgotten_ >= 64 && forgotten_ * 2 >= keys_.size()) {
    keys_.erase(keys_.begin(), keys_.begin() + static_cast<std::ptrdiff_t>(forgotten_));
    base_ += forgotten_;
    forgotten_ = 0;
  }
}

bool CurveSampler::solve() {
  return curve_.solve(size(), [&](std::size_t k) { return key(k).curve; });
}

const CurveSegment& CurveSampler::segment(std::size_t i) {
  if (made_ != i) {
    const std::size_t n = size();
    segment_ = curve_.segment(i, i > 0 ? &key(i - 1).curve : nullptr, key(i).curve, key(i + 1).curve,
                              i + 2 < n ? &key(i + 2).curve : nullptr);
    made_ = i;
  }
  return segment_;
}

SamplePoint CurveSampler::between(std::size_t i, double tau, RateOrder order) {
  const CurveSegment& s = segment(i);
  const double h = s.duration();
  tau = std::clamp(tau, 0.0, h);
  const CurvePoint c = s.at(tau, order);
  SamplePoint p;
  if (channels()) {
    p.channels = c.channels;
  } else {
    p.rotation = sample_rotation(c.q, key(i).rotation, key(i + 1).rotation, tau / h, translated_);
    p.rates = c.rates;
  }
  return p;
}

SamplePoint CurveSampler::at_key(std::size_t k, RateOrder order) {
  SamplePoint p;
  p.key = static_cast<long>(k);
  p.rotation = key(k).rotation;
  if (order != RateOrder::None) {
    const bool last = k + 1 >= size();
    const CurveSegment& s = segment(last ? k - 1 : k);
    const CurvePoint c = s.at(last ? s.duration() : 0, order);
    p.channels = c.channels;
    p.rates = c.rates;
  }
  return p;
}

std::size_t CurveSampler::find(double t) {
  // Samples mostly come in order: try the last segment (and the next) before searching.
  const std::size_t n = size();
  std::size_t i = last_segment_;
  if (!(i + 1 < n && time(i) <= t && t < time(i + 1))) {
    if (i + 2 < n && time(i + 1) <= t && t < time(i + 2)) {
      ++i;
    } else {
      const auto it = std::upper_bound(keys_.begin(), keys_.end(), t,
                                       [](double x, const SampleKey& k) { return x < k.curve.time; });
      i = base_ + static_cast<std::size_t>(it - keys_.begin()) - 1;
    }
    last_segment_ = i;
  }
  return i;
}

SamplePoint CurveSampler::at(double t, RateOrder order) {
  const std::size_t n = size();
  const double first = time(0), last = time(n - 1);
  if (channels()) {
    const double c = std::clamp(t, first, last);
    // The segment that starts at or before c (the last one for c at the last key).
    const std::size_t i = c <= first ? 0 : std::min(find(c), n - 2);
    const CurveSegment& s = segment(i);
    SamplePoint p;
    if (c >= last) {
      p.key = static_cast<long>(n - 1);
      p.channels = s.at(last - time(i), RateOrder::None).channels;
      p.channels.value = key(n - 1).curve.channels;
    } else {
      const double tau = std::max(0.0, c - time(i));
      if (tau == 0) p.key = static_cast<long>(i);
      p.channels = s.at(tau, RateOrder::None).channels;
    }
    if (p.key >= 0) p.rotation = key(static_cast<std::size_t>(p.key)).rotation;
    return p;
  }
  // Outside the keys' times the end key is held: no motion.
  if (t <= first || t >= last) {
    if (order == RateOrder::None || t < first || t > last) {
      SamplePoint p;
      p.key = static_cast<long>(t <= first ? 0 : n - 1);
      p.rotation = key(static_cast<std::size_t>(p.key)).rotation;
      return p;
    }
  }
  // At a key: the key itself, and the rates of the segment that starts there (at the last key,
  // of the one that ends there). Elsewhere the segment's rotation.
  const std::size_t i = t >= last ? n - 2 : find(t);
  if (t >= last) return at_key(n - 1, order);
  if (t == time(i)) return at_key(i, order);
  return between(i, t - time(i), order);
}

Interpolator::Interpolator(std::vector<Quaternion> keys, std::vector<double> times, Method method, bool long_way,
                           std::vector<Angles3> channels)
    : sampler_(method, long_way, false) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    bool half_turn = false;
    CurveKey k;
    k.q = sampler_.curve().sign_key(i > 0 ? &sampler_.key(i - 1).curve.q : nullptr, keys[i], &half_turn);
    k.time = times[i];
    if (i < channels.size()) k.channels = channels[i];
    sampler_.push(k, Rotation::from_quaternion(k.q), {});
    if (half_turn) half_turns_.push_back(i);
  }
  if (sampler_.curve().lookahead() == 0) solved_ = sampler_.solve();
}

Quaternion Interpolator::at(double t, long* key) const {
  const SamplePoint p = sampler_.at(t, RateOrder::None);
  if (key) *key = p.key;
  return p.key >= 0 ? sampler_.key(static_cast<std::size_t>(p.key)).curve.q : p.rotation.q();
}

Quaternion Interpolator::at(double t, RateOrder order, Rates& rates, long* key) const {
  const SamplePoint p = sampler_.at(t, order);
  rates = p.rates;
  if (key) *key = p.key;
  return p.key >= 0 ? sampler_.key(static_cast<std::size_t>(p.key)).curve.q : p.rotation.q();
}

ChannelPoint Interpolator::channels_at(double t, long* key) const {
  const SamplePoint p = sampler_.at(t, RateOrder::None);
  if (key) *key = p.key;
  return p.channels;
}

}  // namespace rotconv::core
