// interp (resample is cli/resample.cpp).
#include <algorithm>
#include <array>
#include <cmath>

#include "cli/command.hpp"
#include "cli/emitter.hpp"
#include "cli/records.hpp"
#include "io/number.hpp"
#include "core/channels.hpp"
#include "core/curve.hpp"

namespace rotconv::cli {

// interp: read every key, then write the samples as they are computed.
namespace {

// Collects the keys (for LineLoop and read_positional).
class KeyJob {
 public:
  KeyJob(const Config& c, Diagnostics& diag, Emitter& emitter)
      : c_(c), diag_(diag), reader_(c, diag, false), emitter_(emitter) {}

  RecordReader& reader() { return reader_; }
  std::vector<core::Rotation>& keys() { return keys_; }
  // Each key's numbers as read, to write the key exactly as it came where that fits.
  const std::vector<std::array<double, 16>>& numbers() const { return numbers_; }
  // Where each key was read ("line 3", "argument 4").
  const std::vector<std::string>& places() const { return places_; }

  bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view) {
    if (!named_) {  // the header (if any) is known now, before any output
      const auto names = reader_.header_names();
      emitter_.set_input_names(names.first, names.second);
      named_ = true;
    }
    if (!reader_.parse(fields, count, where, record_)) return c_.keep_going;
    auto rotation = rotation_of(c_, c_.policy, record_, reader_, where, diag_);
    if (!rotation) return c_.keep_going;
    keys_.push_back(*rotation);
    numbers_.emplace_back();
    std::copy(record_.numbers, record_.numbers + c_.from.size(), numbers_.back().begin());
    places_.push_back(where.record());
    return true;
  }
  int fast(std::string_view, long) { return 0; }

 private:
  const Config& c_;
  Diagnostics& diag_;
  RecordReader reader_;
  Emitter& emitter_;
  Record record_;
  std::vector<core::Rotation> keys_;
  std::vector<std::array<double, 16>> numbers_;
  std::vector<std::string> places_;
  bool named_ = false;
};

int run_interp(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  // Made before the keys are read (it writes nothing until a sample or finish()), so that bad
  // keys still leave a well-formed output: a CSV header, or [] for json.
  Emitter emitter(c, out, diag, c.to.empty() ? std::vector<OutputItem>{{OutputItem::Kind::Form, c.from}} : c.to, io::IndexKind::U);
  emitter.set_field_names({});
  KeyJob job(c, diag, emitter);
  auto fail = [&] {
    emitter.finish();
    return conclude(out, diag, 1);
  };
  const int status = read_records(c, in_fd, out, diag, job.reader(), job);
  std::vector<core::Rotation>& keys = job.keys();
  if (status != 0) return status;
  if (diag.errors() > 0 && !c.keep_going) return fail();
  if (!enough_keys(c, diag, "interp", keys.size())) return fail();
  // The keys at u = 0, 1/(K-1), ..., 1.
  std::vector<double> times(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) times[i] = static_cast<double>(i) / static_cast<double>(keys.size() - 1);
  const double t0 = times.front(), t1 = times.back();
  std::vector<double> listed;
  if (c.sampling == Config::Sampling::At) {
    for (double t : c.at) {
      if ((t < t0 || t > t1) && !c.clamp) {
        diag.error("", fmt::format("--at {}: outside the keys' times [{}, {}] (--clamp holds the end keys)",
                                   io::number_string(t, c.number), io::number_string(t0, c.number),
                                   io::number_string(t1, c.number)));
        return 2;
      }
      listed.push_back(t);
    }
  }

  // The curve (core/curve.hpp): of the quaternions, or of the channels (the keys' numbers as
  // read).
  const bool channels = core::channels(c.method);
  std::vector<core::Quaternion> qs;
  std::vector<core::Angles3> values;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    qs.push_back(keys[k].q());
    if (channels) values.push_back({job.numbers()[k][0], job.numbers()[k][1], job.numbers()[k][2]});
  }
  const core::Interpolator interpolator(std::move(qs), times, c.method, c.long_way, std::move(values));
  if (!interpolator.solved()) {
    diag.error(input_name(c), kCubicUnsolved);
    return fail();
  }
  for (std::size_t k : interpolator.half_turns()) warn_half_turn(c, diag, job.places()[k], job.places()[k - 1]);

  // A generated u within rounding of a key's u is that key's (k / (N - 1) may miss it by an
  // ulp), so the key itself is written there.
  auto snap = [&](double t, double slack) {
    const auto it = std::lower_bound(times.begin(), times.end(), t - slack);
    return it != times.end() && std::fabs(*it - t) <= slack ? *it : t;
  };
  const bool translated = c.from.kind == core::FormKind::Matrix4;
  const core::RateOrder order = emitter.rate_order();
  long sample = 0;
  auto write = [&](double t) {
    if (c.sample_limit >= 0 && sample >= c.sample_limit) return false;
    long key = -1;
    const double at = std::clamp(t, t0, t1);  // --clamp: the end keys (and no motion)
    core::Rates rates;
    core::Rotation rotation;
    core::Angles3 channel_values{};
    core::Quaternion q;
    if (channels) {
      const core::ChannelPoint point = interpolator.channels_at(at, &key);
      channel_values = point.value;
      if (order != core::RateOrder::None && at == t) rates = channel_rates(c, point);
      if (key < 0) {
        auto r = decode_orientation(c, channel_values.data(), c.policy);
        if (!r) {  // keys near the largest doubles can take the spline beyond them
          ++sample;
          diag.error(fmt::format("sample {} (u {})", sample, io::number_string(t, c.number)), kChannelsNotFinite);
          return c.keep_going;
        }
        rotation = *r;
      }
    } else {
      q = order == core::RateOrder::None ? interpolator.at(at, &key) : interpolator.at(t, order, rates, &key);
    }
    if (key >= 0) {  // the key as it was read
      rotation = keys[static_cast<std::size_t>(key)];
    } else if (!channels) {
      // A matrix4's translation moves linearly from key to key: the segment's u is needed.
      std::size_t i = 0;
      double u = 0;
      if (translated) {
        i = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), at) - times.begin()) - 1;
        u = (at - times[i]) / (times[i + 1] - times[i]);
      }
      rotation = core::sample_rotation(q, keys[i], keys[i + 1], u, translated);
    }
    ++sample;
    const double* as_read = key >= 0 ? job.numbers()[static_cast<std::size_t>(key)].data()
                            : channels ? channel_values.data()
                                       : nullptr;
    const auto e = emitter.emit(rotation, {}, t, {}, as_read, {}, nullptr, 0, &rates);
    if (e != Emitter::Emitted::Written) {
      const std::string where = fmt::format("sample {} (u {})", sample, io::number_string(t, c.number));
      if (e == Emitter::Emitted::GimbalLock) emitter.warn(where);
      if (e == Emitter::Emitted::Refused) {
        diag.error(where, emitter.refusal());
        if (!c.keep_going) return false;
      }
    }
    return !out.failed();
  };
  if (c.sampling == Config::Sampling::At) {
    for (double t : listed)
      if (!write(t)) break;
  } else if (c.sampling == Config::Sampling::Steps) {
    for (long k = 0; k < c.steps; ++k) {
      const double step = (t1 - t0) / static_cast<double>(c.steps - 1);
      const double t = k == c.steps - 1 ? t1 : t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(c.steps - 1);
      if (!write(snap(t, core::kInterpSnap * step))) break;
    }
  }
  emitter.finish();
  return conclude(out, diag, 0);
}


}  // namespace

const CommandSpec kInterpCommand = {
    .name = "interp",
    .id = Command::Interp,
    .summary = "interpolate between keys spaced evenly over u = 0..1",
    .description = "Interpolate between keys spaced evenly over u = 0..1",
    .usage = "-f FORM [-t FORM[,FORM...]] (--steps N | --at U[,U...]) [--method M]{~[options]} [NUMBER...]",
    .configure = [](const Options& raw, Config& c) { return build_sequence(raw, kInterpCommand, c); },
    .run = run_interp,
    .sequence = true,
    .sample_choices = "--steps N or --at U,...",
};

}  // namespace rotconv::cli
