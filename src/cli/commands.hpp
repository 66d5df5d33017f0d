// The commands, run on a validated Config (cli/pipeline.cpp chooses).
#pragma once

#include "cli/config.hpp"
#include "cli/diagnostics.hpp"
#include "io/output.hpp"

namespace rotconv::cli {

// convert: each record in, its forms out, streaming (or in parallel chunks with --threads).
int run_convert(const Config& c, int in_fd, io::Output& out, Diagnostics& diag);

// interp: every key in, then the samples out as they are computed (resample: run_resample).
int run_sequence(const Config& c, int in_fd, io::Output& out, Diagnostics& diag);

// resample: the keys streamed through a window (slerp, nlerp, squad, bezier at --fps, --dt or
// --times) or kept compactly (--count, cubic), the samples written as soon as they can be.
int run_resample(const Config& c, int in_fd, io::Output& out, Diagnostics& diag);

}  // namespace rotconv::cli
