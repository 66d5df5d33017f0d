// The values of the options as written (Options), and their parsing into a Config: the shared
// options' (build_common, build_sequence) and helpers for each command's own. The options
// themselves are declared in the option table (cli/option_table.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli/config.hpp"

namespace rotconv::cli {

// Option values as written: the shared options', and each command's own part
// (cli/command_options.hpp). Numbers are parsed by rotconv's own number parser, so their
// messages and spellings are those of the data.
struct Options : SequenceOptions, ComposeOptions, ApplyOptions, DiffOptions, RandomOptions, IdentifyOptions {
  std::string from, to, input, input_format, cols, time_col, delimiter, format, units, in_units, out_units;
  std::string precision, tolerance, threads, in_frame, out_frame, weight_col;
  bool in_frame_given = false, out_frame_given = false;  // (an empty value is not no value)
  bool lossless = false, no_header = false, unwrap = false, no_unwrap = false, quiet = false;
  bool keep_going = false, strict = false, orthonormalize = false, decimal_comma = false;
};

// A word an option's value may be (or a pseudo-form of -t), and what it means (for completions).
struct Word {
  std::string_view word;
  std::string_view about = {};
};

// The listed words of the options that take one of a few (the same tables parse them).
std::span<const Word> format_words();        // --format
std::span<const Word> unit_words();          // --units, --in-units, --out-units
std::span<const Word> delimiter_words();     // --delimiter
std::span<const Word> input_format_words();  // --input-format
std::span<const Word> method_words();        // --method
std::span<const Word> time_unit_words();     // --time-unit

struct CommandSpec;

// The validated values of the shared options, as the command's traits (cli/command.hpp) say they
// apply to it. A message on error.
std::optional<std::string> build_common(const Options& raw, const CommandSpec& spec, Config& c);
// -t's default, when it was not given (after the command's configure, which may set c.from).
void default_output(const CommandSpec& spec, Config& c);
// The validated values of interp's and resample's options.
std::optional<std::string> build_sequence(const Options& raw, const CommandSpec& spec, Config& c);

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
