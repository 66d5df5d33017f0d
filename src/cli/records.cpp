#include "cli/records.hpp"

#include <fcntl.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <numbers>
#include <numeric>

#include "cli/command.hpp"
#include "io/number.hpp"

namespace rotconv::cli {

std::string Location::record() const {
  if (json) return json_place(json->at);
  if (positional) return fmt::format("argument {}", (*args)[first_field] + 1);
  return fmt::format("line {}", line);
}

std::string Location::field(std::size_t f) const {
  if (json) return json_place(json->position(f < json->offsets.size() ? json->offsets[f] : 0));
  if (positional) return fmt::format("argument {}", (*args)[first_field + f] + 1);
  return fmt::format("line {}, field {}", line, f + 1);
}

namespace {

// The option of a column list.
const char* list_option(io::ColumnList list, bool timed) {
  if (list == io::ColumnList::Numbers) return "--cols";
  return timed ? "--time-col" : "--weight-col";
}

// What the layout of the run is, from the Config.
io::LayoutSpec layout_spec(const Config& c, const RecordSchema& schema, bool timed) {
  io::LayoutSpec spec;
  for (const Slot& slot : schema.slots) {
    spec.slot_sizes.push_back(slot.size());
    spec.slot_names.push_back(slot.name());
  }
  spec.describe = schema.describe();
  spec.first_form = c.from.name();
  spec.single = schema.single();
  // NAME=NUMBER: the names of the form table's row.
  if (spec.single) spec.names = core::words(schema.slots[0].form.descriptor().by_name);
  spec.extra = timed                  ? io::LayoutSpec::Extra::Time
               : !c.weight_col.empty() ? io::LayoutSpec::Extra::Weight
                                       : io::LayoutSpec::Extra::None;
  spec.numbers_columns = c.cols;
  spec.extra_column = timed ? c.time_col : c.weight_col;
  spec.configured = c.delimiter;
  return spec;
}

}  // namespace

std::string layout_text(const io::LayoutProblem& p, const Config& c, bool timed) {
  std::string s;
  if (p.named_by) s = fmt::format("{} ", list_option(*p.named_by, timed));
  s += p.what;
  if (p.pick)
    s += timed || !c.weight_col.empty()
             ? fmt::format(" (--cols and {} pick the fields that hold them)", list_option(io::ColumnList::Extra, timed))
             : fmt::format(" (--cols picks the {} fields that hold them)", schema_of(c).size());
  if (!p.separator.empty()) s += p.separator + " (--delimiter any splits at both)";
  if (p.time) s += " (--time-col names another)";
  return s;
}

std::string column_text(const io::ColumnError& e, const Config& c, bool timed) {
  const std::string& spec = e.list == io::ColumnList::Numbers ? c.cols : timed ? c.time_col : c.weight_col;
  std::string s = fmt::format("{} {}: ", list_option(e.list, timed), spec.empty() ? "1" : quote_value(spec));
  s += e.overlap ? fmt::format("field {} is also one of --cols", e.field + 1) : e.what;
  if (e.split_names) s += "; its names were split at white space: --delimiter comma, semicolon or tab keeps names with spaces";
  return s;
}

RecordReader::RecordReader(const Config& c, Diagnostics& diag, bool timed)
    : c_(&c), diag_(&diag), timed_(timed), schema_(schema_of(c)), layout_(layout_spec(c, schema_, timed)) {
  watch_radians_ = c.policy.unit == core::AngleUnit::Degrees && !c.quiet && command_spec(c.command).reads_form;
  for (std::size_t s = 0; watch_radians_ && s < schema_.slots.size(); ++s) {
    const Slot& slot = schema_.slots[s];
    if (slot.kind != Slot::Kind::Rotation) continue;
    const core::FormDescriptor& d = slot.form.descriptor();
    for (int k = 0; k < d.size; ++k)
      if (d.angle(k) && angle_count_ < kMaxRecordNumbers) angle_at_[angle_count_++] = schema_.offset(s) + k;
  }
  watch_radians_ = watch_radians_ && angle_count_ > 0;
}

std::optional<std::string> radians_lookalike(const core::Form& form, const double* numbers) {
  const core::FormDescriptor& d = form.descriptor();
  for (int i = 0; i < d.size; ++i) {
    if (!d.angle(i)) continue;
    const double x = numbers[i];
    const long n = radians_multiple(x);
    if (n == 0) continue;
    const long g = std::gcd(std::labs(n), 12L);
    const long num = n / g, den = 12 / g;
    std::string multiple = num == 1 ? "pi" : num == -1 ? "-pi" : fmt::format("{}pi", num);
    if (den != 1) multiple += fmt::format("/{}", den);
    return fmt::format("{} looks like {}: --units rad?", io::number_string(x, io::NumberFormat{}), multiple);
  }
  return std::nullopt;
}

void RecordReader::check_radians(const double* numbers, std::string_view where) {
  for (std::size_t s = 0; s < schema_.slots.size(); ++s) {
    const Slot& slot = schema_.slots[s];
    if (slot.kind != Slot::Kind::Rotation || !slot.form.has_angles()) continue;
    if (auto words = radians_lookalike(slot.form, numbers + schema_.offset(s))) {
      diag_->warning_once(where, *words, "radians");
      watch_radians_ = false;
      return;
    }
  }
}

void RecordReader::set_columns(const std::vector<std::string>* header, long line) {
  if (auto err = layout_.set_columns(header, line)) throw UsageError{column_text(*err, *c_, timed_)};
}

void RecordReader::report(const Location& where, const io::LayoutProblem& p) {
  diag_->error(p.field >= 0 ? where.field(static_cast<std::size_t>(p.field)) : where.record(),
               layout_text(p, *c_, timed_));
}

bool RecordReader::parse(const io::Field* fields, std::size_t count, const Location& where, Record& r) {
  r.members = {};
  r.stamp = false;
  io::LayoutProblem problem;
  if (layout_.json()) {
    // The numbers as the walk parsed them.
    const double* values = json_record_ && json_record_->values.size() == count ? json_record_->values.data() : nullptr;
    if (!layout_.read_json(fields, count, values, r, problem)) {
      report(where, problem);
      return false;
    }
  } else if (!layout_.read(fields, count, where.positional, where.line, r, problem)) {
    report(where, problem);
    return false;
  }
  if (timed_) {
    r.time = r.extra;
    r.time_text = r.extra_text;
    r.stamp = json_record_ && json_record_->stamp;
  } else if (!c_->weight_col.empty()) {
    r.weight = r.extra;
  }
  // A JSON record that names its unit says what its angles are.
  if (watch_radians_ && !(json_record_ && json_record_->unit) && radians_suspect(r.numbers))
    check_radians(r.numbers, where.record());
  if (json_record_) {
    r.members = json_record_->members;
    // "units" other than the run's: the record's angles in the run's unit.
    if (json_record_->unit && *json_record_->unit != c_->policy.unit) {
      const double scale = c_->policy.unit == core::AngleUnit::Degrees ? core::kDegreesPerRadian
                                                                        : core::kRadiansPerDegree;
      for (std::size_t s = 0; s < schema_.slots.size(); ++s) {
        const Slot& slot = schema_.slots[s];
        if (slot.kind != Slot::Kind::Rotation) continue;
        double* n = r.numbers + schema_.offset(s);
        const core::FormDescriptor& d = slot.form.descriptor();  // its angles (the form table)
        for (int k = 0; k < d.size; ++k)
          if (d.angle(k)) n[k] *= scale;
      }
    }
  }
  return true;
}

void RecordReader::too_many_fields(std::size_t count, long line) {
  const Location where{false, line, nullptr, 0};
  report(where, layout_.too_many_fields(count, line));
}

core::Result<core::Rotation> decode_rotation(const Config& c, const core::Form& form, const double* numbers,
                                             const core::InputPolicy& policy, core::Role role) {
  auto rotation = core::rotation_from_numbers(form, numbers, policy);
  if (rotation) c.transform.apply(*rotation, role);
  return rotation;
}

std::optional<core::Rotation> rotation_of(const Config& c, const core::InputPolicy& policy, const Record& r,
                                          const RecordReader& reader, const Location& where, Diagnostics& diag,
                                          std::size_t slot, std::optional<core::Role> role) {
  const int offset = slot == 0 ? 0 : c.schema.offset(slot);
  const core::Form& form = slot == 0 ? c.from : c.schema.slots[slot].form;
  // A Config made without a command line (as tests make them) has no schema: one orientation.
  const core::Role slot_role = slot < c.schema.slots.size() ? c.schema.slots[slot].role : core::Role::Orientation;
  auto rotation = decode_rotation(c, form, r.numbers + offset, policy, role.value_or(slot_role));
  if (rotation) return *rotation;
  const core::Error& e = rotation.error();
  diag.error(e.number >= 0 ? where.field(reader.field_of_number(r, offset + e.number)) : where.record(), error_text(e));
  return std::nullopt;
}

std::optional<core::Vec3> vector_of(const Config& c, const Record& r, const RecordReader& reader,
                                    const Location& where, Diagnostics& diag, std::size_t slot) {
  const int offset = c.schema.offset(slot);
  core::Vec3 v;
  for (int k = 0; k < 3; ++k) {
    v[static_cast<std::size_t>(k)] = r.numbers[offset + k];
    if (!std::isfinite(v[static_cast<std::size_t>(k)])) {
      diag.error(where.field(reader.field_of_number(r, offset + k)), "expected a finite number");
      return std::nullopt;
    }
  }
  return c.transform.apply(v, c.schema.slots[slot].role);
}

io::JsonQuery json_query(const Config& c) {
  io::JsonQuery q;
  const RecordSchema schema = schema_of(c);
  // Dotted paths, comma-separated: one per slot.
  std::vector<std::string> paths;
  if (!c.cols.empty()) {
    std::string_view rest = c.cols;
    for (;;) {
      const std::size_t comma = rest.find(',');
      paths.emplace_back(io::trim_blanks(rest.substr(0, comma)));
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    if (paths.size() != schema.slots.size())
      throw UsageError{fmt::format("--cols {}: with JSON input, --cols names the member of each operand, "
                                   "PATH[,PATH...] (dotted: pose.orientation); {} takes {}, the list names {}",
                                   quote_value(c.cols), schema.describe(), schema.slots.size(), paths.size())};
  }
  auto split = [&](const char* option, const std::string& text) {
    std::vector<std::string> path;
    std::string_view rest = text;
    for (;;) {
      const std::size_t dot = rest.find('.');
      const std::string_view step = rest.substr(0, dot);
      if (step.empty())
        throw UsageError{fmt::format("{} {}: an empty member name in the path (names are separated by single dots)",
                                     option, quote_value(text))};
      path.emplace_back(step);
      if (dot == std::string_view::npos) break;
      rest.remove_prefix(dot + 1);
    }
    return path;
  };
  for (std::size_t s = 0; s < schema.slots.size(); ++s) {
    const Slot& slot = schema.slots[s];
    io::JsonSlot j;
    j.kind = slot.kind == Slot::Kind::Rotation ? io::JsonSlot::Kind::Rotation
             : slot.kind == Slot::Kind::Vector ? io::JsonSlot::Kind::Vector
                                               : io::JsonSlot::Kind::Numbers;
    j.form = slot.form;
    j.count = slot.size();
    if (!paths.empty()) {
      j.path = split("--cols", paths[s]);
      j.spelled = paths[s];
    }
    q.slots.push_back(std::move(j));
  }
  if (command_spec(c.command).timed) {
    q.extra_option = "--time-col";
    q.extra_default = c.time_col.empty();
    q.extra = c.time_col.empty() ? std::vector<std::string>{"t"} : split("--time-col", c.time_col);
    q.stamps = true;
  } else if (!c.weight_col.empty()) {
    q.extra_option = "--weight-col";
    q.extra = split("--weight-col", c.weight_col);
  }
  q.carry = c.format == io::Format::Json || c.format == io::Format::Jsonl;
  try {
    io::check_query(q);
  } catch (const std::invalid_argument& e) {
    throw UsageError{e.what()};
  }
  return q;
}

InputStart start_input(const Config& c, int fd) {
  InputStart start{io::InputBuffer(fd, std::size_t{1} << 18, io::JsonRecordStream::kPadding)};
  if (c.input_format != Config::InputFormat::Auto) {
    start.format = c.input_format == Config::InputFormat::Json ? io::InputFormat::Json : io::InputFormat::Text;
    return start;
  }
  const io::Sniffed sniffed = io::sniff_input(start.bytes);
  start.format = sniffed.json ? io::InputFormat::Json : io::InputFormat::Text;
  start.blank_lines = sniffed.blank_lines;
  return start;
}

std::optional<Input> open_input(const Config& c, int in_fd, Diagnostics& diag) {
  if (c.input.empty() || c.input == "-") return Input(in_fd, false);
  const int fd = ::open(c.input.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    diag.error(quote_value(c.input), std::strerror(errno));  // quoted if it has blanks ("-i ' '")
    return std::nullopt;
  }
  return Input(fd, true);
}

std::string input_name(const Config& c) {
  return c.input.empty() || c.input == "-" ? std::string("standard input") : c.input;
}

void report_input_end(const Config& c, Diagnostics& diag, int read_error, bool too_long, long line) {
  if (read_error != 0) diag.error(input_name(c), std::strerror(read_error));
  if (too_long) diag.error(fmt::format("line {}", line), "longer than 1 GiB; not read");
}

}  // namespace rotconv::cli
