// rotconv run in the test's process: the command line parsed as main() parses it, the pipeline
// run on temporary files, the exit status, standard output and standard error kept.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "cli/options.hpp"
#include "cli/pipeline.hpp"
#include "cli/temp_file.hpp"

namespace rotconv::test {

struct Ran {
  int status = 0;
  std::string out, err;
};

// rotconv ARGS (without the program name), reading `input` with -i when it is not empty.
inline Ran run_rotconv(std::vector<std::string> args, const std::string& input) {
  TempFile in(input), out(""), err("");
  args.insert(args.begin(), "rotconv");
  if (!input.empty()) {
    args.push_back("-i");
    args.push_back(in.path);
  }
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  cli::ParseOutcome p = cli::parse_command_line(static_cast<int>(argv.size()), argv.data());
  Ran r;
  if (!p.run) {
    r.status = p.status;
    r.out = p.out;
    r.err = p.err;
    return r;
  }
  const int out_fd = ::open(out.path.c_str(), O_WRONLY | O_TRUNC);
  const int err_fd = ::open(err.path.c_str(), O_WRONLY | O_TRUNC);
  r.status = cli::run(p.config, 0, out_fd, err_fd);
  ::close(out_fd);
  ::close(err_fd);
  r.out = out.read();
  r.err = err.read();
  return r;
}

}  // namespace rotconv::test
