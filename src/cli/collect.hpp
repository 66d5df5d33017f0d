// The reading side of the commands that reduce all records to one result (mean, align): every
// good record's decoded slots, collected, with the errors, fail-fast and --keep-going of any
// record reader. The command computes and writes at the end.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/config.hpp"
#include "cli/option_groups.hpp"
#include "cli/diagnostics.hpp"
#include "cli/emitter.hpp"
#include "cli/records.hpp"

namespace rotconv::cli {

class CollectJob {
 public:
  CollectJob(const Config& c, Diagnostics& diag) : c_(c), diag_(diag), reader_(c, diag, false) {}

  RecordReader& reader() { return reader_; }
  // mean: the rotations; align: the vectors a and b of each pair. With their weights.
  const std::vector<core::Quaternion>& rotations() const { return rotations_; }
  const std::vector<core::Vec3>& a() const { return a_; }
  const std::vector<core::Vec3>& b() const { return b_; }
  const std::vector<double>& weights() const { return weights_; }
  // align: where each pair came from, for messages about one of them ("line 4").
  const std::vector<std::string>& where() const { return where_; }

  bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view) {
    if (!reader_.parse(fields, count, where, record_)) return c_.keep_going;
    if (c_.schema.slots[0].kind == Slot::Kind::Rotation) {
      auto rotation = rotation_of(c_, c_.policy, record_, reader_, where, diag_);
      if (!rotation) return c_.keep_going;
      rotations_.push_back(rotation->q());
    } else {
      // a in body coordinates, b in world ones (b = R a), each into the output's frames.
      auto a = vector_of(c_, record_, reader_, where, diag_, 0);
      auto b = a ? vector_of(c_, record_, reader_, where, diag_, 1) : std::nullopt;
      if (!b) return c_.keep_going;
      a_.push_back(*a);
      b_.push_back(*b);
    }
    weights_.push_back(record_.weight);
    // Only align names a record after reading (a zero vector of pair k): mean's records need no
    // formatted place each.
    if (c_.schema.slots[0].kind == Slot::Kind::Vector) where_.push_back(where.record());
    return true;
  }
  int fast(std::string_view, long) { return 0; }

 private:
  const Config& c_;
  Diagnostics& diag_;
  RecordReader reader_;
  Record record_;
  std::vector<core::Quaternion> rotations_;
  std::vector<core::Vec3> a_, b_;
  std::vector<double> weights_;
  std::vector<std::string> where_;
};

// "standard input", the -i FILE, or the last argument: where a run with no records says so.
inline std::string records_place(const Config& c) {
  if (!c.positional.empty()) return fmt::format("argument {}", c.positional.size());
  return input_name(c);
}

// A run that ends without its result: the output closed, exit status 1.
inline int fail_result(io::Output& out, Diagnostics& diag, Emitter& emitter) {
  emitter.finish();
  return conclude(out, diag, 1);
}

// Reads every record into `job` (the emitter made before, so that a run that fails still
// leaves well-formed output). Nothing if the command goes on; else the exit status, after
// saying `none` when no record was good.
inline std::optional<int> read_all(const Config& c, int in_fd, io::Output& out, Diagnostics& diag, CollectJob& job,
                                   Emitter& emitter, const char* none) {
  emitter.set_field_names({});
  const int status = read_records(c, in_fd, out, diag, job.reader(), job);
  if (status != 0) return status;
  if (job.weights().empty() && (diag.errors() == 0 || c.keep_going)) diag.error(records_place(c), none);
  if (job.weights().empty() || (diag.errors() > 0 && !c.keep_going)) return fail_result(out, diag, emitter);
  return std::nullopt;
}

// The one result of a reducing command written (`what` names it in messages: "the mean"), with
// its gimbal-lock warnings or its error, and the output ended. The exit status.
inline int write_result(io::Output& out, Diagnostics& diag, Emitter& emitter, const core::Quaternion& q,
                        const char* what, double rms = 0) {
  const core::Rotation rotation = core::Rotation::from_quaternion(q);
  const auto e = emitter.emit({.rotation = rotation, .rms = rms});
  if (e == Emitter::Emitted::Refused) diag.error(what, emitter.refusal());
  if (e == Emitter::Emitted::GimbalLock) emitter.warn(what);
  emitter.finish();
  return conclude(out, diag, e == Emitter::Emitted::Refused ? 1 : 0);
}

}  // namespace rotconv::cli
