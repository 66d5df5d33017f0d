#include "cli/pipeline.hpp"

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
  }
  diag.summarize();  // the warnings counted but not shown
  return status;
}

}  // namespace rotconv::cli
