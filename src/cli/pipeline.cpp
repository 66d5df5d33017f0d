#include "cli/pipeline.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/interpolation.hpp"
#include "io/number.hpp"
#include "io/output.hpp"
#include "io/reader.hpp"
#include "io/tokenizer.hpp"
#include "io/writer.hpp"

namespace rotconv::cli {

namespace {

using core::Form;
using core::FormKind;

// One-line messages on standard error, each in a single write so lines never interleave. The
// output is flushed first, so every record before a bad one is out before its message.
class Diagnostics {
 public:
  Diagnostics(int fd, io::Output& out, bool quiet) : fd_(fd), out_(out), quiet_(quiet) {}

  void error(std::string_view where, std::string_view what) {
    ++errors_;
    emit("error", where, what);
  }
  void warning(std::string_view where, std::string_view what) {
    if (!quiet_) emit("warning", where, what);
  }
  long errors() const { return errors_; }

 private:
  void emit(std::string_view kind, std::string_view where, std::string_view what) {
    out_.flush();
    std::string line = fmt::format("rotconv: {}: ", kind);
    if (!where.empty()) line += fmt::format("{}: ", where);
    line += what;
    line += '\n';
    std::size_t done = 0;
    while (done < line.size()) {
      const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
  }

  int fd_;
  io::Output& out_;
  bool quiet_;
  long errors_ = 0;
};

// A usage error found only once the input is seen (exit status 2).
struct UsageError {
  std::string message;
};

std::vector<Form> every_form() {
  std::vector<Form> forms;
  for (const char* name : {"quat", "quat:xyzw", "axisangle", "rotvec", "matrix"}) forms.push_back(*core::parse_form(name));
  const char* const sequences[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
  for (const char* s : sequences) {
    std::string lower(s);
    for (char& ch : lower) ch = static_cast<char>(ch - 'A' + 'a');
    forms.push_back(*core::parse_form(std::string("euler:") + s));
    forms.push_back(*core::parse_form("euler:" + lower));
  }
  return forms;
}

// Whether a field is written as a number, even one that is not finite or out of range: a line
// of such fields is data (with errors), not a header.
bool is_number(std::string_view s) {
  double v;
  const io::NumberError e = io::parse_number(s, v);
  return e == io::NumberError::None || e == io::NumberError::NotFinite || e == io::NumberError::OutOfRange;
}

std::string number_text(double v, const io::NumberFormat& nf) {
  char buf[io::kNumberBuffer];
  return std::string(buf, io::format_number(buf, v, nf));
}

// --cols / --time-col items: 1-based numbers, header names, and (for --cols) ranges a-b of
// either. Returns 0-based field indices.
std::optional<std::string> resolve_columns(const char* option, const std::string& spec,
                                           const std::vector<std::string>* header, bool ranges,
                                           std::vector<int>& cols) {
  cols.clear();
  auto number = [](std::string_view s, int& n) {
    if (s.empty() || s.size() > 9) return false;
    n = 0;
    for (char ch : s) {
      if (ch < '0' || ch > '9') return false;
      n = n * 10 + (ch - '0');
    }
    return n >= 1;
  };
  auto field = [&](std::string_view s, int& n) {
    if (header)
      for (std::size_t i = 0; i < header->size(); ++i)
        if ((*header)[i] == s) {
          n = static_cast<int>(i) + 1;
          return true;
        }
    return number(s, n);
  };
  std::string_view rest = spec;
  while (true) {
    const std::size_t comma = ranges ? rest.find(',') : std::string_view::npos;
    const std::string_view item = rest.substr(0, comma);
    int a = 0, b = 0;
    const std::size_t dash = item.find('-');
    if (field(item, a)) {
      cols.push_back(a - 1);
    } else if (ranges && dash != std::string_view::npos && field(item.substr(0, dash), a) &&
               field(item.substr(dash + 1), b)) {
      if (b < a) return fmt::format("{} {}: the range {} runs backwards", option, spec, item);
      for (int n = a; n <= b; ++n) cols.push_back(n - 1);
    } else if (item.empty()) {
      return fmt::format("{} {}: an empty item", option, spec);
    } else if (!header) {
      return fmt::format("{} {}: '{}' is not a field number, and the input has no header line to name it", option,
                         spec, item);
    } else {
      std::string names;
      for (const auto& h : *header) names += (names.empty() ? "" : ", ") + h;
      return fmt::format("{} {}: no column named '{}' in the header ({})", option, spec, item, names);
    }
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  for (std::size_t i = 0; i < cols.size(); ++i)
    for (std::size_t j = i + 1; j < cols.size(); ++j)
      if (cols[i] == cols[j]) return fmt::format("{} {}: field {} is named twice", option, spec, cols[i] + 1);
  return std::nullopt;
}

// A parsed input record: the form's numbers, the time (resample), the passed-through fields,
// and where it came from.
struct Record {
  double numbers[16];
  double time = 0;
  std::vector<std::string_view> passthrough;
  std::vector<std::size_t> passthrough_index;  // the field number of each
};

// Where a record or one of its fields is, for messages: "line 3", "line 3, field 2",
// "argument 4".
struct Location {
  bool positional = false;
  long line = 0;
  const std::vector<int>* args = nullptr;  // positional: the argument of each field
  std::size_t first_field = 0;             // positional: the record's first field

  std::string record() const {
    if (positional) return fmt::format("argument {}", (*args)[first_field] + 1);
    return fmt::format("line {}", line);
  }
  std::string field(std::size_t f) const {
    if (positional) return fmt::format("argument {}", (*args)[first_field + f] + 1);
    return fmt::format("line {}, field {}", line, f + 1);
  }
};

// Records in: positional numbers or lines of a file, the header, --cols and --time-col, and
// the parsing of numbers. Calls sink(record, location) for each good record; reports bad ones.
class RecordReader {
 public:
  RecordReader(const Config& c, Diagnostics& diag, bool timed) : c_(c), diag_(diag), timed_(timed) {}

  // Resolves the columns against the header (or its absence). Throws UsageError.
  void set_columns(const std::vector<std::string>* header) {
    has_header_ = header != nullptr;
    if (header) header_ = *header;
    const int need = c_.from.size();
    if (!c_.cols.empty()) {
      if (auto err = resolve_columns("--cols", c_.cols, header, true, cols_)) throw UsageError{*err};
      if (static_cast<int>(cols_.size()) != need)
        throw UsageError{fmt::format("--cols {}: {} needs {} fields, the list names {}", c_.cols, c_.from.name(), need,
                                     cols_.size())};
    }
    if (timed_) {
      time_col_ = 0;
      if (!c_.time_col.empty()) {
        std::vector<int> t;
        if (auto err = resolve_columns("--time-col", c_.time_col, header, false, t)) throw UsageError{*err};
        time_col_ = t[0];
      }
      if (std::find(cols_.begin(), cols_.end(), time_col_) != cols_.end())
        throw UsageError{fmt::format("--time-col {}: field {} is also one of --cols", c_.time_col.empty() ? "1" : c_.time_col,
                                     time_col_ + 1)};
    }
    selected_.clear();
    auto select = [&](int col) {
      if (selected_.size() <= static_cast<std::size_t>(col)) selected_.resize(static_cast<std::size_t>(col) + 1, false);
      selected_[static_cast<std::size_t>(col)] = true;
    };
    for (int col : cols_) select(col);
    if (timed_) select(time_col_);
  }

  // Names of the passed-through fields, for a CSV header.
  std::vector<std::string> field_names(const Record& r) const {
    std::vector<std::string> names;
    for (std::size_t f : r.passthrough_index)
      names.push_back(has_header_ && f < header_.size() ? header_[f] : fmt::format("field{}", f + 1));
    return names;
  }
  std::vector<std::string> header_passthrough_names() const {
    std::vector<std::string> names;
    if (cols_.empty()) return names;
    for (std::size_t f = 0; f < header_.size(); ++f)
      if (!(f < selected_.size() && selected_[f])) names.push_back(header_[f]);
    return names;
  }

  // Fills `r` from the fields of one record. False if it is bad (already reported).
  bool parse(const io::Field* fields, std::size_t count, const Location& where, Record& r) {
    const int need = c_.from.size();
    r.passthrough.clear();
    r.passthrough_index.clear();
    if (!cols_.empty()) {
      int top = *std::max_element(cols_.begin(), cols_.end());
      if (timed_) top = std::max(top, time_col_);
      if (static_cast<std::size_t>(top) >= count) {
        diag_.error(where.record(), fmt::format("--cols names field {}, but the line has {} field{}", top + 1, count,
                                                count == 1 ? "" : "s"));
        return false;
      }
      for (int n = 0; n < need; ++n)
        if (!number(fields, static_cast<std::size_t>(cols_[static_cast<std::size_t>(n)]), where, r.numbers[n]))
          return false;
      for (std::size_t f = 0; f < count; ++f)
        if (f >= selected_.size() || !selected_[f]) {
          r.passthrough.push_back(fields[f].text);
          r.passthrough_index.push_back(f);
        }
    } else {
      const std::size_t expected = static_cast<std::size_t>(need) + (timed_ ? 1 : 0);
      if (count != expected) {
        if (timed_)
          diag_.error(where.record(), fmt::format("a time and {}'s {} numbers make {} fields, found {}", c_.from.name(),
                                                  need, expected, count));
        else
          diag_.error(where.record(), fmt::format("{} needs {} numbers, found {}", c_.from.name(), need, count));
        return false;
      }
      if (timed_ && static_cast<std::size_t>(time_col_) >= count) {
        diag_.error(where.record(), fmt::format("--time-col names field {}, but the line has {} fields", time_col_ + 1, count));
        return false;
      }
      for (std::size_t f = 0, n = 0; f < count; ++f) {
        if (timed_ && f == static_cast<std::size_t>(time_col_)) continue;
        if (!number(fields, f, where, r.numbers[n++])) return false;
      }
    }
    if (timed_ && !number(fields, static_cast<std::size_t>(time_col_), where, r.time)) return false;
    return true;
  }

  // The field an error about number n of the form refers to.
  std::size_t field_of_number(int n) const {
    if (!cols_.empty()) return static_cast<std::size_t>(cols_[static_cast<std::size_t>(n)]);
    if (timed_ && n >= time_col_) return static_cast<std::size_t>(n) + 1;
    return static_cast<std::size_t>(n);
  }

 private:
  bool number(const io::Field* fields, std::size_t f, const Location& where, double& v) {
    const io::NumberError e = io::parse_number(fields[f].text, v);
    if (e == io::NumberError::None) return true;
    diag_.error(where.field(f), io::describe(e, fields[f].text));
    return false;
  }

  const Config& c_;
  Diagnostics& diag_;
  bool timed_;
  std::vector<int> cols_;
  int time_col_ = 0;
  std::vector<bool> selected_;
  std::vector<std::string> header_;
  bool has_header_ = false;
};

// Where the records come from, and the loop over them. `each(fields, count, location, label)`
// returns false to stop. `fast(line, line_number)` is offered each line of a file first and
// returns whether it dealt with it (it may only take lines it fully understands).
template <class Each, class Fast>
int for_each_record(const Config& c, int in_fd, io::Output& out, Diagnostics& diag, RecordReader& reader, Each each,
                    Fast fast) {
  std::vector<io::Field> fields;
  std::string scratch;
  if (!c.positional.empty()) {
    std::vector<int> arg_of;
    std::vector<io::Field> one;
    std::vector<std::string> scratches(c.positional.size());
    for (std::size_t a = 0; a < c.positional.size(); ++a) {
      io::tokenize(c.positional[a], one, scratches[a], false);
      for (const auto& f : one) {
        fields.push_back(f);
        arg_of.push_back(static_cast<int>(a));
      }
    }
    for (std::size_t f = 0; f < fields.size(); ++f)
      if (fields[f].text.empty() && !fields[f].quoted) {
        diag.error(fmt::format("argument {}", arg_of[f] + 1), "two commas in a row: empty field, expected a number");
        return 1;
      }
    const bool timed = c.command == Command::Resample;
    const std::size_t size = static_cast<std::size_t>(c.from.size()) + (timed ? 1 : 0);
    if (fields.empty() || fields.size() % size != 0) {
      const std::string per = timed ? fmt::format("a time and {} numbers", size - 1) : fmt::format("{} numbers", size);
      diag.error(fmt::format("argument {}", c.positional.size()),
                 fmt::format("{} takes {} per record, found {} number{} in all (the last record is incomplete)",
                             c.from.name(), per, fields.size(), fields.size() == 1 ? "" : "s"));
      return 2;
    }
    reader.set_columns(nullptr);
    const std::size_t records = fields.size() / size;
    for (std::size_t r = 0; r < records; ++r) {
      const Location where{true, 0, &arg_of, r * size};
      const std::string label = records > 1 && c.format == io::Format::Pretty ? fmt::format("record {}", r + 1) : "";
      if (!each(fields.data() + r * size, size, where, std::string_view(label))) break;
    }
    return 0;
  }

  int fd = in_fd;
  const bool from_file = !c.input.empty() && c.input != "-";
  if (from_file) {
    fd = ::open(c.input.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
      diag.error(c.input, std::strerror(errno));
      return 1;
    }
  }
  io::LineReader lines(fd);
  lines.set_refill_hook([](void* o) { static_cast<io::Output*>(o)->flush(); }, &out);
  std::string_view line;
  bool first = true;
  std::string label;
  while (lines.next(line)) {
    if (!first && fast(line, lines.line_number())) {
      if (out.failed()) break;
      continue;
    }
    const auto tok = io::tokenize(line, fields, scratch);
    if (!tok.ok) {
      diag.error(fmt::format("line {}, field {}", lines.line_number(), tok.field), "a quoted field has no closing quote");
      if (!c.keep_going) break;
      continue;
    }
    if (fields.empty()) continue;
    if (first) {
      first = false;
      bool header = true;
      for (const auto& f : fields) header = header && !is_number(f.text);
      if (header) {
        std::vector<std::string> names;
        for (const auto& f : fields) names.emplace_back(f.text);
        reader.set_columns(&names);
        continue;
      }
      reader.set_columns(nullptr);
    }
    const Location where{false, lines.line_number(), nullptr, 0};
    if (c.format == io::Format::Pretty) label = fmt::format("line {}", lines.line_number());
    if (!each(fields.data(), fields.size(), where, std::string_view(label))) break;
  }
  if (lines.error() != 0) diag.error(from_file ? c.input : "standard input", std::strerror(lines.error()));
  if (lines.line_too_long()) diag.error(fmt::format("line {}", lines.line_number() + 1), "longer than 1 GiB; not read");
  if (first) reader.set_columns(nullptr);  // no data: still check --cols
  if (from_file) ::close(fd);
  return 0;
}

// Records out: the forms asked for, continuity, gimbal-lock warnings, and the writer.
class Emitter {
 public:
  Emitter(const Config& c, io::Output& out, Diagnostics& diag, std::vector<Form> forms, io::IndexKind index)
      : c_(c), out_(out), diag_(diag), all_forms_(forms.empty()),
        maker_(all_forms_ ? every_form() : std::move(forms), c.out_unit, c.unwrap) {
    spec_.forms = maker_.forms();
    spec_.unit = c.out_unit;
    spec_.number = c.number;
    spec_.index = index;
    spec_.csv_header = c.csv_header;
    writer_ = io::make_writer(c.format, spec_, out_);
    numbers_.resize(spec_.forms.size());
  }

  const std::vector<Form>& forms() const { return spec_.forms; }

  void set_field_names(std::vector<std::string> names) {
    if (!names_sent_) writer_->set_field_names(std::move(names));
    names_sent_ = true;
  }
  bool names_sent() const { return names_sent_; }

  // Writes one record; true if it is at gimbal lock in some form (then call warn()).
  bool emit(const core::Rotation& rotation, std::span<const std::string_view> fields, double index,
            std::string_view label) {
    continued_ = maker_.has_previous();
    maker_.make(rotation, numbers_.data());
    io::OutRecord r;
    r.fields = fields;
    r.index = index;
    r.numbers = numbers_.data();
    r.label = label;
    writer_->write(r);
    out_.maybe_flush();
    return !c_.quiet && std::any_of(numbers_.begin(), numbers_.end(), [](const auto& n) { return n.gimbal_lock; });
  }

  // The gimbal-lock warnings of the record just written.
  void warn(const std::string& where) {
    int locked = 0;
    for (std::size_t f = 0; f < spec_.forms.size(); ++f) {
      if (!numbers_[f].gimbal_lock) continue;
      ++locked;
      if (all_forms_) continue;
      const std::string middle = number_text(numbers_[f].v[1], c_.number);
      if (continued_ && c_.unwrap)
        diag_.warning(where, fmt::format("{} is at gimbal lock (middle angle {}): first and third angles split to "
                                         "follow the previous record", spec_.forms[f].name(), middle));
      else
        diag_.warning(where, fmt::format("{} is at gimbal lock (middle angle {}): third angle set to 0",
                                         spec_.forms[f].name(), middle));
    }
    if (all_forms_ && locked > 0)
      diag_.warning(where, fmt::format("{} of the 24 Euler conventions are at gimbal lock: their third angle is set to 0",
                                       locked));
  }

  void finish() {
    writer_->finish();
    out_.flush();
  }

 private:
  const Config& c_;
  io::Output& out_;
  Diagnostics& diag_;
  bool all_forms_;
  core::FormMaker maker_;
  io::OutputSpec spec_;
  std::unique_ptr<io::Writer> writer_;
  std::vector<core::FormNumbers> numbers_;
  bool names_sent_ = false;
  bool continued_ = false;
};

// The exit status once the output is finished: a write failure other than a closed pipe is an
// error of its own.
int conclude(io::Output& out, Diagnostics& diag, int status) {
  if (out.failed() && out.error() != EPIPE) {
    diag.error("writing output", std::strerror(out.error()));
    return 1;
  }
  if (status != 0) return status;
  return diag.errors() > 0 ? 1 : 0;
}

// A rotation from a parsed record, or a reported error.
std::optional<core::Rotation> rotation_of(const Config& c, const core::InputPolicy& policy, const Record& r,
                                          const RecordReader& reader, const Location& where, Diagnostics& diag) {
  auto rotation = core::rotation_from_numbers(c.from, r.numbers, policy);
  if (rotation) return *rotation;
  const core::Error& e = rotation.error();
  diag.error(e.number >= 0 ? where.field(reader.field_of_number(e.number)) : where.record(), e.message);
  return std::nullopt;
}

int run_convert(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  RecordReader reader(c, diag, false);
  Emitter emitter(c, out, diag, c.to, io::IndexKind::None);
  core::InputPolicy policy = c.policy;
  const core::Needs needs = core::needs(emitter.forms());
  policy.need_quaternion = needs.quaternion;
  policy.need_matrix = needs.matrix;
  Record record;
  const bool json = c.format == io::Format::Json || c.format == io::Format::Jsonl;
  const bool fast_ok = c.cols.empty() && c.format != io::Format::Pretty && !io::reference_paths();
  int status = for_each_record(c, in_fd, out, diag, reader, [&](const io::Field* fields, std::size_t count,
                                                                const Location& where, std::string_view label) {
    bool ok = reader.parse(fields, count, where, record);
    std::optional<core::Rotation> rotation;
    if (ok) rotation = rotation_of(c, policy, record, reader, where, diag);
    ok = ok && rotation.has_value();
    if (ok && json) {
      for (std::size_t p = 0; p < record.passthrough.size(); ++p)
        if (!io::is_valid_utf8(record.passthrough[p])) {
          diag.error(where.field(record.passthrough_index[p]), "not valid UTF-8, which JSON output cannot hold");
          ok = false;
          break;
        }
    }
    if (!ok) return c.keep_going;
    if (!emitter.names_sent()) emitter.set_field_names(reader.field_names(record));
    if (emitter.emit(*rotation, record.passthrough, 0, label)) emitter.warn(where.record());
    return !out.failed();
  }, [&](std::string_view line, long number) {
    // The common case without the field bookkeeping: a line of exactly the form's numbers.
    // Anything unusual, or any error, goes the general way, which says what is wrong.
    if (!fast_ok || !io::simple_numbers(line, c.from.size(), record.numbers)) return false;
    auto rotation = core::rotation_from_numbers(c.from, record.numbers, policy);
    if (!rotation) return false;
    if (!emitter.names_sent()) emitter.set_field_names({});
    if (emitter.emit(*rotation, {}, 0, {})) emitter.warn(fmt::format("line {}", number));
    return true;
  });
  if (status != 0) return status;
  if (!emitter.names_sent()) emitter.set_field_names(reader.header_passthrough_names());
  emitter.finish();
  return conclude(out, diag, 0);
}

// interp and resample: read every key, then write the samples as they are computed.
int run_sequence(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  const bool timed = c.command == Command::Resample;
  RecordReader reader(c, diag, timed);
  Record record;
  std::vector<core::Rotation> keys;
  std::vector<double> times;
  std::string previous_where;
  int status = for_each_record(c, in_fd, out, diag, reader, [&](const io::Field* fields, std::size_t count,
                                                                const Location& where, std::string_view) {
    if (!reader.parse(fields, count, where, record)) return c.keep_going;
    auto rotation = rotation_of(c, c.policy, record, reader, where, diag);
    if (!rotation) return c.keep_going;
    if (timed && !times.empty() && !(record.time > times.back())) {
      diag.error(where.record(), fmt::format("time {} is not after the previous key's ({}, {}): times must increase",
                                             number_text(record.time, c.number), number_text(times.back(), c.number),
                                             previous_where));
      return c.keep_going;
    }
    keys.push_back(*rotation);
    times.push_back(record.time);
    previous_where = where.record();
    return true;
  }, [](std::string_view, long) { return false; });
  if (status != 0) return status;
  const char* command = timed ? "resample" : "interp";
  if (diag.errors() > 0 && !c.keep_going) return 1;
  if (keys.size() < 2) {
    diag.error("", fmt::format("{} needs at least 2 keys, found {}", command, keys.size()));
    return 1;
  }
  if (!timed)
    for (std::size_t i = 0; i < keys.size(); ++i) times[i] = static_cast<double>(i) / static_cast<double>(keys.size() - 1);

  // The sample times, checked before anything is written.
  const double t0 = times.front(), t1 = times.back();
  std::vector<double> listed;
  if (c.sampling == Config::Sampling::At || c.sampling == Config::Sampling::Times) {
    for (double t : c.at) {
      if ((t < t0 || t > t1) && !c.clamp) {
        diag.error("", fmt::format("{} {}: outside the keys' times [{}, {}] (--clamp holds the end keys)",
                                   timed ? "--times" : "--at", number_text(t, c.number), number_text(t0, c.number),
                                   number_text(t1, c.number)));
        return 2;
      }
      listed.push_back(t);
    }
  }

  std::vector<core::Quaternion> qs;
  qs.reserve(keys.size());
  for (const auto& k : keys) qs.push_back(k.q);
  const core::Interpolator interpolator(std::move(qs), times, c.method, c.long_way);
  Emitter emitter(c, out, diag, c.to.empty() ? std::vector<Form>{c.from} : c.to,
                  timed ? io::IndexKind::T : io::IndexKind::U);
  emitter.set_field_names({});

  long sample = 0;
  auto write = [&](double t) {
    if (c.sample_limit >= 0 && sample >= c.sample_limit) return false;
    long key = -1;
    const core::Quaternion q = interpolator.at(std::clamp(t, t0, t1), &key);  // --clamp: the end keys
    // At a key's own time the key is written exactly as it was read.
    const core::Rotation rotation = key >= 0 ? keys[static_cast<std::size_t>(key)]
                                             : core::Rotation{q, core::to_matrix(q), {0, 0, 0}};
    ++sample;
    if (emitter.emit(rotation, {}, t, {}))
      emitter.warn(fmt::format("sample {} ({} {})", sample, timed ? "t" : "u", number_text(t, c.number)));
    return !out.failed();
  };
  switch (c.sampling) {
    case Config::Sampling::At:
    case Config::Sampling::Times:
      for (double t : listed)
        if (!write(t)) break;
      break;
    case Config::Sampling::Steps:
    case Config::Sampling::Count:
      for (long k = 0; k < c.steps; ++k) {
        const double t = k == c.steps - 1 ? t1 : t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(c.steps - 1);
        if (!write(t)) break;
      }
      break;
    case Config::Sampling::Fps:
    case Config::Sampling::Dt: {
      // t0 + k/F (or t0 + k dt), computed afresh each time so that no error accumulates; a
      // sample within rounding of the last key is the last key.
      const double span = t1 - t0;
      const double slack = 1e-9 * std::max(span, std::fabs(t1));
      for (long k = 0;; ++k) {
        const double kd = static_cast<double>(k);
        double t = c.sampling == Config::Sampling::Fps ? t0 + kd / c.step : t0 + kd * c.step;
        if (t > t1 + slack) break;
        if (std::fabs(t - t1) <= slack) t = t1;
        if (!write(t)) break;
        if (t == t1) break;
      }
      break;
    }
    case Config::Sampling::None: break;
  }
  emitter.finish();
  return conclude(out, diag, 0);
}

}  // namespace

int run(const Config& c, int in_fd, int out_fd, int err_fd) {
  io::Output out(out_fd);
  Diagnostics diag(err_fd, out, c.quiet);
  try {
    if (c.command == Command::Convert) return run_convert(c, in_fd, out, diag);
    return run_sequence(c, in_fd, out, diag);
  } catch (const UsageError& e) {
    diag.error("", e.message);
    return 2;
  }
}

}  // namespace rotconv::cli
