// Records in: positional numbers or the lines of a file, the header line, --cols and
// --time-col, the parsing of numbers, and where each record came from (for messages).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstring>
#include <new>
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
#include "io/tokenizer.hpp"

namespace rotconv::cli {

// A parsed input record: the numbers of the record schema's slots, the time (resample) or the
// weight (--weight-col), the passed-through fields.
struct Record {
  double numbers[kMaxRecordNumbers];  // the schema's slots, in order
  double time = 0;
  double weight = 1;                  // --weight-col (mean, align), else 1
  std::string_view time_text;  // the time field as read (resample), valid while the line is
  bool named = false;               // the rotation's numbers were given by name (x=0.5 ...)
  std::size_t named_field[4] = {};  // then the field of each, in the form's order
  std::vector<std::string_view> passthrough;
  std::vector<std::size_t> passthrough_index;  // the field number of each
  std::span<const io::JsonMember> members;     // JSON input: the record object's top-level members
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


// The field layout of the records: which fields hold the rotation (and the time), which pass
// through. Reports bad records to its Diagnostics.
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
  // fields shows (LineLoop decides once, before the header).
  io::Delimiter delimiter() const { return delimiter_; }
  void set_delimiter(io::Delimiter d) { delimiter_ = d; }
  // The number of fields every line must have (the header's, or the first record's); 0 until
  // it is known.
  std::size_t expected_fields() const { return expected_; }

  // Names of the passed-through fields, for a CSV header.
  std::vector<std::string> field_names(const Record& r) const;
  std::vector<std::string> header_passthrough_names() const;
  // With a header: the time column's name (timed records; else empty) and the names of the
  // fields that hold the rotation's numbers, in the form's order. Without one: both empty.
  std::pair<std::string, std::vector<std::string>> header_names() const;


  // JSON input: the fields are the JsonRecord's numbers (the time or weight first), not the
  // columns of --cols, --time-col or --weight-col (which name members of the objects).
  void set_json();
  // The JSON record the next parse() reads (its "units", its members).
  void set_json_record(const io::JsonRecord* r) { json_record_ = r; }

  // Fills `r` from the fields of one record. False if it is bad (already reported).
  bool parse(const io::Field* fields, std::size_t count, const Location& where, Record& r);

  // The field an error about number n of the form refers to (of record r: its numbers may have
  // been given by name, in any order).
  std::size_t field_of_number(int n) const;
  std::size_t field_of_number(const Record& r, int n) const {
    return r.named && n < 4 ? r.named_field[n] : field_of_number(n);
  }

  // Reports a line of more fields than tokenize keeps.
  void too_many_fields(std::size_t count, long line);

 private:
  // A record of the wrong number of fields for the form (without --cols).
  void report_count(std::size_t count, const Location& where, const io::Field* fields);
  // A line whose field count is not the header's (or the first record's).
  void report_mismatch(std::size_t count, const Location& where, const io::Field* fields);
  // What may explain a record of the wrong size: a one-separator file whose line is separated
  // by white space. Empty, or a sentence starting with "; ".
  std::string separator_hint(const io::Field* fields, std::size_t count) const;
  bool number(const io::Field* fields, std::size_t f, const Location& where, double& v);
  bool parse_json(const io::Field* fields, std::size_t count, const Location& where, Record& r);
  // The schema's numbers from the fields at[0..size): in order, or by name (read_named).
  // False if bad (reported).
  bool read_numbers(const io::Field* fields, const std::size_t* at, const Location& where, Record& r);
  // The rotation's numbers from NAME=NUMBER fields (the fields at[0..n), in any order) into
  // r.numbers in the form's order: 1 done, 0 if none of the fields is named (nothing done), -1
  // a bad record (reported: a name the form does not take, twice or missing, or named and
  // unnamed numbers mixed).
  int read_named(const io::Field* fields, const std::size_t* at, std::size_t n, const Location& where, Record& r);

  // The extra column's option, and its value as written.
  const char* extra_option() const { return timed_ ? "--time-col" : "--weight-col"; }
  const std::string& extra_text() const { return timed_ ? c_->time_col : c_->weight_col; }

  const Config* c_;
  Diagnostics* diag_;
  bool timed_;
  bool extra_;       // a time or weight column besides the numbers
  RecordSchema schema_;
  // The names the numbers may be given by, in the form's order: w x y z or x y z w (quat,
  // quat:xyzw), roll pitch yaw or yaw pitch roll (rpy, ypr); none for other forms, and for
  // records of more than one rotation.
  std::vector<std::string_view> names_;
  std::vector<int> cols_;
  int time_col_ = 0;  // the extra column (time or weight)
  std::vector<bool> selected_;
  std::vector<std::string> header_;
  bool has_header_ = false;
  io::Delimiter delimiter_ = io::Delimiter::Any;
  std::size_t expected_ = 0;
  long expected_line_ = 0;  // the line that set it
  long first_record_ = 0;   // the line of the first record
  bool json_ = false;
  const io::JsonRecord* json_record_ = nullptr;
};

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

// What is wrong with a line as text, before it is split: a UTF-16 input (a byte order mark FF FE
// or FE FF at its start, or NUL bytes between its characters: PowerShell's > writes UTF-16), NUL
// bytes (binary data: never a header), a carriage return inside the line (line ends of CR
// alone, as classic Mac OS wrote them). `what` is empty for a good line; `stop` says the whole
// input is unreadable (UTF-16), so that --keep-going does not report every line of it.
struct LineTrouble {
  std::string what;
  bool stop = false;
};
LineTrouble line_trouble(std::string_view line, bool first_of_input);

// Excel's first line "sep=X" (X one character; the line may be quoted, "sep=;"): the delimiter it
// declares (Comma, Semicolon, Tab, Space), or a message for any other X. Nothing for a line that
// is not such a declaration.
std::optional<io::Delimiter> excel_separator(std::string_view line, std::string& error);

// What a Job offers the loops below:
//   bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view label)
//     one record's fields; false to stop;
//   int fast(std::string_view line, long number)
//     a line, before it is split: 0 if not taken (the general way follows), 1 taken, -1 taken
//     and stop.

// The lines of a file, one at a time: comments and blank lines, the header on the first line
// with fields, the fast path, the split into fields.
template <class Job>
class LineLoop {
 public:
  LineLoop(const Config& c, Diagnostics& diag, RecordReader& reader, Job& job)
      : c_(c), diag_(diag), reader_(reader), job_(job) {}

  // Skips the header detection (the worker threads see only lines after the first).
  void set_started() { first_ = false; }
  bool started() const { return !first_; }

  // False to stop.
  bool line(std::string_view line, long number) {
    if (!first_) {
      const int taken = job_.fast(line, number);
      if (taken != 0) {
        records_ = true;
        return taken > 0;
      }
    }
    if (LineTrouble t = line_trouble(line, number == 1); !t.what.empty()) {
      diag_.error(fmt::format("line {}", number), t.what);
      return c_.keep_going && !t.stop;
    }
    if (number == 1 && first_) {
      // Excel's "sep=;" before the header: the delimiter, declared (unless --delimiter says).
      std::string error;
      if (const auto d = excel_separator(line, error)) {
        declared_ = *d;
        return true;
      }
      if (!error.empty()) {
        diag_.error(fmt::format("line {}", number), error);
        return false;
      }
    }
    auto tok = io::tokenize(line, fields_, scratch_, true, first_ ? io::Delimiter::Any : reader_.delimiter());
    if (tok.ok && first_ && !fields_.empty()) {
      // The first line with fields says how every line is split (unless --delimiter or a
      // "sep=" line did).
      io::Delimiter d = c_.delimiter;
      if (d == io::Delimiter::Auto) d = declared_ ? *declared_ : io::detect_delimiter(line);
      reader_.set_delimiter(d);
      if (d != io::Delimiter::Any) tok = io::tokenize(line, fields_, scratch_, true, d);
    }
    if (!tok.ok) {
      diag_.error(fmt::format("line {}, field {}", number, tok.field), "a quoted field has no closing quote");
      return c_.keep_going;
    }
    if (fields_.empty()) return true;
    if (tok.count > fields_.size()) {  // more fields than tokenize keeps
      reader_.too_many_fields(tok.count, number);
      return c_.keep_going;
    }
    if (first_) {
      first_ = false;
      bool header = true;
      for (const auto& f : fields_) header = header && !io::gives_number(f.text);
      if (header) {
        std::vector<std::string> names;
        for (const auto& f : fields_) names.emplace_back(f.text);
        reader_.set_columns(&names, number);
        header_line_ = number;
        return true;
      }
      reader_.set_columns(nullptr);
    }
    records_ = true;
    const Location where{false, number, nullptr, 0};
    if (c_.format == io::Format::Pretty) label_ = fmt::format("line {}", number);
    return job_.fields(fields_.data(), fields_.size(), where, std::string_view(label_));
  }

  // After the last line: a header with nothing after it says so (else the run would write
  // nothing, without a word).
  void finish() {
    if (header_line_ > 0 && !records_)
      diag_.warning(fmt::format("line {}", header_line_),
                    "read as a header (no field is a number), and no record follows it");
  }

 private:
  const Config& c_;
  Diagnostics& diag_;
  RecordReader& reader_;
  Job& job_;
  std::vector<io::Field> fields_;
  std::string scratch_;
  std::string label_;
  bool first_ = true;
  std::optional<io::Delimiter> declared_;  // by a "sep=" first line
  long header_line_ = 0;  // the header's line, if there is one
  bool records_ = false;  // a line with fields came after the first
};

// The positional NUMBERs as records. An empty field ("1,,2") is a field, reported as any bad
// number is; an argument with no number at all ("") is reported where it stands, before the
// record it comes in. Returns the exit status so far (2: a count that is not a multiple of the
// record's size).
template <class Job>
int read_positional(const Config& c, Diagnostics& diag, RecordReader& reader, Job& job) {
  std::vector<io::Field> fields;
  std::vector<int> arg_of;
  std::vector<std::pair<std::size_t, int>> empty_args;  // (fields before it, argument)
  std::vector<io::Field> one;
  std::vector<std::string> scratches(c.positional.size());
  for (std::size_t a = 0; a < c.positional.size(); ++a) {
    io::tokenize(c.positional[a], one, scratches[a], false);
    if (one.empty()) empty_args.emplace_back(fields.size(), static_cast<int>(a));
    for (const auto& f : one) {
      fields.push_back(f);
      arg_of.push_back(static_cast<int>(a));
    }
  }
  const bool timed = c.command == Command::Resample;
  const bool weighted = !c.weight_col.empty();
  const RecordSchema schema = schema_of(c);
  const std::size_t size = static_cast<std::size_t>(schema.size()) + (timed || weighted ? 1 : 0);
  if (fields.size() % size != 0) {
    // "1,,2,3": the empty field is what is wrong, not the count.
    std::size_t empty = 0, first_empty = fields.size();
    for (std::size_t f = 0; f < fields.size(); ++f)
      if (fields[f].text.empty() && !fields[f].quoted && empty++ == 0) first_empty = f;
    if (empty > 0 && (fields.size() - empty) % size == 0) {
      diag.error(fmt::format("argument {}", arg_of[first_empty] + 1), "two commas in a row, with no number between them");
      return 1;
    }
    const std::string per = timed      ? fmt::format("a time and {} numbers", size - 1)
                            : weighted ? fmt::format("{} numbers and a weight", size - 1)
                                       : fmt::format("{} numbers", size);
    diag.error(fmt::format("argument {}", c.positional.size()),
               fmt::format("{} takes {} per record, found {} number{} in all (the last record is incomplete)",
                           schema.describe(), per, fields.size(), fields.size() == 1 ? "" : "s"));
    return 2;
  }
  reader.set_columns(nullptr);
  const std::size_t records = fields.size() / size;
  std::size_t next_empty = 0;
  // The empty arguments that stand before field `upto`; false to stop.
  auto report_empty = [&](std::size_t upto) {
    for (; next_empty < empty_args.size() && empty_args[next_empty].first < upto; ++next_empty) {
      diag.error(fmt::format("argument {}", empty_args[next_empty].second + 1), "no numbers in this argument");
      if (!c.keep_going) return false;
    }
    return true;
  };
  for (std::size_t r = 0; r < records; ++r) {
    if (!report_empty(r * size + size)) return 0;
    const Location where{true, 0, &arg_of, r * size};
    const std::string label = records > 1 && c.format == io::Format::Pretty ? fmt::format("record {}", r + 1) : "";
    if (!job.fields(fields.data() + r * size, size, where, std::string_view(label))) return 0;
  }
  report_empty(fields.size() + 1);
  return 0;
}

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

// What ended the reading of lines, if not the end of the input: a read error, or a line over
// the longest rotconv takes (line is its number).
void report_input_end(const Config& c, Diagnostics& diag, int read_error, bool too_long, long line);

// Every line of the open input through a LineLoop. Returns the exit status so far.
template <class Job>
int read_lines(const Config& c, int fd, io::Output& out, Diagnostics& diag, RecordReader& reader, Job& job,
               std::string_view prefix = {}) {
  io::LineReader lines(fd);
  lines.prefill(prefix);
  // Flush before each read that may wait: a terminal or a slow pipe sees each result at once.
  lines.set_refill_hook([](void* o) { static_cast<io::Output*>(o)->flush(); }, &out);
  LineLoop<Job> loop(c, diag, reader, job);
  std::string_view line;
  bool stopped = false;
  long at = 1;  // the line being read or taken
  try {
    for (;;) {
      at = lines.line_number() + 1;
      if (!lines.next(line)) break;
      at = lines.line_number();
      if (!loop.line(line, at)) {
        stopped = true;
        break;
      }
    }
  } catch (const std::bad_alloc&) {  // a line too long for the memory, or too many records kept
    throw OutOfMemory{fmt::format("line {}", at)};
  }
  report_input_end(c, diag, lines.error(), lines.line_too_long(), lines.line_number() + 1);
  if (!loop.started()) reader.set_columns(nullptr);  // no data: still check --cols
  if (!stopped) loop.finish();
  return 0;
}

// Where a JSON problem is: "line N, column M".
inline std::string json_place(const io::TextPosition& p) { return fmt::format("line {}, column {}", p.line, p.column); }

// Every record of JSON input (the values of fd after `prefix`, the bytes already read from it)
// through the Job, as LineLoop gives the records of lines: each record's numbers are its
// fields. Returns the exit status so far.
template <class Job>
int read_json(const Config& c, int fd, io::Output& out, Diagnostics& diag, RecordReader& reader, Job& job,
              std::string prefix) {
  io::JsonRecordStream stream(fd, std::move(prefix), json_query(c));
  stream.set_refill_hook([](void* o) { static_cast<io::Output*>(o)->flush(); }, &out);
  reader.set_json();
  io::JsonRecord record;
  io::JsonProblem problem;
  std::vector<io::Field> fields;
  std::string label;
  bool records = false;  // a record (or a message) came
  for (;;) {
    const auto status = stream.next(record, problem);
    if (status == io::JsonRecordStream::Status::End) break;
    if (status != io::JsonRecordStream::Status::Record) {
      // Text lines in braces ("{1, 0, 0, 0}", as Python prints a set) start like JSON: the
      // first message of an input taken for JSON by its first byte says so.
      const bool syntax = problem.what.rfind("not valid JSON", 0) == 0 ||
                          problem.what.find("is not a JSON value") != std::string::npos;
      if (!records && syntax && c.input_format == Config::InputFormat::Auto)
        problem.what += " (the input is read as JSON, as it starts with '{' or '[{'; --input-format text reads "
                        "it as text lines)";
      records = true;
      diag.error(json_place(problem.at), problem.what);
      if (status == io::JsonRecordStream::Status::Stop || !c.keep_going) break;
      continue;
    }
    records = true;
    fields.clear();
    for (std::string_view n : record.numbers) fields.push_back(io::Field{n, false});
    reader.set_json_record(&record);
    Location where;
    where.line = record.at.line;
    where.json = &record;
    if (c.format == io::Format::Pretty) label = fmt::format("line {}", record.at.line);
    const bool go_on = job.fields(fields.data(), fields.size(), where, std::string_view(label));
    reader.set_json_record(nullptr);
    if (!go_on) break;
  }
  if (stream.error() != 0) diag.error(input_name(c), std::strerror(stream.error()));
  return 0;
}

// Whether the input is JSON (--input-format, or CLI.md's rule for auto: the first non-blank
// byte is '{', or '[' followed by '{'). Bytes it had to read from a stream that cannot be read
// again are put in `prefix` (a regular file is read at its offset without moving it).
bool input_is_json(const Config& c, int fd, std::string& prefix);

// The records of the open input: its lines, or its JSON values. Returns the exit status so far.
template <class Job>
int read_input(const Config& c, int fd, io::Output& out, Diagnostics& diag, RecordReader& reader, Job& job,
               bool json, std::string prefix) {
  if (json) return read_json(c, fd, out, diag, reader, job, std::move(prefix));
  return read_lines(c, fd, out, diag, reader, job, prefix);
}

// Every record: the positional NUMBERs, or else the lines or JSON values of the input (-i FILE
// or in_fd). Returns the exit status so far.
template <class Job>
int read_records(const Config& c, int in_fd, io::Output& out, Diagnostics& diag, RecordReader& reader, Job& job) {
  if (!c.positional.empty()) return read_positional(c, diag, reader, job);
  const auto input = open_input(c, in_fd, diag);
  if (!input) return 1;
  std::string prefix;
  const bool json = input_is_json(c, input->fd(), prefix);
  return read_input(c, input->fd(), out, diag, reader, job, json, std::move(prefix));
}

}  // namespace rotconv::cli
