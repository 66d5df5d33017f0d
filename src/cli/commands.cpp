// The registry: one line per command.
#include "cli/command.hpp"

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

}  // namespace rotconv::cli
