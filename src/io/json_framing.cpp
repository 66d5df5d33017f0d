// The framing of JSON input (io/json_input.hpp): the stream cut into records, by a scan of
// the bytes that knows strings and nesting and finds each record object's end (and, at its top
// level, where each member's text is), so that a record is held alone whatever the size of the
// array around it; the layout (JSON lines or not) and what is read after a bad record. Each
// record is then read by the walk (io/json_walk.hpp), following the plan (io/json_plan.hpp).
#include "io/json_input.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "io/number.hpp"
#include "io/json_plan.hpp"
#include "io/json_walk.hpp"

namespace rotconv::io {

using namespace json_detail;

namespace {

constexpr std::size_t kBlock = 1 << 18;

// A control character that JSON text never holds raw (a string writes it escaped); tabs and
// line ends are white space between values (simdjson tells of one inside a string).
constexpr bool stray_control(unsigned char ch) { return ch < 0x20 && ch != '\n' && ch != '\t' && ch != '\r'; }

// The bytes the scan of a record stops at.
constexpr auto kSpecial = [] {
  std::array<bool, 256> t{};
  for (unsigned char ch : std::string_view("\"\\{}[]:,\n")) t[ch] = true;
  for (unsigned ch = 0; ch < 0x20; ++ch)
    if (stray_control(static_cast<unsigned char>(ch))) t[ch] = true;
  return t;
}();

}  // namespace

TextPosition JsonRecord::position(std::size_t offset) const {
  TextPosition p = at;
  offset = std::min(offset, text.size());
  const std::string_view before = text.substr(0, offset);
  const std::size_t lines = static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  if (lines == 0) {
    p.column += static_cast<long>(offset);
  } else {
    p.line += static_cast<long>(lines);
    p.column = static_cast<long>(offset - before.rfind('\n'));
  }
  return p;
}

JsonRecordStream::JsonRecordStream(int fd, std::string_view prefix, JsonQuery query)
    : JsonRecordStream(
          [&] {
            InputBuffer in(fd, kBlock, kPadding);
            in.prefill(prefix);
            return in;
          }(),
          0, std::move(query)) {}

JsonRecordStream::JsonRecordStream(InputBuffer in, long lines_before, JsonQuery query)
    : in_(std::move(in)), query_(std::move(query)), walk_(std::make_unique<JsonWalk>(query_)) {
  in_.reserve_padding(kPadding);
  position_.line = lines_before + 1;
  started_ = in_.consumed() > 0;  // a byte order mark is only at the start
}

JsonRecordStream::~JsonRecordStream() = default;

bool JsonRecordStream::own_member(std::size_t slot) const { return walk_->own_member(slot); }

void JsonRecordStream::advance(std::size_t n) {
  // memrchr, not a loop a byte: most records hold no line end.
  const char* bytes = in_.data();
  const void* last_nl = n > 0 ? ::memrchr(bytes, '\n', n) : nullptr;
  if (!last_nl) {
    position_.column += static_cast<long>(n);
  } else {
    const std::size_t last = static_cast<std::size_t>(static_cast<const char*>(last_nl) - bytes);
    position_.line += static_cast<long>(std::count(bytes, bytes + last + 1, '\n'));
    position_.column = static_cast<long>(n - last);
  }
  in_.consume(n);
}

bool JsonRecordStream::skip_blanks() {
  for (;;) {
    if (in_.size() == 0 && !in_.fill()) return false;
    if (!started_) {
      if (in_.size() < 3 && !in_.eof() && in_.fill()) continue;
      started_ = true;
      if (in_.size() >= 3 && std::memcmp(in_.data(), "\xEF\xBB\xBF", 3) == 0) in_.consume(3);
      continue;
    }
    const char* p = in_.data();
    std::size_t n = 0;
    while (n < in_.size() && blank(p[n])) ++n;
    advance(n);
    if (in_.size() > 0) return true;
  }
}

bool JsonRecordStream::skip_line(JsonProblem& problem) {
  const TextPosition from = position_;
  std::size_t skipped = 0;
  for (;;) {
    const void* nl = std::memchr(in_.data(), '\n', in_.size());
    if (nl) {
      advance(static_cast<std::size_t>(static_cast<const char*>(nl) - in_.data()) + 1);
      return true;
    }
    // The column no longer matters: the line ends further on.
    skipped += in_.size();
    in_.consume(in_.size());
    if (skipped >= kMaxRecord) {
      problem = {from, "the rest of this line is longer than 1 GiB; not read", InputErrorKind::Limit};
      return false;
    }
    if (!in_.fill()) return true;
  }
}

std::string JsonRecordStream::found() const {
  const unsigned char ch = static_cast<unsigned char>(in_.data()[0]);
  if (ch >= 0x21 && ch < 0x7F) return fmt::format("'{}'", static_cast<char>(ch));
  return fmt::format("the byte 0x{:02X}", ch);
}

bool JsonRecordStream::next_line_starts_record(std::size_t i) {
  std::size_t j = i + 1;
  bool bracket = false;
  for (;;) {
    const char* s = in_.data();
    for (; j < in_.size(); ++j) {
      if (blank(s[j])) continue;
      if (s[j] == '[' && !bracket) {
        bracket = true;
        continue;
      }
      return s[j] == '{';
    }
    if (j >= kMaxRecord || !in_.fill()) return false;
  }
}

JsonRecordStream::Status JsonRecordStream::frame(std::size_t& length, JsonProblem& problem) {
  separators_.clear();
  closers_.assign(1, '}');  // what closes each open bracket, innermost last
  const TextPosition start = position_;
  const bool lines = layout_ == Layout::Lines;
  // At a line end inside the record, whether the next line starts a record instead: at every
  // line end in JSON lines, at the first of the first record (a pretty-printed object's first
  // line is its '{', and the next starts with a key).
  bool check_line_end = lines || (layout_ == Layout::Unknown && !in_array_);
  std::size_t i = 1, string_at = 0;
  bool in_string = false, escaped = false;
  // Where the byte at i is, for a message.
  auto at = [&](std::size_t offset) {
    JsonRecord r;
    r.text = std::string_view(in_.data(), offset);
    r.at = start;
    return r.position(offset);
  };
  for (;;) {
    const char* s = in_.data();
    std::size_t n = in_.size();
    for (; i < n; ++i) {
      if (escaped) {
        // The byte after a backslash, whatever it is ('"', '\\', 'u'...), but a line end or a
        // control character.
        escaped = false;
        if (s[i] != '\n' && !stray_control(static_cast<unsigned char>(s[i]))) continue;
      } else {
        // Most bytes are neither quotes, backslashes, brackets, separators, line ends nor
        // control characters.
        while (i < n && !kSpecial[static_cast<unsigned char>(s[i])]) ++i;
        if (i == n) break;
      }
      const char ch = s[i];
      const unsigned char byte = static_cast<unsigned char>(ch);
      if (stray_control(byte)) {
        // Never in JSON text (a string writes it escaped): a file of NUL bytes ends here.
        problem = {at(i), in_string ? fmt::format("a string holds the control character 0x{0:02X} unescaped (JSON "
                                                  "writes it \\u00{0:02x})",
                                                  byte)
                                    : fmt::format("the control character 0x{:02X} is not JSON", byte),
                   InputErrorKind::Encoding};
        length = i;
        return Status::Bad;
      }
      if (in_string) {
        if (ch == '\\') escaped = true;
        else if (ch == '"') in_string = false;
        else if (ch == '\n') {
          // JSON strings hold no raw line ends: the quote is missing.
          problem = {at(string_at), "a string has no closing quote before the line ends", InputErrorKind::Syntax};
          length = i;
          return Status::Bad;
        }
        continue;
      }
      switch (ch) {
        case '"':
          in_string = true;
          string_at = i;
          break;
        case '{':
        case '[':
          if (closers_.size() >= kMaxDepth) {
            problem = {at(i), fmt::format("nested more deeply than rotconv reads ({} levels)", kMaxDepth),
                       InputErrorKind::Limit};
            length = i;
            return Status::Bad;
          }
          closers_.push_back(ch == '{' ? '}' : ']');
          break;
        case '}':
        case ']':
          if (ch != closers_.back()) {
            problem = {at(i), fmt::format("expected '{}' to close the {}, found '{}'", closers_.back(),
                                          closers_.back() == '}' ? "object" : "array", ch),
                       InputErrorKind::Syntax};
            length = i;
            return Status::Bad;
          }
          closers_.pop_back();
          if (closers_.empty()) {
            length = i + 1;
            return Status::Record;
          }
          break;
        case ':':
        case ',':
          if (closers_.size() == 1 && query_.carry) separators_.push_back(i);
          break;
        case '\n':
          if (check_line_end) {
            const bool starts = next_line_starts_record(i);
            s = in_.data();  // it may have read more
            n = in_.size();
            if (starts) {
              // A record cut short (a truncated line of JSON lines): said here, not at the end
              // of the input, and the next line is read next.
              problem = {start,
                         "this object is not closed at the end of its line, and the next line starts a new record",
                         InputErrorKind::Framing};
              length = i;
              if (layout_ == Layout::Unknown) layout_ = Layout::Lines;  // records are lines
              return Status::Bad;
            }
            check_line_end = lines;
          }
          break;
        default:
          break;
      }
    }
    if (n >= kMaxRecord) {
      problem = {start, "a record longer than 1 GiB; not read", InputErrorKind::Limit};
      length = n;
      return lines ? Status::Bad : Status::Stop;
    }
    if (!in_.fill()) {
      if (in_.error() != 0) problem = {start, std::strerror(in_.error()), InputErrorKind::Read};
      else problem = {start, "this object is not closed: the input ends inside it", InputErrorKind::Framing};
      return Status::Stop;
    }
  }
}

void JsonRecordStream::value_ended(long first_line) {
  // JSON lines when the first value is one line and the next starts on a later one (next()).
  if (layout_ != Layout::Unknown) return;
  if (first_line == position_.line) one_line_ = first_line;
  else layout_ = Layout::Free;
}

JsonRecordStream::Status JsonRecordStream::array_error(JsonProblem& problem, std::string what) {
  problem = {position_, std::move(what), InputErrorKind::Framing};
  if (layout_ != Layout::Lines) return Status::Stop;  // no line to start again at
  in_array_ = after_element_ = after_comma_ = false;
  skip_pending_ = true;
  return Status::Bad;
}

JsonRecordStream::Status JsonRecordStream::next(JsonRecord& record, JsonProblem& problem) {
  if (skip_pending_) {
    skip_pending_ = false;
    if (!skip_line(problem)) return Status::Stop;
  }
  for (;;) {
    if (!skip_blanks()) {
      if (in_.error() != 0) return Status::End;
      if (in_array_) {
        problem = {array_at_, "this array is not closed: the input ends inside it", InputErrorKind::Framing};
        in_array_ = false;
        return Status::Stop;
      }
      return Status::End;
    }
    if (!in_array_ && layout_ == Layout::Unknown && one_line_ > 0)
      layout_ = position_.line > one_line_ ? Layout::Lines : Layout::Free;
    const char ch = in_.data()[0];
    if (in_array_) {
      if (after_element_) {
        if (ch != ',' && ch != ']')
          return array_error(problem,
                             fmt::format("expected ',' or ']' after a record of the array, found {}", found()));
        after_element_ = false;
        after_comma_ = ch == ',';  // a ',' wants another record
        advance(1);
        if (ch == ']') {
          in_array_ = false;
          value_ended(array_at_.line);
        }
        continue;
      }
      if (ch == ']' && !after_comma_) {  // [] or [ ]
        in_array_ = false;
        advance(1);
        value_ended(array_at_.line);
        continue;
      }
      if (ch != '{')
        return array_error(problem, fmt::format("expected an object (a record) {}, found {}",
                                                after_comma_ ? "after ','" : "in the array", found()));
      after_comma_ = false;
    } else if (ch == '[') {
      in_array_ = true;
      after_element_ = after_comma_ = false;
      array_at_ = position_;
      advance(1);
      continue;
    } else if (ch != '{') {
      // Said at once (a file of NUL bytes has no line end to wait for); in JSON lines the next
      // line is read next, otherwise there is no telling where a record starts again.
      problem = {position_, fmt::format("expected a JSON object (a record) or an array of them, found {}{}", found(),
                                        layout_ == Layout::Free ? "; reading stops here, as the input is not JSON lines"
                                                                : ""),
                 InputErrorKind::Framing};
      if (layout_ != Layout::Lines) return Status::Stop;
      skip_pending_ = true;
      return Status::Bad;
    }

    std::size_t length = 0;
    const Status framed = frame(length, problem);
    if (framed == Status::Stop) return framed;
    if (framed == Status::Bad) {
      if (in_array_ && layout_ != Layout::Lines) return Status::Stop;  // nothing to start again at
      in_array_ = after_element_ = after_comma_ = false;
      advance(length);  // to the bad byte: the next line is the next record's
      skip_pending_ = true;
      return Status::Bad;
    }
    if (in_array_) after_element_ = true;
    record.text = std::string_view(in_.data(), length);
    record.at = position_;
    JsonWalk& p = *walk_;
    const bool ok = p.read(in_.data(), length, in_.room(), record);
    if (ok && query_.carry) {
      // The top-level members' text, between the separators the scan found.
      record.members.clear();
      std::size_t from = 1, key = 0;
      bool value = false;
      for (std::size_t k = 0; k <= separators_.size(); ++k) {
        const std::size_t to = k < separators_.size() ? separators_[k] : length - 1;
        const bool colon = k < separators_.size() && record.text[to] == ':';
        if (!value && colon) {
          value = true;
          continue;
        }
        if (value && !colon) {
          if (key < p.root_members().size())
            record.members.push_back({p.root_members()[key], trim(record.text.substr(from, to - from))});
          ++key;
          from = to + 1;
          value = false;
        }
      }
    }
    advance(length);
    if (in_array_) {
      if (layout_ == Layout::Unknown && position_.line != array_at_.line) layout_ = Layout::Free;
    } else {
      value_ended(record.at.line);
    }
    if (!ok) {
      problem = {record.position(p.where()), p.what(), p.kind()};
      return Status::Bad;
    }
    return Status::Record;
  }
}

}  // namespace rotconv::io
