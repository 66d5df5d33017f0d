// mean: one rotation for all the records, the weighted chordal L2 mean: the eigenvector of the
// largest eigenvalue of sum w q q^T (Markley, Cheng, Crassidis and Oshman 2007; scipy's
// Rotation.mean; core/algebra.hpp). --weight-col names a field of weights (at least 0; by
// default all 1).
#include "cli/collect.hpp"
#include "cli/command.hpp"
#include "cli/emitter.hpp"
#include "core/algebra.hpp"

namespace rotconv::cli {

namespace {

int run_mean(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  CollectJob job(c, diag);
  Emitter emitter(c, out, diag, c.to, io::IndexKind::None);
  if (auto status = read_all(c, in_fd, out, diag, job, emitter, "mean over no records: there is nothing to average"))
    return *status;
  const auto m = core::mean(job.rotations(), job.weights());
  if (!m) {
    diag.error(records_place(c), error_text(m.error()));
    return fail_result(out, diag, emitter);
  }
  if (!m->unique)
    diag.warning("", "the mean is not unique: the largest eigenvalue of sum w q q^T is repeated (the rotations are "
                     "spread evenly, as two a half turn apart are); one of the means is written");
  return write_result(out, diag, emitter, m->mean, "the mean");
}

}  // namespace

const CommandSpec kMeanCommand = {
    .name = "mean",
    .id = Command::Mean,
    .summary = "one rotation: the weighted mean of all the records' (Markley's)",
    .description = "The weighted mean of all the records' rotations: the chordal L2 mean (Markley et al. 2007)",
    .usage = "-f FORM [-t FORM[,FORM...]] [--weight-col N|NAME] [options] [NUMBER...]",
    .configure = nullptr,  // no options of its own
    .run = run_mean,
};

}  // namespace rotconv::cli
