// Text input as a RecordSource (io/text_source.hpp).
#include "io/text_source.hpp"

#include <cstring>

#include <fmt/format.h>

#include "io/number.hpp"

namespace rotconv::io {

namespace {

// The fields of a line with decimal commas: at its semicolons, else its tabs, else white space.
Delimiter decimal_comma_delimiter(std::string_view line) {
  if (line.find(';') != std::string_view::npos) return Delimiter::Semicolon;
  if (line.find('\t') != std::string_view::npos) return Delimiter::Tab;
  return Delimiter::Space;
}

// A field of a line with a semicolon or a tab that looks like a number with a decimal comma
// (-?[0-9]+,[0-9]+), or nothing.
std::string_view decimal_comma_seen(std::string_view line) {
  const char sep = line.find(';') != std::string_view::npos ? ';' : line.find('\t') != std::string_view::npos ? '\t' : 0;
  if (sep == 0) return {};
  for (std::size_t at = 0; at <= line.size();) {
    const std::size_t end = std::min(line.find(sep, at), line.size());
    const std::string_view f = trim_blanks(line.substr(at, end - at));
    const std::size_t comma = f.find(',');
    const std::string_view whole = f.substr(0, comma), rest = comma == std::string_view::npos ? "" : f.substr(comma + 1);
    const std::string_view digits = !whole.empty() && whole[0] == '-' ? whole.substr(1) : whole;
    auto all_digits = [](std::string_view s) {
      return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
    };
    if (comma != std::string_view::npos && all_digits(digits) && all_digits(rest)) return f;
    at = end + 1;
  }
  return {};
}

}  // namespace

bool decimal_comma_number(std::string_view f) {
  std::size_t i = 0;
  if (i < f.size() && (f[i] == '-' || f[i] == '+')) ++i;
  std::size_t digits = 0, commas = 0;
  for (; i < f.size(); ++i) {
    if (f[i] >= '0' && f[i] <= '9') ++digits;
    else if (f[i] == ',' && commas == 0) ++commas;
    else break;
  }
  if (digits == 0 || commas != 1) return false;
  if (i == f.size()) return true;
  if (f[i] != 'e' && f[i] != 'E') return false;
  ++i;
  if (i < f.size() && (f[i] == '-' || f[i] == '+')) ++i;
  if (i == f.size()) return false;
  for (; i < f.size(); ++i)
    if (f[i] < '0' || f[i] > '9') return false;
  return true;
}

RecordSource::Status TextSource::next(SourceRecord& record, SourceProblem& problem) {
  std::string_view line;
  for (;;) {
    at_ = lines_.line_number() + 1;
    if (!lines_.next(line)) return Status::End;
    const long number = at_ = lines_.line_number();
    if (!first_ && fast_ && !decimal_comma_) {
      const int taken = fast_(fast_context_, line, number);
      if (taken > 0) return Status::Taken;
      if (taken < 0) return Status::Halt;
    }
    if (LineTrouble t = line_trouble(line, number == 1); !t.what.empty()) {
      problem = {{number}, std::move(t.what), InputErrorKind::Encoding};
      return t.stop ? Status::Stop : Status::Bad;
    }
    if (number == 1 && first_) {
      // Excel's "sep=;" before the header: the delimiter, declared (unless --delimiter says).
      std::string error;
      if (const auto d = excel_separator(line, error)) {
        declared_ = *d;
        continue;
      }
      if (!error.empty()) {
        problem = {{number}, std::move(error), InputErrorKind::Syntax};
        return Status::Stop;
      }
    }
    auto tok = tokenize(line, fields_, scratch_, true, first_ ? Delimiter::Any : delimiter_);
    if (tok.ok && first_ && !fields_.empty()) {
      // The first line with fields says how every line is split (unless --delimiter or a
      // "sep=" line did).
      Delimiter d = configured_;
      if (d == Delimiter::Auto) d = declared_ ? *declared_ : decimal_comma_ ? decimal_comma_delimiter(line) : detect_delimiter(line);
      delimiter_ = d;
      if (d != Delimiter::Any) tok = tokenize(line, fields_, scratch_, true, d);
    }
    // The first line with fields and the first record after a header: decimal commas said.
    if (hint_pending_ && !decimal_comma_ && configured_ == Delimiter::Auto && tok.ok && !fields_.empty()) {
      const std::string_view seen = decimal_comma_seen(line);
      if (!seen.empty()) {
        std::string point(seen);
        point[point.find(',')] = '.';
        problem = {{number},
                   fmt::format("{} looks like a number with a decimal comma ({}), the line's fields separated by {}",
                               quote(seen), point, line.find(';') != std::string_view::npos ? "semicolons" : "tabs"),
                   InputErrorKind::DecimalComma};
        return Status::Stop;
      }
    }
    if (!tok.ok) {
      problem = {{number, tok.field}, "a quoted field has no closing quote", InputErrorKind::Syntax};
      return Status::Bad;
    }
    if (fields_.empty()) continue;
    if (decimal_comma_) {
      decimal_scratch_.clear();
      decimal_scratch_.reserve(line.size());  // string_views into it must not move
      for (Field& f : fields_) {
        if (f.quoted || f.text.find(',') == std::string_view::npos || !decimal_comma_number(f.text)) continue;
        const std::size_t at = decimal_scratch_.size();
        decimal_scratch_.append(f.text);
        decimal_scratch_[at + f.text.find(',')] = '.';
        f.text = std::string_view(decimal_scratch_.data() + at, f.text.size());
      }
    }
    record.fields = fields_.data();
    record.count = fields_.size();
    record.split = tok.count;
    record.line = number;
    record.json = nullptr;
    record.first = false;
    if (tok.count > fields_.size()) return Status::Record;  // more fields than tokenize keeps: the decoder says so
    if (first_) {
      first_ = false;
      bool header = true;
      for (const auto& f : fields_) header = header && !gives_number(f.text);
      if (header) return Status::Header;
      record.first = true;
    }
    hint_pending_ = false;
    return Status::Record;
  }
}

LineTrouble line_trouble(std::string_view line, bool first_of_input) {
  constexpr const char* kIconv = "rotconv reads UTF-8 (or ASCII): convert it first, e.g. iconv -f UTF-16 -t UTF-8";
  if (first_of_input && line.size() >= 2 &&
      (line.substr(0, 2) == "\xFF\xFE" || line.substr(0, 2) == "\xFE\xFF"))
    return {fmt::format("the input is UTF-16: it starts with the byte order mark {}, as PowerShell's > and Out-File "
                        "write; {}",
                        line[0] == '\xFF' ? "FF FE" : "FE FF", kIconv),
            true};
  if (std::memchr(line.data(), '\0', line.size())) {
    // UTF-16 text of ASCII characters: a NUL at every other byte, and only there.
    std::size_t nul[2] = {0, 0}, bytes[2] = {0, 0};
    for (std::size_t i = 0; i < line.size(); ++i) {
      ++bytes[i % 2];
      if (line[i] == '\0') ++nul[i % 2];
    }
    for (int parity = 0; parity < 2; ++parity)
      if (line.size() >= 2 && nul[parity] == bytes[parity] && nul[1 - parity] == 0)
        return {fmt::format("NUL bytes between the characters: the input looks like UTF-16 (as PowerShell's > "
                            "writes); {}",
                            kIconv),
                true};
    return {fmt::format("the line holds NUL bytes (binary data, not text), the first at byte {}",
                        static_cast<const char*>(std::memchr(line.data(), '\0', line.size())) - line.data() + 1),
            false};
  }
  // A carriage return with more of the line after it (outside quotes and comments): lines that
  // end in CR alone run together into one.
  for (std::size_t at = line.find('\r'); at != std::string_view::npos; at = line.find('\r', at + 1)) {
    bool quoted = false;
    for (std::size_t i = 0; i < at; ++i) {
      if (line[i] == '"') quoted = !quoted;
      if (line[i] == '#' && !quoted) return {};
    }
    if (quoted) continue;
    if (line.find_first_not_of("\r \t", at) == std::string_view::npos) break;
    return {"a carriage return (CR) inside the line: the input's lines seem to end in CR alone (as classic Mac OS "
            "and some exports write them), and rotconv's end in LF or CR LF; convert them first, e.g. tr '\\r' "
            "'\\n'",
            false};
  }
  return {};
}

std::optional<Delimiter> excel_separator(std::string_view line, std::string& error) {
  std::string_view t = line;
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  if (t.size() != 5 || t.substr(0, 4) != "sep=") return std::nullopt;
  switch (t[4]) {
    case ',': return Delimiter::Comma;
    case ';': return Delimiter::Semicolon;
    case '\t': return Delimiter::Tab;
    case ' ': return Delimiter::Space;
    default:
      error = fmt::format("{}: a delimiter declaration (as Excel writes) of a separator rotconv does not split at; "
                          "its fields are separated by commas, semicolons, tabs or spaces",
                          quote(line));
      return std::nullopt;
  }
}

std::unique_ptr<RecordSource> make_text_source(InputBuffer in, long lines_before, const SourceOptions& options) {
  auto source = std::make_unique<TextSource>(std::move(in), lines_before, options.delimiter);
  source->set_decimal_comma(options.decimal_comma);
  return source;
}

}  // namespace rotconv::io
