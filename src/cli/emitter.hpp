// Records out: the forms asked for, continuity, gimbal-lock warnings, and the writer.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli/config.hpp"
#include "cli/diagnostics.hpp"
#include "core/channels.hpp"
#include "core/form.hpp"
#include "core/rates.hpp"
#include "io/json_input.hpp"
#include "io/output.hpp"
#include "io/writer.hpp"

namespace rotconv::cli {

// Every form, as convert writes them without -t: both quaternion orders, axis-angle, the
// rotation vector, the matrix, and the 24 Euler conventions in intrinsic/extrinsic pairs.
std::vector<core::Form> every_form();

// The rates of a channel curve's point (the Euler kinematics of c.from's numbers, in its unit),
// in the output's frames: the channels are the input's numbers, before the transform.
inline core::Rates channel_rates(const Config& c, const core::ChannelPoint& point) {
  const core::EulerRates e = core::channel_rates(c.from, point, c.policy.unit);
  return c.transform.apply(core::Rates{e.velocity, e.body_velocity, e.acceleration, e.body_acceleration});
}

// One output record, as a command builds it: the rotation, and what the output items other than
// forms read (each item is a column provider, emitter.cpp's `provider`: its columns, its numbers
// from this record, what a number of it that is not finite means).
struct OutputRecord {
  const core::Rotation& rotation;
  std::span<const std::string_view> fields = {};  // passed through unchanged
  double index = 0;                               // interp's u, resample's t
  std::string_view index_text = {};               // if not empty, written for the index (resample's t, exactly)
  std::string_view label = {};                    // a pretty block's heading ("line 3")
  // The input form's numbers of a key: an output in the input's own form that says the same (up
  // to whole turns of Euler angles) is written as those numbers, exactly. With a channel method
  // (--method channels:*), the channels' values at the sample: an output of the input's Euler
  // angles is those values, in the output's unit, as they are (not wrapped, not made
  // continuous), whenever no frame change is asked for.
  const double* as_read = nullptr;
  const core::Vec3* vector = nullptr;  // -t vector: apply's rotated vector
  double rms = 0;                      // align's, in JSON
  // -t angvel and the like: the rates of the curve the rotation lies on, radians per time unit,
  // in the output's frames as the rotation is (cli/transform.hpp maps those of a curve made in
  // the input's); their absence writes zeros.
  const core::Rates* rates = nullptr;
  // JSON input and output: the input object's members, carried (those rotconv writes replaced
  // in place, the others as written).
  std::span<const io::JsonMember> members = {};
};

class Emitter {
 public:
  // items empty: every form.
  Emitter(const Config& c, io::Output& out, Diagnostics& diag, const std::vector<OutputItem>& items,
          io::IndexKind index);

  // The forms among the outputs (not the pseudo-forms).
  const std::vector<core::Form>& forms() const { return maker_.forms(); }
  // The rates the outputs need (core/rates.hpp): what emit() is to be given.
  core::RateOrder rate_order() const { return rate_order_; }

  // The passed-through fields' names (from_header: a header's, which JSON output names its
  // members by; else field1, field2, ...).
  void set_field_names(std::vector<std::string> names, bool from_header = false);
  // The input header's names (before the first record): the time column's (empty: none) names
  // the CSV index column, and the rotation's numbers' name the columns of the input's form when
  // that is the only output.
  void set_input_names(const std::string& time, const std::vector<std::string>& rotation);
  bool names_sent() const { return names_sent_; }
  // Writes as if records had been written before (for the chunks of a parallel run, whose first
  // record is not the output's first).
  void continue_after_records();

  // What emit() did: wrote the record; wrote it, at gimbal lock in some form (then call warn());
  // or wrote nothing, as the rotation has no numbers in some form asked for (a half turn's Gibbs
  // vector) or a number to be written is not finite (a result beyond the doubles: a matrix4's
  // translation, apply's vector, a rate): refusal() says why, for an error naming the record.
  // Every number any command writes passes this check, in every output form and format.
  enum class Emitted { Written, GimbalLock, Refused };

  // Writes one record (see OutputRecord).
  Emitted emit(const OutputRecord& record);
  // The same, its parts as parameters (the sequence commands' call sites).
  Emitted emit(const core::Rotation& rotation, std::span<const std::string_view> fields, double index,
               std::string_view label, const double* as_read = nullptr, std::string_view index_text = {},
               const core::Vec3* vector = nullptr, double rms = 0, const core::Rates* rates = nullptr) {
    return emit(OutputRecord{rotation, fields, index, index_text, label, as_read, vector, rms, rates, {}});
  }
  const char* refusal() const { return refusal_; }
  // The gimbal-lock warnings of the record just written.
  void warn(const std::string& where);

  void finish();

 private:
  // What of the record is not finite, as the error names it; nullptr if all is.
  const char* not_finite(const io::OutRecord& r, const core::Rotation& rotation) const;
  void keep_as_read(const core::Form& form, core::FormNumbers& n, const double* as_read) const;
  void write_channels(core::FormNumbers& n, const double* values) const;
  void add_noise_groups(std::size_t item, const core::NoiseGroups& groups);

  const Config& c_;
  io::Output& out_;
  Diagnostics& diag_;
  bool all_forms_;
  core::FormMaker maker_;
  double noise_ = 0;                           // the rounding noise ratio (core/noise.hpp; 0: none)
  // Each output item's groups (core/noise.hpp): the item, a group of its numbers.
  std::vector<std::pair<std::size_t, std::uint32_t>> noise_groups_;
  io::OutputSpec spec_;
  std::unique_ptr<io::Writer> writer_;
  std::vector<core::FormNumbers> numbers_;  // the forms', as maker_ makes them
  // With pseudo-forms among the outputs: each output's maker_ form (-1: a pseudo-form, which its
  // provider fills), and the numbers in the outputs' order.
  std::vector<OutputItem> items_;
  std::vector<int> form_of_item_;
  std::vector<core::FormNumbers> item_numbers_;
  bool pseudo_ = false;
  core::RateOrder rate_order_ = core::RateOrder::None;
  bool names_sent_ = false;
  bool continued_ = false;
  const char* refusal_ = nullptr;
};

}  // namespace rotconv::cli
