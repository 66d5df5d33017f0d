// The validated configuration of one run: what the command line asked for.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/form.hpp"
#include "core/identify.hpp"
#include "core/interpolation.hpp"
#include "core/rates.hpp"
#include "io/tokenizer.hpp"
#include "cli/transform.hpp"
#include "io/writer.hpp"

namespace rotconv::cli {

enum class Command { Convert, Interp, Resample, Compose, Inverse, Apply, Diff, Mean, Align, Random, Identify };

// The record schema: what a record's numbers are, slot after slot, read in order from the fields
// that hold numbers (all but a time or weight column, or those --cols names). Most commands
// read one rotation in the input form; compose and diff read several, apply a rotation and a
// vector, align two vectors, identify some numbers (of no known form) and a rotation.
//
// Each slot declares its role (core::Role): what the value is, which says how --in-frame and
// --out-frame re-express it when it is decoded (cli/transform.hpp lists every command's). A new
// command states the role of each slot it adds; there is no default to forget.
struct Slot {
  enum class Kind { Rotation, Vector, Numbers } kind = Kind::Rotation;
  core::Role role = core::Role::Orientation;  // a rotation role for Rotation, a vector role for Vector
  core::Form form;  // of a rotation
  int count = 0;      // Numbers: how many
  std::string label;  // if not empty, what describe() calls it: "euler (3 numbers)", "quat (4)"

  Slot(Kind k, core::Role r, core::Form f, int n = 0, std::string l = {})
      : kind(k), role(r), form(f), count(n), label(std::move(l)) {}

  int size() const { return kind == Kind::Vector ? 3 : kind == Kind::Numbers ? count : form.size(); }
  // "quat", "euler:ZYX", "a vector"
  std::string name() const {
    return kind == Kind::Vector ? "a vector" : kind == Kind::Numbers ? label : form.name();
  }
};

// The most numbers a record holds (four matrix4s).
inline constexpr int kMaxRecordNumbers = 64;

struct RecordSchema {
  std::vector<Slot> slots;

  // The numbers of a record.
  int size() const {
    int n = 0;
    for (const Slot& s : slots) n += s.size();
    return n;
  }
  // One rotation: the messages name its form alone.
  bool single() const { return slots.size() == 1 && slots[0].kind == Slot::Kind::Rotation; }
  // For messages: "quat", "quat then quat", "quat then a vector".
  std::string describe() const {
    std::string s;
    for (const Slot& slot : slots) s += (s.empty() ? "" : " then ") + (slot.label.empty() ? slot.name() : slot.label);
    return s;
  }
  // The first of the numbers of slot i.
  int offset(std::size_t i) const {
    int n = 0;
    for (std::size_t k = 0; k < i; ++k) n += slots[k].size();
    return n;
  }
};

// An output of -t: a form, or a pseudo-form: the rotation's angle, apply's rotated vector, a
// sequence's rates (interp and resample: angvel, angvel:body, angacc, angacc:body; core/rates.hpp)
// (and, not of -t, align's RMS in JSON).
struct OutputItem {
  enum class Kind {
    Form,
    Angle,
    Vector,
    Rms,
    Velocity,          // angvel: w, world frame
    BodyVelocity,      // angvel:body: W
    Acceleration,      // angacc: dw/dt
    BodyAcceleration,  // angacc:body: dW/dt
  } kind = Kind::Form;
  core::Form form;
};

// The rates the outputs need: none, velocities, or accelerations too.
inline core::RateOrder rate_order(const std::vector<OutputItem>& items) {
  core::RateOrder order = core::RateOrder::None;
  for (const OutputItem& i : items) {
    if (i.kind == OutputItem::Kind::Acceleration || i.kind == OutputItem::Kind::BodyAcceleration)
      return core::RateOrder::Acceleration;
    if (i.kind == OutputItem::Kind::Velocity || i.kind == OutputItem::Kind::BodyVelocity)
      order = core::RateOrder::Velocity;
  }
  return order;
}

// resample's limit of samples between two keys unless --max-samples is given (CLI.md, "Times").
inline constexpr long kDefaultMaxSamples = 100'000'000;

struct Config {
  Command command = Command::Convert;
  core::Form from;         // the input form (of the first rotation, if a record holds several)
  RecordSchema schema;     // a record's numbers: one rotation in `from` unless the command says otherwise
  std::vector<OutputItem> to;  // empty: every form (convert) or the command's default (its input's form)
  core::InputPolicy policy;
  Transform transform;  // applied to every rotation read (cli/transform.hpp)
  core::AngleUnit out_unit = core::AngleUnit::Degrees;
  io::Format format = io::Format::Text;
  io::NumberFormat number;
  bool csv_header = true;
  bool unwrap = false;
  bool quiet = false;
  bool keep_going = false;
  int threads = 1;  // convert --threads (0: one per core)

  // Where the records come from: positional arguments (each a string of one or more numbers),
  // or else the file `input` ("-" or empty: standard input).
  std::vector<std::string> positional;
  std::string input;
  io::Delimiter delimiter = io::Delimiter::Auto;  // how input lines split into fields
  // --input-format: text lines, JSON values, or (auto) JSON when the input starts with '{' or
  // with '[' and then '{' (CLI.md's rule).
  enum class InputFormat { Auto, Text, Json } input_format = InputFormat::Auto;
  std::string cols;      // --cols, as written
  std::string time_col;  // --time-col, as written (resample)
  std::string weight_col;  // --weight-col, as written (mean, align)

  // interp and resample
  core::Method method = core::Method::Slerp;
  bool long_way = false;
  enum class Sampling { None, Steps, At, Fps, Dt, Count, Times } sampling = Sampling::None;
  long steps = 0;              // --steps, --count
  double step = 0;             // --fps (as a rate) or --dt
  std::string step_text;       // --fps or --dt as written
  std::vector<double> at;      // --at, --times
  std::vector<std::string> at_text;  // --times as written, item by item
  bool clamp = false;
  // resample --key-fps: the keys' times are frame numbers at this rate (0: times in seconds),
  // as written in key_fps_text.
  double key_fps = 0;
  std::string key_fps_text;
  // resample --start-frame (with --key-fps and --fps): the first output frame's number, as
  // written (empty: the first key's frame number).
  double start_frame = 0;
  std::string start_frame_text;
  // resample --time-unit: the keys' times count 10^-time_exponent seconds (s 0, ms 3, us 6,
  // ns 9); time_unit_given: said on the command line (the sample guard's hint is for when not).
  int time_exponent = 0;
  bool time_unit_given = false;
  // resample --max-samples: the most samples one segment (key to key) may get before the run is
  // refused (resample.cpp's SampleGuard).
  long max_samples = kDefaultMaxSamples;

  // compose, apply, diff
  std::optional<core::Rotation> left, right;  // compose --left, --right
  bool running = false;                       // compose --running
  std::optional<core::Vec3> vector;           // apply --vector
  bool direction = false;                     // apply --direction
  bool consecutive = false;                   // diff --consecutive
  std::uint64_t count = 1;                    // random -n
  std::uint64_t seed = 0;                     // random --seed
  bool seeded = false;

  // identify: the family of the unknown numbers (the first slot), whether to try the 48 frames,
  // the largest worst error (radians) of a reading that explains the data.
  core::Family family = core::Family::Euler;
  bool frames = false;
  double fit_tolerance = core::kIdentifyDefaultTolerance;

  // Not an option: the most samples interp and resample write (negative: no limit). The fuzz
  // targets set it, so that an input asking for 10^12 samples does not look like a hang.
  long sample_limit = -1;
};

}  // namespace rotconv::cli
