#include "cli/pipeline.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>
#include <string>

#include "cli/command.hpp"
#include "cli/diagnostics.hpp"
#include "cli/options.hpp"
#include "io/output.hpp"

namespace rotconv::cli {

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

}  // namespace

int run(const Config& c, int in_fd, int out_fd, int err_fd) {
  io::Output out(out_fd);
  Diagnostics diag(err_fd, out, c.quiet);
  int status = 2;
  try {
    status = command_spec(c.command).run(c, in_fd, out, diag);
  } catch (const UsageError& e) {
    diag.error("", e.message);
  } catch (const OutOfMemory& e) {
    // As coreutils do: a message and exit status 1, never an abort. The command's memory is
    // freed by now, so the message has room.
    diag.error(e.where, "out of memory");
    status = 1;
  } catch (const std::bad_alloc&) {
    diag.error("", "out of memory");
    status = 1;
  }
  diag.summarize();  // the warnings counted but not shown
  return status;
}

int run_command_line(int argc, const char* const* argv, int in_fd, int out_fd, int err_fd,
                     const std::function<void(Config&)>& adjust) {
  auto outcome = parse_command_line(argc, argv);
  if (!outcome.run) {
    if (!outcome.out.empty()) {
      // Help and version text: a closed pipe is fine, a full disk is not.
      const int err = put(out_fd, outcome.out);
      if (err != 0 && err != EPIPE) {
        put(err_fd, std::string("rotconv: error: writing output: ") + std::strerror(err) + "\n");
        return 1;
      }
    }
    if (!outcome.err.empty()) {
      // Each message escapes the arguments it shows; this is the net under them all, so that no
      // byte from the command line reaches the terminal raw.
      put(err_fd, "rotconv: error: " + shown(outcome.err) + "\n");
    }
    return outcome.status;
  }
  if (adjust) adjust(outcome.config);
  return run(outcome.config, in_fd, out_fd, err_fd);
}

}  // namespace rotconv::cli
