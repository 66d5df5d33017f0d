// The command line: CLI11 options -> a validated Config.
#pragma once

#include <string>

#include "cli/config.hpp"

namespace rotconv::cli {

struct ParseOutcome {
  bool run = false;     // true: run `config`; false: print `out`/`err` and exit with `status`
  int status = 0;
  std::string out;      // help or version text for standard output
  std::string err;      // a usage error message (one line, without "rotconv: error: ")
  Config config;
};

ParseOutcome parse_command_line(int argc, const char* const* argv);

}  // namespace rotconv::cli
