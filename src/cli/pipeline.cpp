#include "cli/pipeline.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <optional>
#include <string>
#include <vector>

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

// Where a record or one of its fields is, for messages: "line 3", "line 3, field 2",
// "argument 4".
struct Location {
  bool positional = false;
  long line = 0;                         // input line
  const std::vector<int>* args = nullptr;  // positional: the argument of each field
  std::size_t first_field = 0;           // positional: index of the record's first field

  std::string record() const {
    if (positional) return fmt::format("argument {}", (*args)[first_field] + 1);
    return fmt::format("line {}", line);
  }
  // field is 0-based within the record's fields.
  std::string field(std::size_t f) const {
    if (positional) return fmt::format("argument {}", (*args)[first_field + f] + 1);
    return fmt::format("line {}, field {}", line, f + 1);
  }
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

bool is_number(std::string_view s) {
  double v;
  return io::parse_number(s, v) == io::NumberError::None;
}

// --cols: "2,3,4,5", "2-5", header names, or a mix. Returns 0-based field indices, or an error.
std::optional<std::string> resolve_columns(const std::string& spec, const std::vector<std::string>* header,
                                           std::vector<int>& cols) {
  cols.clear();
  std::string_view rest = spec;
  auto number = [](std::string_view s, int& n) {
    if (s.empty() || s.size() > 9) return false;
    n = 0;
    for (char ch : s) {
      if (ch < '0' || ch > '9') return false;
      n = n * 10 + (ch - '0');
    }
    return n >= 1;
  };
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    // A field is a header name or a 1-based number; an item is a field or a range of them.
    auto field = [&](std::string_view s, int& n) {
      if (header)
        for (std::size_t i = 0; i < header->size(); ++i)
          if ((*header)[i] == s) {
            n = static_cast<int>(i) + 1;
            return true;
          }
      return number(s, n);
    };
    int a = 0, b = 0;
    const std::size_t dash = item.find('-');
    if (field(item, a)) {
      cols.push_back(a - 1);
    } else if (dash != std::string_view::npos && field(item.substr(0, dash), a) && field(item.substr(dash + 1), b)) {
      if (b < a) return fmt::format("--cols {}: the range {} runs backwards", spec, item);
      for (int n = a; n <= b; ++n) cols.push_back(n - 1);
    } else if (item.empty()) {
      return fmt::format("--cols {}: an empty item", spec);
    } else if (!header) {
      return fmt::format("--cols {}: '{}' is not a field number, and the input has no header line to name it", spec,
                         item);
    } else {
      std::string names;
      for (const auto& h : *header) names += (names.empty() ? "" : ", ") + h;
      return fmt::format("--cols {}: no column named '{}' in the header ({})", spec, item, names);
    }
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  for (std::size_t i = 0; i < cols.size(); ++i)
    for (std::size_t j = i + 1; j < cols.size(); ++j)
      if (cols[i] == cols[j]) return fmt::format("--cols {}: field {} is named twice", spec, cols[i] + 1);
  return std::nullopt;
}

class Converter {
 public:
  Converter(const Config& c, io::Output& out, Diagnostics& diag)
      : c_(c), out_(out), diag_(diag), all_forms_(c.to.empty()),
        maker_(all_forms_ ? every_form() : c.to, c.out_unit, c.unwrap) {
    spec_.forms = maker_.forms();
    spec_.unit = c.out_unit;
    spec_.number = c.number;
    spec_.csv_header = c.csv_header;
    writer_ = io::make_writer(c.format, spec_, out_);
    numbers_.resize(spec_.forms.size());
  }

  // Resolves --cols against the first line's fields (a header or not). False on a usage error.
  bool set_columns(const std::vector<std::string>* header) {
    header_ = header ? *header : std::vector<std::string>{};
    has_header_ = header != nullptr;
    if (c_.cols.empty()) return true;
    if (auto err = resolve_columns(c_.cols, header, cols_)) {
      usage_error_ = *err;
      return false;
    }
    if (static_cast<int>(cols_.size()) != c_.from.size()) {
      usage_error_ = fmt::format("--cols {}: {} needs {} fields, the list names {}", c_.cols, c_.from.name(),
                                 c_.from.size(), cols_.size());
      return false;
    }
    selected_.clear();
    for (int col : cols_) {
      if (selected_.size() <= static_cast<std::size_t>(col)) selected_.resize(static_cast<std::size_t>(col) + 1, false);
      selected_[static_cast<std::size_t>(col)] = true;
    }
    return true;
  }
  const std::string& usage_error() const { return usage_error_; }

  // Converts and writes one record. False if the record was bad (already reported).
  bool record(const std::vector<io::Field>& all, std::size_t first, std::size_t count, const Location& where,
              std::string_view label) {
    const io::Field* fields = all.data() + first;
    double values[16];
    const int need = c_.from.size();
    passthrough_.clear();
    passthrough_index_.clear();
    if (!cols_.empty()) {
      const int top = *std::max_element(cols_.begin(), cols_.end());
      if (static_cast<std::size_t>(top) >= count) {
        diag_.error(where.record(), fmt::format("--cols names field {}, but the line has {} field{}", top + 1, count,
                                                count == 1 ? "" : "s"));
        return false;
      }
      for (int n = 0; n < need; ++n) {
        const auto f = static_cast<std::size_t>(cols_[static_cast<std::size_t>(n)]);
        if (!number(fields[f].text, where, f, values[n])) return false;
      }
      for (std::size_t f = 0; f < count; ++f)
        if (f >= selected_.size() || !selected_[f]) {
          passthrough_.push_back(fields[f].text);
          passthrough_index_.push_back(f);
        }
    } else {
      if (count != static_cast<std::size_t>(need)) {
        diag_.error(where.record(), fmt::format("{} needs {} numbers, found {}", c_.from.name(), need, count));
        return false;
      }
      for (int n = 0; n < need; ++n)
        if (!number(fields[n].text, where, static_cast<std::size_t>(n), values[n])) return false;
    }
    auto rotation = core::rotation_from_numbers(c_.from, values, c_.policy);
    if (!rotation) {
      const core::Error& e = rotation.error();
      std::size_t field = static_cast<std::size_t>(e.number);
      if (!cols_.empty() && e.number >= 0) field = static_cast<std::size_t>(cols_[field]);
      diag_.error(e.number >= 0 ? where.field(field) : where.record(), e.message);
      return false;
    }
    if (c_.format == io::Format::Json || c_.format == io::Format::Jsonl) {
      for (std::size_t p = 0; p < passthrough_.size(); ++p)
        if (!io::is_valid_utf8(passthrough_[p])) {
          diag_.error(where.field(passthrough_index_[p]), "not valid UTF-8, which JSON output cannot hold");
          return false;
        }
    }
    maker_.make(*rotation, numbers_.data());
    warn_gimbal_lock(where);
    if (!names_sent_) {
      std::vector<std::string> names;
      for (std::size_t f : passthrough_index_)
        names.push_back(has_header_ && f < header_.size() ? header_[f] : fmt::format("field{}", f + 1));
      writer_->set_field_names(std::move(names));
      names_sent_ = true;
    }
    io::OutRecord out;
    out.fields = passthrough_;
    out.numbers = numbers_.data();
    out.label = label;
    writer_->write(out);
    out_.maybe_flush();
    return true;
  }

  void finish() {
    if (!names_sent_) {
      std::vector<std::string> names;
      for (std::size_t f = 0; f < header_.size(); ++f)
        if (!cols_.empty() && !(f < selected_.size() && selected_[f])) names.push_back(header_[f]);
      writer_->set_field_names(std::move(names));
    }
    writer_->finish();
    out_.flush();
  }

 private:
  bool number(std::string_view text, const Location& where, std::size_t field, double& v) {
    const io::NumberError e = io::parse_number(text, v);
    if (e == io::NumberError::None) return true;
    diag_.error(where.field(field), io::describe(e, text));
    return false;
  }

  void warn_gimbal_lock(const Location& where) {
    int locked = 0;
    std::string names;
    for (std::size_t f = 0; f < spec_.forms.size(); ++f) {
      if (!numbers_[f].gimbal_lock) continue;
      ++locked;
      if (!all_forms_)
        diag_.warning(where.record(), fmt::format("{} is at gimbal lock (middle angle {}): third angle set to 0",
                                                  spec_.forms[f].name(), middle(f)));
    }
    if (all_forms_ && locked > 0)
      diag_.warning(where.record(),
                    fmt::format("{} of the Euler conventions are at gimbal lock: their third angle is set to 0", locked));
  }

  std::string middle(std::size_t f) const {
    char buf[40];
    return std::string(buf, io::format_number(buf, numbers_[f].v[1], c_.number));
  }

  const Config& c_;
  io::Output& out_;
  Diagnostics& diag_;
  bool all_forms_;
  core::FormMaker maker_;
  io::OutputSpec spec_;
  std::unique_ptr<io::Writer> writer_;
  std::vector<core::FormNumbers> numbers_;
  std::vector<int> cols_;
  std::vector<bool> selected_;
  std::vector<std::string> header_;
  bool has_header_ = false;
  std::vector<std::string_view> passthrough_;
  std::vector<std::size_t> passthrough_index_;  // the field number of each
  bool names_sent_ = false;
  std::string usage_error_;
};

void flush_hook(void* out) { static_cast<io::Output*>(out)->flush(); }

// The exit status once the output is finished: a write failure other than a closed pipe is an
// error of its own.
int conclude(io::Output& out, Diagnostics& diag) {
  if (out.failed() && out.error() != EPIPE) {
    diag.error("writing output", std::strerror(out.error()));
    return 1;
  }
  return diag.errors() > 0 ? 1 : 0;
}

}  // namespace

int run(const Config& c, int in_fd, int out_fd, int err_fd) {
  io::Output out(out_fd);
  Diagnostics diag(err_fd, out, c.quiet);
  Converter conv(c, out, diag);
  std::vector<io::Field> fields;
  std::string scratch;

  if (!c.positional.empty()) {
    // Every argument's numbers, with the argument each came from.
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
    const std::size_t size = static_cast<std::size_t>(c.from.size());
    if (fields.empty() || fields.size() % size != 0) {
      diag.error("arguments", fmt::format("{} takes {} numbers per rotation, found {}", c.from.name(), size, fields.size()));
      return 2;
    }
    conv.set_columns(nullptr);
    const std::size_t records = fields.size() / size;
    for (std::size_t r = 0; r < records; ++r) {
      Location where{true, 0, &arg_of, r * size};
      const std::string label = records > 1 ? fmt::format("record {}", r + 1) : std::string();
      if (!conv.record(fields, r * size, size, where, label) && !c.keep_going) break;
      if (out.failed()) break;
    }
    conv.finish();
    return conclude(out, diag);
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
  io::LineReader reader(fd);
  reader.set_refill_hook(flush_hook, &out);
  std::string_view line;
  bool first = true;
  std::string label;
  while (reader.next(line)) {
    const auto tok = io::tokenize(line, fields, scratch);
    if (!tok.ok) {
      diag.error(fmt::format("line {}, field {}", reader.line_number(), tok.field), "a quoted field has no closing quote");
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
        if (!conv.set_columns(&names)) {
          diag.error("", conv.usage_error());
          return 2;
        }
        continue;
      }
      if (!conv.set_columns(nullptr)) {
        diag.error("", conv.usage_error());
        return 2;
      }
    }
    Location where{false, reader.line_number(), nullptr, 0};
    if (c.format == io::Format::Pretty) label = fmt::format("line {}", reader.line_number());
    if (!conv.record(fields, 0, fields.size(), where, label) && !c.keep_going) break;
    if (out.failed()) break;
  }
  if (reader.error() != 0) diag.error(from_file ? c.input : "standard input", std::strerror(reader.error()));
  if (reader.line_too_long())
    diag.error(fmt::format("line {}", reader.line_number() + 1), "longer than 1 GiB; not read");
  if (first && !c.cols.empty() && !conv.set_columns(nullptr)) {
    diag.error("", conv.usage_error());
    return 2;
  }
  conv.finish();
  if (from_file) ::close(fd);
  return conclude(out, diag);
}

}  // namespace rotconv::cli
