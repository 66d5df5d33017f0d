// The sequence engine: one curve through keys at increasing times, whatever the method, for
// interp (keys at u = k / (K - 1)) and resample (keys at their times) alike.
//
// A Curve is made by its method (make_curve, the method factory: slerp, nlerp, squad, bezier,
// cubic, cubic:symmetric, channels:linear, channels:cubic; the maths of each is in
// core/interpolation.hpp and core/channels.hpp). It is sampled a segment at a time: segment i
// (key i to key i + 1, tau = t - t_i in [0, h_i]) is made from the keys around it, and gives the
// value and its derivatives at tau (CurvePoint). The methods whose segment needs only the keys
// next to it stream: lookahead() keys past the segment's end (1: slerp, nlerp, channels:linear;
// 2: squad and bezier, whose segment also needs the key before), so a sampler holds a window
// of four keys. The splines (cubic, cubic:symmetric, channels:cubic) tie every segment to every
// key: lookahead() is 0 and solve() is given all the keys once, before any segment is made.
//
// CurveSampler, below, is the one sampler of interp and resample: the keys (a window, or all),
// each segment made once, a sample at a key (the key as read) or between keys.
//
// The quaternion methods' sign step is here alone (sign_key): each key's q or -q, whichever is
// nearer the key before (the shorter way, Shoemake 1985), or farther with long_way.
//
// A new method: a Method (interpolation.hpp), its segment's maths, and its case in make_curve,
// CurveSegment's constructor and CurveSegment::at (curve.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

#include "core/channels.hpp"
#include "core/interpolation.hpp"
#include "core/rates.hpp"

namespace rotconv::core {

// A key as a curve takes it.
struct CurveKey {
  Quaternion q;         // quaternion methods: the rotation, its sign chosen (sign_key)
  Angles3 channels{};   // channel methods: the Euler form's numbers as read
  double time = 0;      // strictly increasing from key to key
};

// The curve at one time: the rotation (quaternion methods) or the channels' values with their
// first and second derivatives (channel methods), and the quaternion methods' rates up to the
// order asked (the others 0), in radians per unit of time.
struct CurvePoint {
  Quaternion q;
  ChannelPoint channels;
  Rates rates;
};

// One segment's curve, key i to key i + 1, as its method makes it.
class CurveSegment {
 public:
  CurveSegment() = default;
  // The curve at tau = t - t_i, 0 <= tau <= h_i; at tau = 0 the key's own values (channels).
  CurvePoint at(double tau, RateOrder order) const;
  double duration() const { return h_; }

 private:
  friend class Curve;
  enum class Kind { Arc, Cubic, Channels };
  Kind kind_ = Kind::Arc;
  double h_ = 1;
  Segment arc_;            // slerp, nlerp, squad, bezier
  CubicSegment cubic_;     // cubic, cubic:symmetric
  ChannelSegment channel_; // channels:linear, channels:cubic
};

class Curve {
 public:
  // Keys past a segment's end that its curve needs (the one before it too for 2), or 0: every
  // key, given to solve() first.
  std::size_t lookahead() const { return lookahead_; }
  bool channels() const { return core::channels(method_); }
  Method method() const { return method_; }

  // The sign step of the quaternion methods, the one place it is made: q or -q, whichever is
  // nearer the key before's signed q (q . before >= 0), or farther with long_way; the first key
  // (before null) and the channel methods' keys keep q. Keys exactly a half turn apart
  // (q . before = 0) have no nearer or farther sign: q is kept as given, and *half_turn (if
  // given) says so. *negated (if given): whether -q was taken.
  Quaternion sign_key(const Quaternion* before, const Quaternion& q, bool* half_turn = nullptr,
                      bool* negated = nullptr) const;

  // The splines: key(k) for k = 0 .. n - 1 in order (signs chosen, times from the first key),
  // n >= 2; keeps what each segment needs of them (the cubic's rotation vectors and key rates,
  // the channel spline's moments). False if the cubic's key rates do not settle (cubic_rates).
  bool solve(std::size_t n, const std::function<CurveKey(std::size_t)>& key);

  // Segment i from its keys: before = key i - 1 (null at the first), from = key i, to = key i + 1,
  // after = key i + 2 (null at the last). The splines use solve()'s data of segment i.
  CurveSegment segment(std::size_t i, const CurveKey* before, const CurveKey& from, const CurveKey& to,
                       const CurveKey* after) const;

 private:
  friend Curve make_curve(Method method, bool long_way);
  Method method_ = Method::Slerp;
  bool long_way_ = false;
  std::size_t lookahead_ = 1;
  double centre_ = 0;            // cubic: 0, cubic:symmetric: 1/2
  std::vector<Vec3> r_, w_;      // cubic: each segment's rotation vector, each key's rate
  std::vector<Angles3> moments_; // channels:cubic: each key's second derivatives
};

// The method factory.
Curve make_curve(Method method, bool long_way);

// A sample's rotation: the curve's q between keys a and b, at u = tau / h of the segment; with
// `translated` (matrix4 keys) the translation moves linearly from a's to b's.
Rotation sample_rotation(const Quaternion& q, const Rotation& a, const Rotation& b, double u, bool translated);

// A key as the sampler keeps it: the curve's key, and what a sample at the key writes (its
// rotation and its form's numbers, as read).
struct SampleKey {
  CurveKey curve;
  Rotation rotation;
  std::array<double, 16> numbers{};

  // A constructor, not aggregate initialization, for emplace_back: clang 14 (the sanitizer
  // build's) has no parenthesized aggregate initialization.
  SampleKey() = default;
  SampleKey(const CurveKey& c, const Rotation& r) : curve(c), rotation(r) {}
};

// One sample of the curve. At a key (key >= 0): that key's rotation as read (no interpolation:
// its numbers are written as read). Between keys: the curve's rotation (quaternion methods; a
// matrix4's translation moved linearly) or the channels' values (channel methods: their
// rotation is the caller's to decode). The rates up to the order asked: the quaternion methods'
// in `rates`, the channel methods' derivatives in `channels`.
struct SamplePoint {
  Rotation rotation;
  ChannelPoint channels;
  Rates rates;
  long key = -1;
};

// The one sampler of a curve, for interp (keys at u = k / (K - 1), every key held, sampled at any
// u) and resample (keys at their times, streamed through a window where the method allows):
// the keys in time order (signs chosen, Curve::sign_key), each segment made once from the keys
// around it, and the samples of it (at a key: the key itself; between: the curve, with a
// matrix4's translation).
class CurveSampler {
 public:
  // translated: the keys are matrix4s (their translations are interpolated linearly).
  CurveSampler(Method method, bool long_way, bool translated);

  const Curve& curve() const { return curve_; }
  bool channels() const { return curve_.channels(); }

  // The next key (times strictly increasing).
  void push(const CurveKey& curve, const Rotation& rotation, const std::array<double, 16>& numbers) {
    push(curve, rotation, numbers.data(), numbers.size());
  }
  // The same from the first n of the form's numbers (the others 0): made in place, no copy.
  void push(const CurveKey& curve, const Rotation& rotation, const double* numbers, std::size_t n) {
    SampleKey& k = keys_.emplace_back(curve, rotation);
    std::copy(numbers, numbers + n, k.numbers.begin());
  }
  // Every key at once, in time order (signs chosen), before any other.
  void adopt(std::vector<SampleKey> keys) { keys_ = std::move(keys); }
  // The keys pushed so far, and key k of them (k not forgotten).
  std::size_t size() const { return base_ + keys_.size(); }
  const SampleKey& key(std::size_t k) const { return keys_[k - base_]; }
  double time(std::size_t k) const { return key(k).curve.time; }
  // Streaming: the keys before k are no longer needed.
  void forget_before(std::size_t k);
  // The splines (lookahead 0): solve for what each segment needs (Curve::solve), from the keys
  // held, or from the n keys `key` gives before any is pushed.
  bool solve();
  bool solve(std::size_t n, const std::function<CurveKey(std::size_t)>& key) { return curve_.solve(n, key); }

  // Segment i (key i to key i + 1), made once (the last made is kept), from the keys around it
  // (its `after`, key i + 2, if pushed: a streaming caller makes it once the curve's lookahead
  // keys are in, or the keys have ended).
  const CurveSegment& segment(std::size_t i);
  // Segment i's sample at tau = t - t_i (clamped to [0, h_i]).
  SamplePoint between(std::size_t i, double tau, RateOrder order);
  // The sample at key k: the key, with the rates of the segment that starts there (at the last
  // key pushed, of the one that ends there).
  SamplePoint at_key(std::size_t k, RateOrder order);

  // Every key held (interp): the segment i with t_i <= t < t_i+1, for t inside (t_0, t_n).
  std::size_t find(double t);
  // Every key held: the sample at time t, clamped to [t_0, t_n] (the end key held, no motion).
  // At a key's time exactly, that key (its rates those of the segment that starts there; at the
  // last key, of the one that ends there). The channel methods: the segment that starts at or
  // before t (at or past the last key, the last segment), its derivatives at t.
  SamplePoint at(double t, RateOrder order);

 private:
  Curve curve_;
  bool translated_;
  std::vector<SampleKey> keys_;  // from key base_ (a window moved up now and then: no node a key)
  std::size_t base_ = 0;         // the index of keys_.front()
  std::size_t forgotten_ = 0;    // keys before base_ + forgotten_ are no longer needed
  std::size_t made_ = static_cast<std::size_t>(-1);
  CurveSegment segment_;
  std::size_t last_segment_ = 0;  // find(): where the last sample fell
};

// A curve with all its keys in memory, sampled at any time (interp, and the tests).
class Interpolator {
 public:
  // keys: unit quaternions (signs as given: chosen here) and, for the channel methods, their
  // numbers; times strictly increasing; at least two keys.
  Interpolator(std::vector<Quaternion> keys, std::vector<double> times, Method method, bool long_way,
               std::vector<Angles3> channels = {});

  // The rotation at time t (clamped to [t_0, t_n]). If t is a key's time exactly, *key is set
  // to that key's index (else to -1) and the key itself is returned.
  Quaternion at(double t, long* key = nullptr) const;
  // The same, and the curve's rates at t up to `order` (the others 0), in radians per time
  // unit. At a key the rates are those of the segment that starts there (at the last key, of
  // the one that ends there): for slerp and nlerp, which are only C0 there, that is the key rule
  // of shared/CLI.md; squad's and bezier's accelerations jump there too. Outside [t_0, t_n]
  // (the end key held) they are 0.
  Quaternion at(double t, RateOrder order, Rates& rates, long* key = nullptr) const;
  // The channel methods: the channels at t (clamped), their derivatives those of the segment
  // that starts at or before t (at or past the last key, of the last segment); at a key's time
  // *key is its index and the values are the key's own.
  ChannelPoint channels_at(double t, long* key = nullptr) const;
  // False if the method is cubic and its key rates did not settle (see cubic_rates).
  bool solved() const { return solved_; }
  // The keys i (> 0) that are exactly a half turn from key i - 1 (see Curve::sign_key).
  const std::vector<std::size_t>& half_turns() const { return half_turns_; }

 private:
  // The keys (signs chosen) and the segment last made: at() changes it, so one Interpolator
  // must not be shared between threads.
  mutable CurveSampler sampler_;
  bool solved_ = true;
  std::vector<std::size_t> half_turns_;
};

}  // namespace rotconv::core
