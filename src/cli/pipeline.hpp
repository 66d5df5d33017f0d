// The run itself: records in -> rotations -> records out, with diagnostics on stderr.
#pragma once

#include "cli/config.hpp"

namespace rotconv::cli {

// Runs the configured command, reading from in_fd (unless the records are positional), writing
// to out_fd and diagnostics to err_fd. Returns the exit status: 0 success, 1 bad data or an
// I/O failure, 2 a usage error found only once the input is seen (a --cols name, say).
int run(const Config& config, int in_fd, int out_fd, int err_fd);

}  // namespace rotconv::cli
