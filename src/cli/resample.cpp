// resample: keys (a time, then a rotation) in, samples at new times out.
//
// Times are exact (core/sampling.hpp says how each is written). slerp, nlerp, squad and bezier
// need only the keys around a sample, so the keys stream through a window of four and each
// sample is written as soon as the keys around it are read: constant memory. --count needs the
// last key's time before the first sample, and cubic solves for every key's rate at once: those
// keep the keys, compactly (each key's numbers as read and its time; the cubic adds r, t and w),
// and sample once all are read.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>

#include "cli/command.hpp"
#include "cli/emitter.hpp"
#include "cli/records.hpp"
#include "cli/sequence.hpp"
#include "core/axis_angle.hpp"
#include "core/channels.hpp"
#include "core/decimal.hpp"
#include "core/curve.hpp"
#include "core/sampling.hpp"
#include "core/tolerances.hpp"
#include "io/number.hpp"
#include "io/tokenizer.hpp"

namespace rotconv::cli {

namespace {

// A time: exact where it fits (a key's or a --times decimal, a grid time), else a double.
// (The members in this order: 48 bytes, copied for each key and sample.)
struct Time {
  core::Rational r;
  mutable double value = std::nan("");  // the double; for exact times made once, when first asked
  int decimals = 0;  // as written (exact decimals only)
  bool exact = false;
  // An exact time's value is r correctly rounded, read from the time's text (not made by
  // approx()): two such doubles that differ order their times the same way (rounding keeps
  // order), with no exact comparison.
  bool rounded = false;

  double approx() const {
    if (std::isnan(value)) value = core::to_double(r);
    return value;
  }
};

// A time read exactly: its double is the decimal's, correctly rounded (the one from_chars reads).
Time time_from_decimal(const core::Decimal& d, double value) {
  Time t;
  t.value = value;
  t.exact = true;
  t.r = core::to_rational(d);
  t.decimals = d.decimals;
  t.rounded = true;
  return t;
}

Time time_from_text(std::string_view text, double value) {
  if (const auto d = core::parse_decimal(text)) return time_from_decimal(*d, value);
  Time t;
  t.value = value;
  return t;
}

int compare(const Time& a, const Time& b) {
  if (a.exact && b.exact) {
    if (a.rounded && b.rounded && a.value != b.value) return a.value < b.value ? -1 : 1;
    return core::compare(a.r, b.r);
  }
  const double x = a.approx(), y = b.approx();
  return x < y ? -1 : x > y ? 1 : 0;
}

// t - t0 as a double: the exact difference where both are exact, so that epoch times keep
// every digit in the interpolation.
// *sure (if given): whether it is the exact difference's double (within an ulp of it), not the
// difference of the doubles.
double offset(const Time& t, const Time& t0, bool* sure = nullptr) {
  if (sure) *sure = t.exact && t0.exact;
  if (t.exact && t0.exact) {
    if (t0.r.num == 0) {  // keys from 0: t itself, correctly rounded either way
      // As read (from_chars): the same double as to_double's of a decimal of a 64-bit mantissa
      // (-0 aside).
      constexpr core::Int128 k64 = core::Int128(1) << 64;
      if (t.rounded && t.r.num != 0 && t.decimals <= 19 && t.r.num < k64 && t.r.num > -k64) return t.value;
      return core::to_double(t.r);
    }
    if (const auto d = core::subtract(t.r, t0.r)) return core::to_double(*d);
  }
  if (sure) *sure = false;
  return t.approx() - t0.approx();
}

// A time's text: the exact value in fixed notation (for key and --times times, as read), or
// the double as any number is written.
std::string time_text(const Time& t, const io::NumberFormat& number) {
  if (t.exact) {
    char buf[core::kFixedBuffer];
    // A time that is no finite decimal (a frame number in seconds, 1/24) as sampling.hpp says.
    const std::optional<int> decimals = core::finite_decimals(t.r);
    char* end = decimals ? core::write_fixed(buf, t.r, *decimals)
                         : core::write_time(buf, t.r, t.decimals, number.lossless ? 17 : number.precision);
    if (end) return std::string(buf, end);
  }
  return io::number_string(t.approx(), number);
}

// --key-fps: key times are frame numbers at F per second, read as seconds (t / F) or, with
// --fps G, as frames at the output's rate numbered on from the first key's (N + (t - t_0) G / F,
// N the first key's frame t_0 or --start-frame's). The factor, exactly where it fits.
struct TimeScale {
  bool on = false;
  bool frames = false;  // with --fps: output frames, numbered on from the first key's
  std::optional<core::Rational> exact;
  double value = 1;

  explicit TimeScale(const Config& c) : c_(c) {
    if (c.key_fps <= 0) return;
    on = true;
    frames = c.sampling == Config::Sampling::Fps;
    value = frames ? c.step / c.key_fps : 1 / c.key_fps;
    const auto key_fps = core::parse_decimal(c.key_fps_text);
    const auto fps = frames ? core::parse_decimal(c.step_text) : core::parse_decimal("1");
    if (!key_fps || !fps) return;
    const core::Rational f = core::to_rational(*key_fps), g = core::to_rational(*fps);
    if (const auto a = core::multiply(g, f.den)) exact = core::divide(*a, f.num);
  }

  // The first key's time as read (t_0). With --fps the output frames continue the keys'
  // numbering (CLI.md, "Times"): the first key is output frame N = t_0 (or --start-frame's).
  void set_first(const Time& first) {
    first_ = first;
    label_ = c_.start_frame_text.empty() ? first : time_from_text(c_.start_frame_text, c_.start_frame);
  }

  // A key's time as read, in the unit the samples are taken in.
  Time apply(const Time& t) const {
    if (!on) return t;
    Time out;
    if (t.exact && exact && (!frames || (first_.exact && label_.exact))) {
      std::optional<core::Rational> d = frames ? core::subtract(t.r, first_.r) : std::optional(t.r);
      if (d) d = core::multiply(*d, exact->num);
      if (d) d = core::divide(*d, exact->den);
      if (d && frames) d = core::add(*d, label_.r);
      if (d) {
        out.exact = true;
        out.r = *d;
        out.decimals = core::finite_decimals(*d).value_or(t.decimals);
        return out;
      }
    }
    out.value = frames ? label_.approx() + offset(t, first_) * value : t.approx() * value;
    return out;
  }

 private:
  const Config& c_;
  Time first_, label_;  // --fps: the first key's frame as read, and its output frame
};

// --key-fps with --fps: the samples are every output frame, a step of 1 in the scaled times.
bool frame_grid(const Config& c) { return c.key_fps > 0 && c.sampling == Config::Sampling::Fps; }

// Whether the times are written in the unit they are read in (CLI.md, "Times"): always but under
// --key-fps, there only as frames at the keys' own rate (--fps F with --key-fps F). Only then does
// the time column keep its header's name; else it is t.
bool written_as_read(const Config& c) {
  if (c.key_fps <= 0) return true;
  if (c.sampling != Config::Sampling::Fps) return false;  // seconds
  const auto f = core::parse_decimal(c.key_fps_text), g = core::parse_decimal(c.step_text);
  if (f && g) return core::compare(core::to_rational(*f), core::to_rational(*g)) == 0;
  return c.key_fps == c.step;
}

// The keys' unit of time in seconds' powers of ten (--time-unit): 1, 10^3, 10^6 or 10^9 units a
// second, exactly.
// --time-unit's name for 10^-exponent seconds.
const char* unit_name(int exponent) { return exponent == 9 ? "ns" : exponent == 6 ? "us" : exponent == 3 ? "ms" : "s"; }

double units_per_second(const Config& c) { return std::pow(10.0, c.time_exponent); }

// The step of the --fps or --dt grid in the unit the samples are taken in: 10^e / F for F per
// second, S 10^e for S seconds (10^e units a second), 1 for every output frame (--key-fps with
// --fps); exactly where it fits (F and S read as decimals).
struct GridStep {
  std::optional<core::Rational> exact;
  double value = 0;
};

GridStep grid_step(const Config& c) {
  GridStep s;
  if (frame_grid(c)) {
    s.exact = core::Rational{1, 1};
    s.value = 1;
    return s;
  }
  const bool fps = c.sampling == Config::Sampling::Fps;
  s.value = fps ? units_per_second(c) / c.step : c.step * units_per_second(c);
  if (const auto d = core::parse_decimal(c.step_text)) {
    const core::Rational given = core::to_rational(*d);
    const auto seconds = fps ? core::reciprocal(given) : std::optional(core::reduced(given));
    if (seconds) s.exact = core::multiply(*seconds, core::power_of_ten(c.time_exponent));
  }
  return s;
}

// The i-th --times time: exact from its text where it fits. (A Config made without the texts,
// not from the command line, has doubles only.)
Time listed_time(const Config& c, std::size_t i) {
  if (i < c.at_text.size()) return time_from_text(c.at_text[i], c.at[i]);
  Time t;
  t.value = c.at[i];
  return t;
}

// A key as read, for the sampler.
struct Key {
  core::Rotation rotation;        // as read
  std::array<double, 16> numbers{};  // the form's numbers as read
  core::Quaternion q;             // sign chosen against the previous key
  Time time;
};

// Storage in fixed chunks: no doubling peak, no copying as it grows.
template <class T>
class Chunked {
 public:
  void push_back(const T& v) {
    if (size_ % kChunk == 0) chunks_.emplace_back(new T[kChunk]);
    chunks_.back()[size_ % kChunk] = v;
    ++size_;
  }
  const T& operator[](std::size_t i) const { return chunks_[i / kChunk][i % kChunk]; }
  std::size_t size() const { return size_; }

 private:
  static constexpr std::size_t kChunk = 1 << 14;
  std::vector<std::unique_ptr<T[]>> chunks_;
  std::size_t size_ = 0;
};

// Keys kept for --count and cubic: the numbers as read, the time as a 64-bit mantissa, and a
// byte of its decimals and whether the sign step negated the key's quaternion (9 bytes), the
// rare time that needs more in a side list.
class KeyStore {
 public:
  explicit KeyStore(int numbers) : per_key_(static_cast<std::size_t>(numbers)) {}

  void push(const double* numbers, const Time& t, bool negated) {
    for (std::size_t i = 0; i < per_key_; ++i) numbers_.push_back(numbers[i]);
    const std::size_t k = mantissas_.size();
    const std::uint8_t sign = negated ? kNegated : 0;
    if (t.exact && t.r.num >= INT64_MIN && t.r.num <= INT64_MAX) {
      mantissas_.push_back(static_cast<std::int64_t>(t.r.num));
      tags_.push_back(static_cast<std::uint8_t>(t.decimals | sign));  // decimals <= 38 < kWide
    } else {
      mantissas_.push_back(0);
      tags_.push_back(kWide | sign);
      wide_.emplace_back(k, t);
    }
  }
  std::size_t size() const { return mantissas_.size(); }
  void numbers(std::size_t k, double* out) const {
    for (std::size_t i = 0; i < per_key_; ++i) out[i] = numbers_[k * per_key_ + i];
  }
  // Whether key k's quaternion is the negated one of its numbers (the sign step's choice).
  bool negated(std::size_t k) const { return (tags_[k] & kNegated) != 0; }
  Time time(std::size_t k) const {
    if (tags_[k] & kWide)
      return std::lower_bound(wide_.begin(), wide_.end(), k, [](const auto& w, std::size_t i) { return w.first < i; })->second;
    Time t;
    t.exact = true;
    t.decimals = tags_[k] & kDecimals;
    t.r = {mantissas_[k], core::power_of_ten(t.decimals)};
    return t;
  }

 private:
  static constexpr std::uint8_t kDecimals = 63, kWide = 64, kNegated = 128;
  std::size_t per_key_;
  Chunked<double> numbers_;
  Chunked<std::int64_t> mantissas_;
  Chunked<std::uint8_t> tags_;
  std::vector<std::pair<std::size_t, Time>> wide_;
};

// A sample time with what is written for it.
struct Sample {
  Time time;
  double offset = 0;
  bool sure = false;  // offset is the exact offset's double
  std::size_t order = 0;  // --times: the place in the list
};

// One sample, computed and waiting to be written (--times).
struct Held {
  bool ready = false;
  core::Rotation rotation;
  std::array<double, 16> numbers{};
  bool as_read = false;
  std::string text;
  bool skipped = false;  // reported, not written
  core::Rates rates;
};

// The samples: made and written in time order from the keys as they come.
class Sampler {
 public:
  // curve: the method's (a spline's solved before its first key is pushed).
  Sampler(const Config& c, Emitter& emitter, io::Output& out, Diagnostics& diag, core::CurveSampler& curve)
      : c_(c), writer_(c, emitter, out, diag, "t"), diag_(diag), curve_(curve),
        channels_(curve.channels()), order_(emitter.rate_order()),
        rate_scale_(frame_grid(c) ? c.step : units_per_second(c)) {
    grid_ = c.sampling == Config::Sampling::Fps || c.sampling == Config::Sampling::Dt ||
            c.sampling == Config::Sampling::Count;
    lookahead_ = std::max<std::size_t>(curve.curve().lookahead(), 1);  // a spline's segment: its two keys, once solved
    precision_ = c.number.lossless ? 17 : c.number.precision;
    if (!grid_) {
      for (std::size_t i = 0; i < c.at.size(); ++i) {
        Sample s;
        s.time = listed_time(c, i);
        s.order = i;
        listed_.push_back(s);
      }
      std::stable_sort(listed_.begin(), listed_.end(), [](const Sample& a, const Sample& b) { return compare(a.time, b.time) < 0; });
      held_.resize(listed_.size());
    }
  }

  // --count: the grid from the first key's time to the last's.
  void set_last(const Time& t0, const Time& t1) {
    count_ = c_.steps;
    if (t0.exact && t1.exact)
      if (const auto d = core::subtract(t1.r, t0.r))
        if (const auto s = core::divide(*d, c_.steps - 1)) exact_ = core::TimeGrid::make(t0.r, *s);
    if (exact_) step_exact_ = exact_->step();
    last_ = t1;
    step_ = (t1.approx() - t0.approx()) / static_cast<double>(c_.steps - 1);
    current_.reset();
  }

  // The next key; false to stop (the output failed or the sample limit was reached).
  bool push(const Key& key) { return push(key.rotation, key.numbers.data(), key.q, key.time); }
  // The same from its parts (the form's numbers as read, the quaternion its sign chosen): no
  // Key made and copied.
  bool push(const core::Rotation& rotation, const double* numbers, const core::Quaternion& q, const Time& time) {
    if (count_keys_ == 0) start(time);
    bool sure = false;
    const double since = offset(time, t0_, &sure);
    decimals_ = std::max(decimals_, time.exact ? time.decimals : 0);
    times_.push_back({time, since, decimals_, sure});
    const std::size_t n = static_cast<std::size_t>(c_.from.size());
    curve_.push({q, {numbers[0], numbers[1], numbers[2]}, since}, rotation, numbers, n);
    ++count_keys_;
    // Segment s needs keys s .. s + lookahead (s - 1 is kept for squad and bezier).
    while (!stopped_ && next_segment_ + lookahead_ < count_keys_) segment(next_segment_++);
    // The samples at the key where the next segment starts need no more keys: written now,
    // before any bad key after it. (Not so their rates: those of the segment that starts there.)
    if (order_ == core::RateOrder::None && count_keys_ >= 2 && next_segment_ < count_keys_) {
      const KeyTime& k = at(next_segment_);
      const core::SampleKey& next = curve_.key(next_segment_);
      while (!stopped_ && has_sample() && current_snaps(k, next_segment_)) {
        put(current(), next.rotation, next.numbers.data(), k.decimals);
        advance();
      }
    }
    return !stopped_;
  }

  // The keys have ended (there are at least two): the last segments and the samples at the last
  // key or beyond it.
  void finish() {
    while (!stopped_ && next_segment_ + 1 < count_keys_) segment(next_segment_++);
    if (stopped_) return;
    const KeyTime& last = at(count_keys_ - 1);
    const core::SampleKey& last_key = curve_.key(count_keys_ - 1);
    while (!stopped_ && has_sample()) {
      const Sample& s = current();  // valid until advance()
      const int cmp = compare(s.time, last.time);
      if (grid_ && cmp > 0 && !snaps(s, last)) break;
      if (cmp > 0 && !grid_ && !c_.clamp) break;  // outside: reported by the caller
      // At the last key, the rates of the segment that ends there; beyond it (--clamp), none.
      core::Rates rates;
      if (order_ != core::RateOrder::None && (cmp <= 0 || snaps(s, last))) {
        const core::SamplePoint p = curve_.at_key(count_keys_ - 1, order_);
        rates = channels_ ? channel_rates(c_, p.channels) : p.rates;
      }
      put(s, last_key.rotation, last_key.numbers.data(), last.decimals, &rates);
      advance();
      if (grid_ && cmp >= 0) break;
    }
  }

  // --times (without --clamp): whether every listed time lies within the keys' [t0, t1] (then
  // the samples are written), and the first that does not. (Given both ends: the stored methods
  // ask before the sampler has seen a key.)
  const Sample* outside(const Time& t0, const Time& t1) const {
    for (const Sample& s : listed_)
      if (compare(s.time, t0) < 0 || compare(s.time, t1) > 0) return &s;
    return nullptr;
  }

  // Writes the --times samples computed so far, in the list's order, up to the first that is
  // not.
  void release() {
    for (; released_ < held_.size() && held_[released_].ready && !stopped_; ++released_) {
      Held& h = held_[released_];
      if (!h.skipped) write(h.rotation, h.as_read ? h.numbers.data() : nullptr, h.text, &h.rates);
      h = Held{};
    }
  }

 private:
  void start(const Time& first) {
    t0_ = first;
    current_.reset();
    if (c_.sampling == Config::Sampling::Fps || c_.sampling == Config::Sampling::Dt) {
      const GridStep step = grid_step(c_);
      step_ = step.value;
      if (t0_.exact && step.exact) exact_ = core::TimeGrid::make(t0_.r, *step.exact);
      if (exact_) step_exact_ = exact_->step();
    }
  }

  // A key's time, its offset from the first key's, and the most decimals of the keys up to it.
  struct KeyTime {
    Time time;
    double offset = 0;
    int decimals = 0;
    bool sure = false;  // offset is the exact offset's double
  };
  const KeyTime& at(std::size_t k) const { return times_[k - base_]; }

  bool has_sample() const {
    if (!grid_) return next_listed_ < listed_.size();
    if (count_ >= 0 && k_ >= count_) return false;
    if (!exact_ || current_) return true;
    const auto t = exact_->at(k_);  // none past the 128-bit times: the grid ends there
    if (!t) return false;
    current_ = grid_sample(*t);      // for current()
    return true;
  }

  // The next sample (made once: the loops ask for it several times).
  const Sample& current() const {
    if (!current_) current_ = make_current();
    return *current_;
  }
  Sample make_current() const {
    if (!grid_) {
      Sample s = listed_[next_listed_];
      s.offset = offset(s.time, t0_, &s.sure);
      return s;
    }
    if (exact_) return grid_sample(*exact_->at(k_));
    Sample s;
    // Doubles, as before exact times: t0 + k/F (or k dt), afresh each time so that no error
    // accumulates; --count's last sample is the last key.
    const double kd = static_cast<double>(k_), t0 = t0_.approx();
    double t;
    if (count_ >= 0)
      t = k_ == count_ - 1 ? last_.approx() : t0 + (last_.approx() - t0) * kd / static_cast<double>(count_ - 1);
    else if (frame_grid(c_))
      t = t0 + kd;
    else  // k 10^e / F or k S 10^e, as one product and one quotient
      t = c_.sampling == Config::Sampling::Fps ? t0 + kd * units_per_second(c_) / c_.step
                                               : t0 + kd * (c_.step * units_per_second(c_));
    s.time.value = t;
    s.offset = t - t0;
    return s;
  }
  // The exact grid's sample k_ at time t.
  Sample grid_sample(const core::Rational& t) const {
    Sample s;
    s.time.exact = true;
    s.time.r = t;
    s.offset = exact_->offset(k_);
    s.sure = true;
    return s;
  }
  void advance() {
    current_.reset();
    if (grid_) ++k_;
    else ++next_listed_;
  }

  // Whether a grid sample is taken for the key at time t: exactly there, or (grid times) within
  // a kSampleSnapParts-th of a step of it.
  bool snaps(const Sample& s, const KeyTime& key) const {
    const Time& t = key.time;
    if (!grid_) return compare(s.time, t) == 0;
    if (s.time.exact && t.exact && exact_) {
      // Most samples are far from every key: told by their offsets from t0 (doubles, within
      // an ulp or two of the exact ones) before the exact test.
      const double gap = std::fabs(s.offset - key.offset);
      const double margin = core::kOffsetRounding * std::max(std::fabs(s.offset), std::fabs(key.offset));
      const double window = step_ / static_cast<double>(core::kSampleSnapParts);
      if (gap > 2 * window + margin) return false;
      // Likewise a sample on the key, or next to it (a key time written as 0.70000000000000007).
      if (s.sure && key.sure && gap + margin < window / 2) return true;
      return core::snaps(s.time.r, t.r, *step_exact_);
    }
    const double step = count_ >= 0 ? (last_.approx() - t0_.approx()) / static_cast<double>(count_ - 1) : step_;
    const double slack = std::max(step / static_cast<double>(core::kSampleSnapParts),
                                  core::kTimeRounding * std::max(std::fabs(t0_.approx()), std::fabs(t.approx())));
    return std::fabs(s.time.approx() - t.approx()) <= slack;
  }

  // snaps(current(), key), key the key of that index: remembered where it holds for a grid
  // sample, since segment() and then push() ask it of the same sample and key.
  bool current_snaps(const KeyTime& key, std::size_t index) {
    if (grid_ && snapped_sample_ == k_ && snapped_key_ == index) return true;
    if (!snaps(current(), key)) return false;
    if (grid_) {
      snapped_sample_ = k_;
      snapped_key_ = index;
    }
    return true;
  }

  // Whether the sample is before the key: told by their offsets from t0 (within an ulp or two
  // of the exact ones) where they are more than that apart.
  bool before(const Sample& s, const KeyTime& key) const {
    if (s.sure && key.sure) {
      const double margin = core::kOffsetRounding * std::max(std::fabs(s.offset), std::fabs(key.offset));
      if (key.offset - s.offset > margin) return true;
      if (s.offset - key.offset > margin) return false;
    }
    return compare(s.time, key.time) < 0;
  }

  // Segment i: key i to key i + 1, its samples.
  void segment(std::size_t i) {
    const KeyTime& a = at(i);
    const KeyTime& b = at(i + 1);
    const core::SampleKey& key = curve_.key(i);
    if (i == 0) {  // --times before the first key (--clamp): the first key
      while (!stopped_ && !grid_ && has_sample() && compare(current().time, a.time) < 0) {
        put(current(), key.rotation, key.numbers.data(), a.decimals);
        advance();
      }
    }
    while (!stopped_ && has_sample()) {
      const Sample& s = current();  // valid until advance()
      if ((grid_ && current_snaps(b, i + 1)) || !before(s, b)) break;
      if (snaps(s, a)) {
        core::Rates rates;
        if (order_ != core::RateOrder::None) {  // the rates of the segment that starts at the key
          const core::SamplePoint p = curve_.at_key(i, order_);
          rates = channels_ ? channel_rates(c_, p.channels) : p.rates;
        }
        put(s, key.rotation, key.numbers.data(), b.decimals, &rates);
      } else {
        const core::SamplePoint p = curve_.between(i, s.offset - a.offset, order_);
        if (channels_) {
          const core::Rates rates = order_ != core::RateOrder::None ? channel_rates(c_, p.channels) : core::Rates{};
          const core::Angles3 values = p.channels.value;
          auto rotation = writer_.decode_channels(values);
          if (rotation) {
            put(s, *rotation, values.data(), b.decimals, &rates);
          } else {  // keys near the largest doubles can take the spline beyond them
            diag_.error(fmt::format("sample (t {})", time_text(s.time, c_.number)), kChannelsNotFinite);
            if (!c_.keep_going) stopped_ = true;
            if (!grid_) held_[s.order] = Held{true, {}, {}, false, {}, true, {}};
          }
          advance();
          continue;
        }
        put(s, p.rotation, nullptr, b.decimals, &p.rates);
      }
      advance();
    }
    // The curve made, for the rates at the last key's samples should this be the last segment.
    if (order_ != core::RateOrder::None) curve_.segment(i);
    // Keep keys i .. i + 2 (the next segment's before, from, to, after).
    curve_.forget_before(i);
    // (The few still needed move to the front once many are done with: no deque's blocks.)
    if (i > base_ + 64 && (i - base_) * 2 >= times_.size()) {
      times_.erase(times_.begin(), times_.begin() + static_cast<std::ptrdiff_t>(i - base_));
      base_ = i;
    }
  }

  // One sample, with the rotation of a key (as_read: its numbers as read) or an interpolated one
  // (as_read: the channels' values, or none), and its rates (per the keys' unit of time).
  void put(const Sample& s, const core::Rotation& rotation, const double* as_read, int decimals,
           const core::Rates* rates = nullptr) {
    // Per second: the curve's rates are per unit of the times it was given (a nanosecond under
    // --time-unit ns, an output frame under --key-fps with --fps).
    if (rates && rate_scale_ != 1) {
      core::Rates scaled = *rates;
      for (int k = 0; k < 3; ++k) {
        scaled.velocity[k] *= rate_scale_;
        scaled.body_velocity[k] *= rate_scale_;
        scaled.acceleration[k] *= rate_scale_ * rate_scale_;
        scaled.body_acceleration[k] *= rate_scale_ * rate_scale_;
      }
      put_per_second(s, rotation, as_read, decimals, &scaled);
    } else {
      put_per_second(s, rotation, as_read, decimals, rates);
    }
  }
  void put_per_second(const Sample& s, const core::Rotation& rotation, const double* as_read, int decimals,
                      const core::Rates* rates) {
    if (grid_ && s.time.exact) {
      char buf[core::kFixedBuffer];
      // A finite grid's times have at most its decimals: written exactly, with no test (their
      // digits in 64 bits where they fit: t 10^D = n (10^D / q) for t = n / q).
      char* end = exact_ && exact_->decimals() ? grid_text(buf, s.time.r, *exact_->decimals())
                                               : core::write_time(buf, s.time.r, decimals, precision_);
      // Written from the buffer (no string made a sample).
      if (end) write(rotation, as_read, std::string_view(buf, static_cast<std::size_t>(end - buf)), rates);
      else write(rotation, as_read, io::number_string(s.time.approx(), c_.number), rates);
      return;
    }
    std::string text = time_text(s.time, c_.number);
    if (grid_) {
      write(rotation, as_read, text, rates);
      return;
    }
    Held& h = held_[s.order];
    h.ready = true;
    h.rotation = rotation;
    h.as_read = as_read != nullptr;
    if (as_read) std::copy(as_read, as_read + c_.from.size(), h.numbers.begin());
    h.text = std::move(text);
    h.rates = rates ? *rates : core::Rates{};
    if (c_.clamp) release();
  }

  // A finite grid's time t (of `decimals` decimals at most) as write_fixed writes it.
  char* grid_text(char* buf, const core::Rational& t, int decimals) {
    if (t.den != unit_den_) {  // the grid's denominator: the same every time
      unit_den_ = t.den;
      const core::Int128 power = decimals <= 18 ? core::power_of_ten(decimals) : 0;
      unit_ = power != 0 && power % t.den == 0 && power / t.den <= INT64_MAX ? static_cast<std::int64_t>(power / t.den) : 0;
    }
    std::int64_t v;
    if (unit_ != 0 && t.num >= INT64_MIN && t.num <= INT64_MAX &&
        !__builtin_mul_overflow(static_cast<std::int64_t>(t.num), unit_, &v))
      return core::write_fixed(buf, v, decimals);
    return core::write_fixed(buf, t, decimals);
  }

  void write(const core::Rotation& rotation, const double* as_read, std::string_view text,
             const core::Rates* rates) {
    if (!writer_.write(rotation, 0, text, as_read, rates)) stopped_ = true;
  }

  const Config& c_;
  SampleWriter writer_;
  Diagnostics& diag_;
  core::CurveSampler& curve_;     // the keys of the window (all of them, stored), the segments
  bool channels_;
  core::RateOrder order_;         // the rates wanted
  double rate_scale_ = 1;  // the sampled times' units a second (--time-unit; output frames with --key-fps)
  bool grid_ = false;
  std::size_t lookahead_ = 1;
  int precision_ = 15;
  Time t0_, last_;
  double step_ = 0;
  std::optional<core::TimeGrid> exact_;
  std::optional<core::Rational> step_exact_;
  long count_ = -1;  // --count: the number of samples
  long k_ = 0;       // the next grid sample
  core::Int128 unit_den_ = 0;     // grid_text(): the grid's denominator q, and 10^D / q (0: none)
  std::int64_t unit_ = 0;
  long snapped_sample_ = -1;      // current_snaps(): the grid sample and the key it was
  std::size_t snapped_key_ = 0;  // last found to snap to
  mutable std::optional<Sample> current_;  // current(), until advance()
  std::vector<Sample> listed_;  // --times, in time order
  std::size_t next_listed_ = 0;
  std::vector<Held> held_;      // --times, in the list's order
  std::size_t released_ = 0;
  std::vector<KeyTime> times_;  // the window's keys' times
  std::size_t base_ = 0;        // the key index of times_.front()
  std::size_t count_keys_ = 0;
  std::size_t next_segment_ = 0;
  int decimals_ = 0;
  bool stopped_ = false;
};

// The per-segment sample guard (CLI.md, "Times"): a segment between two keys that would get
// more than --max-samples samples (10^8 unless given) is refused before its first sample is
// written. Times in a smaller unit than the one assumed (integer nanoseconds read as seconds)
// would otherwise write 10^9 times the samples, for days. A segment's samples are those at
// times in [a, b): ceil((b - t0) / s) - ceil((a - t0) / s) of a grid from t0 with step s
// (--fps, --dt, --count), the listed times there (--times).
class SampleGuard {
 public:
  explicit SampleGuard(const Config& c) : c_(c) {
    if (c.sampling == Config::Sampling::Fps || c.sampling == Config::Sampling::Dt) {
      const GridStep step = grid_step(c);
      step_ = step.exact;
      step_value_ = step.value;
    } else if (c.sampling == Config::Sampling::Times) {
      for (std::size_t i = 0; i < c.at.size(); ++i) listed_.push_back(listed_time(c, i));
      std::sort(listed_.begin(), listed_.end(), [](const Time& a, const Time& b) { return compare(a, b) < 0; });
    }
  }

  // --count: its grid is known once the last key is (t1).
  void set_span(const Time& t0, const Time& t1) {
    if (t0.exact && t1.exact)
      if (const auto d = core::subtract(t1.r, t0.r)) step_ = core::divide(*d, c_.steps - 1);
    step_value_ = offset(t1, t0) / static_cast<double>(c_.steps - 1);
  }
  // Whether a segment can get too many at all (--count: not when N is within the limit).
  bool needed() const { return c_.sampling != Config::Sampling::Count || c_.steps > c_.max_samples; }

  // The samples of the segment from a to b (times as the samples are taken, t0 the first key's),
  // if they are more than the limit.
  std::optional<double> too_many(const Time& t0, const Time& a, const Time& b) const {
    const double limit = static_cast<double>(c_.max_samples);
    double n = 0;
    if (c_.sampling == Config::Sampling::Times) {
      auto first_at = [&](const Time& t) {
        return std::lower_bound(listed_.begin(), listed_.end(), t, [](const Time& x, const Time& y) { return compare(x, y) < 0; });
      };
      n = static_cast<double>(first_at(b) - first_at(a));
    } else if (clearly_within(a, b, limit) || offset(b, a) / step_value_ < limit * (1 - 1e-9) - 1) {
      return std::nullopt;  // clearly within (most segments): no exact count needed
    } else if (const auto exact = exact_count(t0, a, b)) {
      n = *exact;
    } else {
      n = std::ceil(offset(b, t0) / step_value_) - std::ceil(offset(a, t0) / step_value_);
    }
    if (!(n > limit)) return std::nullopt;
    return n;
  }

  // The refusal, said at the key b (read: the keys' times as read).
  std::string message(double n, const Time& a_read, const std::string& a_where, const Time& b_read) const {
    std::string count = n < 9e18 ? std::to_string(static_cast<long long>(n)) : fmt::format("about {:.3g}", n);
    std::string how;
    switch (c_.sampling) {
      case Config::Sampling::Fps: how = fmt::format(" at --fps {}", c_.step_text); break;
      case Config::Sampling::Dt: how = fmt::format(" at --dt {}", c_.step_text); break;
      case Config::Sampling::Count: how = fmt::format(" of --count {}", c_.steps); break;
      default: how = " of --times"; break;
    }
    if (c_.time_unit_given) how += fmt::format(" (--time-unit {})", unit_name(c_.time_exponent));
    const std::string limit = c_.max_samples == kDefaultMaxSamples
                                  ? fmt::format("more than the {} one segment may get (--max-samples N allows more)", c_.max_samples)
                                  : fmt::format("more than --max-samples {} allows", c_.max_samples);
    return fmt::format("{} samples{} from the key before ({}, t {}) to this one (t {}), {}: refused, none of them "
                       "written{}",
                       count, how, a_where, time_text(a_read, c_.number), time_text(b_read, c_.number), limit,
                       hint(b_read));
  }

 private:
  // Times as read whose doubles (each within half an ulp) are less than half the limit's steps
  // apart, by a margin far above their rounding: no exact difference needed.
  bool clearly_within(const Time& a, const Time& b, double limit) const {
    if (!a.rounded || !b.rounded) return false;
    const double margin = 1e-12 * std::max(std::fabs(a.value), std::fabs(b.value));
    return (b.value - a.value + margin) / step_value_ < limit / 2 - 1;
  }

  // ceil((b - t0) / s) - ceil((a - t0) / s) exactly, where it fits.
  std::optional<double> exact_count(const Time& t0, const Time& a, const Time& b) const {
    if (!step_ || !t0.exact || !a.exact || !b.exact) return std::nullopt;
    auto steps = [&](const Time& t) -> std::optional<core::Int128> {
      const auto d = core::subtract(t.r, t0.r);
      if (!d) return std::nullopt;
      const auto x = core::multiply(*d, step_->den);
      if (!x) return std::nullopt;
      const auto q = core::divide(*x, step_->num);  // (t - t0) / s >= 0, reduced
      if (!q) return std::nullopt;
      return q->num / q->den + (q->num % q->den != 0 ? 1 : 0);
    };
    const auto sb = steps(b), sa = steps(a);
    if (!sb || !sa) return std::nullopt;
    return static_cast<double>(*sb - *sa);
  }

  // Integer times this large are more likely nanoseconds (epoch stamps), microseconds or
  // milliseconds than seconds: said when neither --time-unit nor --key-fps says what they are.
  std::string hint(const Time& t) const {
    if (c_.time_unit_given || c_.key_fps > 0 || !t.exact) return {};
    if (c_.sampling != Config::Sampling::Fps && c_.sampling != Config::Sampling::Dt) return {};
    const core::Rational r = core::absolute(core::reduced(t.r));
    if (r.den != 1) return {};
    struct Unit {
      int exponent;
      const char* name;
      const char* words;
    };
    for (const Unit u : {Unit{17, "ns", "nanoseconds"}, Unit{14, "us", "microseconds"}, Unit{11, "ms", "milliseconds"}})
      if (r.num >= core::power_of_ten(u.exponent))
        return fmt::format("; integer times of 1e{} or more look like {}: --time-unit {}", u.exponent, u.words, u.name);
    return {};
  }

  const Config& c_;
  std::optional<core::Rational> step_;
  double step_value_ = 1;
  std::vector<Time> listed_;  // --times, in time order
};

// Reads the keys (for LineLoop and read_positional): each good key goes to the sampler
// (streaming) or the store.
class ResampleJob {
 public:
  ResampleJob(const Config& c, Diagnostics& diag, Emitter& emitter, const core::Curve& curve, Sampler* sampler,
              KeyStore* store)
      : c_(c), diag_(diag), reader_(c, diag, true), emitter_(emitter), curve_(curve), sampler_(sampler), store_(store),
        scale_(c), guard_(c) {
    fast_ok_ = c.cols.empty() && c.time_col.empty() && !io::reference_paths();
    // Only the trigonometry the outputs need (the curve needs the quaternion).
    policy_.need_matrix = core::needs(emitter.forms()).matrix;
    policy_.need_quaternion = true;
  }

  RecordReader& reader() { return reader_; }
  std::size_t keys() const { return keys_; }
  const Time& first() const { return first_; }
  const Time& last() const { return last_; }
  bool stopped() const { return stopped_; }

  bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view) {
    if (!named_) {  // the header (if any) is known now, before any output
      const auto names = reader_.header_names();
      emitter_.set_input_names(written_as_read(c_) ? names.first : std::string(), names.second);
      named_ = true;
    }
    if (!reader_.parse(fields, count, where, record_)) return c_.keep_going;
    return key(where);
  }

  // The common key without the field bookkeeping: a line of exactly a time and the form's
  // numbers, after the first record. Anything unusual goes the general way, which says what is
  // wrong.
  int fast(std::string_view line, long number) {
    const std::size_t n = static_cast<std::size_t>(c_.from.size()) + 1;
    const std::size_t expected = reader_.expected_fields();
    double numbers[kMaxRecordNumbers + 1];
    std::string_view time_text;  // the first field, as written
    core::Decimal decimal;
    bool read = false;  // a common decimal, read as the field was found
    if (!fast_ok_ || !named_ || n > kMaxRecordNumbers + 1 || (expected != 0 && expected != n) ||
        !io::simple_numbers_after_first(line, static_cast<int>(n), numbers, reader_.delimiter(), time_text, &decimal,
                                        &read))
      return 0;
    // The time read once, as a decimal, its double made from it (the same as parse_number's);
    // one that is no such decimal as any number, or the general way says what is wrong.
    const std::optional<core::Decimal> exact = read ? std::optional(decimal) : core::parse_decimal(time_text);
    if (exact) numbers[0] = core::to_double(*exact);
    else if (io::parse_number(time_text, numbers[0]) != io::NumberError::None) return 0;
    record_.time_text = time_text;
    record_.time = numbers[0];
    std::copy(numbers + 1, numbers + n, record_.numbers);
    record_.named = false;
    record_.stamp = false;
    Location where;
    where.line = number;
    if (reader_.watching_radians() && reader_.radians_suspect(record_.numbers))
      reader_.check_radians(record_.numbers, where.record());
    return key(where, exact ? &*exact : nullptr) ? 1 : -1;
  }

  // A key read (its record parsed into record_; exact: its time's decimal, if read already).
  bool key(const Location& where, const core::Decimal* exact = nullptr) {
    auto rotation = rotation_of(c_, policy_, record_, reader_, where, diag_);
    if (!rotation) return c_.keep_going;
    if (record_.stamp && c_.time_exponent != 0) {  // a stamp counts seconds, whatever the column's unit
      diag_.error(where.record(), fmt::format("the time is a ROS stamp, in seconds: --time-unit {} does not apply to it "
                                              "(leave --time-unit out for stamps)",
                                              unit_name(c_.time_exponent)));
      return c_.keep_going;
    }
    // As written (frames with --key-fps).
    const Time read = exact ? time_from_decimal(*exact, record_.time) : time_from_text(record_.time_text, record_.time);
    if (keys_ > 0 && compare(read, last_read_) <= 0) {
      diag_.error(where.record(), fmt::format("time {} is not after the previous key's ({}, {}): times must increase",
                                              time_text(read, c_.number), time_text(last_read_, c_.number),
                                              previous_where()));
      return c_.keep_going;
    }
    if (keys_ == 0) scale_.set_first(read);
    std::optional<Time> scaled;
    const Time& t = scale_.on ? scaled.emplace(scale_.apply(read)) : read;  // no copy without --key-fps
    if (keys_ > 0 && c_.sampling != Config::Sampling::Count)
      if (const auto n = guard_.too_many(first_, last_, t)) {
        diag_.error(where.record(), guard_.message(*n, last_read_, previous_where(), read));
        refused_ = true;
        return false;
      }
    if (keys_ == 0) first_ = t;
    last_ = t;
    last_read_ = read;
    // The sign step, here for every path (the stored keys keep its choice).
    bool half_turn = false, negated = false;
    const core::Quaternion q = curve_.sign_key(keys_ > 0 ? &previous_q_ : nullptr, rotation->q(), &half_turn, &negated);
    if (half_turn) warn_half_turn(c_, diag_, where.record(), previous_where());
    previous_q_ = q;
    // Where it was read, the text made only for a message (a line's from its number).
    previous_line_ = where.positional || where.json ? -1 : where.line;
    if (previous_line_ < 0) previous_where_ = where.record();
    ++keys_;
    if (store_) {
      store_->push(record_.numbers, read, negated);
      if (c_.sampling == Config::Sampling::Count && guard_.needed()) places_.push_back(where.record());
      return true;
    }
    if (!sampler_->push(*rotation, record_.numbers, q, t)) {
      stopped_ = true;
      return false;
    }
    return true;
  }

  // --count, once every key is read: the first segment that gets too many samples is said
  // (true), before any is written.
  bool refuse_count(const KeyStore& store) {
    if (!guard_.needed()) return false;
    guard_.set_span(first_, last_);
    Time a = first_;
    for (std::size_t k = 1; k < store.size(); ++k) {
      const Time b = scale_.apply(store.time(k));
      if (const auto n = guard_.too_many(first_, a, b)) {
        diag_.error(places_[k], guard_.message(*n, store.time(k - 1), places_[k - 1], store.time(k)));
        return refused_ = true;
      }
      a = b;
    }
    return false;
  }
  // A segment was refused (the guard said so).
  bool refused() const { return refused_; }
  // --key-fps: how key times become the samples' (see TimeScale).
  const TimeScale& scale() const { return scale_; }

 private:
  const Config& c_;
  Diagnostics& diag_;
  RecordReader reader_;
  Emitter& emitter_;
  const core::Curve& curve_;
  Record record_;
  Sampler* sampler_;
  KeyStore* store_;
  TimeScale scale_;
  bool named_ = false;
  std::size_t keys_ = 0;
  Time first_, last_;  // in the unit the samples are taken in
  Time last_read_;     // as written
  core::Quaternion previous_q_;
  long previous_line_ = -1;     // the previous key's line, or -1: its place is previous_where_
  std::string previous_where_;
  std::string previous_where() const {
    return previous_line_ >= 0 ? fmt::format("line {}", previous_line_) : previous_where_;
  }
  bool fast_ok_ = false;
  core::InputPolicy policy_ = c_.policy;
  SampleGuard guard_;
  std::vector<std::string> places_;  // --count beyond the limit: where each key was read
  bool stopped_ = false;
  bool refused_ = false;
};

// resample: the keys streamed through a window (slerp, nlerp, squad, bezier at --fps, --dt or
// --times) or kept compactly (--count, cubic), the samples written as soon as they can be.
int run_resample(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  // Made before the keys are read (it writes nothing until a sample or finish()), so that bad
  // keys still leave a well-formed output: a CSV header, or [] for json.
  Emitter emitter(c, out, diag, c.to.empty() ? std::vector<OutputItem>{{OutputItem::Kind::Form, c.from}} : c.to, io::IndexKind::T);
  emitter.set_field_names({});
  auto fail = [&](int status) {
    emitter.finish();
    return conclude(out, diag, status);
  };
  core::CurveSampler curve(c.method, c.long_way, c.from.kind == core::FormKind::Matrix4);
  // The splines (lookahead 0) and --count need every key before the first sample.
  const bool stored = curve.curve().lookahead() == 0 || c.sampling == Config::Sampling::Count;
  const bool listed = c.sampling == Config::Sampling::Times;
  std::optional<KeyStore> store;
  if (stored) store.emplace(c.from.size());
  Sampler sampler(c, emitter, out, diag, curve);
  ResampleJob job(c, diag, emitter, curve.curve(), stored ? nullptr : &sampler, store ? &*store : nullptr);
  const int status = read_records(c, in_fd, out, diag, job.reader(), job);
  if (status != 0) return status;
  if (job.refused()) return fail(1);
  if (job.stopped()) return fail(0);  // the output failed: conclude says so
  // --times without --clamp writes nothing before every listed time is known to lie within the
  // keys' times, which a bad key leaves unknown.
  if (diag.errors() > 0 && !c.keep_going) return fail(1);
  if (!enough_keys(c, diag, "resample", job.keys())) return fail(1);
  const Time& t0 = job.first();
  const Time& t1 = job.last();
  if (listed && !c.clamp) {
    // Checked before anything is written: the samples wait until the end.
    if (const Sample* s = sampler.outside(t0, t1)) {
      diag.error("", fmt::format("--times {}: outside the keys' times [{}, {}] (--clamp holds the end keys)",
                                 time_text(s->time, c.number), time_text(t0, c.number), time_text(t1, c.number)));
      return fail(2);
    }
  }
  if (stored) {
    if (c.sampling == Config::Sampling::Count) {
      if (job.refuse_count(*store)) return fail(1);
      sampler.set_last(t0, t1);
    }
    const std::size_t n = store->size();
    // The keys again, in order, from their numbers as read, with the sign step's choice.
    double numbers[16];
    auto key_at = [&](std::size_t k) {
      Key key;
      store->numbers(k, numbers);
      key.rotation = *decode_orientation(c, numbers, c.policy);
      std::copy(numbers, numbers + c.from.size(), key.numbers.begin());
      key.q = store->negated(k) ? -key.rotation.q() : key.rotation.q();
      key.time = job.scale().apply(store->time(k));
      return key;
    };
    if (curve.curve().lookahead() == 0) {
      const bool solved = curve.solve(n, [&](std::size_t k) {
        const Key key = key_at(k);
        return core::CurveKey{key.q, {key.numbers[0], key.numbers[1], key.numbers[2]}, offset(key.time, t0)};
      });
      if (!solved) {
        diag.error(input_name(c), kCubicUnsolved);
        return fail(1);
      }
    }
    bool going = true;
    for (std::size_t k = 0; k < n && going; ++k) going = sampler.push(key_at(k));
    if (going) sampler.finish();
  } else {
    sampler.finish();
  }
  if (listed) sampler.release();
  emitter.finish();
  return conclude(out, diag, diag.errors() > 0 ? 1 : 0);
}


}  // namespace

const CommandSpec kResampleCommand = {
    .name = "resample",
    .id = Command::Resample,
    .summary = "resample timed keys (time, then rotation) at new times",
    .description = "Resample keys given as a time, then a rotation",
    .usage = "-f FORM [-t FORM[,FORM...]]~(--fps F | --dt S | --count N | --times T[,T...])^[--method M]{~[options]} [NUMBER...]",
    .configure = [](const Options& raw, Config& c) { return build_sequence(raw, kResampleCommand, c); },
    .run = run_resample,
    .sequence = true,
    .timed = true,
    .sample_choices = "--fps F, --dt S, --count N or --times T,...",
};

}  // namespace rotconv::cli
