// The commands: each is one file (convert.cpp, interp.cpp, resample.cpp, ...) that defines its
// CommandSpec, and one line of the registry (commands.cpp). The registry drives dispatch, the
// top-level --help (usage lines and the command list), each command's --help, and
// `rotconv --list-commands`, which the docs and completion tests read.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "cli/config.hpp"
#include "cli/diagnostics.hpp"
#include "cli/option_groups.hpp"
#include "io/output.hpp"

namespace rotconv::cli {

struct CommandSpec {
  std::string_view name;
  Command id;
  const char* summary;      // its line in the top-level help's command list
  const char* description;  // the first line of its own --help
  // Its usage after "rotconv NAME", written once for both places that show it (usage_lines):
  // the top-level help's list and its own --help's Usage: line(s). Marks say where the lines of
  // each break (a line's continuation is indented under the first word after the name): "\n" in
  // both, '~' in its --help alone, '^' in the list alone (each a space where it does not break);
  // {...} is in its --help alone.
  const char* usage;
  // Its options are the rows of the option table (cli/option_table.hpp) that name it.
  // Validates its own options into c (after the shared ones); a message on error. nullptr: it has
  // none.
  std::optional<std::string> (*configure)(const Options& raw, Config& c);
  // Runs on a validated Config: records from in_fd (unless positional), results to out,
  // messages to diag. Returns the exit status.
  int (*run)(const Config& c, int in_fd, io::Output& out, Diagnostics& diag);
  // The end of its --help (nullptr: where the man page is).
  const char* footer = nullptr;

  // What the shared options mean for it (build_common reads these, never the command's id).
  // -f names the forms of the rotations a record starts with (false: random makes its rotations,
  // align reads vectors, identify's -f is a family its configure reads).
  bool reads_form = true;
  // How many rotations -f may name: one, or several (compose, diff: their configure says how many).
  enum class Rotations { One, Several } rotations = Rotations::One;
  // The role (cli/transform.hpp) of each rotation -f names after the first (compose: R2 ... Rn
  // turn the body in its own axes); the first is an orientation.
  core::Role later_rotations = core::Role::Orientation;
  // The slots a record holds after those rotations, each with its role (apply: the vector; align:
  // a, then b). identify states its schema in its configure (its sizes follow -f and -k).
  struct Operand {
    Slot::Kind kind;
    core::Role role;
  };
  std::span<const Operand> operands = {};
  // A sequence (interp, resample): -t takes its curve's rates, --unwrap is the default.
  bool sequence = false;
  // Its records start with a time (resample's keys: the first field, or --time-col's member, a
  // number or a ROS stamp).
  bool timed = false;
  // -t vector: apply's rotated vector.
  bool writes_vector = false;
  // What -t is when not given: the input's form (the first rotation's; random's and align's is
  // quat), every form (convert; identify writes its own rows), or apply's rotated vector.
  enum class Output { InputForm, Every, Vector } default_output = Output::InputForm;
  // The format when neither --format nor -t is given (convert: every form, pretty).
  io::Format bare_format = io::Format::Text;
  // A sequence's ways of choosing the samples, for "say where to sample: ..." when none is given.
  const char* sample_choices = nullptr;
};

// Every command, in the order the help lists them; the first is the default command.
std::span<const CommandSpec* const> commands();
const CommandSpec* find_command(std::string_view name);
const CommandSpec& command_spec(Command id);

// A command's usage lines (without the last newline): as the top-level help lists them
// ("  rotconv NAME      ...", the names in a column), or as its --help's "Usage: rotconv NAME ...".
// The default command's name is in brackets ([convert]).
enum class UsageFor { List, Help };
std::string usage_lines(const CommandSpec& spec, UsageFor where);

// Each command file's spec (listed in commands.cpp).
extern const CommandSpec kConvertCommand;
extern const CommandSpec kInterpCommand;
extern const CommandSpec kResampleCommand;
extern const CommandSpec kIdentifyCommand;
extern const CommandSpec kComposeCommand;
extern const CommandSpec kInverseCommand;
extern const CommandSpec kApplyCommand;
extern const CommandSpec kDiffCommand;
extern const CommandSpec kMeanCommand;
extern const CommandSpec kAlignCommand;
extern const CommandSpec kRandomCommand;

// What interp and resample say when the cubic spline's key rates do not settle.
extern const char* const kCubicUnsolved;
// What they say when the channels at a sample are beyond the doubles (keys near 1e308).
extern const char* const kChannelsNotFinite;

// interp's and resample's "needs at least 2 keys": false (said, at the input's place) for fewer.
bool enough_keys(const Config& c, Diagnostics& diag, std::string_view command, std::size_t keys);

// The warning of interp and resample for a key exactly a half turn from the key before it
// (core::Curve::sign_key): `where` and `previous` say where each is.
void warn_half_turn(const Config& c, Diagnostics& diag, const std::string& where, const std::string& previous);

}  // namespace rotconv::cli
