// The reading side of the commands that reduce all records to one result (mean, align): every
// good record's decoded slots, collected, with the errors, fail-fast and --keep-going of any
// record reader. The command computes and writes at the end.
#pragma once

#include <string>
#include <vector>

#include "cli/config.hpp"
#include "cli/diagnostics.hpp"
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
  // Where each record came from, for messages about one of them ("line 4").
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
      auto b = a ? vector_of(c_, record_, reader_, where, diag_, 1, true) : std::nullopt;
      if (!b) return c_.keep_going;
      a_.push_back(*a);
      b_.push_back(*b);
    }
    weights_.push_back(record_.weight);
    where_.push_back(where.record());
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

}  // namespace rotconv::cli
