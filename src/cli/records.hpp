// Records in, as the commands see them: the record source of the input (io/record_source.hpp)
// or the positional numbers, each record through the record layout (io/record_layout.hpp: the
// header, --cols, --time-col and --weight-col, the field-count rule, numbers by name) with the
// options' words in its messages, and where each record came from (for messages).
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <new>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "cli/config.hpp"
#include "cli/diagnostics.hpp"
#include "core/form.hpp"
#include "io/output.hpp"
#include "io/json_input.hpp"
#include "io/reader.hpp"
#include "io/record_layout.hpp"
#include "io/record_source.hpp"
#include "io/tokenizer.hpp"

namespace rotconv::cli {

// A parsed input record: the layout's (io/record_layout.hpp: the numbers of the record schema's
// slots, the pass-through fields) and, from its extra number, the time (resample) or the weight
// (--weight-col).
struct Record : io::LayoutRecord {
  double time = 0;
  double weight = 1;           // --weight-col (mean, align), else 1
  std::string_view time_text;  // the time field as read (resample), valid while the line is
  bool stamp = false;          // the time was a ROS stamp (JSON): time_text is S.NNNNNNNNN seconds
  std::span<const io::JsonMember> members;  // JSON input: the record object's top-level members
};

// The record schema of the run: the command's, or one rotation in c.from (a Config made
// without a command line, as tests make them, has no schema of its own).
inline RecordSchema schema_of(const Config& c) {
  if (!c.schema.slots.empty()) return c.schema;
  RecordSchema s;
  s.slots.push_back({Slot::Kind::Rotation, core::Role::Orientation, c.from});
  return s;
}

// Where a record or one of its fields is: "line 3", "line 3, field 2", "argument 4".
struct Location {
  bool positional = false;
  long line = 0;
  const std::vector<int>* args = nullptr;  // positional: the argument of each field
  std::size_t first_field = 0;             // positional: the record's first field
  const io::JsonRecord* json = nullptr;    // JSON input: the record (a field is one of its numbers)

  std::string record() const;
  std::string field(std::size_t f) const;  // f is 0-based within the record's fields
};


// A layout problem's message (io/record_layout.hpp), with the words of the options it names:
// --cols, --time-col (timed) or --weight-col, --delimiter.
std::string layout_text(const io::LayoutProblem& problem, const Config& c, bool timed);
// A column list's problem as the message of a usage error.
std::string column_text(const io::ColumnError& error, const Config& c, bool timed);

// The k of an angle x (in degrees) within 5e-12 |x| of k pi/12, 1 <= |k| <= 48, else 0: the
// one test of degrees that look like radians. Inline, as it is on every record's way; angles
// outside [0.13, 12.7] (about [pi/24, 48.5 pi/12]), most of them, cost two comparisons.
inline long radians_multiple(double x) {
  const double a = std::fabs(x);
  if (!(a >= 0.13 && a <= 12.7)) return 0;
  const double y = x * (12 / std::numbers::pi);
  const long k = static_cast<long>(y < 0 ? y - 0.5 : y + 0.5);
  return std::fabs(x - static_cast<double>(k) * (std::numbers::pi / 12)) <= 5e-12 * a ? k : 0;
}

// The record layout of the run (io::RecordLayout, made from the Config: the record schema, --cols,
// --time-col or --weight-col, --delimiter), reporting bad records to its Diagnostics with the
// options' words.
class RecordReader {
 public:
  // timed: resample's keys, with a time column. Without it, --weight-col (if given) names a
  // weight column: the record's other column of its own.
  RecordReader(const Config& c, Diagnostics& diag, bool timed);

  // The same layout, reporting to another Diagnostics (for a worker thread).
  RecordReader with(Diagnostics& diag) const {
    RecordReader r = *this;
    r.diag_ = &diag;
    return r;
  }

  // Resolves the columns against the header (or its absence; `line` is the header's line).
  // Throws UsageError.
  void set_columns(const std::vector<std::string>* header, long line = 0);

  // How the lines are split: the configured delimiter, or (Auto) the one the first line with
  // fields shows (the source decides once, before the header).
  io::Delimiter delimiter() const { return layout_.delimiter(); }
  void set_delimiter(io::Delimiter d) { layout_.set_delimiter(d); }
  // The number of fields every line must have (the header's, or the first record's); 0 until
  // it is known.
  std::size_t expected_fields() const { return layout_.expected_fields(); }

  // Names of the passed-through fields, for a CSV header.
  std::vector<std::string> field_names(const Record& r) const { return layout_.field_names(r); }
  std::vector<std::string> header_passthrough_names() const { return layout_.header_passthrough_names(); }
  bool has_header() const { return layout_.has_header(); }
  // With a header: the time column's name (timed records; else empty) and the names of the
  // fields that hold the rotation's numbers, in the form's order. Without one: both empty.
  std::pair<std::string, std::vector<std::string>> header_names() const { return layout_.header_names(); }

  // JSON input: the fields are the JsonRecord's numbers (the time or weight first), not the
  // columns of --cols, --time-col or --weight-col (which name members of the objects).
  void set_json() { layout_.set_json(); }
  // The JSON record the next parse() reads (its "units", its members).
  void set_json_record(const io::JsonRecord* r) { json_record_ = r; }

  // Fills `r` from the fields of one record. False if it is bad (already reported).
  bool parse(const io::Field* fields, std::size_t count, const Location& where, Record& r);

  // The field an error about number n of the form refers to (of record r: its numbers may have
  // been given by name, in any order).
  std::size_t field_of_number(int n) const { return layout_.field_of_number(n); }
  std::size_t field_of_number(const Record& r, int n) const { return layout_.field_of_number(r, n); }

  // Reports a line of more fields than tokenize keeps.
  void too_many_fields(std::size_t count, long line);

  // Degrees that look like radians (issue 22): the first input angle in degrees equal to a
  // nonzero multiple of pi/12 to 12 digits gets one warning in the run (`where` its place), for
  // the commands that read rotation forms (not identify), while no warning has been given here.
  // The numbers are the schema's, in slot order.
  bool watching_radians() const { return watch_radians_; }
  // Whether an angle of the record looks like radians (radians_multiple), for check_radians.
  bool radians_suspect(const double* numbers) const {
    for (int i = 0; i < angle_count_; ++i)
      if (radians_multiple(numbers[angle_at_[i]]) != 0) return true;
    return false;
  }
  void check_radians(const double* numbers, std::string_view where);

  // What the positional arguments' records are (io::make_argument_source).
  io::ArgumentRecords argument_records() const {
    return {layout_.record_fields(), schema_.describe(), layout_.per_record()};
  }

 private:
  void report(const Location& where, const io::LayoutProblem& problem);

  const Config* c_;
  Diagnostics* diag_;
  bool timed_;
  RecordSchema schema_;
  io::RecordLayout layout_;
  const io::JsonRecord* json_record_ = nullptr;
  bool watch_radians_ = false;
  int angle_count_ = 0;                // the schema's angles (of its rotation slots) ...
  int angle_at_[kMaxRecordNumbers]{};  // ... at these numbers
};

// An angle of `form` among `numbers` (in degrees) within 5e-12 of its size of k pi / 12 for an
// integer 1 <= |k| <= 48 (1.5707963267949): the warning's words, "1.5707963267949 looks like
// pi/2: --units rad?"; else nothing.
std::optional<std::string> radians_lookalike(const core::Form& form, const double* numbers);

// The record query of JSON input: the slots of the record schema at the members of --cols
// (PATH[,PATH...], dotted), the time's member (--time-col, else "t") or the weight's
// (--weight-col). Throws UsageError.
io::JsonQuery json_query(const Config& c);

// The decoder's last step: the rotation of `form` written by `numbers`, through the transform
// stage (c.transform) by its role (cli/transform.hpp). Every path that reads a rotation goes
// through it, saying what the rotation is.
core::Result<core::Rotation> decode_rotation(const Config& c, const core::Form& form, const double* numbers,
                                             const core::InputPolicy& policy, core::Role role);
// An orientation in the input form (convert's records, interp's and resample's keys and samples).
inline core::Result<core::Rotation> decode_orientation(const Config& c, const double* numbers,
                                                       const core::InputPolicy& policy) {
  return decode_rotation(c, c.from, numbers, policy, core::Role::Orientation);
}

// The rotation of slot `slot` of the record schema (the first: c.from) from a parsed record
// (decode_rotation, in the slot's role, or in `role` where the command gives the same slot
// another role from record to record: compose --running), or a reported error (naming the field
// when it can).
std::optional<core::Rotation> rotation_of(const Config& c, const core::InputPolicy& policy, const Record& r,
                                          const RecordReader& reader, const Location& where, Diagnostics& diag,
                                          std::size_t slot = 0, std::optional<core::Role> role = std::nullopt);
// A vector slot's numbers, through the transform stage in the slot's role (a body or a world
// vector), or a reported error (a number that is not finite).
std::optional<core::Vec3> vector_of(const Config& c, const Record& r, const RecordReader& reader,
                                    const Location& where, Diagnostics& diag, std::size_t slot);

// Where the loops below hand each record (a command's Job, through RecordSinkOf): one virtual
// call a record, nothing next to the work of one (the loops are compiled once, in
// cli/record_loops.cpp, not for each Job).
class RecordSink {
 public:
  // One record's fields; false to stop.
  virtual bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view label) = 0;
  // A line, before it is split: 0 if not taken (the general way follows), 1 taken, -1 taken
  // and stop.
  virtual int fast(std::string_view line, long number) = 0;

 protected:
  ~RecordSink() = default;
};

// A Job (anything with the two calls above) as a RecordSink.
template <class Job>
class RecordSinkOf final : public RecordSink {
 public:
  explicit RecordSinkOf(Job& job) : job_(job) {}
  bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view label) override {
    return job_.fields(fields, count, where, label);
  }
  int fast(std::string_view line, long number) override { return job_.fast(line, number); }

 private:
  Job& job_;
};

// The records of a RecordSource (io/record_source.hpp) to a RecordSink, one at a time: what the
// source found wrong reported, the header and the first record's layout given to the
// RecordReader, the fast path (text) handed the lines after the first record.
class SourceLoop {
 public:
  SourceLoop(const Config& c, Diagnostics& diag, RecordReader& reader, RecordSink& sink, io::RecordSource& source);
  SourceLoop(const SourceLoop&) = delete;
  SourceLoop& operator=(const SourceLoop&) = delete;

  enum class Step { More, End, Stopped };
  // The source's next record or problem: More, End (the end of the input) or Stopped (a record
  // or a problem stopped the run).
  Step step();
  // Every record to the end (or a stop); then, as every reading ends, what ended the input,
  // --cols checked if no line with fields came, and finish(). Returns the exit status so far.
  int run();

  bool started() const { return source_.started(); }

  // After the last record: a header with nothing after it says so (else the run would write
  // nothing, without a word).
  void finish();

 private:
  const Config& c_;
  Diagnostics& diag_;
  RecordReader& reader_;
  RecordSink& sink_;
  io::RecordSource& source_;
  std::string label_;
  long header_line_ = 0;  // the header's line, if there is one
  bool records_ = false;  // a record came (JSON: or a message)
  int stop_status_ = 0;   // positional: the arguments make no records (1; 2: a usage error)
};

// The input: -i FILE (opened here, closed with the Input), or the descriptor given.
class Input {
 public:
  Input(int fd, bool owned) : fd_(fd), owned_(owned) {}
  Input(Input&& o) noexcept : fd_(o.fd_), owned_(o.owned_) { o.owned_ = false; }
  Input(const Input&) = delete;
  Input& operator=(const Input&) = delete;
  ~Input() {
    if (owned_) ::close(fd_);
  }
  int fd() const { return fd_; }

 private:
  int fd_;
  bool owned_;
};

// Opens -i FILE, or takes in_fd; nothing (after saying why) if the file cannot be opened.
std::optional<Input> open_input(const Config& c, int in_fd, Diagnostics& diag);

// "standard input", or the -i FILE name: where read errors happened.
std::string input_name(const Config& c);

// What ended the reading of the input, if not its end: a read error, or a line over the
// longest rotconv takes (line is its number).
void report_input_end(const Config& c, Diagnostics& diag, int read_error, bool too_long, long line);

// The open input's bytes as read so far, and what they say it is: --input-format, or (auto)
// io::sniff_input's look at the first bytes, which consumes the blank lines before them.
struct InputStart {
  io::InputBuffer bytes;
  io::InputFormat format = io::InputFormat::Text;
  long blank_lines = 0;  // lines consumed before the record source's first
};
InputStart start_input(const Config& c, int fd);

// Where a JSON problem is: "line N, column M".
inline std::string json_place(const io::TextPosition& p) { return fmt::format("line {}, column {}", p.line, p.column); }

// The positional NUMBERs as records (io::make_argument_source) through a SourceLoop. Returns the
// exit status so far (2: a count that is not a multiple of the record's size).
int read_positional(const Config& c, Diagnostics& diag, RecordReader& reader, RecordSink& sink);

// The record source of the open input, by its format (the factory io::make_record_source).
std::unique_ptr<io::RecordSource> make_source(const Config& c, InputStart start);

// The records of the open input (its lines, or its JSON values) through a SourceLoop. Returns
// the exit status so far.
int read_input(const Config& c, InputStart start, io::Output& out, Diagnostics& diag, RecordReader& reader,
               RecordSink& sink);

// Every record: the positional NUMBERs, or else the lines or JSON values of the input (-i FILE
// or in_fd). Returns the exit status so far.
int read_records(const Config& c, int in_fd, io::Output& out, Diagnostics& diag, RecordReader& reader,
                 RecordSink& sink);
template <class Job>
int read_records(const Config& c, int in_fd, io::Output& out, Diagnostics& diag, RecordReader& reader, Job& job) {
  RecordSinkOf<Job> sink(job);
  return read_records(c, in_fd, out, diag, reader, static_cast<RecordSink&>(sink));
}

}  // namespace rotconv::cli
