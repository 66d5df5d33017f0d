// The option table: every option of every command, declared once (ripgrep's flags/defs.rs is the
// model). A row says its names, its value's name, its help line, what its value may be, the
// commands that take it and its text in the man page. From the table come the CLI11 options of
// the command given (options.cpp: the one file that includes CLI11), each command's --help (CLI11
// lays it out), and `rotconv --generate complete-bash|complete-zsh|complete-fish|man-options`
// (generate.cpp), whose output is the shipped completions/ and the OPTIONS of man/rotconv.1
// (tests/docs/check_generated.sh compares them).
//
// A new option is a row here, a field of Options (option_groups.hpp) and its parsing into the
// Config in the configure of the command that takes it (or build_common for the shared ones).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli/config.hpp"
#include "cli/option_groups.hpp"

namespace rotconv::cli {

// A set of commands, one bit per Command.
using CommandSet = std::uint32_t;
constexpr CommandSet of(Command c) { return CommandSet{1} << static_cast<int>(c); }
template <class... C>
constexpr CommandSet of(Command c, C... more) {
  return of(c) | of(more...);
}
// The commands that read or write rotations with the shared options (all but identify).
inline constexpr CommandSet kRotationCommands =
    of(Command::Convert, Command::Interp, Command::Resample, Command::Compose, Command::Inverse, Command::Apply,
       Command::Diff, Command::Mean, Command::Align, Command::Random);
inline constexpr CommandSet kSequenceCommands = of(Command::Interp, Command::Resample);
inline constexpr CommandSet kEveryCommand = kRotationCommands | of(Command::Identify);
// Not a command's option: an answer in place of a command (rotconv --version).
inline constexpr CommandSet kTopLevel = CommandSet{1} << 31;

inline bool takes(CommandSet set, Command c) { return (set & of(c)) != 0; }

// What a completion offers for an option's value.
enum class ValueKind {
  Flag,      // no value
  Text,      // anything (a number, a list, a field name): nothing to offer
  File,      // a file name
  Form,      // a FORM spelling (core::form_spellings())
  FormList,  // FORM[,FORM...], and the pseudo-forms of the command (OptionSpec::extras)
  Frame,     // FRAME[/BODY] (core::named_frames())
  Choice,    // one of OptionSpec::choices
};

// Commands that take an option only to refuse it with a message of their own (random reads no
// records, so -i is an error there, not "unknown option"): the option is in neither their --help
// nor their completions. `message` may hold {}: the option's first name and value as given.
struct Refusal {
  CommandSet commands;
  const char* message;
};

// The help line of an option for some of its commands, where it differs from the row's, and the
// pseudo-forms a FormList value takes there.
struct HelpVariant {
  CommandSet commands;
  const char* help;
  std::span<const Word> extras = {};
};

struct OptionSpec {
  const char* names;          // as CLI11 takes them: "-f,--from", "--cols"
  const char* value;          // the value's name in help ("FORM"); nullptr for a flag
  const char* help;           // its line in COMMAND --help
  CommandSet commands;        // the commands that take it (kTopLevel: in place of one)
  ValueKind kind = ValueKind::Text;
  // Where CLI11 puts it: the text of a value, or the flag; `given` is set whenever it is given
  // (an empty value is not no value). Neither text nor flag: CLI11's help flag (or, for
  // kTopLevel, the parser's own answer).
  std::string Options::*text = nullptr;
  bool Options::*flag = nullptr;
  bool Options::*given = nullptr;
  std::span<const Word> (*choices)() = nullptr;  // ValueKind::Choice: the listed words
  std::span<const Word> extras = {};      // ValueKind::FormList: the pseudo-forms
  std::span<const HelpVariant> variants = {};
  std::span<const Refusal> refusals = {};
  // Its text in the man page's OPTIONS (roff) after the tag, in the subsection of its commands;
  // nullptr: described there by the row of the same tag (identify's --format is that of every
  // command, though its help line is its own).
  const char* man = nullptr;
};

// Every option, in the order each command's --help lists them.
std::span<const OptionSpec> option_table();

// The help line and the pseudo-forms of a row for one command. "{forms}" in a help line is the
// form table's list (core::form_list()), so a new form needs no edit here.
// The refusal of an option by a command (nullptr: the command takes it), and whether the
// command offers it (takes it and does not refuse it: its --help and completions list it).
const char* refusal(const OptionSpec& o, Command c);
bool offers(const OptionSpec& o, Command c);
std::string help_for(const OptionSpec& o, Command c);
std::span<const Word> extras_for(const OptionSpec& o, Command c);

// The single names of a row ("-f,--from" -> "-f", "--from").
std::vector<std::string_view> option_names(const OptionSpec& o);

// A man page subsection's text before its first option (by the commands of its options).
const char* man_section_intro(CommandSet commands);

}  // namespace rotconv::cli
