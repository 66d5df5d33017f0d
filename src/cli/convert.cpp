// convert: records in, their forms out: a Job on the generic runner (cli/runner.hpp), which
// streams the records in constant memory (the output flushed whenever the input would wait)
// or, with --threads N on a regular file, maps them on N threads, the output the same to the
// byte.
#include <optional>

#include "cli/command.hpp"
#include "cli/emitter.hpp"
#include "cli/records.hpp"
#include "cli/runner.hpp"
#include "io/number.hpp"
#include "io/tokenizer.hpp"

namespace rotconv::cli {

namespace {

// The work of one record: the Job of the generic runner.
class ConvertJob {
 public:
  ConvertJob(const Config& c, io::Output& out, Diagnostics& diag, const RecordReader& reader)
      : c_(c), out_(out), diag_(diag), reader_(reader), emitter_(c, out, diag, c.to, io::IndexKind::None),
        policy_(c.policy), json_(c.format == io::Format::Json || c.format == io::Format::Jsonl) {
    // Only the trigonometry the outputs need.
    const core::Needs needs = core::needs(emitter_.forms());
    policy_.need_quaternion = needs.quaternion;
    policy_.need_matrix = needs.matrix;
    fast_ok_ = c.cols.empty() && c.format != io::Format::Pretty && !io::reference_paths();
  }

  RecordReader& reader() { return reader_; }
  long emitted() const { return emitted_; }
  // Continuity (--unwrap) ties each record to the one before.
  bool independent() const { return !c_.unwrap; }
  void continue_after_records() { emitter_.continue_after_records(); }

  bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view label) {
    bool ok = reader_.parse(fields, count, where, record_);
    std::optional<core::Rotation> rotation;
    if (ok) rotation = rotation_of(c_, policy_, record_, reader_, where, diag_);
    ok = ok && rotation.has_value();
    if (ok && json_)
      for (std::size_t p = 0; p < record_.passthrough.size(); ++p)
        if (!io::is_valid_utf8(record_.passthrough[p])) {
          diag_.error(where.field(record_.passthrough_index[p]), "not valid UTF-8, which JSON output cannot hold");
          ok = false;
          break;
        }
    if (!ok) return c_.keep_going;
    if (!emitter_.names_sent()) emitter_.set_field_names(reader_.field_names(record_), reader_.has_header());
    if (!written(emitter_.emit({.rotation = *rotation, .fields = record_.passthrough, .label = label,
                                .members = record_.members}),
                 [&] { return where.record(); }))
      return c_.keep_going;
    return !out_.failed();
  }

  // The common case without the field bookkeeping: a line of exactly the form's numbers.
  // Anything unusual, or any error, goes the general way, which says what is wrong.
  int fast(std::string_view line, long number) {
    // Only where the line's field count is sure to be right (a header of another count makes
    // it an error, said the general way).
    const std::size_t expected = reader_.expected_fields();
    if (!fast_ok_ || (expected != 0 && expected != static_cast<std::size_t>(c_.from.size())) ||
        !io::simple_numbers(line, c_.from.size(), record_.numbers, reader_.delimiter()))
      return 0;
    auto rotation = decode_orientation(c_, record_.numbers, policy_);
    if (!rotation) return 0;
    if (reader_.watching_radians() && reader_.radians_suspect(record_.numbers))
      reader_.check_radians(record_.numbers, fmt::format("line {}", number));
    if (!emitter_.names_sent()) emitter_.set_field_names({});
    if (!written(emitter_.emit({.rotation = *rotation}), [&] { return fmt::format("line {}", number); }))
      return c_.keep_going ? 1 : -1;
    return out_.failed() ? -1 : 1;
  }

  void finish() {
    if (!emitter_.names_sent()) emitter_.set_field_names(reader_.header_passthrough_names());
    emitter_.finish();
  }

 private:
  // After emit(): the gimbal-lock warnings, or the error of a record that could not be written.
  // False for the latter. `where` makes the record's place, only when a message needs it (not
  // once a record: that would cost a tenth of a plain conversion's time).
  template <class Where>
  bool written(Emitter::Emitted e, const Where& where) {
    if (e == Emitter::Emitted::Refused) {
      diag_.error(where(), emitter_.refusal());
      return false;
    }
    ++emitted_;
    if (e == Emitter::Emitted::GimbalLock) emitter_.warn(where());
    return true;
  }

  const Config& c_;
  io::Output& out_;
  Diagnostics& diag_;
  RecordReader reader_;
  Emitter emitter_;
  core::InputPolicy policy_;
  Record record_;
  bool json_;
  bool fast_ok_ = false;
  long emitted_ = 0;
};

// convert: each record in, its forms out, streaming (or in parallel chunks with --threads).
int run_convert(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  ConvertJob job(c, out, diag, RecordReader(c, diag, false));
  return run_each_record(c, in_fd, out, diag, job);
}


}  // namespace

const CommandSpec kConvertCommand = {
    .name = "convert",
    .id = Command::Convert,
    .summary = "convert each record (the default command)",
    .description = "Convert each record from one form to others",
    .usage = "-f FORM [-t FORM[,FORM...]] [options] [NUMBER...]",
    .configure = nullptr,
    .run = run_convert,
    .default_output = CommandSpec::Output::Every,
    .bare_format = io::Format::Pretty,
};

}  // namespace rotconv::cli
