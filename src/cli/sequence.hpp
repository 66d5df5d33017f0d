// What interp and resample share past the curve (core::CurveSampler, core/curve.hpp, is the one
// sampler of both): writing a sample, and the messages about keys and samples.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "cli/config.hpp"
#include "cli/diagnostics.hpp"
#include "cli/emitter.hpp"
#include "core/form.hpp"
#include "core/rates.hpp"
#include "io/output.hpp"

namespace rotconv::cli {

// Writes the samples of a curve, the one place: --sample-limit, the emit, and the messages that
// name a sample, "sample N (u U)" (interp) or "sample N (t T)" (resample).
class SampleWriter {
 public:
  // index_name: "u" or "t".
  SampleWriter(const Config& c, Emitter& emitter, io::Output& out, Diagnostics& diag, const char* index_name)
      : c_(c), emitter_(emitter), out_(out), diag_(diag), index_name_(index_name) {}

  // --sample-limit is reached: no more samples.
  bool full() const { return c_.sample_limit >= 0 && written_ >= c_.sample_limit; }
  // A sample counted but not written (its error said by the caller, with where()).
  void count() { ++written_; }
  // Stopped: the limit reached, a refusal without --keep-going, or the output failed.
  bool stopped() const { return stopped_; }

  // One sample: the rotation, its index (interp's u; resample's t as index_text, exactly), its
  // numbers as read (a key's, or the channels' values) and its rates. False once stopped.
  bool write(const core::Rotation& rotation, double index, std::string_view index_text, const double* as_read,
             const core::Rates* rates);
  // The last sample counted, as messages name it.
  std::string where(double index, std::string_view index_text) const;
  // The channel methods: the rotation of the channels' values between keys, or none if they are
  // beyond the doubles (the caller says kChannelsNotFinite).
  std::optional<core::Rotation> decode_channels(const core::Angles3& values) const;

 private:
  const Config& c_;
  Emitter& emitter_;
  io::Output& out_;
  Diagnostics& diag_;
  const char* index_name_;
  long written_ = 0;
  bool stopped_ = false;
};

}  // namespace rotconv::cli
