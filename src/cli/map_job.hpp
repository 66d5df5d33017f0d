// The Job of a per-record command (compose, inverse, apply, diff): the runner (cli/runner.hpp)
// feeds it records, it decodes them by the record schema, hands them to the command's Mapper,
// and writes what the Mapper made through the Emitter, with the pass-through fields, the
// gimbal-lock warnings and the errors, as convert does.
//
// A Mapper is the command's own part:
//   explicit Mapper(const Config& c);          one per thread
//   bool independent() const;                  whether a record's result depends on no other
//   bool map(const Record& r, const RecordReader& reader, const Location& where,
//            Diagnostics& diag, Mapped& out);  false: a bad record, already reported
//   void finish(Diagnostics& diag);            optional: after the last record
#pragma once

#include <optional>
#include <string>

#include "cli/config.hpp"
#include "cli/diagnostics.hpp"
#include "cli/emitter.hpp"
#include "cli/records.hpp"
#include "io/tokenizer.hpp"

namespace rotconv::cli {

// What a Mapper makes of a record: a rotation, and for apply the rotated vector.
struct Mapped {
  core::Rotation rotation;
  core::Vec3 vector{0, 0, 0};
  bool skip = false;  // a good record with nothing to write (diff --consecutive's first)
};

template <class Mapper>
class MapJob {
 public:
  MapJob(const Config& c, io::Output& out, Diagnostics& diag, RecordReader reader)
      : c_(c), out_(out), diag_(diag), reader_(std::move(reader)), emitter_(c, out, diag, c.to, io::IndexKind::None),
        mapper_(c), json_(c.format == io::Format::Json || c.format == io::Format::Jsonl) {}

  RecordReader& reader() { return reader_; }
  long emitted() const { return emitted_; }
  bool independent() const { return mapper_.independent(); }
  void continue_after_records() { emitter_.continue_after_records(); }
  int fast(std::string_view, long) { return 0; }

  bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view label) {
    if (!reader_.parse(fields, count, where, record_)) return c_.keep_going;
    if (json_)
      for (std::size_t p = 0; p < record_.passthrough.size(); ++p)
        if (!io::is_valid_utf8(record_.passthrough[p])) {
          diag_.error(where.field(record_.passthrough_index[p]), "not valid UTF-8, which JSON output cannot hold");
          return c_.keep_going;
        }
    Mapped m;
    if (!mapper_.map(record_, reader_, where, diag_, m)) return c_.keep_going;
    if (m.skip) return true;
    if (!emitter_.names_sent()) emitter_.set_field_names(reader_.field_names(record_), reader_.has_header());
    const auto e = emitter_.emit({.rotation = m.rotation, .fields = record_.passthrough, .label = label,
                                  .vector = &m.vector, .members = record_.members});
    if (e == Emitter::Emitted::Refused) {
      diag_.error(where.record(), emitter_.refusal());
      return c_.keep_going;
    }
    ++emitted_;
    if (e == Emitter::Emitted::GimbalLock) emitter_.warn(where.record());
    return !out_.failed();
  }

  void finish() {
    if constexpr (requires { mapper_.finish(diag_); }) mapper_.finish(diag_);  // its last word, if any
    if (!emitter_.names_sent()) emitter_.set_field_names(reader_.header_passthrough_names());
    emitter_.finish();
  }

 private:
  const Config& c_;
  io::Output& out_;
  Diagnostics& diag_;
  RecordReader reader_;
  Emitter emitter_;
  Mapper mapper_;
  Record record_;
  bool json_;
  long emitted_ = 0;
};

}  // namespace rotconv::cli
