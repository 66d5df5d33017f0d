// The run itself: records in -> rotations -> records out, with diagnostics on stderr.
#pragma once

#include <functional>

#include "cli/config.hpp"

namespace rotconv::cli {

// Runs the configured command, reading from in_fd (unless the records are positional), writing
// to out_fd and diagnostics to err_fd. Returns the exit status: 0 success, 1 bad data or an
// I/O failure, 2 a usage error found only once the input is seen (a --cols name, say).
int run(const Config& config, int in_fd, int out_fd, int err_fd);

// What `rotconv ARGS...` does, on the given descriptors (main() is this on 0, 1 and 2): parses
// argv, then writes the help, the version or the usage error, or runs the command. Returns the
// exit status. `adjust`, if given, changes the parsed Config before the run (the fuzz targets
// bound the samples written). SIGPIPE is the caller's to ignore.
int run_command_line(int argc, const char* const* argv, int in_fd, int out_fd, int err_fd,
                     const std::function<void(Config&)>& adjust = {});

}  // namespace rotconv::cli
