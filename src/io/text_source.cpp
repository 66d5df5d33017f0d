// Text input as a RecordSource (io/text_source.hpp).
#include "io/text_source.hpp"

#include <cstring>

#include <fmt/format.h>

#include "io/number.hpp"

namespace rotconv::io {

RecordSource::Status TextSource::next(SourceRecord& record, SourceProblem& problem) {
  std::string_view line;
  for (;;) {
    at_ = lines_.line_number() + 1;
    if (!lines_.next(line)) return Status::End;
    const long number = at_ = lines_.line_number();
    if (!first_ && fast_) {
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
      if (d == Delimiter::Auto) d = declared_ ? *declared_ : detect_delimiter(line);
      delimiter_ = d;
      if (d != Delimiter::Any) tok = tokenize(line, fields_, scratch_, true, d);
    }
    if (!tok.ok) {
      problem = {{number, tok.field}, "a quoted field has no closing quote", InputErrorKind::Syntax};
      return Status::Bad;
    }
    if (fields_.empty()) continue;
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
  return std::make_unique<TextSource>(std::move(in), lines_before, options.delimiter);
}

}  // namespace rotconv::io
