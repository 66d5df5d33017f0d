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
#include "io/record_layout.hpp"
#include "io/tokenizer.hpp"
#include "cli/command_options.hpp"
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
inline constexpr int kMaxRecordNumbers = io::kMaxRecordNumbers;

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

// The shared options' values, and each command's own (cli/command_options.hpp): its configure
// fills its part, its run reads it.
struct Config : SequenceConfig, ComposeConfig, ApplyConfig, DiffConfig, RandomConfig, IdentifyConfig {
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
  int threads = 1;  // --threads of the per-record commands (0: one per core)

  // Where the records come from: positional arguments (each a string of one or more numbers),
  // or else the file `input` ("-" or empty: standard input).
  std::vector<std::string> positional;
  std::string input;
  io::Delimiter delimiter = io::Delimiter::Auto;  // how input lines split into fields
  bool decimal_comma = false;                     // --decimal-comma: input numbers are written 0,5
  // --input-format: text lines, JSON values, or (auto) JSON when the input starts with '{' or
  // with '[' and then '{' (CLI.md's rule).
  enum class InputFormat { Auto, Text, Json } input_format = InputFormat::Auto;
  std::string cols;      // --cols, as written
  std::string time_col;  // --time-col, as written (resample)
  std::string weight_col;  // --weight-col, as written (mean, align)
};

}  // namespace rotconv::cli
