// align: one rotation for all the records, each a pair of vectors a (3 numbers) then b (3), with
// an optional weight (--weight-col): the R minimizing sum w |b - R a|^2 (Wahba's problem, solved
// by the SVD of B = sum w b a^T with the determinant fixed: Markley 1988; core/algebra.hpp).
// One pair gives the shortest rotation from a to b (antiparallel ones: a half turn, about the
// axis core/algebra.hpp documents). A line on standard error gives the pair count and the
// weighted RMS of |b - R a| (JSON also has "rms"); pairs that do not fix the rotation (all
// parallel) are warned about, and the shortest rotation is given.
#include "cli/collect.hpp"
#include "cli/command.hpp"
#include "cli/emitter.hpp"
#include "core/algebra.hpp"
#include "io/number.hpp"

namespace rotconv::cli {

namespace {

int run_align(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  CollectJob job(c, diag);
  std::vector<OutputItem> items = c.to;
  if (c.format == io::Format::Json || c.format == io::Format::Jsonl) items.push_back({OutputItem::Kind::Rms, {}});
  Emitter emitter(c, out, diag, items, io::IndexKind::None);
  if (auto status =
          read_all(c, in_fd, out, diag, job, emitter, "align over no records: it needs at least one pair of vectors a b"))
    return *status;
  const auto r = core::align(job.a(), job.b(), job.weights());
  if (!r) {
    // An error about one pair (its place among the good records): say where it came from.
    const core::Error& e = r.error();
    const bool one = e.item >= 0 && static_cast<std::size_t>(e.item) < job.where().size();
    diag.error(one ? job.where()[static_cast<std::size_t>(e.item)] : records_place(c), error_text(e));
    return fail_result(out, diag, emitter);
  }
  if (r->note == core::AlignNote::kOnePair)
    diag.warning("", "one pair does not fix the rotation: the turn about b is free (every rotation taking a's "
                     "direction to b's fits it); the shortest rotation is given");
  else if (r->note == core::AlignNote::kAllParallel)
    diag.warning("", "every pair is parallel: the turn about their direction is not fixed by them; the shortest "
                     "rotation is given");
  else if (r->note == core::AlignNote::kNotUnique)
    diag.warning("", "the pairs do not fix the rotation uniquely (more than one rotation fits them as well); one is "
                     "given");
  const std::size_t pairs = job.a().size();
  diag.note("align", fmt::format("{} pair{}, RMS |b - R a| {}", pairs, pairs == 1 ? "" : "s",
                                 io::number_string(r->rms, c.number)));
  return write_result(out, diag, emitter, r->rotation, "the rotation", r->rms);
}


std::optional<std::string> configure_align(const Options&, Config& c) {
  c.from = *core::parse_form("quat");
  return std::nullopt;
}

// Pairs of vectors: a in the body's axes, b in the world's.
constexpr CommandSpec::Operand kAlignOperands[] = {{Slot::Kind::Vector, core::Role::BodyVector},
                                                   {Slot::Kind::Vector, core::Role::WorldVector}};

}  // namespace

const CommandSpec kAlignCommand = {
    .name = "align",
    .id = Command::Align,
    .summary = "one rotation: the best fit of R a to b over pairs of vectors (Wahba)",
    .description = "The rotation R that best maps each record's vector a onto its b (least squares: Wahba's problem)",
    .usage = "[-t FORM[,FORM...]] [--weight-col N|NAME] [options] [NUMBER...]",
    .configure = configure_align,
    .run = run_align,
    .reads_form = false,
    .operands = kAlignOperands,
};

}  // namespace rotconv::cli
