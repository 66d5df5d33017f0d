#include "io/yaml_document.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <fmt/format.h>

#include "io/number.hpp"
#include "io/writer.hpp"

namespace rotconv::io {

YamlPlace YamlJson::place_of(std::size_t offset) const {
  auto it = std::upper_bound(marks.begin(), marks.end(), offset,
                             [](std::size_t o, const Mark& m) { return o < m.offset; });
  return it == marks.begin() ? YamlPlace{} : std::prev(it)->place;
}

namespace {

YamlPlace place(const YAML::Mark& m) {
  if (m.is_null()) return {};
  return {m.line + 1L, m.column + 1L};
}

bool digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// A plain scalar that the YAML 1.2 core schema reads as a finite number, in JSON's grammar
// ("+1" -> "1", ".5" -> "0.5", "1." -> "1.0", "007" -> "7"); empty if it is none.
std::string json_number(std::string_view s) {
  std::string sign;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    if (s[0] == '-') sign = "-";
    s.remove_prefix(1);
  }
  std::string_view mantissa = s, exponent;
  if (const std::size_t e = s.find_first_of("eE"); e != std::string_view::npos) {
    mantissa = s.substr(0, e);
    exponent = s.substr(e + 1);
    std::string_view ed = exponent;
    if (!ed.empty() && (ed[0] == '-' || ed[0] == '+')) ed.remove_prefix(1);
    if (!digits(ed)) return {};
  }
  const std::size_t dot = mantissa.find('.');
  std::string_view whole = mantissa.substr(0, dot), fraction;
  if (dot != std::string_view::npos) fraction = mantissa.substr(dot + 1);
  if (whole.empty() && fraction.empty()) return {};
  if ((!whole.empty() && !digits(whole)) || (!fraction.empty() && !digits(fraction))) return {};
  while (whole.size() > 1 && whole[0] == '0') whole.remove_prefix(1);
  // Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "." + std::string(...).
  std::string out = sign;
  out.append(whole.empty() ? std::string_view("0") : whole);
  if (dot != std::string_view::npos) {
    out.push_back('.');
    out.append(fraction.empty() ? std::string_view("0") : fraction);
  }
  if (s.find_first_of("eE") != std::string_view::npos) {
    out.push_back('e');
    out.append(exponent);
  }
  return out;
}

bool is_null(std::string_view s) { return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL"; }
bool is_true(std::string_view s) { return s == "true" || s == "True" || s == "TRUE"; }
bool is_false(std::string_view s) { return s == "false" || s == "False" || s == "FALSE"; }

// The JSON of a document, built as the parser's events come.
class ToJson final : public YAML::EventHandler {
 public:
  explicit ToJson(YamlJson& out) : out_(out) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override {
    if (key_expected()) return fail(m, "a mapping key that is empty");
    value(m, "null");
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override {
    fail(m, "an alias (*NAME): rotconv reads no aliases");
  }
  void OnScalar(const YAML::Mark& m, const std::string& tag, YAML::anchor_t, const std::string& v) override {
    // The text was UTF-8, but an escape may still make a byte that is not (yaml-cpp writes
    // "\N", U+0085, as the one byte 0x85).
    if (utf8_error_at(v) < v.size()) return fail(m, "a quoted scalar whose escapes make no valid UTF-8");
    if (key_expected()) {  // a mapping's key: its text, whatever it looks like
      start(m);
      out_.text += json_string(v);
      out_.text += ':';
      stack_.back().key_next = false;
      return;
    }
    if (tag == "?") {  // plain: resolved by the core schema
      if (is_null(v)) return value(m, "null");
      if (is_true(v)) return value(m, "true");
      if (is_false(v)) return value(m, "false");
      if (const std::string n = json_number(v); !n.empty()) return value(m, n);
    }
    value(m, json_string(v));
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    if (key_expected()) return fail(m, "a mapping key that is a sequence: keys must be names");
    value(m, "[");
    stack_.push_back({false, false, true});
  }
  void OnSequenceEnd() override { close(']'); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    if (key_expected()) return fail(m, "a mapping key that is a mapping: keys must be names");
    value(m, "{");
    stack_.push_back({true, true, true});
  }
  void OnMapEnd() override { close('}'); }

  bool failed() const { return failed_; }
  const YamlProblem& problem() const { return problem_; }

 private:
  struct Level {
    bool map;
    bool key_next;  // map: the next scalar is a key
    bool first;     // nothing written in it yet
  };

  bool key_expected() const { return !stack_.empty() && stack_.back().map && stack_.back().key_next; }

  // Before a key or a value: the comma after the one before, and its mark.
  void start(const YAML::Mark& m) {
    if (!stack_.empty()) {
      Level& l = stack_.back();
      if (!l.map || l.key_next) {
        if (!l.first) out_.text += ',';
        l.first = false;
      }
    }
    out_.marks.push_back({out_.text.size(), place(m)});
  }
  void value(const YAML::Mark& m, std::string_view text) {
    if (failed_) return;
    start(m);
    out_.text += text;
    out_.empty = false;
    if (!stack_.empty() && stack_.back().map) stack_.back().key_next = true;
  }
  void close(char c) {
    if (failed_ || stack_.empty()) return;
    out_.text += c;
    stack_.pop_back();
    if (!stack_.empty() && stack_.back().map) stack_.back().key_next = true;
  }
  void fail(const YAML::Mark& m, std::string message) {
    if (failed_) return;
    failed_ = true;
    problem_ = {std::move(message), place(m)};
  }

  YamlJson& out_;
  std::vector<Level> stack_;
  bool failed_ = false;
  YamlProblem problem_;
};

}  // namespace

bool yaml_to_json(std::string_view document, YamlJson& out, YamlProblem& problem) {
  out = YamlJson{};
  // Its text must be UTF-8 (as JSON input's) without control characters but tab and the line
  // ends (YAML's printable set; a NUL would also make yaml-cpp read the text as UTF-16 or
  // UTF-32): said at the byte, by line and column.
  const std::size_t broken = utf8_error_at(document);
  std::size_t bad = broken;
  for (std::size_t i = 0; i < broken; ++i) {
    const unsigned char c = static_cast<unsigned char>(document[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
      bad = i;
      break;
    }
  }
  if (bad < document.size()) {
    const std::string_view before = document.substr(0, bad);
    const std::size_t line_start = before.rfind('\n');
    const long line = 1 + static_cast<long>(std::count(before.begin(), before.end(), '\n'));
    const long column = static_cast<long>(line_start == std::string_view::npos ? bad + 1 : bad - line_start);
    const unsigned char c = static_cast<unsigned char>(document[bad]);
    problem = {bad == broken ? fmt::format("not valid UTF-8 (the byte 0x{:02X} here starts no well-formed character)", c)
                             : fmt::format("a control character (0x{:02X}): YAML text holds none but tab", c),
               {line, column}};
    return false;
  }
  std::istringstream in{std::string(document)};
  ToJson handler(out);
  try {
    YAML::Parser parser(in);
    parser.HandleNextDocument(handler);
    if (!handler.failed() && parser.HandleNextDocument(handler) && !handler.failed()) {
      problem = {"a second document in one (after a '...' line): start each with a '---' line", {}};
      return false;
    }
  } catch (const YAML::Exception& e) {
    problem = {e.msg, place(e.mark)};
    return false;
  }
  if (handler.failed()) {
    problem = handler.problem();
    return false;
  }
  return true;
}

namespace {

// "---" alone or followed by white space: the rest of the line after it (empty for none).
bool document_start(std::string_view line, std::string_view& rest) {
  if (!line.starts_with("---")) return false;
  if (line.size() > 3 && line[3] != ' ' && line[3] != '\t') return false;
  rest = line.substr(std::min<std::size_t>(line.size(), 4));
  return true;
}

bool document_end(std::string_view line) {
  if (!line.starts_with("...")) return false;
  return line.size() == 3 || line[3] == ' ' || line[3] == '\t';
}

}  // namespace

bool YamlDocuments::line(std::string_view text, long number, Document& done) {
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  std::string_view rest;
  if (document_start(text, rest)) {
    const bool had = started_;
    if (had) done = std::move(current_);
    current_ = Document{std::string(rest), number, rest.empty() ? 1 : 5};
    current_.text += '\n';
    started_ = true;
    ended_ = false;
    return had;
  }
  if (ended_) return false;
  if (document_end(text)) {
    ended_ = true;
    return false;
  }
  if (!started_) {
    current_ = Document{std::string(), number, 1};
    started_ = true;
  }
  current_.text.append(text);
  current_.text += '\n';
  return false;
}

bool YamlDocuments::finish(Document& done) {
  if (!started_) return false;
  done = std::move(current_);
  current_ = Document{};
  started_ = false;
  ended_ = false;
  return true;
}

}  // namespace rotconv::io
