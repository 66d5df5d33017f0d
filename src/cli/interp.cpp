// interp: keys at u = k / (K - 1), sampled at --steps or --at by the one sampler
// (core::CurveSampler; resample is cli/resample.cpp).
#include <algorithm>
#include <array>
#include <cmath>

#include "cli/command.hpp"
#include "cli/emitter.hpp"
#include "cli/records.hpp"
#include "cli/sequence.hpp"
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
  // The keys as the sampler takes them: each key's rotation and numbers as read (to write the
  // key exactly as it came where that fits), its quaternion (its sign not yet chosen) and its
  // numbers as the channels; the times are the caller's.
  std::vector<core::SampleKey>& keys() { return keys_; }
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
    core::SampleKey& key = keys_.emplace_back();
    key.rotation = *rotation;
    std::copy(record_.numbers, record_.numbers + c_.from.size(), key.numbers.begin());
    key.curve.q = rotation->q();
    key.curve.channels = {key.numbers[0], key.numbers[1], key.numbers[2]};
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
  std::vector<core::SampleKey> keys_;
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
  std::vector<core::SampleKey>& keys = job.keys();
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

  // The curve through the keys (core::CurveSampler, resample's too): of the quaternions, or of
  // the channels (the keys' numbers as read).
  core::CurveSampler sampler(c.method, c.long_way, c.from.kind == core::FormKind::Matrix4);
  std::vector<std::size_t> half_turns;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    bool half_turn = false;
    keys[k].curve.q = sampler.curve().sign_key(k > 0 ? &keys[k - 1].curve.q : nullptr, keys[k].curve.q, &half_turn);
    keys[k].curve.time = times[k];
    if (half_turn) half_turns.push_back(k);
  }
  sampler.adopt(std::move(keys));
  if (sampler.curve().lookahead() == 0 && !sampler.solve()) {
    diag.error(input_name(c), kCubicUnsolved);
    return fail();
  }
  for (std::size_t k : half_turns) warn_half_turn(c, diag, job.places()[k], job.places()[k - 1]);

  // A generated u within rounding of a key's u is that key's (k / (N - 1) may miss it by an
  // ulp), so the key itself is written there.
  auto snap = [&](double t, double slack) {
    const auto it = std::lower_bound(times.begin(), times.end(), t - slack);
    return it != times.end() && std::fabs(*it - t) <= slack ? *it : t;
  };
  const bool channels = sampler.channels();
  const core::RateOrder order = emitter.rate_order();
  SampleWriter writer(c, emitter, out, diag, "u");
  auto write = [&](double t) {
    if (writer.full()) return false;
    core::SamplePoint p = sampler.at(t, order);  // --clamp: the end keys (and no motion)
    if (channels) {
      if (order != core::RateOrder::None && std::clamp(t, t0, t1) == t) p.rates = channel_rates(c, p.channels);
      if (p.key < 0) {
        auto r = writer.decode_channels(p.channels.value);
        if (!r) {  // keys near the largest doubles can take the spline beyond them
          writer.count();
          diag.error(writer.where(t, {}), kChannelsNotFinite);
          return c.keep_going;
        }
        p.rotation = *r;
      }
    }
    // At a key: the key as it was read.
    const double* as_read = p.key >= 0 ? sampler.key(static_cast<std::size_t>(p.key)).numbers.data()
                            : channels ? p.channels.value.data()
                                       : nullptr;
    return writer.write(p.rotation, t, {}, as_read, &p.rates);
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
