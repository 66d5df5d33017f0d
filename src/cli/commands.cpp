// The registry: one line per command.
#include "cli/command.hpp"

#include <fmt/format.h>

namespace rotconv::cli {

namespace {

const CommandSpec* const kCommands[] = {
    &kConvertCommand,
    &kInterpCommand,
    &kResampleCommand,
    &kIdentifyCommand,
    &kComposeCommand,
    &kInverseCommand,
    &kApplyCommand,
    &kDiffCommand,
    &kMeanCommand,
    &kAlignCommand,
    &kRandomCommand,
};

}  // namespace

std::span<const CommandSpec* const> commands() { return kCommands; }

const CommandSpec* find_command(std::string_view name) {
  for (const CommandSpec* c : kCommands)
    if (c->name == name) return c;
  return nullptr;
}

const CommandSpec& command_spec(Command id) {
  for (const CommandSpec* c : kCommands)
    if (c->id == id) return *c;
  return *kCommands[0];
}

std::string usage_lines(const CommandSpec& spec, UsageFor where) {
  const bool help = where == UsageFor::Help;
  const std::string name = &spec == kCommands[0] ? fmt::format("[{}]", spec.name) : std::string(spec.name);
  std::string text = help ? fmt::format("Usage: rotconv {} ", name) : fmt::format("  rotconv {:<9} ", name);
  const std::string indent(text.size(), ' ');
  const char own_break = help ? '~' : '^', other_break = help ? '^' : '~';
  bool shown = true;  // outside a {...} the list leaves out
  for (const char ch : std::string_view(spec.usage)) {
    if (ch == '{' || ch == '}') {
      shown = ch == '}' || help;
    } else if (!shown) {
      continue;
    } else if (ch == '\n' || ch == own_break) {
      text += '\n' + indent;
    } else {
      text += ch == other_break ? ' ' : ch;
    }
  }
  return text;
}

}  // namespace rotconv::cli
