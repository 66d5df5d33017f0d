// rotconv: convert 3D rotations between forms, and interpolate between them.
#include <csignal>

#include "cli/pipeline.hpp"

int main(int argc, char** argv) {
  // A closed pipe shows up as EPIPE from write(2), and the run ends quietly.
  std::signal(SIGPIPE, SIG_IGN);
  return rotconv::cli::run_command_line(argc, argv, 0, 1, 2);
}
