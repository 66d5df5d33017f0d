// rotconv: convert 3D rotations between forms, and interpolate between them.
#include <unistd.h>

#include <csignal>
#include <new>

#include "cli/pipeline.hpp"

int main(int argc, char** argv) {
  // A closed pipe shows up as EPIPE from write(2), and the run ends quietly.
  std::signal(SIGPIPE, SIG_IGN);
  try {
    return rotconv::cli::run_command_line(argc, argv, 0, 1, 2);
  } catch (const std::bad_alloc&) {  // the run's own are reported in cli::run, with a place if known
    static const char kMessage[] = "rotconv: error: out of memory\n";
    if (::write(2, kMessage, sizeof kMessage - 1) < 0) return 1;
    return 1;
  }
}
