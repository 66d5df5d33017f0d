// apply: each record's rotation applied to a vector, R v: the vector is in the record after the
// rotation (x y z), or --vector X,Y,Z for every record. A matrix4 also adds its translation
// (R v + t: the vector is a point) unless --direction. Written as three numbers (-t vector, the
// default; CSV vx,vy,vz, JSON "vector"), or beside the rotation's forms.
#include "cli/command.hpp"
#include "cli/map_job.hpp"
#include "cli/runner.hpp"

namespace rotconv::cli {

namespace {

using core::operator*;  // matrix products (std::array operands: no argument-dependent lookup)

class ApplyMapper {
 public:
  explicit ApplyMapper(const Config& c) : c_(c) {
    if (c.vector) vector_ = c.transform.apply(*c.vector, core::Role::BodyVector);  // --vector: a body vector
  }
  bool independent() const { return true; }

  bool map(const Record& r, const RecordReader& reader, const Location& where, Diagnostics& diag, Mapped& out) {
    auto rotation = rotation_of(c_, c_.policy, r, reader, where, diag);
    if (!rotation) return false;
    core::Vec3 v = vector_;
    if (!c_.vector) {
      auto read = vector_of(c_, r, reader, where, diag, 1);
      if (!read) return false;
      v = *read;
    }
    out.vector = rotation->m() * v;
    if (!c_.direction)
      for (int k = 0; k < 3; ++k) out.vector[static_cast<std::size_t>(k)] += rotation->translation[static_cast<std::size_t>(k)];
    out.rotation = *rotation;
    return true;
  }

 private:
  const Config& c_;
  core::Vec3 vector_{0, 0, 0};
};

int run_apply(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  MapJob<ApplyMapper> job(c, out, diag, RecordReader(c, diag, false));
  return run_each_record(c, in_fd, out, diag, job);
}


std::optional<std::string> configure_apply(const Options& raw, Config& c) {
  c.direction = raw.direction;
  if (!raw.vector.empty()) {
    core::Vec3 v;
    if (auto err = vector_option("--vector", raw.vector, v)) return err;
    c.vector = v;
    c.schema.slots.pop_back();  // not the record's
  }
  return std::nullopt;
}

// A rotation, then the vector it turns (unless --vector gives it), in the body's axes.
constexpr CommandSpec::Operand kApplyOperands[] = {{Slot::Kind::Vector, core::Role::BodyVector}};

}  // namespace

const CommandSpec kApplyCommand = {
    .name = "apply",
    .id = Command::Apply,
    .summary = "each record's rotation applied to a vector: R v",
    .description = "Rotate a vector by each record's rotation: R v (a matrix4 adds its translation)",
    .usage = "-f FORM [-t vector[,FORM...]] [--vector X,Y,Z] [--direction] [options]^[NUMBER...]",
    .configure = configure_apply,
    .run = run_apply,
    .operands = kApplyOperands,
    .writes_vector = true,
    .default_output = CommandSpec::Output::Vector,
};

}  // namespace rotconv::cli
