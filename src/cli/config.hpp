// The validated configuration of one run: what the command line asked for.
#pragma once

#include <string>
#include <vector>

#include "core/form.hpp"
#include "core/interpolation.hpp"
#include "io/tokenizer.hpp"
#include "cli/transform.hpp"
#include "io/writer.hpp"

namespace rotconv::cli {

enum class Command { Convert, Interp, Resample };

struct Config {
  Command command = Command::Convert;
  core::Form from;
  std::vector<core::Form> to;  // empty: every form (convert) or the input's form (interp, resample)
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
  std::string cols;      // --cols, as written
  std::string time_col;  // --time-col, as written (resample)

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

  // Not an option: the most samples interp and resample write (negative: no limit). The fuzz
  // targets set it, so that an input asking for 10^12 samples does not look like a hang.
  long sample_limit = -1;
};

}  // namespace rotconv::cli
