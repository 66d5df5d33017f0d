// inverse: each record's R^-1 = R^T (the conjugate quaternion and the transposed matrix, both
// exact); for a matrix4 the inverse transform [R^T, -R^T t].
#include "cli/command.hpp"
#include "cli/map_job.hpp"
#include "cli/runner.hpp"

namespace rotconv::cli {

namespace {

using core::operator*;  // matrix products (std::array operands: no argument-dependent lookup)

class InverseMapper {
 public:
  explicit InverseMapper(const Config& c) : c_(c) {}
  bool independent() const { return true; }

  bool map(const Record& r, const RecordReader& reader, const Location& where, Diagnostics& diag, Mapped& out) {
    auto rotation = rotation_of(c_, c_.policy, r, reader, where, diag);
    if (!rotation) return false;
    const core::Rotation& a = *rotation;
    core::Vec3 t{0, 0, 0};
    if (a.translation != core::Vec3{0, 0, 0}) {
      const core::Vec3 rt = core::transpose(a.m()) * a.translation;
      t = {-rt[0], -rt[1], -rt[2]};
    }
    // Each part that was made, inverted exactly; the other is made from it on first use.
    if (a.has_quaternion() && a.has_matrix())
      out.rotation = core::Rotation(core::conjugate(a.q()), core::transpose(a.m()), t);
    else if (a.has_quaternion())
      out.rotation = core::Rotation::from_quaternion(core::conjugate(a.q()), t);
    else
      out.rotation = core::Rotation::from_matrix(core::transpose(a.m()), t);
    return true;
  }

 private:
  const Config& c_;
};

int run_inverse(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  MapJob<InverseMapper> job(c, out, diag, RecordReader(c, diag, false));
  return run_each_record(c, in_fd, out, diag, job);
}

}  // namespace

const CommandSpec kInverseCommand = {
    .name = "inverse",
    .id = Command::Inverse,
    .summary = "the inverse of each record's rotation (of a matrix4: the inverse transform)",
    .description = "Invert each record's rotation: R^-1 = R^T; a matrix4's inverse transform",
    .usage = "-f FORM [-t FORM[,FORM...]] [options] [NUMBER...]",
    .configure = nullptr,  // no options of its own
    .run = run_inverse,
};

}  // namespace rotconv::cli
