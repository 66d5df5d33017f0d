#include "cli/pipeline.hpp"

#include <new>

#include "cli/command.hpp"
#include "cli/diagnostics.hpp"
#include "io/output.hpp"

namespace rotconv::cli {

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

}  // namespace rotconv::cli
