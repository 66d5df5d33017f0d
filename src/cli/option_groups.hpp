// The options commands share, in groups, and the parsing of their values into a Config. Each
// command (cli/command.hpp) adds the groups it takes and its own options.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli/config.hpp"

namespace rotconv::cli {

// Option values as written; numbers are parsed by rotconv's own number parser, so their
// messages and spellings are those of the data.
struct Options {
  std::string from, to, input, input_format, cols, time_col, delimiter, format, units, in_units, out_units;
  std::string precision, tolerance, threads, in_frame, out_frame, weight_col;
  bool in_frame_given = false, out_frame_given = false;  // (an empty value is not no value)
  bool left_given = false, right_given = false;
  bool lossless = false, no_header = false, unwrap = false, no_unwrap = false, quiet = false;
  bool keep_going = false, strict = false, orthonormalize = false;
  // interp and resample
  std::string method, at, times, steps, count, fps, dt, key_fps, time_unit, max_samples, start_frame;
  bool long_way = false, clamp = false;
  // the algebra commands
  std::string left, right, vector, count_n, seed;
  bool running = false, direction = false, consecutive = false;
  // identify
  std::string known;
  bool frames = false;
};

// An option with a value, taken as written (the last one wins when given twice).
CLI::Option* option(CLI::App* app, const char* names, std::string& value, const char* help, const char* type);

// The options of every command that reads and writes rotations (sequence: interp and resample,
// whose defaults differ).
void add_common(CLI::App* app, Options& raw, bool sequence);
// interp and resample: the method and where to sample (timed: resample's).
void add_sequence(CLI::App* app, Options& raw, bool timed);

// Sets the help line of -t: what it writes when not given.
void set_to_default(CLI::App* app, const char* what);

// The validated values of add_common's options (c.command already set). A message on error.
std::optional<std::string> build_common(const Options& raw, Config& c);
// The validated values of add_sequence's options.
std::optional<std::string> build_sequence(const Options& raw, Config& c);

// The error of a -f list (-f quat,quat) given to a command that reads one rotation a record.
std::optional<std::string> one_form(const Options& raw, const Config& c, std::string_view command);

// A fixed rotation given as 'FORM N N ...' (compose --left/--right), in the input's units and
// frames, re-expressed in the output's by its role (--left a world-relative turn, --right a
// body-relative one). A message on error.
std::optional<std::string> fixed_rotation(const char* name, const std::string& text, const Config& c,
                                          core::Role role, std::optional<core::Rotation>& out);
// A list of exactly three numbers (apply --vector X,Y,Z).
std::optional<std::string> vector_option(const char* name, const std::string& text, core::Vec3& out);

// A whole number option in [lo, hi] (lo >= 0). One rule for every whole-number option: decimal
// digits alone, blanks around them allowed (as "$(wc -l < f)" pads them on BSD); no sign,
// point, exponent or hexadecimal. The message gives the range.
std::optional<std::string> whole(const char* name, const std::string& text, long lo, long hi, long& n);
std::optional<std::string> whole_u64(const char* name, const std::string& text, std::uint64_t lo, std::uint64_t hi,
                                     std::uint64_t& n);

}  // namespace rotconv::cli
