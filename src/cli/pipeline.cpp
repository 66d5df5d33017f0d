#include "cli/pipeline.hpp"

#include "cli/commands.hpp"
#include "cli/diagnostics.hpp"
#include "io/output.hpp"

namespace rotconv::cli {

int run(const Config& c, int in_fd, int out_fd, int err_fd) {
  io::Output out(out_fd);
  Diagnostics diag(err_fd, out, c.quiet);
  int status = 2;
  try {
    status = c.command == Command::Convert ? run_convert(c, in_fd, out, diag) : run_sequence(c, in_fd, out, diag);
  } catch (const UsageError& e) {
    diag.error("", e.message);
  }
  diag.summarize();  // the warnings counted but not shown
  return status;
}

}  // namespace rotconv::cli
