// interp and resample.
#include <algorithm>
#include <cmath>

#include "cli/commands.hpp"
#include "cli/emitter.hpp"
#include "cli/records.hpp"
#include "core/interpolation.hpp"

namespace rotconv::cli {

// interp and resample: read every key, then write the samples as they are computed.
namespace {

// Collects the keys (for LineLoop and read_positional).
class KeyJob {
 public:
  KeyJob(const Config& c, Diagnostics& diag, bool timed) : c_(c), diag_(diag), timed_(timed), reader_(c, diag, timed) {}

  RecordReader& reader() { return reader_; }
  std::vector<core::Rotation>& keys() { return keys_; }
  std::vector<double>& times() { return times_; }

  bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view) {
    if (!reader_.parse(fields, count, where, record_)) return c_.keep_going;
    auto rotation = rotation_of(c_, c_.policy, record_, reader_, where, diag_);
    if (!rotation) return c_.keep_going;
    if (timed_ && !times_.empty() && !(record_.time > times_.back())) {
      diag_.error(where.record(), fmt::format("time {} is not after the previous key's ({}, {}): times must increase",
                                              number_text(record_.time, c_.number), number_text(times_.back(), c_.number),
                                              previous_where_));
      return c_.keep_going;
    }
    keys_.push_back(*rotation);
    times_.push_back(record_.time);
    previous_where_ = where.record();
    return true;
  }
  int fast(std::string_view, long) { return 0; }

 private:
  const Config& c_;
  Diagnostics& diag_;
  bool timed_;
  RecordReader reader_;
  Record record_;
  std::vector<core::Rotation> keys_;
  std::vector<double> times_;
  std::string previous_where_;
};

}  // namespace

int run_sequence(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  const bool timed = c.command == Command::Resample;
  KeyJob job(c, diag, timed);
  // Made before the keys are read (it writes nothing until a sample or finish()), so that bad
  // keys still leave a well-formed output: a CSV header, or [] for json.
  Emitter emitter(c, out, diag, c.to.empty() ? std::vector<core::Form>{c.from} : c.to,
                  timed ? io::IndexKind::T : io::IndexKind::U);
  emitter.set_field_names({});
  auto fail = [&] {
    emitter.finish();
    return conclude(out, diag, 1);
  };
  const int status = read_records(c, in_fd, out, diag, job.reader(), job);
  std::vector<core::Rotation>& keys = job.keys();
  std::vector<double>& times = job.times();
  if (status != 0) return status;
  const char* command = timed ? "resample" : "interp";
  if (diag.errors() > 0 && !c.keep_going) return fail();
  if (keys.size() < 2) {
    const std::string where = !c.positional.empty() ? fmt::format("argument {}", c.positional.size())
                              : !c.input.empty() && c.input != "-" ? c.input : std::string("standard input");
    diag.error(where, fmt::format("{} needs at least 2 keys, found {}", command, keys.size()));
    return fail();
  }
  if (!timed)
    for (std::size_t i = 0; i < keys.size(); ++i) times[i] = static_cast<double>(i) / static_cast<double>(keys.size() - 1);

  // The sample times, checked before anything is written.
  const double t0 = times.front(), t1 = times.back();
  if (c.sampling == Config::Sampling::Fps || c.sampling == Config::Sampling::Dt) {
    const double step = c.sampling == Config::Sampling::Fps ? 1 / c.step : c.step;
    constexpr double kMostSamples = 1e12;
    if ((t1 - t0) / step + 1 > kMostSamples) {
      diag.error("", fmt::format("{} {}: about {} samples over the keys' times [{}, {}], more than the 1e12 rotconv writes",
                                 c.sampling == Config::Sampling::Fps ? "--fps" : "--dt", number_text(c.step, c.number),
                                 number_text((t1 - t0) / step + 1, io::NumberFormat{3, false}),
                                 number_text(t0, c.number), number_text(t1, c.number)));
      return 2;
    }
  }
  std::vector<double> listed;
  if (c.sampling == Config::Sampling::At || c.sampling == Config::Sampling::Times) {
    for (double t : c.at) {
      if ((t < t0 || t > t1) && !c.clamp) {
        diag.error("", fmt::format("{} {}: outside the keys' times [{}, {}] (--clamp holds the end keys)",
                                   timed ? "--times" : "--at", number_text(t, c.number), number_text(t0, c.number),
                                   number_text(t1, c.number)));
        return 2;
      }
      listed.push_back(t);
    }
  }

  std::vector<core::Quaternion> qs;
  qs.reserve(keys.size());
  for (const auto& k : keys) qs.push_back(k.q);
  const core::Interpolator interpolator(std::move(qs), times, c.method, c.long_way);

  long sample = 0;
  auto write = [&](double t) {
    if (c.sample_limit >= 0 && sample >= c.sample_limit) return false;
    long key = -1;
    const core::Quaternion q = interpolator.at(std::clamp(t, t0, t1), &key);  // --clamp: the end keys
    // At a key's own time the key is written exactly as it was read.
    const core::Rotation rotation = key >= 0 ? keys[static_cast<std::size_t>(key)]
                                             : core::Rotation{q, core::to_matrix(q), {0, 0, 0}};
    ++sample;
    if (emitter.emit(rotation, {}, t, {}))
      emitter.warn(fmt::format("sample {} ({} {})", sample, timed ? "t" : "u", number_text(t, c.number)));
    return !out.failed();
  };
  switch (c.sampling) {
    case Config::Sampling::At:
    case Config::Sampling::Times:
      for (double t : listed)
        if (!write(t)) break;
      break;
    case Config::Sampling::Steps:
    case Config::Sampling::Count:
      for (long k = 0; k < c.steps; ++k) {
        const double t = k == c.steps - 1 ? t1 : t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(c.steps - 1);
        if (!write(t)) break;
      }
      break;
    case Config::Sampling::Fps:
    case Config::Sampling::Dt: {
      // t0 + k/F (or t0 + k dt), computed afresh each time so that no error accumulates; a
      // sample within rounding of the last key is the last key.
      // The slack: a billionth of a step, and at least the rounding of t0 + k dt itself.
      const double step = c.sampling == Config::Sampling::Fps ? 1 / c.step : c.step;
      const double slack = std::max(1e-9 * step, 8e-16 * std::max(std::fabs(t0), std::fabs(t1)));
      for (long k = 0;; ++k) {
        const double kd = static_cast<double>(k);
        double t = c.sampling == Config::Sampling::Fps ? t0 + kd / c.step : t0 + kd * c.step;
        if (t > t1 + slack) break;
        if (std::fabs(t - t1) <= slack) t = t1;
        if (!write(t)) break;
        if (t == t1) break;
      }
      break;
    }
    case Config::Sampling::None: break;
  }
  emitter.finish();
  return conclude(out, diag, 0);
}

}  // namespace rotconv::cli
