// diff: d = a^-1 b for each record's two rotations (-f FORM for both, or -f FORM,FORM), so that
// a d = b (scipy's a.inv() * b); with --consecutive one rotation a record and the difference
// from the previous record to this one, from the second record on. -t angle gives the angle
// between them.
#include "cli/command.hpp"
#include "cli/map_job.hpp"
#include "cli/runner.hpp"

namespace rotconv::cli {

namespace {

using core::operator*;  // matrix products (std::array operands: no argument-dependent lookup)

// a^-1 b, in quaternions (normalised against rounding), the matrices too where both have one
// from the input (exact matrices give an exact difference); as transforms (matrix4), the
// relative pose [Ra^T Rb, Ra^T (tb - ta)]. Both products are formed from b - a
// (core::conjugate_product, core::transpose_product): a rotation's difference from itself is
// the identity bit for bit, and close rotations keep their small difference's digits.
core::Rotation difference(const core::Rotation& a, const core::Rotation& b) {
  const core::Quaternion q = *core::normalized(core::conjugate_product(a.q(), b.q()));
  const core::Vec3 d = {b.translation[0] - a.translation[0], b.translation[1] - a.translation[1],
                        b.translation[2] - a.translation[2]};
  const core::Vec3 t = d == core::Vec3{0, 0, 0} ? d : core::transpose(a.m()) * d;
  if (a.has_matrix() && b.has_matrix() && !(a.has_quaternion() && b.has_quaternion()))
    return core::Rotation(q, core::transpose_product(a.m(), b.m()), t);
  return core::Rotation::from_quaternion(q, t);
}

class DiffMapper {
 public:
  explicit DiffMapper(const Config& c) : c_(c) {}
  bool independent() const { return !c_.consecutive; }

  bool map(const Record& r, const RecordReader& reader, const Location& where, Diagnostics& diag, Mapped& out) {
    auto a = rotation_of(c_, c_.policy, r, reader, where, diag, 0);
    if (!a) return false;
    if (c_.consecutive) {
      const std::optional<core::Rotation> before = previous_;
      previous_ = *a;
      if (++records_ == 1) first_ = where.record();
      if (!before) {
        out.skip = true;  // the first record has no difference
        return true;
      }
      out.rotation = difference(*before, *a);
      return true;
    }
    auto b = rotation_of(c_, c_.policy, r, reader, where, diag, 1);
    if (!b) return false;
    out.rotation = difference(*a, *b);
    return true;
  }

  // --consecutive of a single good record writes nothing: said, not left silent.
  void finish(Diagnostics& diag) const {
    if (c_.consecutive && records_ == 1)
      diag.warning(first_, fmt::format("the only {}record: diff --consecutive writes the difference from each record "
                                       "to the next, so one record gives none",
                                       diag.errors() > 0 ? "good " : ""));
  }

 private:
  const Config& c_;
  std::optional<core::Rotation> previous_;
  long records_ = 0;   // --consecutive: the good records so far
  std::string first_;  // and where the first one was
};

int run_diff(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  MapJob<DiffMapper> job(c, out, diag, RecordReader(c, diag, false));
  return run_each_record(c, in_fd, out, diag, job);
}


std::optional<std::string> configure_diff(const Options& raw, Config& c) {
  c.consecutive = raw.consecutive;
  if (c.schema.slots.size() > 2 || (c.consecutive && c.schema.slots.size() > 1))
    return fmt::format("-f {}: diff takes {} (-f FORM{})", quote_value(raw.from),
                       c.consecutive ? "one rotation a record with --consecutive" : "two rotations a record",
                       c.consecutive ? "" : " for both, or -f FORM,FORM");
  if (!c.consecutive && c.schema.slots.size() == 1) c.schema.slots.push_back(c.schema.slots[0]);
  return std::nullopt;
}

}  // namespace

const CommandSpec kDiffCommand = {
    .name = "diff",
    .id = Command::Diff,
    .summary = "the rotation from a to b of each record's two: a^-1 b (or --consecutive)",
    .description = "The difference d = a^-1 b of each record's two rotations (a d = b), or of consecutive records",
    .usage = "-f FORM[,FORM] [-t FORM|angle[,...]] [--consecutive] [options] [NUMBER...]",
    .configure = configure_diff,
    .run = run_diff,
    .rotations = CommandSpec::Rotations::Several,
};

}  // namespace rotconv::cli
