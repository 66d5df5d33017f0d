#include "io/json_input.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>
#include <simdjson.h>

#include "io/number.hpp"
#include "io/ros_stamp.hpp"

namespace rotconv::io {

namespace od = simdjson::ondemand;

namespace {

constexpr std::size_t kBlock = 1 << 18;
static_assert(JsonRecordStream::kPadding >= simdjson::SIMDJSON_PADDING);

bool blank(char ch) { return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r'; }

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

std::string_view trim(std::string_view s) {
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

// A name in a message, in double quotes: as a JSON key (or a --cols path) is written, with
// control characters and broken UTF-8 as \xNN (io::escaped), never raw.
std::string dq(std::string_view s) { return fmt::format("\"{}\"", escaped(s)); }

// "w x y z", "pose.orientation"
template <class Names>
std::string joined(const Names& names, const char* between) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += between;
    out += n;
  }
  return out;
}

// Names from the input or the command line, listed in a message (escaped as dq does).
template <class Names>
std::string listed(const Names& names, const char* between) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += between;
    out += escaped(n);
  }
  return out;
}

const char* type_name(od::json_type t) {
  switch (t) {
    case od::json_type::array: return "an array";
    case od::json_type::object: return "an object";
    case od::json_type::number: return "a number";
    case od::json_type::string: return "a string";
    case od::json_type::boolean: return "true or false";
    case od::json_type::null: return "null";
  }
  return "a value";
}

// What simdjson's error means, in the words of rotconv's messages.
std::string describe(simdjson::error_code e) {
  switch (e) {
    case simdjson::NUMBER_ERROR: return "not a valid JSON number";
    case simdjson::STRING_ERROR: return "not a valid JSON string (a bad escape or control character)";
    case simdjson::UNCLOSED_STRING: return "a string has no closing quote";
    case simdjson::UTF8_ERROR: return "not valid UTF-8";
    case simdjson::T_ATOM_ERROR: case simdjson::F_ATOM_ERROR: case simdjson::N_ATOM_ERROR:
      return "not a JSON value (true, false and null are the only words JSON has)";
    case simdjson::INCORRECT_TYPE: return "not a JSON value";
    case simdjson::TAPE_ERROR:
      return "not valid JSON: a ',' or ':' is missing or out of place, or a bracket does not match";
    case simdjson::DEPTH_ERROR: return "nested more deeply than rotconv reads (1024 levels)";
    default: return fmt::format("not valid JSON ({})", simdjson::error_message(e));
  }
}

// The kind of problem simdjson's error is.
InputErrorKind kind_of(simdjson::error_code e) {
  switch (e) {
    case simdjson::NUMBER_ERROR: return InputErrorKind::Number;
    case simdjson::UTF8_ERROR: return InputErrorKind::Encoding;
    case simdjson::DEPTH_ERROR: return InputErrorKind::Limit;
    default: return InputErrorKind::Syntax;  // a bad string, a word, a ',' or ':' out of place, ...
  }
}

// The offset of the first byte of `s` that is not part of a well-formed UTF-8 character
// (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF), or s.size().
std::size_t invalid_utf8_at(std::string_view s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = p[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    int more = 0;
    unsigned char low = 0x80, high = 0xBF;  // the second byte's range
    if (c >= 0xC2 && c <= 0xDF) more = 1;
    else if (c == 0xE0) more = 2, low = 0xA0;
    else if (c == 0xED) more = 2, high = 0x9F;
    else if (c >= 0xE1 && c <= 0xEF) more = 2;
    else if (c == 0xF0) more = 3, low = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) more = 3;
    else if (c == 0xF4) more = 3, high = 0x8F;
    else return i;
    for (int k = 1; k <= more; ++k) {
      if (i + static_cast<std::size_t>(k) >= n) return i;
      const unsigned char d = p[i + static_cast<std::size_t>(k)];
      if (k == 1 ? (d < low || d > high) : (d < 0x80 || d > 0xBF)) return i;
    }
    i += static_cast<std::size_t>(more) + 1;
  }
  return n;
}

// The offset of the first byte below 0x20 inside a string of the JSON text `s`, or s.size().
std::size_t control_in_string_at(std::string_view s) {
  bool in_string = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    if (!in_string) {
      in_string = ch == '"';
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      return i;
    } else if (ch == '\\') {
      ++i;
    } else if (ch == '"') {
      in_string = false;
    }
  }
  return s.size();
}

}  // namespace

bool is_json_number(std::string_view t) {
  const char* p = t.data();
  const char* const end = p + t.size();
  const auto digit = [&] { return p < end && static_cast<unsigned char>(*p - '0') < 10; };
  if (p < end && *p == '-') ++p;
  if (!digit()) return false;
  if (*p++ == '0') {
    if (digit()) return false;  // no leading zeros
  } else {
    while (digit()) ++p;
  }
  if (p < end && *p == '.') {
    ++p;
    if (!digit()) return false;
    while (digit()) ++p;
  }
  if (p < end && (*p == 'e' || *p == 'E')) {
    ++p;
    if (p < end && (*p == '+' || *p == '-')) ++p;
    if (!digit()) return false;
    while (digit()) ++p;
  }
  return p == end;
}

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

// ---------------------------------------------------------------------------------------------
// The plan of a record's walk, made once from the query: a tree of the members of interest.

namespace {

// A bare member of a slot's object: a number, or an array of `count` numbers, going to the
// form's numbers from `first` on.
struct BareMember {
  std::string name;
  int count = 1;
  bool array = false;
  int first = 0;
  std::string shown = {};  // the name in quotes, for messages
};

// One way of writing a slot with bare members (w x y z; roll pitch yaw; "SEQ": [..]; ...).
struct Alternative {
  std::vector<BareMember> members;
  bool at_root = true;  // also at the record's root (not only at a path given)
  std::string names() const {
    std::vector<std::string> n;
    for (const auto& m : members) n.push_back(m.name);
    return joined(n, " ");
  }
};

struct SlotPlan {
  JsonSlot slot;
  std::string key;  // the form's own member ("quat", "euler", ...; "vector"); empty: none
  std::string shown_key;  // in quotes
  std::vector<Alternative> alternatives;
  int size = 0;
  bool matrix = false;  // rows of n (n * n numbers)
  int rows = 0;
  bool flatten = false;  // Numbers: nested arrays read in order
};

struct Capture {
  enum class Kind { None, Target, FormValue, Bare, Extra, Units } kind = Kind::None;
  int slot = 0;
  int alternative = 0;
  int member = 0;
};

struct Node {
  std::string key;
  std::vector<Node> children;
  Capture capture;
  Node* child(std::string_view k) {
    for (auto& c : children)
      if (c.key == k) return &c;
    return nullptr;
  }
};

SlotPlan plan_slot(const JsonSlot& s) {
  SlotPlan p;
  p.slot = s;
  auto number = [](std::string name, int first) { return BareMember{std::move(name), 1, false, first}; };
  switch (s.kind) {
    case JsonSlot::Kind::Vector:
      p.key = "vector";
      p.size = 3;
      p.alternatives.push_back({{number("x", 0), number("y", 1), number("z", 2)}, false});
      break;
    case JsonSlot::Kind::Numbers:
      p.size = s.count;
      p.flatten = true;
      break;
    case JsonSlot::Kind::Rotation: {
      // The form's member and its ways with bare members, from the form table.
      const core::Form& f = s.form;
      const core::FormDescriptor& d = f.descriptor();
      p.key = d.json_key;
      p.size = f.size();
      for (int w = 0; w < d.json_way_count; ++w) {
        Alternative a{{}, true};
        for (int m = 0; m < d.json_ways[w].count; ++m) {
          const core::JsonMember& jm = d.json_ways[w].members[m];
          a.members.push_back({jm.name ? jm.name : f.euler_key(), jm.count, jm.count > 1, jm.first});
        }
        p.alternatives.push_back(std::move(a));
      }
      p.matrix = d.layout == core::Layout::Matrix;
      while (p.matrix && p.rows * p.rows < p.size) ++p.rows;  // rows of rows: 3 or 4
      break;
    }
  }
  for (auto& a : p.alternatives)
    for (auto& m : a.members) m.shown = dq(m.name);
  p.shown_key = dq(p.key);
  return p;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The walk of one record.

struct JsonRecordStream::Parser {
  od::parser parser;
  std::vector<SlotPlan> slots;
  Node root;
  bool carry = false;
  std::string extra_option;
  std::string extra_spelled;
  bool extra_default = false;

  // Per record.
  struct SlotState {
    std::vector<std::string_view> numbers;
    std::vector<std::size_t> offsets;
    bool from_key = false;       // read from the form's own member (then bare members beside it are not)
    bool reading_key = false;    // reading that member now
    std::size_t key_offset = 0;
    std::vector<std::vector<bool>> seen;  // [alternative][member]
    bool target = false;         // the path given was found
    std::size_t target_offset = 0;
    std::vector<std::string_view> target_members;  // the members the target has (for messages)
  };
  std::vector<SlotState> state;
  std::string_view extra_text;
  std::size_t extra_offset = 0;
  bool extra_seen = false;
  bool stamps = false;       // the extra (the time) may be a ROS stamp
  bool extra_stamp = false;  // it was: extra_text is stamp_text
  std::string stamp_text;
  std::optional<core::AngleUnit> unit;
  const char* base = nullptr;   // the record's first byte
  std::size_t length = 0;       // and its length
  od::document* doc = nullptr;  // the record's, while it is read
  std::size_t last = 0;         // the offset of the value last looked at (for simdjson's errors)
  std::string what;             // the problem, if the walk failed
  std::size_t where = 0;
  InputErrorKind kind = InputErrorKind::Record;
  // Keys as simdjson unescaped them (valid until the next record).
  std::vector<std::string_view> root_members;  // what the record has (for messages, and the carry)
  std::vector<std::string_view> key_members;   // what the form's own member has (for messages)

  std::size_t offset(std::string_view token) const { return static_cast<std::size_t>(token.data() - base); }

  bool fail(std::size_t at, std::string message, InputErrorKind k = InputErrorKind::Record) {
    if (what.empty()) {
      what = std::move(message);
      where = at;
      kind = k;
    }
    return false;
  }
  bool fail(simdjson::error_code e) {
    // simdjson checks the whole record's UTF-8 and its strings' bytes first, without saying
    // where: the place is the first bad byte's.
    if (e == simdjson::UTF8_ERROR) {
      const std::size_t bad = invalid_utf8_at(std::string_view(base, length));
      if (bad < length)
        return fail(bad, fmt::format("not valid UTF-8 (the byte 0x{:02X} here starts no well-formed character)",
                                     static_cast<unsigned char>(base[bad])),
                    InputErrorKind::Encoding);
    }
    if (e == simdjson::UNESCAPED_CHARS) {
      const std::size_t bad = control_in_string_at(std::string_view(base, length));
      if (bad < length)
        return fail(bad, fmt::format("a string holds the control character 0x{0:02X} unescaped (JSON writes it "
                                     "\\u00{0:02x})",
                                     static_cast<unsigned char>(base[bad])),
                    InputErrorKind::Encoding);
    }
    // A misplaced ',' or ':' or bracket: where simdjson stopped (else the value last looked at).
    std::size_t at = last;
    const char* stopped = nullptr;
    if (e == simdjson::TAPE_ERROR && doc && !doc->current_location().get(stopped) && stopped >= base &&
        stopped < base + length) {
      at = static_cast<std::size_t>(stopped - base);
      // There a word that is no JSON value (+1, .5, NaN, 'a'), or a value where a ',' or ':'
      // is due (which the message below says).
      std::size_t end = at;
      while (end < length && std::string_view(" \t\r\n,:[]{}\"").find(base[end]) == std::string_view::npos) ++end;
      const std::string_view word(base + at, end - at);
      if (!word.empty() && !is_json_number(word) && word != "true" && word != "false" && word != "null")
        return fail(at, word.find('\'') == std::string_view::npos
                            ? fmt::format("{} is not a JSON value", quote(word))
                            : fmt::format("{} is not a JSON value", escaped(word.substr(0, 50))),
                    InputErrorKind::Syntax);
    }
    return fail(at, describe(e), kind_of(e));
  }

  // A number: its text as written (a JSON number), or a message naming `name`.
  // What a number is called in messages ("w", "quat" element 2, "matrix" row 1 element 3),
  // made only for a message.
  struct Name {
    const std::string& base;
    int element = 0, row = 0;
    std::string str() const {
      if (row > 0) return fmt::format("{} row {} element {}", base, row, element);
      if (element > 0) return fmt::format("{} element {}", base, element);
      return base;
    }
  };

  bool number(od::value& v, const Name& name, std::string_view& text, std::size_t& at) {
    const std::string_view token = v.raw_json_token();
    at = offset(token);
    last = at;
    od::json_type t;
    if (auto e = v.type().get(t)) return fail(e);
    if (t != od::json_type::number)
      return fail(at, fmt::format("{} must be a number, found {}", name.str(), type_name(t)));
    text = trim(token);
    if (!is_json_number(text)) return fail(at, fmt::format("{}: {} is not a valid JSON number", name.str(), quote(text)), InputErrorKind::Number);
    return true;
  }

  // Every value below v, for its validity alone.
  bool validate(od::value& v) {
    last = offset(v.raw_json_token());
    od::json_type t;
    if (auto e = v.type().get(t)) return fail(e);
    switch (t) {
      case od::json_type::object: {
        od::object o;
        if (auto e = v.get_object().get(o)) return fail(e);
        for (auto field : o) {
          std::string_view key;
          if (auto e = field.unescaped_key().get(key)) return fail(e);
          od::value x;
          if (auto e = field.value().get(x)) return fail(e);
          if (!validate(x)) return false;
        }
        return true;
      }
      case od::json_type::array: {
        od::array a;
        if (auto e = v.get_array().get(a)) return fail(e);
        for (auto element : a) {
          od::value x;
          if (auto e = element.get(x)) return fail(e);
          if (!validate(x)) return false;
        }
        return true;
      }
      case od::json_type::number: {
        const std::string_view text = trim(v.raw_json_token());
        if (!is_json_number(text)) return fail(last, fmt::format("{} is not a valid JSON number", quote(text)), InputErrorKind::Number);
        return true;
      }
      case od::json_type::string: {
        std::string_view s;
        if (auto e = v.get_string().get(s)) return fail(e);
        return true;
      }
      case od::json_type::boolean: {
        bool b;
        if (v.get_bool().get(b)) return fail(simdjson::T_ATOM_ERROR);  // "tru", "f"
        return true;
      }
      case od::json_type::null: {
        bool b = false;
        if (auto e = v.is_null().get(b); e || !b) return fail(last, describe(simdjson::N_ATOM_ERROR), InputErrorKind::Syntax);
        return true;
      }
    }
    return true;
  }

  // An array of numbers into slot s's numbers from `first` on: exactly `count` of them (any
  // count with `flatten`, nested arrays read in order: the count is checked by the caller).
  bool numbers_array(od::value& v, const std::string& name, int s, int first, int count, int& filled,
                     bool flatten) {
    const std::size_t at = offset(v.raw_json_token());
    od::array a;
    if (auto e = v.get_array().get(a)) return fail(e);
    int n = 0;
    for (auto element : a) {
      od::value x;
      if (auto e = element.get(x)) return fail(e);
      od::json_type t;
      if (auto e = x.type().get(t)) return fail(e);
      if (flatten && t == od::json_type::array) {
        int inner = 0;
        if (!numbers_array(x, name, s, first + n, count - n, inner, true)) return false;
        n += inner;
        continue;
      }
      std::string_view text;
      std::size_t number_at = 0;
      if (!number(x, Name{name, n + 1}, text, number_at)) return false;
      if (n < count) {
        state[s].numbers[first + n] = text;
        state[s].offsets[first + n] = number_at;
      }
      ++n;
    }
    filled = n;
    if (!flatten && n != count)
      return fail(at, fmt::format("{} needs {} number{}, found {}", name, count, count == 1 ? "" : "s", n));
    return true;
  }

  // The form's numbers as one array: flat in the form's order (its storage order for
  // matrices), or a matrix's rows.
  bool form_array(od::value& v, const std::string& name, int s) {
    const SlotPlan& p = slots[s];
    const std::size_t at = offset(v.raw_json_token());
    if (p.matrix) {
      // Rows if the first element is an array.
      od::array a;
      if (auto e = v.get_array().get(a)) return fail(e);
      int row = 0;
      bool rows = false, flat = false;
      int n = 0;
      for (auto element : a) {
        od::value x;
        if (auto e = element.get(x)) return fail(e);
        od::json_type t;
        if (auto e = x.type().get(t)) return fail(e);
        if (t == od::json_type::array) {
          if (flat) return fail(offset(x.raw_json_token()), fmt::format("{} mixes numbers and rows", name));
          rows = true;
          if (row >= p.rows)
            return fail(at, fmt::format("{} needs {} rows of {} numbers, found more rows", name, p.rows, p.rows));
          od::array r;
          if (auto e = x.get_array().get(r)) return fail(e);
          const std::size_t row_at = offset(x.raw_json_token());
          int col = 0;
          for (auto cell : r) {
            od::value y;
            if (auto e = cell.get(y)) return fail(e);
            std::string_view text;
            std::size_t number_at = 0;
            if (!number(y, Name{name, col + 1, row + 1}, text, number_at)) return false;
            if (col < p.rows) {
              const int index = p.slot.form.column_major ? col * p.rows + row : row * p.rows + col;
              state[s].numbers[index] = text;
              state[s].offsets[index] = number_at;
            }
            ++col;
          }
          if (col != p.rows)
            return fail(row_at, fmt::format("{} row {} needs {} numbers, found {}", name, row + 1, p.rows, col));
          ++row;
        } else {
          if (rows) return fail(offset(x.raw_json_token()), fmt::format("{} mixes rows and numbers", name));
          flat = true;
          std::string_view text;
          std::size_t number_at = 0;
          if (!number(x, Name{name, n + 1}, text, number_at)) return false;
          if (n < p.size) {
            state[s].numbers[n] = text;
            state[s].offsets[n] = number_at;
          }
          ++n;
        }
      }
      if (rows && row != p.rows)
        return fail(at, fmt::format("{} needs {} rows of {} numbers, found {} row{}", name, p.rows, p.rows, row,
                                    row == 1 ? "" : "s"));
      if (!rows && n != p.size)
        return fail(at, fmt::format("{} needs {} numbers (or {} rows of {}), found {}", name, p.size, p.rows, p.rows, n));
      return true;
    }
    int filled = 0;
    if (!numbers_array(v, name, s, 0, p.size, filled, p.flatten)) return false;
    if (p.flatten && filled != p.size)
      return fail(at, fmt::format("{} needs {} number{}, found {}", name, p.size, p.size == 1 ? "" : "s", filled));
    return true;
  }

  // A bare member of slot s.
  bool bare(od::value& v, int s, int alternative, int member, std::size_t key_at) {
    const BareMember& m = slots[s].alternatives[alternative].members[member];
    SlotState& st = state[s];
    if (st.from_key && !st.reading_key) return validate(v);  // the form's own member was read
    std::vector<bool>::reference seen = st.seen[alternative][member];
    if (seen) return fail(key_at, fmt::format("member {} appears twice", dq(m.name)));
    seen = true;
    if (m.array) {
      int filled = 0;
      return numbers_array(v, m.shown, s, m.first, m.count, filled, false);
    }
    return number(v, Name{m.shown}, state[s].numbers[m.first], state[s].offsets[m.first]);
  }

  // The place of the key of the member whose value is v: back from the value over blanks, ':'
  // and the key's text.
  std::size_t key_offset(od::value& v) const {
    std::size_t key_at = offset(v.raw_json_token());
    while (key_at > 0 && base[key_at - 1] != '"') --key_at;
    if (key_at > 0) --key_at;
    while (key_at > 0 && base[key_at - 1] != '"') --key_at;
    if (key_at > 0) --key_at;
    return key_at;
  }

  // The time as a ROS stamp object (io/ros_stamp) at `at`: its exact seconds into stamp_text.
  bool stamp(od::value& v, std::size_t at) {
    od::object o;
    if (auto e = v.get_object().get(o)) return fail(e);
    RosStampReader reader;
    std::string problem;
    for (auto field : o) {
      std::string_view key;
      if (auto e = field.unescaped_key().get(key)) return fail(e);
      od::value x;
      if (auto e = field.value().get(x)) return fail(e);
      const std::size_t key_at = key_offset(x);
      std::string_view text;
      std::size_t number_at = 0;
      if (RosStampReader::is_stamp_member(key) && !number(x, Name{dq(key)}, text, number_at)) return false;
      switch (reader.member(key, text, problem)) {
        case RosStampReader::Fault::None: break;
        case RosStampReader::Fault::Name: return fail(key_at, problem);
        case RosStampReader::Fault::Value: return fail(number_at, problem);
      }
    }
    if (!reader.finish(stamp_text, problem)) return fail(at, problem);
    extra_text = stamp_text;
    extra_offset = at;
    extra_stamp = true;
    return true;
  }

  // The members of an object (the record, or an object on a path), those of interest by `node`.
  bool object(od::value& v, Node& node, std::vector<std::string_view>* members) {
    od::object o;
    if (auto e = v.get_object().get(o)) return fail(e);
    return object(o, node, members);
  }
  bool object(od::object& o, Node& node, std::vector<std::string_view>* members) {
    std::uint64_t seen = 0;  // of the node's children (a few: the members of a form, a path's step)
    for (auto field : o) {
      std::string_view key;
      if (auto e = field.unescaped_key().get(key)) return fail(e);
      od::value x;
      if (auto e = field.value().get(x)) return fail(e);
      if (members) members->emplace_back(key);
      Node* child = nullptr;
      for (std::size_t k = 0; k < node.children.size(); ++k)
        if (node.children[k].key == key) {
          const std::size_t key_at = key_offset(x);
          const std::uint64_t bit = std::uint64_t{1} << (k & 63);
          if ((seen & bit) && node.children[k].capture.kind != Capture::Kind::Bare)
            return fail(key_at, fmt::format("member {} appears twice", dq(key)));
          seen |= bit;
          child = &node.children[k];
          if (!visit(x, *child, key_at)) return false;
          break;
        }
      if (!child && !validate(x)) return false;
    }
    return true;
  }

  // A value of interest.
  bool visit(od::value& v, Node& node, std::size_t key_at) {
    const Capture& c = node.capture;
    const std::size_t at = offset(v.raw_json_token());
    last = at;
    od::json_type t;
    if (auto e = v.type().get(t)) return fail(e);
    switch (c.kind) {
      case Capture::Kind::None:  // on the way along a path
        if (t != od::json_type::object)
          return fail(at, fmt::format("{} is {}, where an object is expected (on a path {} gives)", dq(node.key),
                                      type_name(t), paths_through(node)));
        return object(v, node, nullptr);
      case Capture::Kind::Target: {
        SlotState& st = state[c.slot];
        st.target = true;
        st.target_offset = at;
        const std::string name = dq(slots[c.slot].slot.spelled);
        if (t == od::json_type::array) {
          st.from_key = true;
          return form_array(v, name, c.slot);
        }
        if (t != od::json_type::object || slots[c.slot].slot.kind == JsonSlot::Kind::Numbers)
          return fail(at, fmt::format("{} is {}, where {} is expected", name, type_name(t),
                                      slots[c.slot].slot.kind == JsonSlot::Kind::Numbers ? "an array of numbers"
                                                                                        : "an object or an array"));
        return object(v, target_node(c.slot, true), &st.target_members);
      }
      case Capture::Kind::FormValue: {
        SlotState& st = state[c.slot];
        if (st.from_key) return fail(key_at, fmt::format("member {} appears twice", dq(slots[c.slot].key)));
        st.key_offset = at;
        const std::string& name = slots[c.slot].shown_key;
        // Bare members before it do not count.
        for (auto& a : st.seen) std::fill(a.begin(), a.end(), false);
        if (t == od::json_type::array) {
          st.from_key = true;
          return form_array(v, name, c.slot);
        }
        if (t == od::json_type::object && !slots[c.slot].alternatives.empty()) {
          key_members.clear();
          st.reading_key = true;
          const bool ok = object(v, target_node(c.slot, false), &key_members);
          st.reading_key = false;
          st.from_key = true;
          return ok && complete(c.slot, name, at, key_members, false, false);
        }
        return fail(at, fmt::format("{} is {}, where {} is expected", name, type_name(t),
                                    slots[c.slot].alternatives.empty() ? "an array" : "an object or an array"));
      }
      case Capture::Kind::Bare:
        return bare(v, c.slot, c.alternative, c.member, key_at);
      case Capture::Kind::Extra: {
        if (extra_seen) return fail(key_at, fmt::format("member {} appears twice", dq(node.key)));
        extra_seen = true;
        const std::string name = dq(node.key);
        if (stamps && t == od::json_type::object) return stamp(v, at);
        if (stamps && t != od::json_type::number)
          return fail(at, fmt::format("{} must be a number or a ROS stamp ({{\"sec\": S, \"nanosec\": N}}), found {}",
                                      name, type_name(t)));
        return number(v, Name{name}, extra_text, extra_offset);
      }
      case Capture::Kind::Units: {
        if (unit) return fail(key_at, "member \"units\" appears twice");
        std::string_view s;
        if (t != od::json_type::string || v.get_string().get(s))
          return fail(at, fmt::format("\"units\" must be \"deg\" or \"rad\", found {}", type_name(t)));
        if (s == "deg" || s == "degrees") unit = core::AngleUnit::Degrees;
        else if (s == "rad" || s == "radians") unit = core::AngleUnit::Radians;
        else return fail(at, fmt::format("\"units\" must be \"deg\" or \"rad\", found {}", dq(s)));
        return true;
      }
    }
    return true;
  }

  std::string paths_through(const Node& node) const {
    std::vector<std::string> names;
    for (const auto& p : slots)
      if (!p.slot.spelled.empty() && std::find(p.slot.path.begin(), p.slot.path.end(), node.key) != p.slot.path.end())
        names.push_back(p.slot.spelled);
    if (names.empty()) names.push_back(extra_spelled);
    return listed(names, ", ");
  }

  // The members a slot's object is read by: its bare members, and (at a path given) its form's
  // own member.
  std::vector<std::vector<Node>> targets_with_key, targets_bare;
  Node& target_node(int s, bool with_key) { return (with_key ? targets_with_key : targets_bare)[s].front(); }

  // After the object of slot s (named `name`, at `at`) was read: one of its ways complete.
  bool complete(int s, const std::string& name, std::size_t at, const std::vector<std::string_view>& has, bool at_root,
                bool with_key) {
    SlotState& st = state[s];
    const SlotPlan& p = slots[s];
    int best = -1, best_count = 0;
    for (std::size_t a = 0; a < p.alternatives.size(); ++a) {
      if (at_root && !p.alternatives[a].at_root) continue;
      const auto& seen = st.seen[a];
      const int count = static_cast<int>(std::count(seen.begin(), seen.end(), true));
      if (count == static_cast<int>(seen.size())) return true;
      if (count > best_count) {
        best = static_cast<int>(a);
        best_count = count;
      }
    }
    // A way of writing the slot: `a member "rpy"`, `members roll pitch yaw`.
    auto way = [](const Alternative& a) {
      if (a.members.size() == 1) return fmt::format("a member {}", a.members[0].shown);
      return "members " + a.names();
    };
    std::vector<std::string> ways;
    for (const auto& a : p.alternatives)
      if (!at_root || a.at_root) ways.push_back(way(a));
    if (best >= 0) {
      std::vector<std::string> found;
      for (std::size_t m = 0; m < st.seen[best].size(); ++m)
        if (st.seen[best][m]) found.push_back(p.alternatives[best].members[m].name);
      return fail(at, fmt::format("{} needs {}, found {}", name, joined(ways, " or "), joined(found, " ")));
    }
    std::vector<std::string> options;
    if (!p.key.empty() && with_key) options.push_back(fmt::format("a member {}", p.shown_key));
    options.insert(options.end(), ways.begin(), ways.end());
    std::string none;
    if (options.size() == 1) {
      none = "no " + (options[0].starts_with("a ") ? options[0].substr(2) : options[0]);
    } else {
      none = "none of: " + joined(options, "; ");
    }
    return fail(at, fmt::format("{} has {} ({})", name, none,
                                has.empty() ? std::string("it has no members") : "it has " + listed(has, ", ")));
  }

  // After the whole record: every slot read.
  bool finish_record() {
    for (std::size_t s = 0; s < slots.size(); ++s) {
      SlotState& st = state[s];
      const SlotPlan& p = slots[s];
      if (!p.slot.path.empty()) {
        if (!st.target) return fail(0, missing_path(p.slot.spelled, "--cols"));
        if (!st.from_key &&
            !complete(static_cast<int>(s), dq(p.slot.spelled), st.target_offset, st.target_members, false, true))
          return false;
        // A form's own member inside it was read whole by complete() in visit().
        continue;
      }
      if (st.from_key) continue;
      if (!complete(static_cast<int>(s), "the record", 0, root_members, true, true)) return false;
    }
    if (!extra_option.empty() && !extra_seen) {
      return fail(0, extra_default ? fmt::format("no member \"t\" (the key's time; {} names another member)",
                                                  extra_option)
                                   : missing_path(extra_spelled, extra_option.c_str()));
    }
    return true;
  }

  std::string missing_path(const std::string& spelled, const char* option) {
    const std::string shown = escaped(spelled);
    return fmt::format("{} {}: the record has no member at {} (it has {})", option, shown, shown,
                       root_members.empty() ? std::string("no members") : listed(root_members, ", "));
  }

  void reset() {
    for (std::size_t s = 0; s < slots.size(); ++s) {
      SlotState& st = state[s];
      std::fill(st.numbers.begin(), st.numbers.end(), std::string_view{});
      st.from_key = false;
      st.reading_key = false;
      st.target = false;
      st.target_members.clear();
      for (auto& a : st.seen) std::fill(a.begin(), a.end(), false);
    }
    extra_seen = false;
    extra_stamp = false;
    unit.reset();
    what.clear();
    where = 0;
    last = 0;
    root_members.clear();
  }

  // Reads the record at `text` (with padding readable after it). False: `what` says why.
  bool read(const char* text, std::size_t size, std::size_t room, JsonRecord& r) {
    reset();
    base = text;
    length = size;
    od::document document;
    if (auto e = parser.iterate(text, size, room).get(document)) return fail(e);
    doc = &document;
    od::object o;
    bool ok = false;
    if (auto e = document.get_object().get(o)) ok = fail(e);
    else ok = object(o, root, &root_members);
    doc = nullptr;
    if (!ok || !finish_record()) return false;
    r.numbers.clear();
    r.offsets.clear();
    if (!extra_option.empty()) {
      r.numbers.push_back(extra_text);
      r.offsets.push_back(extra_offset);
    }
    for (const auto& st : state) {
      r.numbers.insert(r.numbers.end(), st.numbers.begin(), st.numbers.end());
      r.offsets.insert(r.offsets.end(), st.offsets.begin(), st.offsets.end());
    }
    r.unit = unit;
    r.stamp = extra_stamp;
    return true;
  }
};

void check_query(const JsonQuery& query) {
  // The members each slot without a path reads at the root are its own: no other slot's, and
  // not the first step of a path given.
  std::vector<std::pair<std::string, std::size_t>> claimed;  // a root member, and the slot that reads it
  for (std::size_t s = 0; s < query.slots.size(); ++s) {
    const JsonSlot& slot = query.slots[s];
    if (!slot.path.empty()) continue;
    if (slot.kind == JsonSlot::Kind::Numbers)
      throw std::invalid_argument("with JSON input, --cols PATH,PATH names the member of each operand "
                                  "(an array of the unknown numbers, then the known rotation)");
    const SlotPlan p = plan_slot(slot);
    std::vector<std::string> names;
    if (!p.key.empty()) names.push_back(p.key);
    for (const auto& a : p.alternatives)
      if (a.at_root)
        for (const auto& m : a.members) names.push_back(m.name);
    for (const auto& name : names) {
      for (const auto& [n, other] : claimed)
        if (n == name && other != s)
          throw std::invalid_argument(fmt::format("with JSON input, operands {} and {} would both read the member "
                                                  "\"{}\": --cols PATH,PATH,... says where each one is",
                                                  other + 1, s + 1, name));
      claimed.emplace_back(name, s);
    }
  }
  // Each path given, and what names it in messages.
  std::vector<std::pair<std::vector<std::string>, std::string>> paths;
  for (const auto& s : query.slots)
    if (!s.path.empty()) paths.emplace_back(s.path, "--cols " + escaped(s.spelled));
  if (!query.extra.empty()) {
    const std::string spelled = escaped(joined(query.extra, "."));
    paths.emplace_back(query.extra, query.extra_default ? fmt::format("the time's member \"{}\" ({} names another)",
                                                                      spelled, query.extra_option)
                                                        : query.extra_option + " " + spelled);
  }
  for (const auto& [path, named] : paths)
    for (const auto& [n, s] : claimed)
      if (path.front() == n)
        throw std::invalid_argument(fmt::format("with JSON input, {} names the member \"{}\", which operand {} "
                                                "reads: --cols PATH says where the operand is",
                                                named, n, s + 1));
  // A path may not run through another's end.
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = i + 1; j < paths.size(); ++j) {
      const auto& a = paths[i].first;
      const auto& b = paths[j].first;
      const std::size_t common = std::min(a.size(), b.size());
      if (std::equal(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(common), b.begin()))
        throw std::invalid_argument(fmt::format("with JSON input, {} and {} {}", paths[i].second, paths[j].second,
                                                a.size() == b.size() ? "name the same member"
                                                                     : "overlap: one is inside the other"));
    }
}

// ---------------------------------------------------------------------------------------------
// The stream.

JsonRecordStream::JsonRecordStream(int fd, std::string_view prefix, JsonQuery query)
    : JsonRecordStream(
          [&] {
            InputBuffer in(fd, kBlock, kPadding);
            in.prefill(prefix);
            return in;
          }(),
          0, std::move(query)) {}

JsonRecordStream::JsonRecordStream(InputBuffer in, long lines_before, JsonQuery query)
    : in_(std::move(in)), query_(std::move(query)), parser_(std::make_unique<Parser>()) {
  in_.reserve_padding(kPadding);
  position_.line = lines_before + 1;
  started_ = in_.consumed() > 0;  // a byte order mark is only at the start
  Parser& p = *parser_;
  p.carry = query_.carry;
  p.extra_option = query_.extra_option;
  p.extra_default = query_.extra_default;
  p.stamps = query_.stamps;
  p.extra_spelled = joined(query_.extra, ".");
  auto path_node = [&](const std::vector<std::string>& path) -> Node& {
    Node* n = &p.root;
    for (const auto& step : path) {
      Node* c = n->child(step);
      if (!c) {
        n->children.push_back(Node{step, {}, {}});
        c = &n->children.back();
      }
      n = c;
    }
    return *n;
  };
  p.targets_with_key.resize(query_.slots.size());
  p.targets_bare.resize(query_.slots.size());
  for (std::size_t s = 0; s < query_.slots.size(); ++s) {
    const SlotPlan plan = plan_slot(query_.slots[s]);
    p.slots.push_back(plan);
    Parser::SlotState st;
    st.numbers.resize(static_cast<std::size_t>(plan.size));
    st.offsets.resize(static_cast<std::size_t>(plan.size));
    for (const auto& a : plan.alternatives) st.seen.emplace_back(a.members.size(), false);
    p.state.push_back(std::move(st));
    // The members that read the slot from an object: its own member, its bare members.
    auto members = [&](Node& into, bool with_key, bool root) {
      if (with_key && !plan.key.empty()) into.children.push_back(Node{plan.key, {}, {Capture::Kind::FormValue, int(s)}});
      for (std::size_t a = 0; a < plan.alternatives.size(); ++a) {
        if (root && !plan.alternatives[a].at_root) continue;
        for (std::size_t m = 0; m < plan.alternatives[a].members.size(); ++m)
          into.children.push_back(
              Node{plan.alternatives[a].members[m].name, {}, {Capture::Kind::Bare, int(s), int(a), int(m)}});
      }
    };
    p.targets_with_key[s].push_back(Node{});
    members(p.targets_with_key[s].front(), true, false);
    p.targets_bare[s].push_back(Node{});
    members(p.targets_bare[s].front(), false, false);
    if (query_.slots[s].path.empty()) members(p.root, true, true);
    else path_node(query_.slots[s].path).capture = {Capture::Kind::Target, int(s)};
  }
  if (!query_.extra.empty()) path_node(query_.extra).capture = {Capture::Kind::Extra};
  // "units" is rotconv's member, checked in every record (also of forms without angles, where
  // it says nothing: a "units" that rotconv's output replaces must have meant deg or rad).
  if (!p.root.child("units")) p.root.children.push_back(Node{"units", {}, {Capture::Kind::Units}});
}

JsonRecordStream::~JsonRecordStream() = default;

void JsonRecordStream::advance(std::size_t n) {
  const std::string_view bytes(in_.data(), n);
  const std::size_t last_nl = bytes.rfind('\n');
  if (last_nl == std::string_view::npos) {
    position_.column += static_cast<long>(n);
  } else {
    position_.line += static_cast<long>(std::count(bytes.begin(), bytes.end(), '\n'));
    position_.column = static_cast<long>(n - last_nl);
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
    Parser& p = *parser_;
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
          if (key < p.root_members.size())
            record.members.push_back({p.root_members[key], trim(record.text.substr(from, to - from))});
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
      problem = {record.position(p.where), p.what, p.kind};
      return Status::Bad;
    }
    return Status::Record;
  }
}

}  // namespace rotconv::io
