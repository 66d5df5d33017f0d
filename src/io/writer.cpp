#include "io/writer.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <unordered_set>

namespace rotconv::io {

using core::Form;
using core::FormNumbers;

namespace {

// Room for one number and its separator: format_number may use all of kNumberBuffer.
constexpr std::size_t kNumberRoom = kNumberBuffer;

const char* unit_name(core::AngleUnit unit) { return unit == core::AngleUnit::Degrees ? "deg" : "rad"; }


// The index (u or t) and every form's numbers, separated by sep, then the line end.
void write_numbers(const OutRecord& r, const OutputSpec& spec, Output& out, char sep) {
  char* p = out.reserve(kNumberRoom * 17);
  bool any = false;
  if (spec.index != IndexKind::None) {
    if (r.index_text.empty()) {
      p = format_number(p, r.index, spec.number);
    } else {
      out.commit(p);
      out.put(r.index_text);
      p = out.reserve(kNumberRoom * 17);
    }
    any = true;
  }
  for (std::size_t f = 0; f < spec.columns.size(); ++f) {
    const FormNumbers& n = r.numbers[f];
    if (f > 0) {  // room for the next column (up to 16 numbers)
      out.commit(p);
      p = out.reserve(kNumberRoom * 17);
    }
    for (int i = 0; i < n.n; ++i) {
      if (any) *p++ = sep;
      p = format_number(p, n.v[static_cast<std::size_t>(i)], spec.number);
      any = true;
    }
  }
  *p++ = '\n';
  out.commit(p);
}

// Characters at which rotconv's reader splits a line or that it skips: a field holding one is
// quoted, so that the output reads back field for field.
constexpr std::string_view kSplitting = ",\"\r\n \t\v\f;#[](){}";

// Whether a field holds one of kSplitting: a table look-up a byte (std::string_view's
// find_first_of calls memchr over the set for every byte).
bool needs_quotes(std::string_view f) {
  static constexpr auto kSplits = [] {
    std::array<bool, 256> t{};
    for (char c : kSplitting) t[static_cast<unsigned char>(c)] = true;
    return t;
  }();
  for (char c : f)
    if (kSplits[static_cast<unsigned char>(c)]) return true;
  return false;
}

// The first line end ('\r' or '\n') in s, or npos: two memchr scans of the whole text rather
// than one memchr a byte.
std::size_t find_line_end(std::string_view s) {
  const void* nl = std::memchr(s.data(), '\n', s.size());
  const std::size_t end = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - s.data()) : s.size();
  const void* cr = std::memchr(s.data(), '\r', end);
  if (cr) return static_cast<std::size_t>(static_cast<const char*>(cr) - s.data());
  return nl ? end : std::string_view::npos;
}

void put_quoted(Output& out, std::string_view f) {
  out.put('"');
  for (char c : f) {
    if (c == '"') out.put('"');
    out.put(c);
  }
  out.put('"');
}

// ---------------------------------------------------------------------------------------- text

class TextWriter final : public Writer {
 public:
  TextWriter(const OutputSpec& spec, Output& out) : spec_(spec), out_(out) {}

  void write(const OutRecord& r) override {
    // Passed-through fields as written, quoted where they hold a separator (or are empty), as
    // in CSV: "a, b" 180 0 0 reads back as the three numbers after one field.
    for (std::string_view f : r.fields) {
      if (f.empty() || needs_quotes(f))
        put_quoted(out_, f);
      else
        out_.put(f);
      out_.put(' ');
    }
    write_numbers(r, spec_, out_, ' ');
  }

 private:
  const OutputSpec& spec_;
  Output& out_;
};

// ----------------------------------------------------------------------------------------- csv

// RFC 4180 quotes a field with a comma, a quote or a line end; rotconv also quotes one with any
// other character its own reader would split at or skip (white space, ';', '#', brackets), so
// that its CSV reads back field for field.
void put_csv_field(Output& out, std::string_view f) {
  if (!needs_quotes(f))
    out.put(f);
  else
    put_quoted(out, f);
}

class CsvWriter final : public Writer {
 public:
  CsvWriter(const OutputSpec& spec, Output& out) : spec_(spec), out_(out) {}

  void set_field_names(std::vector<std::string> names, bool) override { field_names_ = std::move(names); }
  void continue_after_records() override { header_done_ = true; }

  void write(const OutRecord& r) override {
    if (!header_done_) header();
    bool first = true;
    for (std::string_view f : r.fields) {
      if (!first) out_.put(',');
      put_csv_field(out_, f);
      first = false;
    }
    if (!first) out_.put(',');
    write_numbers(r, spec_, out_, ',');
  }

  void finish() override {
    if (!header_done_) header();
  }

 private:
  void header() {
    header_done_ = true;
    if (!spec_.csv_header) return;
    std::vector<std::string> names = field_names_;
    if (spec_.index != IndexKind::None)
      names.emplace_back(!spec_.index_name.empty() ? spec_.index_name : spec_.index == IndexKind::U ? "u" : "t");
    for (const Column& c : spec_.columns) names.insert(names.end(), c.names.begin(), c.names.end());
    // Unique names: a repeated one gets _2, _3, ...
    std::unordered_set<std::string> used;
    bool first = true;
    for (std::string& n : names) {
      std::string name = n;
      for (int k = 2; used.count(name); ++k) name = n + "_" + std::to_string(k);
      used.insert(name);
      if (!first) out_.put(',');
      put_csv_field(out_, name);
      first = false;
    }
    out_.put('\n');
  }

  const OutputSpec& spec_;
  Output& out_;
  std::vector<std::string> field_names_;
  bool header_done_ = false;
};

// ---------------------------------------------------------------------------------------- json

// Writes s as a JSON string at p (room for 6 bytes a byte of s, and 2): RFC 8259's escapes,
// and \u00XX for the other control characters. The end.
char* json_string_at(char* p, std::string_view s) {
  static const char hex[] = "0123456789abcdef";
  *p++ = '"';
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != '"' && c != '\\') {
      *p++ = ch;
      continue;
    }
    *p++ = '\\';
    switch (c) {
      case '"':
      case '\\': *p++ = ch; break;
      case '\n': *p++ = 'n'; break;
      case '\t': *p++ = 't'; break;
      case '\r': *p++ = 'r'; break;
      default:
        *p++ = 'u';
        *p++ = '0';
        *p++ = '0';
        *p++ = hex[c >> 4];
        *p++ = hex[c & 15];
    }
  }
  *p++ = '"';
  return p;
}

}  // namespace

void put_json_string(Output& out, std::string_view s) {
  // Straight into the output's buffer, in pieces it has room for.
  constexpr std::size_t kPiece = 4096;
  if (s.size() <= kPiece) {
    out.commit(json_string_at(out.reserve(6 * s.size() + 2), s));
    return;
  }
  std::string text = json_string(s);
  out.put(text);
}

std::string json_string(std::string_view s) {
  std::string text(6 * s.size() + 2, '\0');
  text.resize(static_cast<std::size_t>(json_string_at(text.data(), s) - text.data()));
  return text;
}

void JsonRows::row() {
  out_.put(rows_++ == 0 ? "[{" : "},\n {");
  first_ = true;
}

void JsonRows::key(std::string_view k) {
  if (!first_) out_.put(", ");
  first_ = false;
  put_json_string(out_, k);
  out_.put(": ");
}

void JsonRows::string(std::string_view k, std::string_view value) {
  key(k);
  put_json_string(out_, value);
}

void JsonRows::number(std::string_view k, double value, const NumberFormat& format) {
  key(k);
  out_.commit(format_number(out_.reserve(kNumberRoom), value, format));
}

void JsonRows::integer(std::string_view k, long long value) {
  key(k);
  out_.put(std::to_string(value));
}

void JsonRows::strings(std::string_view k, std::span<const std::string> values) {
  key(k);
  out_.put('[');
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out_.put(", ");
    put_json_string(out_, values[i]);
  }
  out_.put(']');
}

void JsonRows::boolean(std::string_view k, bool value) {
  key(k);
  out_.put(value ? "true" : "false");
}

void JsonRows::finish() { out_.put(rows_ == 0 ? "[]\n" : "}]\n"); }

namespace {

// One member of a record object: the column it comes from, or for the Euler layout the
// sequences under it.
struct JsonEntry {
  std::size_t column;                                      // index into spec.columns
  std::vector<std::pair<std::string, std::size_t>> euler;  // "key": (as written), column index
};

class JsonWriter final : public Writer {
 public:
  JsonWriter(const OutputSpec& spec, Output& out, bool lines) : spec_(spec), out_(out), lines_(lines) {
    // Columns of the same key (quat and quat:xyzw; matrix and matrix:col) appear once; Euler
    // forms share "euler", each sequence once under it.
    for (std::size_t f = 0; f < spec_.columns.size(); ++f) {
      const Column& column = spec_.columns[f];
      if (column.angles) angles_ = true;
      auto same = std::find_if(entries_.begin(), entries_.end(),
                               [&](const JsonEntry& e) { return spec_.columns[e.column].key == column.key; });
      if (same == entries_.end()) {
        entries_.push_back({f, {}});
        same = entries_.end() - 1;
      }
      if (column.layout == core::Layout::Euler) {
        const std::string key = json_string(column.form.euler_key()) + ':';
        if (std::none_of(same->euler.begin(), same->euler.end(), [&](const auto& k) { return k.first == key; }))
          same->euler.emplace_back(key, f);
      }
    }
    auto add = [&](std::vector<Member>& to, Member::Kind kind, std::size_t entry, std::string_view key) {
      to.push_back({kind, entry, key, json_string(key) + ':'});
    };
    if (spec_.index != IndexKind::None) add(members_, Member::Index, 0, spec_.index == IndexKind::U ? "u" : "t");
    for (std::size_t e = 0; e < entries_.size(); ++e) add(members_, Member::Entry, e, spec_.columns[entries_[e].column].key);
    if (angles_) add(members_, Member::Units, 0, "units");
    units_ = json_string(unit_name(spec_.unit));
    for (const Member& m : members_) reserved_.emplace_back(m.key);
    add(with_fields_, Member::Fields, 0, "fields");
    with_fields_.insert(with_fields_.end(), members_.begin(), members_.end());
  }

  // A CSV header's names of the passed-through fields name their members (shared/CLI.md, "Paths
  // and JSON output"), unless one is empty, repeated, not UTF-8 or one of rotconv's own
  // members (those of this output, "fields", and any form's key, which rotconv's JSON input
  // would read as a rotation): then "fields", an array, as without a header.
  void set_field_names(std::vector<std::string> names, bool from_header) override {
    if (!from_header || names.empty()) return;
    std::unordered_set<std::string_view> seen;
    for (const std::string& n : names) {
      bool own = n == "fields" || n == "units" || n == "t" || n == "u" ||
                 std::find(reserved_.begin(), reserved_.end(), n) != reserved_.end();
      for (const core::FormDescriptor& d : core::form_table()) own = own || n == d.json_key;
      if (n.empty() || own || !is_valid_utf8(n) || !seen.insert(n).second) return;
    }
    for (const std::string& n : names) field_heads_.push_back(json_string(n) + ':');
  }

  void write(const OutRecord& r) override {
    // The array opens with the first record, so a run that stops on a usage error before any
    // record leaves standard output empty.
    if (!lines_) out_.put(count_ > 0 ? ",\n" : "[\n");
    ++count_;
    out_.put('{');
    first_ = true;
    // rotconv's members, in their order: "fields" (if the record has any), the index, each
    // entry, "units".
    const std::vector<Member>& members = r.fields.empty() ? members_ : with_fields_;
    if (r.members.empty()) {
      for (const Member& m : members) member(r, m);
    } else {
      // The input object's members in their places, those rotconv writes replaced (like jq's
      // `. + {...}`), then rotconv's others.
      written_.assign(members.size(), false);
      for (const JsonMember& carried : r.members) {
        std::size_t k = 0;
        while (k < members.size() && members[k].key != carried.key) ++k;
        if (k < members.size()) {
          if (!written_[k]) member(r, members[k]);
          written_[k] = true;
          continue;
        }
        if (!first_) out_.put(',');
        first_ = false;
        if (!lines_) {
          out_.put(carried.text);
          continue;
        }
        // One record a line: the line ends of a member written over several lines (outside
        // its strings, which cannot hold them) become spaces.
        std::string_view text = carried.text;
        for (std::size_t nl; (nl = find_line_end(text)) != std::string_view::npos;) {
          out_.put(text.substr(0, nl));
          out_.put(' ');
          text.remove_prefix(nl + 1);
        }
        out_.put(text);
      }
      for (std::size_t k = 0; k < members.size(); ++k)
        if (!written_[k]) member(r, members[k]);
    }
    out_.put('}');
    if (lines_) out_.put('\n');
  }

  void finish() override {
    if (!lines_) out_.put(count_ > 0 ? "\n]\n" : "[]\n");
  }
  void continue_after_records() override { count_ = 1; }

 private:
  struct Member {
    enum Kind { Fields, Index, Entry, Units } kind;
    std::size_t entry;
    std::string_view key;
    std::string head;  // "key": as written
  };

  void member(const OutRecord& r, const Member& m) {
    if (!first_) out_.put(',');
    first_ = false;
    if (m.kind == Member::Fields && r.fields.size() == field_heads_.size()) {
      // Named by the header: each field a member, a JSON number as written, other text a string.
      for (std::size_t i = 0; i < r.fields.size(); ++i) {
        if (i) out_.put(',');
        out_.put(field_heads_[i]);
        if (is_json_number(r.fields[i])) out_.put(r.fields[i]);
        else put_json_string(out_, r.fields[i]);
      }
      return;
    }
    out_.put(m.head);
    switch (m.kind) {
      case Member::Fields:
        out_.put('[');
        for (std::size_t i = 0; i < r.fields.size(); ++i) {
          if (i) out_.put(',');
          put_json_string(out_, r.fields[i]);
        }
        out_.put(']');
        return;
      case Member::Index:
        if (r.index_text.empty()) number(r.index);
        else out_.put(r.index_text);
        return;
      case Member::Units:
        out_.put(units_);
        return;
      case Member::Entry:
        break;
    }
    const JsonEntry& e = entries_[m.entry];
      const Column& column = spec_.columns[e.column];
      const double* v = r.numbers[e.column].v.data();
      switch (column.layout) {
        case core::Layout::Quaternion:
        case core::Layout::AxisAngle: {
          // An object of the form's members, as the form table's first JSON way names them
          // (plain names: no escaping).
          const core::JsonWay& way = column.form.descriptor().json_ways[0];
          out_.put('{');
          for (int k = 0; k < way.count; ++k) {
            const core::JsonMember& jm = way.members[static_cast<std::size_t>(k)];
            if (k) out_.put(',');
            out_.put('"');
            out_.put(std::string_view(jm.name));
            out_.put('"');
            out_.put(':');
            if (jm.count > 1) array(v + jm.first, jm.count);
            else number(v[jm.first]);
          }
          out_.put('}');
          break;
        }
        case core::Layout::Array:
          array(v, r.numbers[e.column].n);
          break;
        case core::Layout::Scalar:
          number(v[0]);
          break;
        case core::Layout::Matrix: {
          const int n = r.numbers[e.column].n == 9 ? 3 : 4;
          out_.put('[');
          for (int i = 0; i < n; ++i) {
            if (i) out_.put(',');
            double row[4];
            for (int j = 0; j < n; ++j) row[j] = column.form.column_major ? v[j * n + i] : v[i * n + j];
            array(row, n);
          }
          out_.put(']');
          break;
        }
        case core::Layout::Euler:
          out_.put('{');
          for (std::size_t k = 0; k < e.euler.size(); ++k) {
            if (k) out_.put(',');
            out_.put(e.euler[k].first);
            array(r.numbers[e.euler[k].second].v.data(), 3);
          }
          out_.put('}');
          break;
      }
  }

  void number(double v) {
    char* p = out_.reserve(kNumberRoom);
    out_.commit(format_number(p, v, spec_.number));
  }
  void array(const double* v, int n) {
    out_.put('[');
    for (int i = 0; i < n; ++i) {
      if (i) out_.put(',');
      number(v[i]);
    }
    out_.put(']');
  }

  const OutputSpec& spec_;
  Output& out_;
  bool lines_;
  bool first_ = true;
  std::vector<Member> members_;      // rotconv's members of a record without fields
  std::vector<Member> with_fields_;  // and of one with them
  std::vector<bool> written_;
  std::vector<std::string> reserved_;     // rotconv's members of this output, by key
  std::vector<std::string> field_heads_;  // "name": of each passed-through field (a header's)
  std::string units_;  // "deg" or "rad", as written
  bool angles_ = false;
  long count_ = 0;
  std::vector<JsonEntry> entries_;
};

// -------------------------------------------------------------------------------------- pretty

class PrettyWriter final : public Writer {
 public:
  PrettyWriter(const OutputSpec& spec, Output& out) : spec_(spec), out_(out) {}

  void continue_after_records() override { count_ = 1; }

  void write(const OutRecord& r) override {
    if (count_++ > 0) out_.put('\n');
    std::vector<std::pair<std::string, std::string>> rows;  // label, value
    struct EulerPair {
      std::size_t row;
      std::string cells[6];
      bool locked[2];
    };
    std::vector<EulerPair> pairs;
    bool split = false;
    if (!r.label.empty()) rows.emplace_back(std::string(r.label), "");
    if (!r.fields.empty()) {
      std::string v;
      for (std::string_view f : r.fields) {
        if (!v.empty()) v += "  ";
        v += f;
      }
      rows.emplace_back("fields", v);
    }
    if (spec_.index != IndexKind::None)
      rows.emplace_back(spec_.index == IndexKind::U ? "u" : "t", r.index_text.empty() ? num(r.index) : std::string(r.index_text));
    const std::string deg = std::string(" (") + unit_name(spec_.unit) + ")";
    const auto& columns = spec_.columns;
    for (std::size_t f = 0; f < columns.size(); ++f) {
      const Column& column = columns[f];
      const Form& form = column.form;
      const double* v = r.numbers[f].v.data();
      const int count = r.numbers[f].n;
      switch (column.layout) {
        case core::Layout::Quaternion:
          rows.emplace_back(form.name() + " (" + form.descriptor().by_name + ")", join(v, 4));  // quat (w x y z)
          break;
        case core::Layout::AxisAngle:
          rows.emplace_back(column.key, "axis " + join(v, 3) + "  angle " + num(v[3]) + " " + unit_name(spec_.unit));
          break;
        case core::Layout::Array:
        case core::Layout::Scalar:
          rows.emplace_back(!column.angles  ? column.key
                            : column.per.empty() ? column.key + deg
                                                 : column.key + " (" + unit_name(spec_.unit) + column.per + ")",
                            join(v, count));
          break;
        case core::Layout::Matrix: {
          const int n = count == 9 ? 3 : 4;
          std::vector<std::string> cells(static_cast<std::size_t>(n * n));
          std::size_t width = 0;
          for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
              auto& c = cells[static_cast<std::size_t>(i * n + j)];
              c = num(form.column_major ? v[j * n + i] : v[i * n + j]);
              width = std::max(width, c.size());
            }
          for (int i = 0; i < n; ++i) {
            std::string line;
            for (int j = 0; j < n; ++j) {
              const auto& c = cells[static_cast<std::size_t>(i * n + j)];
              if (j) line += "  ";
              line += std::string(width - c.size(), ' ') + c;
            }
            rows.emplace_back(i == 0 ? column.key : "", line);
          }
          break;
        }
        case core::Layout::Euler: {
          // An intrinsic sequence followed by the extrinsic one of the same letters shares a
          // row (the all-forms block lists them so).
          const Form* next = f + 1 < columns.size() && columns[f + 1].layout == core::Layout::Euler ? &columns[f + 1].form
                                                                                                     : nullptr;
          const bool pair = next && next->alias == core::EulerAlias::None && form.alias == core::EulerAlias::None &&
                            form.sequence.intrinsic && !next->sequence.intrinsic &&
                            next->sequence.axes == form.sequence.axes;
          const std::string label = form.name();
          if (pair) {
            if (pairs.empty() || pairs.back().row + 1 != rows.size())
              rows.emplace_back("euler" + deg, "intrinsic (rotating axes) | extrinsic (fixed axes)");
            EulerPair p;
            p.row = rows.size();
            for (int k = 0; k < 3; ++k) {
              p.cells[k] = num(v[k]);
              p.cells[3 + k] = num(r.numbers[f + 1].v[static_cast<std::size_t>(k)]);
            }
            p.locked[0] = r.numbers[f].gimbal_lock;
            p.locked[1] = r.numbers[f + 1].gimbal_lock;
            split = split || r.numbers[f].lock_split || r.numbers[f + 1].lock_split;
            pairs.push_back(p);
            std::string pair_label = "  ";
            pair_label.append(form.sequence.name()).append(" | ").append(next->sequence.name());
            rows.emplace_back(std::move(pair_label), "");
            ++f;
          } else {
            const bool unity = form.alias == core::EulerAlias::Unity, unreal = form.alias == core::EulerAlias::Unreal;
            const char* lock = !r.numbers[f].gimbal_lock ? ""
                               : r.numbers[f].lock_split ? (unity    ? "  (gimbal lock: z and y split to follow the last)"
                                                            : unreal ? "  (gimbal lock: yaw and roll split to follow the last)"
                                                                     : "  (gimbal lock: first and third split to follow the last)")
                               : unity  ? "  (gimbal lock: y 0)"
                               : unreal ? "  (gimbal lock: roll 0)"
                                        : "  (gimbal lock: third angle 0)";
            rows.emplace_back(label + deg, join(v, 3) + lock);
          }
          break;
        }
      }
    }
    // The paired Euler rows as a table: each column right-aligned, '*' after a set at gimbal
    // lock.
    if (!pairs.empty()) {
      std::size_t w[6] = {0, 0, 0, 0, 0, 0};
      bool any_lock = false;
      for (const auto& p : pairs)
        for (int k = 0; k < 6; ++k) w[k] = std::max(w[k], p.cells[k].size());
      for (const auto& p : pairs) {
        std::string line;
        for (int half = 0; half < 2; ++half) {
          if (half) line += " | ";
          for (int k = 0; k < 3; ++k) {
            const std::string& c = p.cells[half * 3 + k];
            line += std::string(w[half * 3 + k] - c.size() + (k ? 2 : 0), ' ') + c;
          }
          line += p.locked[half] ? " *" : "  ";
          any_lock = any_lock || p.locked[half];
        }
        while (!line.empty() && line.back() == ' ') line.pop_back();
        rows[p.row].second = line;
      }
      if (any_lock)
        rows.emplace_back("", split ? "* gimbal lock: the first and third angles split to follow the last record"
                                    : "* gimbal lock: the third angle is set to 0");
    }
    std::size_t width = 0;
    for (const auto& row : rows)
      if (!row.second.empty()) width = std::max(width, row.first.size());
    for (const auto& row : rows) {
      out_.put(row.first);
      if (!row.second.empty()) {
        out_.put(std::string(width + 2 - row.first.size(), ' '));
        out_.put(row.second);
      }
      out_.put('\n');
    }
  }

 private:
  std::string num(double v) const { return number_string(v, spec_.number); }
  std::string join(const double* v, int n) const {
    std::string s;
    for (int i = 0; i < n; ++i) {
      if (i) s += "  ";
      s += num(v[i]);
    }
    return s;
  }

  const OutputSpec& spec_;
  Output& out_;
  long count_ = 0;
};

}  // namespace

std::unique_ptr<Writer> make_writer(Format format, const OutputSpec& spec, Output& out) {
  switch (format) {
    case Format::Text: return std::make_unique<TextWriter>(spec, out);
    case Format::Pretty: return std::make_unique<PrettyWriter>(spec, out);
    case Format::Csv: return std::make_unique<CsvWriter>(spec, out);
    case Format::Json: return std::make_unique<JsonWriter>(spec, out, false);
    case Format::Jsonl: return std::make_unique<JsonWriter>(spec, out, true);
  }
  return nullptr;
}

Column Column::of(const core::Form& form) {
  const core::FormDescriptor& info = form.descriptor();
  Column c;
  c.layout = info.layout;
  c.key = info.json_key;
  c.names = form.column_names();
  c.angles = info.angles != 0;
  c.form = form;
  return c;
}

Column Column::value(core::Layout layout, std::string key, std::vector<std::string> names, bool angles,
                     std::string per) {
  Column c;
  c.layout = layout;
  c.key = std::move(key);
  c.names = std::move(names);
  c.angles = angles;
  c.per = std::move(per);
  return c;
}

}  // namespace rotconv::io
