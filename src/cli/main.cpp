// rotconv: convert 3D rotations between forms, and interpolate between them.
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <new>
#include <cstring>
#include <string>

#include "cli/options.hpp"
#include "cli/pipeline.hpp"

namespace {

// Writes all of s; the errno of a failure, or 0.
int put(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

int run_main(int argc, char** argv) {
  const auto outcome = rotconv::cli::parse_command_line(argc, argv);
  if (!outcome.run) {
    if (!outcome.out.empty()) {
      // Help and version text: a closed pipe is fine, a full disk is not.
      const int err = put(1, outcome.out);
      if (err != 0 && err != EPIPE) {
        put(2, std::string("rotconv: error: writing output: ") + std::strerror(err) + "\n");
        return 1;
      }
    }
    if (!outcome.err.empty()) put(2, "rotconv: error: " + outcome.err + "\n");
    return outcome.status;
  }
  return rotconv::cli::run(outcome.config, 0, 1, 2);
}

}  // namespace

int main(int argc, char** argv) {
  // A closed pipe shows up as EPIPE from write(2), and the run ends quietly.
  std::signal(SIGPIPE, SIG_IGN);
  try {
    return run_main(argc, argv);
  } catch (const std::bad_alloc&) {  // the run's own are reported in cli::run, with a place if known
    static const char kMessage[] = "rotconv: error: out of memory\n";
    if (::write(2, kMessage, sizeof kMessage - 1) < 0) return 1;
    return 1;
  }
}
