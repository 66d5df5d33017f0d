#include "cli/records.hpp"

#include <fcntl.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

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

// --cols / --time-col items: 1-based numbers, header names, and (for --cols) ranges a-b of
// either. Returns 0-based field indices.
std::optional<std::string> resolve_columns(const char* option, const std::string& spec,
                                           const std::vector<std::string>* header, bool ranges,
                                           io::Delimiter delimiter, std::vector<int>& cols) {
  cols.clear();
  // Field numbers go up to the most fields a line may hold: a larger one is too large (said by
  // unknown()), whatever its digits.
  constexpr long kLargest = static_cast<long>(io::kMaxFields);
  auto digits = [](std::string_view s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
  };
  auto number = [&](std::string_view s, int& n) {
    if (!digits(s)) return false;
    long v = 0;
    for (char ch : s) v = std::min(v * 10 + (ch - '0'), kLargest + 1);
    n = static_cast<int>(v);
    return v >= 1 && v <= kLargest;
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
  auto unknown = [&](std::string_view item) -> std::string {
    if (digits(item) && item.find_first_not_of('0') == std::string_view::npos)
      return fmt::format("{} {}: field numbers start at 1", option, quote_value(spec));
    if (digits(item))
      return fmt::format("{} {}: field {} is too large: a line holds at most {} fields", option, quote_value(spec),
                         item, kLargest);
    if (!header)
      return fmt::format("{} {}: '{}' is not a field number, and the input has no header line to name it", option,
                         quote_value(spec), io::escaped(item));
    std::string names;
    for (const auto& h : *header) names += (names.empty() ? "" : ", ") + io::escaped(h);
    // "Rotation X" in a header split at white space is two names.
    const bool split = item.find_first_of(" \t") != std::string_view::npos &&
                       (delimiter == io::Delimiter::Any || delimiter == io::Delimiter::Space);
    return fmt::format("{} {}: no column named '{}' in the header ({}){}", option, quote_value(spec), io::escaped(item), names,
                       split ? "; its names were split at white space: --delimiter comma, semicolon or tab keeps "
                               "names with spaces"
                             : "");
  };
  // Items may have spaces around them ("qw, qx"): only the text between is the name.
  auto trim = io::trim_blanks;
  std::string_view rest = spec;
  while (true) {
    const std::size_t comma = ranges ? rest.find(',') : std::string_view::npos;
    const std::string_view item = trim(rest.substr(0, comma));
    int a = 0, b = 0;
    const std::size_t dash = item.find('-');
    if (item.empty()) return fmt::format("{} {}: an empty item", option, quote_value(spec));
    if (field(item, a)) {
      cols.push_back(a - 1);
    } else if (ranges && dash != std::string_view::npos && dash > 0 && dash + 1 < item.size()) {
      const std::string_view from = trim(item.substr(0, dash)), to = trim(item.substr(dash + 1));
      if (!field(from, a)) return unknown(from);
      if (!field(to, b)) return unknown(to);
      if (b < a) return fmt::format("{} {}: the range {} runs backwards", option, quote_value(spec), io::escaped(item));
      for (int n = a; n <= b; ++n) cols.push_back(n - 1);
    } else {
      return unknown(item);
    }
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (header)
    for (int col : cols)
      if (static_cast<std::size_t>(col) >= header->size())
        return fmt::format("{} {}: field {} is beyond the header's {} columns", option, quote_value(spec), col + 1, header->size());
  for (std::size_t i = 0; i < cols.size(); ++i)
    for (std::size_t j = i + 1; j < cols.size(); ++j)
      if (cols[i] == cols[j]) return fmt::format("{} {}: field {} is named twice", option, quote_value(spec), cols[i] + 1);
  return std::nullopt;
}

}  // namespace

void RecordReader::set_json() {
  json_ = true;
  has_header_ = false;
  cols_.clear();
  time_col_ = 0;
  selected_.clear();
}

RecordReader::RecordReader(const Config& c, Diagnostics& diag, bool timed)
    : c_(&c), diag_(&diag), timed_(timed), extra_(timed || !c.weight_col.empty()), schema_(schema_of(c)) {
  if (!schema_.single()) return;
  names_ = core::words(schema_.slots[0].form.descriptor().by_name);  // NAME=NUMBER (the form table)
}

void RecordReader::set_columns(const std::vector<std::string>* header, long line) {
  if (json_) return;
  has_header_ = header != nullptr;
  if (header) {
    header_ = *header;
    expected_ = header->size();
    expected_line_ = line;
  }
  const Config& c = *c_;
  const int need = schema_.size();
  if (!c.cols.empty()) {
    if (auto err = resolve_columns("--cols", c.cols, header, true, delimiter_, cols_)) throw UsageError{*err};
    if (static_cast<int>(cols_.size()) != need)
      throw UsageError{fmt::format("--cols {}: {} needs {} fields, the list names {}", quote_value(c.cols),
                                   schema_.describe(), need, cols_.size())};
  }
  if (extra_) {
    // The time is the first field unless --time-col says; a weight column is only where
    // --weight-col names it.
    time_col_ = 0;
    if (!extra_text().empty()) {
      std::vector<int> t;
      if (auto err = resolve_columns(extra_option(), extra_text(), header, false, delimiter_, t)) throw UsageError{*err};
      time_col_ = t[0];
    }
    if (std::find(cols_.begin(), cols_.end(), time_col_) != cols_.end())
      throw UsageError{fmt::format("{} {}: field {} is also one of --cols", extra_option(),
                                   extra_text().empty() ? "1" : quote_value(extra_text()), time_col_ + 1)};
  }
  selected_.clear();
  auto select = [&](int col) {
    if (selected_.size() <= static_cast<std::size_t>(col)) selected_.resize(static_cast<std::size_t>(col) + 1, false);
    selected_[static_cast<std::size_t>(col)] = true;
  };
  for (int col : cols_) select(col);
  if (extra_) select(time_col_);
}

std::vector<std::string> RecordReader::field_names(const Record& r) const {
  std::vector<std::string> names;
  for (std::size_t f : r.passthrough_index)
    names.push_back(has_header_ && f < header_.size() ? header_[f] : fmt::format("field{}", f + 1));
  return names;
}

std::vector<std::string> RecordReader::header_passthrough_names() const {
  std::vector<std::string> names;
  if (cols_.empty()) return names;
  for (std::size_t f = 0; f < header_.size(); ++f)
    if (!(f < selected_.size() && selected_[f])) names.push_back(header_[f]);
  return names;
}

std::pair<std::string, std::vector<std::string>> RecordReader::header_names() const {
  std::pair<std::string, std::vector<std::string>> names;
  if (!has_header_) return names;
  auto name = [&](std::size_t f) { return f < header_.size() ? header_[f] : std::string(); };
  if (timed_) names.first = name(static_cast<std::size_t>(time_col_));
  for (int n = 0; n < schema_.size(); ++n) names.second.push_back(name(field_of_number(n)));
  return names;
}

bool RecordReader::parse(const io::Field* fields, std::size_t count, const Location& where, Record& r) {
  const int need = schema_.size();
  r.passthrough.clear();
  r.passthrough_index.clear();
  r.members = {};
  r.stamp = false;
  if (json_) return parse_json(fields, count, where, r);
  // Every line has the header's number of fields (or the first record's): a row with one more
  // or one fewer would put its values under the wrong names. Without a header and --cols the
  // form's own count below is the rule.
  if (!where.positional) {
    if (first_record_ == 0) first_record_ = where.line;
    if (expected_ == 0) {
      expected_ = count;
      expected_line_ = where.line;
    } else if (count != expected_ && (has_header_ || !cols_.empty())) {
      report_mismatch(count, where, fields);
      return false;
    }
  }
  if (!cols_.empty()) {
    const int top = *std::max_element(cols_.begin(), cols_.end());
    for (const auto& [option, field] : {std::pair{"--cols", top}, std::pair{extra_option(), extra_ ? time_col_ : -1}})
      if (field >= 0 && static_cast<std::size_t>(field) >= count) {
        diag_->error(where.record(), fmt::format("{} names field {}, but the line has {} field{}{}", option, field + 1,
                                                 count, count == 1 ? "" : "s", separator_hint(fields, count)));
        return false;
      }
    std::size_t at[kMaxRecordNumbers];
    for (int n = 0; n < need; ++n) at[n] = static_cast<std::size_t>(cols_[static_cast<std::size_t>(n)]);
    if (!read_numbers(fields, at, where, r)) return false;
    for (std::size_t f = 0; f < count; ++f)
      if (f >= selected_.size() || !selected_[f]) {
        r.passthrough.push_back(fields[f].text);
        r.passthrough_index.push_back(f);
      }
  } else {
    // The fields of the numbers: all but the time's (or weight's).
    std::size_t at[kMaxRecordNumbers + 1];
    std::size_t n = 0;
    for (std::size_t f = 0; f < count && n <= kMaxRecordNumbers; ++f)
      if (!(extra_ && f == static_cast<std::size_t>(time_col_))) at[n++] = f;
    if (count != static_cast<std::size_t>(need) + (extra_ ? 1 : 0)) {
      // Numbers by name: the names say what is missing or too many.
      if (n > kMaxRecordNumbers || read_named(fields, at, n, where, r) == 0) report_count(count, where, fields);
      return false;
    }
    if (extra_ && static_cast<std::size_t>(time_col_) >= count) {
      diag_->error(where.record(), fmt::format("{} names field {}, but the line has {} fields", extra_option(),
                                               time_col_ + 1, count));
      return false;
    }
    if (!read_numbers(fields, at, where, r)) return false;
  }
  if (timed_) {
    if (!number(fields, static_cast<std::size_t>(time_col_), where, r.time)) return false;
    r.time_text = fields[time_col_].text;
  } else if (extra_) {
    const std::size_t f = static_cast<std::size_t>(time_col_);
    if (!number(fields, f, where, r.weight)) return false;
    if (!(r.weight >= 0) || !std::isfinite(r.weight)) {
      diag_->error(where.field(f), fmt::format("a weight must be a finite number, at least 0, found {}", fields[f].text));
      return false;
    }
  }
  return true;
}

bool RecordReader::parse_json(const io::Field* fields, std::size_t count, const Location& where, Record& r) {
  // The stream gives the extra number first, then the schema's: as the text layout with the
  // time (or weight) in field 1.
  const std::size_t base = extra_ ? 1 : 0;
  r.named = false;
  if (count != static_cast<std::size_t>(schema_.size()) + base) {  // cannot happen: the stream counts them
    diag_->error(where.record(), fmt::format("{} numbers where {} were expected", count, schema_.size() + base));
    return false;
  }
  // The numbers as the walk parsed them (NaN: no double holds it, said from its text here).
  const double* values = json_record_ && json_record_->values.size() == count ? json_record_->values.data() : nullptr;
  auto value = [&](std::size_t f, double& v) {
    if (values && !std::isnan(values[f])) {
      v = values[f];
      return true;
    }
    return number(fields, f, where, v);
  };
  for (std::size_t f = base; f < count; ++f)
    if (!value(f, r.numbers[f - base])) return false;
  if (timed_) {
    if (!value(0, r.time)) return false;
    r.time_text = fields[0].text;
    r.stamp = json_record_ && json_record_->stamp;
  } else if (extra_) {
    if (!value(0, r.weight)) return false;
    if (!(r.weight >= 0) || !std::isfinite(r.weight)) {
      diag_->error(where.field(0), fmt::format("a weight must be a finite number, at least 0, found {}", fields[0].text));
      return false;
    }
  }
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

bool RecordReader::read_numbers(const io::Field* fields, const std::size_t* at, const Location& where, Record& r) {
  const std::size_t need = static_cast<std::size_t>(schema_.size());
  r.named = false;
  for (std::size_t n = 0; n < need; ++n) {
    if (io::parse_number(fields[at[n]].text, r.numbers[n]) == io::NumberError::None) continue;
    // Not a number: NAME=NUMBER fields (then all must be), or else a bad field.
    const int named = read_named(fields, at, need, where, r);
    if (named != 0) return named > 0;
    return number(fields, at[n], where, r.numbers[n]);  // says what is wrong with it
  }
  return true;
}

int RecordReader::read_named(const io::Field* fields, const std::size_t* at, std::size_t n, const Location& where,
                             Record& r) {
  r.named = false;
  auto name_of = [&](std::size_t k) {
    const io::Field& f = fields[at[k]];
    return f.quoted ? std::nullopt : io::named_field(f.text);
  };
  std::size_t first = 0;  // the first named field
  while (first < n && !name_of(first)) ++first;
  if (first == n) return 0;
  const std::string form = schema_.describe();
  if (names_.empty()) {
    diag_->error(where.field(at[first]),
                 fmt::format("{} takes no numbers by name, found {} ({})", form, io::quote(fields[at[first]].text),
                             core::named_forms()));
    return -1;
  }
  const std::string list = fmt::format("{}", fmt::join(names_, " "));
  unsigned given = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto named = name_of(k);
    if (!named) {
      // All by name or none: the record's first number says which was meant.
      const std::size_t odd = first == 0 ? k : first;
      diag_->error(where.field(at[odd]),
                   fmt::format("{} among numbers {}: give {}'s numbers all by name ({}) or none",
                               first == 0 ? "a number without a name"
                                          : fmt::format("a number by name ({})", io::quote(fields[at[odd]].text)),
                               first == 0 ? "by name" : "without names", form, list));
      return -1;
    }
    const auto i = static_cast<std::size_t>(std::find(names_.begin(), names_.end(), named->name) - names_.begin());
    if (i == names_.size()) {
      diag_->error(where.field(at[k]),
                   fmt::format("{} is not a name of {}'s numbers ({})", io::quote(named->name), form, list));
      return -1;
    }
    if (given & (1u << i)) {
      diag_->error(where.field(at[k]), fmt::format("{} is given twice in the record", io::quote(named->name)));
      return -1;
    }
    given |= 1u << i;
    const io::NumberError e = io::parse_number(named->value, r.numbers[i]);
    if (e != io::NumberError::None) {
      diag_->error(where.field(at[k]), fmt::format("{} (the value of {})", io::describe(e, named->value), named->name));
      return -1;
    }
    r.named_field[i] = at[k];
  }
  std::string missing;
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (!(given & (1u << i))) missing += fmt::format("{}{}", missing.empty() ? "" : " ", names_[i]);
  if (!missing.empty()) {
    diag_->error(where.record(), fmt::format("{} takes its numbers by name as {}; missing: {}", form, list, missing));
    return -1;
  }
  r.named = true;
  return 1;
}

std::string RecordReader::separator_hint(const io::Field* fields, std::size_t count) const {
  const char* name = delimiter_ == io::Delimiter::Comma       ? "a comma"
                     : delimiter_ == io::Delimiter::Semicolon ? "a semicolon"
                     : delimiter_ == io::Delimiter::Tab       ? "a tab"
                                                              : nullptr;
  if (!name || !fields) return "";
  // Only where splitting at white space too would give the fields wanted ("1 0 0 0" in a
  // comma-separated file), not for any junk with a space in it.
  std::size_t words = 0;
  bool spaced = false;
  for (std::size_t f = 0; f < count; ++f) {
    std::size_t w = 0;
    bool in_word = false;
    for (char ch : fields[f].text) {
      const bool space = ch == ' ' || ch == '\t';
      if (!space && !in_word) ++w;
      in_word = !space;
    }
    spaced = spaced || (!fields[f].quoted && w > 1);
    words += std::max<std::size_t>(w, 1);
  }
  const std::size_t size = static_cast<std::size_t>(schema_.size()) + (extra_ ? 1 : 0);
  if (spaced && (words == size || (expected_ != 0 && words == expected_)))
      return fmt::format("; only {} separates fields in this input{}, so white space does not "
                         "(--delimiter any splits at both)",
                         name, c_->delimiter == io::Delimiter::Auto ? " (its first line has it)" : "");
  return "";
}

void RecordReader::report_count(std::size_t count, const Location& where, const io::Field* fields) {
  const Config& c = *c_;
  const int need = schema_.size();
  const std::size_t size = static_cast<std::size_t>(need) + (extra_ ? 1 : 0);
  // A log with more columns than the rotation: --cols picks them (said at its first record,
  // where a run on such a log stops).
  std::string hint;
  if (!where.positional && count > size && where.line == first_record_)
    hint = extra_ ? fmt::format(" (--cols and {} pick the fields that hold them)", extra_option())
                  : fmt::format(" (--cols picks the {} fields that hold them)", need);
  // Several operands: which one the record runs short in.
  if (!schema_.single() && count < size) {
    const std::size_t numbers = count - (extra_ ? std::min<std::size_t>(count, 1) : 0);
    for (std::size_t i = 0; i < schema_.slots.size(); ++i) {
      const std::size_t end = static_cast<std::size_t>(schema_.offset(i) + schema_.slots[i].size());
      if (numbers < end) {
        static const char* const kOrdinals[] = {"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth"};
        const std::string which = i < 8 ? kOrdinals[i] : fmt::format("number {}", i + 1);
        const std::size_t has = numbers > static_cast<std::size_t>(schema_.offset(i)) ? numbers - schema_.offset(i) : 0;
        hint = fmt::format(": the {} operand ({}) is short, with {} of its {}", which, schema_.slots[i].name(), has,
                           schema_.slots[i].size()) + hint;
        break;
      }
    }
  }
  hint += separator_hint(fields, count);
  if (timed_)
    diag_->error(where.record(), fmt::format("a time and {}'s {} numbers make {} fields, found {}{}", c.from.name(), need,
                                             need + 1, count, hint));
  else if (extra_)
    diag_->error(where.record(), fmt::format("{}'s {} numbers and a weight make {} fields, found {}{}",
                                             schema_.describe(), need, need + 1, count, hint));
  else
    diag_->error(where.record(), fmt::format("{} needs {} numbers, found {}{}", schema_.describe(), need, count, hint));
}

void RecordReader::report_mismatch(std::size_t count, const Location& where, const io::Field* fields) {
  std::string hint;
  if (count == expected_ + 1 && !fields[count - 1].quoted && fields[count - 1].text.empty())
    hint = " (the last one is empty: the line ends with a separator)";
  if (hint.empty()) hint = separator_hint(fields, count);
  diag_->error(where.record(), fmt::format("{} field{}, but {} (line {}) has {}{}", count, count == 1 ? "" : "s",
                                           has_header_ ? "the header" : "the first record", expected_line_, expected_,
                                           hint));
}

void RecordReader::too_many_fields(std::size_t count, long line) {
  const Location where{false, line, nullptr, 0};
  if (cols_.empty()) {
    report_count(count, where, nullptr);  // the same message as for any wrong count
    return;
  }
  diag_->error(where.record(), fmt::format("{} fields, more than rotconv keeps of a line ({})", count, io::kMaxFields));
}

std::size_t RecordReader::field_of_number(int n) const {
  if (!cols_.empty()) return static_cast<std::size_t>(cols_[static_cast<std::size_t>(n)]);
  if (extra_ && n >= time_col_) return static_cast<std::size_t>(n) + 1;
  return static_cast<std::size_t>(n);
}

bool RecordReader::number(const io::Field* fields, std::size_t f, const Location& where, double& v) {
  const io::NumberError e = io::parse_number(fields[f].text, v);
  if (e == io::NumberError::None) return true;
  std::string what = io::describe(e, fields[f].text);
  // resample's time: a file whose first field is not the time says so here.
  if (e == io::NumberError::NotANumber && timed_ && f == static_cast<std::size_t>(time_col_) && !where.positional &&
      c_->time_col.empty())
    what += fmt::format("; field {} is taken as the time (--time-col names another)", f + 1);
  diag_->error(where.field(f), what);
  return false;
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
