// compose: the product R = R1 R2 ... Rn of each record's rotations (-f A,B,...), as matrices act
// on column vectors (Rn turns a vector first; scipy's r1 * r2), with --left L and --right R fixed
// on either side of every product, or with --running the product of the records so far.
//
// The product is taken in quaternions (Hamilton's product, then normalised: a product of unit
// quaternions is a unit quaternion but for rounding, so normalising each step keeps --running
// from drifting off the unit sphere, the error of R_1 ... R_k growing only as the rounding of k
// products). Where every operand was read as a matrix the matrix product is taken too, so that
// exact matrices (cube rotations) compose exactly. A matrix4's translation composes as a
// transform: T1 T2 = [R1 R2, R1 t2 + t1].
#include "cli/command.hpp"
#include "cli/map_job.hpp"
#include "cli/runner.hpp"

namespace rotconv::cli {

namespace {

using core::operator*;  // matrix products (std::array operands: no argument-dependent lookup)

bool is_matrix(const core::Form& f) {
  return f.kind == core::FormKind::Matrix || f.kind == core::FormKind::Matrix4;
}

// a b, as transforms.
core::Rotation product(const core::Rotation& a, const core::Rotation& b, bool matrices) {
  const core::Quaternion q = *core::normalized(a.q() * b.q());
  const core::Vec3 rt = a.m() * b.translation;
  const core::Vec3 t = {rt[0] + a.translation[0], rt[1] + a.translation[1], rt[2] + a.translation[2]};
  if (matrices) return core::Rotation(q, a.m() * b.m(), t);
  return core::Rotation::from_quaternion(q, t);
}

class ComposeMapper {
 public:
  // --left and --right are copied, one per thread: a Rotation makes its missing part on first
  // use (core/form.hpp), so the one in the shared Config must not be read by several threads;
  // and whether each was read as a matrix is taken once, before that first use makes its matrix
  // (it was asked per record, so the first record alone took the quaternion route).
  explicit ComposeMapper(const Config& c) : c_(c), left_(c.left), right_(c.right) {
    matrices_ = !c.running;
    for (const Slot& s : c.schema.slots) matrices_ = matrices_ && is_matrix(s.form);
    left_matrix_ = matrices_ && left_ && left_->has_matrix();
    right_matrix_ = matrices_ && right_ && right_->has_matrix();
  }
  bool independent() const { return !c_.running; }

  bool map(const Record& r, const RecordReader& reader, const Location& where, Diagnostics& diag, Mapped& out) {
    std::optional<core::Rotation> p;
    // --running: the first record's product is the orientation, each later one a step of the
    // body (body-relative), first operand included.
    const bool step = c_.running && total_.has_value();
    for (std::size_t s = 0; s < c_.schema.slots.size(); ++s) {
      auto rotation = rotation_of(c_, c_.policy, r, reader, where, diag, s,
                                  step ? std::optional(core::Role::BodyRelative) : std::nullopt);
      if (!rotation) return false;
      p = p ? product(*p, *rotation, matrices_) : *rotation;
    }
    if (c_.running) {
      total_ = total_ ? product(*total_, *p, false) : *p;
      p = total_;
    }
    if (left_) p = product(*left_, *p, left_matrix_);
    if (right_) p = product(*p, *right_, right_matrix_);
    out.rotation = *p;
    return true;
  }

 private:
  const Config& c_;
  bool matrices_ = false;
  std::optional<core::Rotation> left_, right_;  // this thread's copies of --left, --right
  bool left_matrix_ = false, right_matrix_ = false;
  std::optional<core::Rotation> total_;  // --running: the product so far
};

int run_compose(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  MapJob<ComposeMapper> job(c, out, diag, RecordReader(c, diag, false));
  return run_each_record(c, in_fd, out, diag, job);
}


std::optional<std::string> configure_compose(const Options& raw, Config& c) {
  c.running = raw.running;
  if (raw.left_given)
    if (auto err = fixed_rotation("--left", raw.left, c, core::Role::WorldRelative, c.left)) return err;
  if (raw.right_given)
    if (auto err = fixed_rotation("--right", raw.right, c, core::Role::BodyRelative, c.right)) return err;
  return std::nullopt;
}

}  // namespace

const CommandSpec kComposeCommand = {
    .name = "compose",
    .id = Command::Compose,
    .summary = "the product of each record's rotations (-f A,B,...)",
    .description = "Compose rotations: the product R1 R2 ... Rn of each record's, as matrices on column vectors",
    .usage = "-f FORM[,FORM...] [-t FORM[,FORM...]] [--left 'FORM N...'] [--right 'FORM N...']\n[--running] [options] [NUMBER...]",
    .configure = configure_compose,
    .run = run_compose,
    .rotations = CommandSpec::Rotations::Several,
    // The roles (cli/transform.hpp): R1 is the orientation, R2 ... Rn turn the body in its own axes.
    .later_rotations = core::Role::BodyRelative,
};

}  // namespace rotconv::cli
