// The layout of records (io/record_layout.hpp).
#include "io/record_layout.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/form.hpp"
#include "io/number.hpp"

namespace rotconv::io {

namespace {

// A problem that is `what` alone, about field `field` (0-based; -1: the record), or named by a
// column list.
LayoutProblem problem_of(std::string what, long field = -1) {
  LayoutProblem p;
  p.what = std::move(what);
  p.field = field;
  return p;
}
LayoutProblem named_by(ColumnList list, std::string what) {
  LayoutProblem p = problem_of(std::move(what));
  p.named_by = list;
  return p;
}

// A column list's items: 1-based numbers, header names, and (`ranges`) ranges a-b of either.
// Gives 0-based field indices, or what is wrong with the list.
std::optional<ColumnError> resolve_columns(ColumnList list, const std::string& spec,
                                           const std::vector<std::string>* header, bool ranges, Delimiter delimiter,
                                           std::vector<int>& cols) {
  cols.clear();
  auto error = [&](std::string what, bool split_names = false) {
    return ColumnError{list, std::move(what), false, 0, split_names};
  };
  // Field numbers go up to the most fields a line may hold: a larger one is too large (said by
  // unknown()), whatever its digits.
  constexpr long kLargest = static_cast<long>(kMaxFields);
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
  auto unknown = [&](std::string_view item) -> ColumnError {
    if (digits(item) && item.find_first_not_of('0') == std::string_view::npos)
      return error("field numbers start at 1");
    if (digits(item))
      return error(fmt::format("field {} is too large: a line holds at most {} fields", item, kLargest));
    if (!header)
      return error(fmt::format("'{}' is not a field number, and the input has no header line to name it",
                               escaped(item)));
    std::string names;
    for (const auto& h : *header) names += (names.empty() ? "" : ", ") + escaped(h);
    // "Rotation X" in a header split at white space is two names.
    const bool split = item.find_first_of(" \t") != std::string_view::npos &&
                       (delimiter == Delimiter::Any || delimiter == Delimiter::Space);
    return error(fmt::format("no column named '{}' in the header ({})", escaped(item), names), split);
  };
  // Items may have spaces around them ("qw, qx"): only the text between is the name.
  auto trim = trim_blanks;
  std::string_view rest = spec;
  while (true) {
    const std::size_t comma = ranges ? rest.find(',') : std::string_view::npos;
    const std::string_view item = trim(rest.substr(0, comma));
    int a = 0, b = 0;
    const std::size_t dash = item.find('-');
    if (item.empty()) return error("an empty item");
    if (field(item, a)) {
      cols.push_back(a - 1);
    } else if (ranges && dash != std::string_view::npos && dash > 0 && dash + 1 < item.size()) {
      const std::string_view from = trim(item.substr(0, dash)), to = trim(item.substr(dash + 1));
      if (!field(from, a)) return unknown(from);
      if (!field(to, b)) return unknown(to);
      if (b < a) return error(fmt::format("the range {} runs backwards", escaped(item)));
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
        return error(fmt::format("field {} is beyond the header's {} columns", col + 1, header->size()));
  for (std::size_t i = 0; i < cols.size(); ++i)
    for (std::size_t j = i + 1; j < cols.size(); ++j)
      if (cols[i] == cols[j]) return error(fmt::format("field {} is named twice", cols[i] + 1));
  return std::nullopt;
}

}  // namespace

RecordLayout::RecordLayout(LayoutSpec spec) : spec_(std::move(spec)) {
  for (int n : spec_.slot_sizes) need_ += n;
}

void RecordLayout::set_json() {
  json_ = true;
  has_header_ = false;
  cols_.clear();
  extra_col_ = 0;
  selected_.clear();
}

std::optional<ColumnError> RecordLayout::set_columns(const std::vector<std::string>* header, long line) {
  if (json_) return std::nullopt;
  has_header_ = header != nullptr;
  if (header) {
    header_ = *header;
    expected_ = header->size();
    expected_line_ = line;
  }
  if (!spec_.numbers_columns.empty()) {
    if (auto err = resolve_columns(ColumnList::Numbers, spec_.numbers_columns, header, true, delimiter_, cols_))
      return err;
    if (static_cast<int>(cols_.size()) != need_)
      return ColumnError{ColumnList::Numbers,
                         fmt::format("{} needs {} fields, the list names {}", spec_.describe, need_, cols_.size())};
  }
  if (extra()) {
    // The time is the first field unless its column is given; a weight column is only where
    // one is given.
    extra_col_ = 0;
    if (!spec_.extra_column.empty()) {
      std::vector<int> t;
      if (auto err = resolve_columns(ColumnList::Extra, spec_.extra_column, header, false, delimiter_, t)) return err;
      extra_col_ = t[0];
    }
    if (std::find(cols_.begin(), cols_.end(), extra_col_) != cols_.end())
      return ColumnError{ColumnList::Extra, {}, true, extra_col_};
  }
  selected_.clear();
  auto select = [&](int col) {
    if (selected_.size() <= static_cast<std::size_t>(col)) selected_.resize(static_cast<std::size_t>(col) + 1, false);
    selected_[static_cast<std::size_t>(col)] = true;
  };
  for (int col : cols_) select(col);
  if (extra()) select(extra_col_);
  return std::nullopt;
}

std::vector<std::string> RecordLayout::field_names(const LayoutRecord& r) const {
  std::vector<std::string> names;
  for (std::size_t f : r.passthrough_index)
    names.push_back(has_header_ && f < header_.size() ? header_[f] : fmt::format("field{}", f + 1));
  return names;
}

std::vector<std::string> RecordLayout::header_passthrough_names() const {
  std::vector<std::string> names;
  if (cols_.empty()) return names;
  for (std::size_t f = 0; f < header_.size(); ++f)
    if (!(f < selected_.size() && selected_[f])) names.push_back(header_[f]);
  return names;
}

std::pair<std::string, std::vector<std::string>> RecordLayout::header_names() const {
  std::pair<std::string, std::vector<std::string>> names;
  if (!has_header_) return names;
  auto name = [&](std::size_t f) { return f < header_.size() ? header_[f] : std::string(); };
  if (spec_.extra == LayoutSpec::Extra::Time) names.first = name(static_cast<std::size_t>(extra_col_));
  for (int n = 0; n < need_; ++n) names.second.push_back(name(field_of_number(n)));
  return names;
}

bool RecordLayout::read(const Field* fields, std::size_t count, bool positional, long line, LayoutRecord& r,
                        LayoutProblem& problem) {
  r.passthrough.clear();
  r.passthrough_index.clear();
  // Every line has the header's number of fields (or the first record's): a row with one more
  // or one fewer would put its values under the wrong names. Without a header and a numbers'
  // list the schema's own count below is the rule.
  if (!positional) {
    if (first_record_ == 0) first_record_ = line;
    if (expected_ == 0) {
      expected_ = count;
      expected_line_ = line;
    } else if (count != expected_ && (has_header_ || !cols_.empty())) {
      report_mismatch(count, fields, problem);
      return false;
    }
  }
  if (!cols_.empty()) {
    const int top = *std::max_element(cols_.begin(), cols_.end());
    for (const auto& [list, field] : {std::pair{ColumnList::Numbers, top}, std::pair{ColumnList::Extra, extra() ? extra_col_ : -1}})
      if (field >= 0 && static_cast<std::size_t>(field) >= count) {
        problem = named_by(list, fmt::format("names field {}, but the line has {} field{}", field + 1, count,
                                             count == 1 ? "" : "s"));
        problem.separator = separator_hint(fields, count);
        return false;
      }
    std::size_t at[kMaxRecordNumbers];
    for (int n = 0; n < need_; ++n) at[n] = static_cast<std::size_t>(cols_[static_cast<std::size_t>(n)]);
    if (!read_numbers(fields, at, positional, r, problem)) return false;
    for (std::size_t f = 0; f < count; ++f)
      if (f >= selected_.size() || !selected_[f]) {
        r.passthrough.push_back(fields[f].text);
        r.passthrough_index.push_back(f);
      }
  } else {
    // The fields of the numbers: all but the extra's.
    std::size_t at[kMaxRecordNumbers + 1];
    std::size_t n = 0;
    for (std::size_t f = 0; f < count && n <= kMaxRecordNumbers; ++f)
      if (!(extra() && f == static_cast<std::size_t>(extra_col_))) at[n++] = f;
    if (count != static_cast<std::size_t>(need_) + (extra() ? 1 : 0)) {
      // Numbers by name: the names say what is missing or too many.
      const int named = n > kMaxRecordNumbers ? 0 : read_named(fields, at, n, r, problem);
      if (named == 0) report_count(count, positional, line, fields, problem);
      return false;
    }
    if (extra() && static_cast<std::size_t>(extra_col_) >= count) {
      problem = named_by(ColumnList::Extra, fmt::format("names field {}, but the line has {} fields", extra_col_ + 1, count));
      return false;
    }
    if (!read_numbers(fields, at, positional, r, problem)) return false;
  }
  if (!extra()) return true;
  const std::size_t f = static_cast<std::size_t>(extra_col_);
  if (!number(fields, f, positional, r.extra, problem)) return false;
  return check_extra(fields, f, r, problem);
}

bool RecordLayout::check_extra(const Field* fields, std::size_t f, LayoutRecord& r, LayoutProblem& p) const {
  r.extra_text = fields[f].text;
  if (spec_.extra == LayoutSpec::Extra::Weight && (!(r.extra >= 0) || !std::isfinite(r.extra))) {
    p = problem_of(fmt::format("a weight must be a finite number, at least 0, found {}", fields[f].text),
                   static_cast<long>(f));
    return false;
  }
  return true;
}

bool RecordLayout::read_json(const Field* fields, std::size_t count, const double* values, LayoutRecord& r,
                             LayoutProblem& problem) {
  // The source gives the extra number first, then the schema's: as the text layout with the
  // extra in field 1.
  const std::size_t base = extra() ? 1 : 0;
  r.named = false;
  r.passthrough.clear();
  r.passthrough_index.clear();
  if (count != static_cast<std::size_t>(need_) + base) {  // cannot happen: the source counts them
    problem = problem_of(fmt::format("{} numbers where {} were expected", count, need_ + base));
    return false;
  }
  // The numbers as the source parsed them (NaN: no double holds it, said from its text here).
  auto value = [&](std::size_t f, double& v) {
    if (values && !std::isnan(values[f])) {
      v = values[f];
      return true;
    }
    return number(fields, f, false, v, problem);
  };
  for (std::size_t f = base; f < count; ++f)
    if (!value(f, r.numbers[f - base])) return false;
  if (!extra()) return true;
  if (!value(0, r.extra)) return false;
  return check_extra(fields, 0, r, problem);
}

bool RecordLayout::read_numbers(const Field* fields, const std::size_t* at, bool positional, LayoutRecord& r,
                                LayoutProblem& p) const {
  const std::size_t need = static_cast<std::size_t>(need_);
  r.named = false;
  for (std::size_t n = 0; n < need; ++n) {
    if (parse_number(fields[at[n]].text, r.numbers[n]) == NumberError::None) continue;
    // Not a number: NAME=NUMBER fields (then all must be), or else a bad field.
    const int named = read_named(fields, at, need, r, p);
    if (named != 0) return named > 0;
    return number(fields, at[n], positional, r.numbers[n], p);  // says what is wrong with it
  }
  return true;
}

int RecordLayout::read_named(const Field* fields, const std::size_t* at, std::size_t n, LayoutRecord& r,
                             LayoutProblem& p) const {
  r.named = false;
  auto name_of = [&](std::size_t k) {
    const Field& f = fields[at[k]];
    return f.quoted ? std::nullopt : named_field(f.text);
  };
  auto bad = [&](std::size_t field, std::string what) {
    p = problem_of(std::move(what), static_cast<long>(field));
    return -1;
  };
  std::size_t first = 0;  // the first named field
  while (first < n && !name_of(first)) ++first;
  if (first == n) return 0;
  const std::string& form = spec_.describe;
  const std::vector<std::string_view>& names = spec_.names;
  if (names.empty())
    return bad(at[first], fmt::format("{} takes no numbers by name, found {} ({})", form,
                                      quote(fields[at[first]].text), core::named_forms()));
  const std::string list = fmt::format("{}", fmt::join(names, " "));
  unsigned given = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto named = name_of(k);
    if (!named) {
      // All by name or none: the record's first number says which was meant.
      const std::size_t odd = first == 0 ? k : first;
      return bad(at[odd], fmt::format("{} among numbers {}: give {}'s numbers all by name ({}) or none",
                                      first == 0 ? "a number without a name"
                                                 : fmt::format("a number by name ({})", quote(fields[at[odd]].text)),
                                      first == 0 ? "by name" : "without names", form, list));
    }
    const auto i = static_cast<std::size_t>(std::find(names.begin(), names.end(), named->name) - names.begin());
    if (i == names.size())
      return bad(at[k], fmt::format("{} is not a name of {}'s numbers ({})", quote(named->name), form, list));
    if (given & (1u << i)) return bad(at[k], fmt::format("{} is given twice in the record", quote(named->name)));
    given |= 1u << i;
    const NumberError e = parse_number(named->value, r.numbers[i]);
    if (e != NumberError::None)
      return bad(at[k], fmt::format("{} (the value of {})", describe(e, named->value), named->name));
    r.named_field[i] = at[k];
  }
  std::string missing;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!(given & (1u << i))) missing += fmt::format("{}{}", missing.empty() ? "" : " ", names[i]);
  if (!missing.empty()) {
    p = problem_of(fmt::format("{} takes its numbers by name as {}; missing: {}", form, list, missing));
    return -1;
  }
  r.named = true;
  return 1;
}

std::string RecordLayout::separator_hint(const Field* fields, std::size_t count) const {
  const char* name = delimiter_ == Delimiter::Comma       ? "a comma"
                     : delimiter_ == Delimiter::Semicolon ? "a semicolon"
                     : delimiter_ == Delimiter::Tab       ? "a tab"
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
  const std::size_t size = static_cast<std::size_t>(need_) + (extra() ? 1 : 0);
  if (spaced && (words == size || (expected_ != 0 && words == expected_)))
    return fmt::format("; only {} separates fields in this input{}, so white space does not", name,
                       spec_.configured == Delimiter::Auto ? " (its first line has it)" : "");
  return "";
}

void RecordLayout::report_count(std::size_t count, bool positional, long line, const Field* fields,
                                LayoutProblem& p) const {
  const int need = need_;
  const std::size_t size = static_cast<std::size_t>(need) + (extra() ? 1 : 0);
  p = LayoutProblem{};
  // A log with more columns than the record: the column lists pick them (said at its first
  // record, where a run on such a log stops).
  p.pick = !positional && count > size && line == first_record_;
  std::string hint;
  // Several operands: which one the record runs short in.
  const std::size_t slots = spec_.slot_sizes.size();
  if (!spec_.single && count < size) {
    const std::size_t numbers = count - (extra() ? std::min<std::size_t>(count, 1) : 0);
    std::size_t offset = 0;
    for (std::size_t i = 0; i < slots; ++i) {
      const std::size_t slot_size = static_cast<std::size_t>(spec_.slot_sizes[i]);
      if (numbers < offset + slot_size) {
        static const char* const kOrdinals[] = {"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth"};
        const std::string which = i < 8 ? kOrdinals[i] : fmt::format("number {}", i + 1);
        const std::size_t has = numbers > offset ? numbers - offset : 0;
        hint = fmt::format(": the {} operand ({}) is short, with {} of its {}", which, spec_.slot_names[i], has,
                           slot_size);
        break;
      }
      offset += slot_size;
    }
  }
  p.separator = separator_hint(fields, count);
  if (spec_.extra == LayoutSpec::Extra::Time)
    p.what = fmt::format("a time and {}'s {} numbers make {} fields, found {}{}", spec_.first_form, need, need + 1,
                         count, hint);
  else if (extra())
    p.what = fmt::format("{}'s {} numbers and a weight make {} fields, found {}{}", spec_.describe, need, need + 1,
                         count, hint);
  else
    p.what = fmt::format("{} needs {} numbers, found {}{}", spec_.describe, need, count, hint);
}

void RecordLayout::report_mismatch(std::size_t count, const Field* fields, LayoutProblem& p) const {
  std::string hint;
  if (count == expected_ + 1 && !fields[count - 1].quoted && fields[count - 1].text.empty())
    hint = " (the last one is empty: the line ends with a separator)";
  p = problem_of(fmt::format("{} field{}, but {} (line {}) has {}{}", count, count == 1 ? "" : "s",
                             has_header_ ? "the header" : "the first record", expected_line_, expected_, hint));
  if (hint.empty()) p.separator = separator_hint(fields, count);
}

std::string RecordLayout::per_record() const {
  switch (spec_.extra) {
    case LayoutSpec::Extra::Time: return fmt::format("a time and {} numbers", need_);
    case LayoutSpec::Extra::Weight: return fmt::format("{} numbers and a weight", need_);
    case LayoutSpec::Extra::None: break;
  }
  return fmt::format("{} numbers", need_);
}

LayoutProblem RecordLayout::too_many_fields(std::size_t count, long line) {
  LayoutProblem p;
  if (cols_.empty()) {
    report_count(count, false, line, nullptr, p);  // the same message as for any wrong count
    return p;
  }
  p.what = fmt::format("{} fields, more than rotconv keeps of a line ({})", count, kMaxFields);
  return p;
}

std::size_t RecordLayout::field_of_number(int n) const {
  if (!cols_.empty()) return static_cast<std::size_t>(cols_[static_cast<std::size_t>(n)]);
  if (extra() && n >= extra_col_) return static_cast<std::size_t>(n) + 1;
  return static_cast<std::size_t>(n);
}

bool RecordLayout::number(const Field* fields, std::size_t f, bool positional, double& v, LayoutProblem& p) const {
  const NumberError e = parse_number(fields[f].text, v);
  if (e == NumberError::None) return true;
  p = problem_of(describe(e, fields[f].text), static_cast<long>(f));
  // A time: a file whose first field is not the time says so here.
  if (e == NumberError::NotANumber && spec_.extra == LayoutSpec::Extra::Time &&
      f == static_cast<std::size_t>(extra_col_) && !positional && spec_.extra_column.empty()) {
    p.what += fmt::format("; field {} is taken as the time", f + 1);
    p.time = true;
  }
  return false;
}

}  // namespace rotconv::io
