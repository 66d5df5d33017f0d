// The walk of one JSON record (io/json_walk.hpp).
#include "io/json_walk.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <simdjson.h>

#include "io/json_plan.hpp"
#include "io/number.hpp"
#include "io/ros_stamp.hpp"

namespace rotconv::io {

namespace od = simdjson::ondemand;
using namespace json_detail;

namespace {

static_assert(JsonRecordStream::kPadding >= simdjson::SIMDJSON_PADDING);

// Whether a member's key is `key`: its first byte compared first (most keys of a record differ
// there, and most are a letter or a few long: w x y z), memcmp only after.
inline bool same_key(const std::string& a, std::string_view key) {
  return a.size() == key.size() && (key.empty() || (a[0] == key[0] && std::string_view(a) == key));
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

// Whether a JSON number's text (not empty) has at most 19 significant digits (its mantissa's
// digits from the first that is not 0): at once where it has at most 19 characters besides its
// sign and the point of a "0." or "D.", else by counting.
bool few_digits(std::string_view t) {
  const std::size_t sign = t[0] == '-' ? 1 : 0;
  const std::size_t point = t.size() > sign + 1 && t[sign + 1] == '.' ? 1 : 0;
  if (t.size() - sign - point <= 19) return true;
  std::size_t i = 0, n = t.size();
  while (i < n && (t[i] == '-' || t[i] == '0' || t[i] == '.')) ++i;
  std::size_t digits = 0;
  for (; i < n && t[i] != 'e' && t[i] != 'E'; ++i) digits += t[i] != '.';
  return digits <= 19;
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

struct JsonWalk::State : JsonPlan {
  explicit State(JsonPlan plan) : JsonPlan(std::move(plan)) {
    for (const SlotPlan& p : slots) {
      SlotState st;
      st.base = p.base;
      for (const auto& a : p.alternatives) st.seen.emplace_back(a.members.size(), false);
      state.push_back(std::move(st));
    }
  }

  od::parser parser;

  // Per record.
  struct SlotState {
    // The slot's numbers, written where the record keeps them (from `base` on in its arrays).
    std::size_t base = 0;
    std::string_view* numbers = nullptr;
    std::size_t* offsets = nullptr;
    double* values = nullptr;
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
  double extra_value = 0;
  bool extra_seen = false;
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
      const std::size_t bad = utf8_error_at(std::string_view(base, length));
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

  // A member's key: as written where it holds no backslash (most do: no copy then), else as
  // simdjson unescapes it. Either is valid until the next record.
  simdjson::error_code key_of(simdjson::simdjson_result<od::field>& field, std::string_view& key) {
    if (field.error()) return field.error();
    const char* k = field.value_unsafe().key().raw();
    for (const char* p = k; p < base + length; ++p) {
      if (*p == '"') {
        key = std::string_view(k, static_cast<std::size_t>(p - k));
        return simdjson::SUCCESS;
      }
      if (*p == '\\') break;
    }
    return field.unescaped_key().get(key);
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

  // Its value is parsed here, once: by simdjson (its exact parse of a JSON number, which checks
  // JSON's grammar as it goes) for up to 19 significant digits, else (and where simdjson gives
  // no finite double: 1e400, or a number it refuses) the text is checked by JSON's grammar and
  // read by io::parse_number; a JSON number that no double holds gets NaN (the record's decoder
  // says what is wrong with it, from its text). simdjson 3.0.1 (Debian 12's) misreads some
  // longer ones: -0.0098350832335944016156 as -0.00061171119673962581.
  bool number(od::value& v, const Name& name, std::string_view& text, std::size_t& at, double& value) {
    const std::string_view token = v.raw_json_token();
    at = offset(token);
    last = at;
    od::json_type t;
    if (auto e = v.type().get(t)) return fail(e);
    if (t != od::json_type::number)
      return fail(at, fmt::format("{} must be a number, found {}", name.str(), type_name(t)));
    text = token;  // from its first byte, up to the blanks before the next ',' ']' '}'
    while (!text.empty() && blank(text.back())) text.remove_suffix(1);
    if (few_digits(text) && !v.get_double().get(value) && std::isfinite(value)) {
      value += 0.0;  // no -0 inside (as io::parse_number)
      return true;
    }
    if (!is_json_number(text))
      return fail(at, fmt::format("{}: {} is not a valid JSON number", name.str(), quote(text)), InputErrorKind::Number);
    if (parse_number(text, value) != NumberError::None) value = std::numeric_limits<double>::quiet_NaN();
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
          if (auto e = key_of(field, key)) return fail(e);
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
        if (!is_json_number(text))
          return fail(last, fmt::format("{} is not a valid JSON number", quote(text)), InputErrorKind::Number);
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
        if (auto e = v.is_null().get(b); e || !b)
          return fail(last, describe(simdjson::N_ATOM_ERROR), InputErrorKind::Syntax);
        return true;
      }
    }
    return true;
  }

  // A number into slot s's number `index` (its text, place and value), or, where `keep` is false
  // (past the count, read only to say how many there are), checked and dropped.
  bool slot_number(od::value& v, const Name& name, int s, int index, bool keep) {
    std::string_view text;
    std::size_t at = 0;
    double value = 0;
    if (!number(v, name, text, at, value)) return false;
    if (keep) {
      state[s].numbers[index] = text;
      state[s].offsets[index] = at;
      state[s].values[index] = value;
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
      if (!slot_number(x, Name{name, n + 1}, s, first + n, n < count)) return false;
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
            const bool keep = col < p.rows;
            const int index = !keep ? 0 : p.slot.form.column_major ? col * p.rows + row : row * p.rows + col;
            if (!slot_number(y, Name{name, col + 1, row + 1}, s, index, keep)) return false;
            ++col;
          }
          if (col != p.rows)
            return fail(row_at, fmt::format("{} row {} needs {} numbers, found {}", name, row + 1, p.rows, col));
          ++row;
        } else {
          if (rows) return fail(offset(x.raw_json_token()), fmt::format("{} mixes rows and numbers", name));
          flat = true;
          if (!slot_number(x, Name{name, n + 1}, s, n, n < p.size)) return false;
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
    return number(v, Name{m.shown}, st.numbers[m.first], st.offsets[m.first], st.values[m.first]);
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
      double value = 0;  // the stamp's members are read by their text
      if (RosStampReader::is_stamp_member(key) && !number(x, Name{dq(key)}, text, number_at, value)) return false;
      switch (reader.member(key, text, problem)) {
        case RosStampReader::Fault::None: break;
        case RosStampReader::Fault::Name: return fail(key_at, problem);
        case RosStampReader::Fault::Value: return fail(number_at, problem);
      }
    }
    if (!reader.finish(stamp_text, problem)) return fail(at, problem);
    extra_text = stamp_text;
    if (parse_number(stamp_text, extra_value) != NumberError::None) extra_value = std::numeric_limits<double>::quiet_NaN();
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
      if (auto e = key_of(field, key)) return fail(e);
      od::value x;
      if (auto e = field.value().get(x)) return fail(e);
      if (members) members->emplace_back(key);
      Node* child = nullptr;
      for (std::size_t k = 0; k < node.children.size(); ++k)
        if (same_key(node.children[k].key, key)) {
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

  // A value of interest. Inlined into object(), as GCC chose while the walk and the framing were
  // one file: about 90 instructions a record fewer, JSON lines in and out (tests/bench/README.md).
  [[gnu::always_inline]] bool visit(od::value& v, Node& node, std::size_t key_at) {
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
        return number(v, Name{name}, extra_text, extra_offset, extra_value);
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

  // The node of the members slot s's object is read by (JsonPlan::targets_with_key, targets_bare).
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
    // The numbers go straight into the record's arrays: the extra's first, then each slot's.
    r.numbers.assign(total, std::string_view{});
    r.offsets.assign(total, 0);
    r.values.assign(total, 0.0);
    for (auto& st : state) {
      st.numbers = r.numbers.data() + st.base;
      st.offsets = r.offsets.data() + st.base;
      st.values = r.values.data() + st.base;
    }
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
    if (!extra_option.empty()) {
      r.numbers[0] = extra_text;
      r.offsets[0] = extra_offset;
      r.values[0] = extra_value;
    }
    r.unit = unit;
    r.stamp = extra_stamp;
    return true;
  }
};

JsonWalk::JsonWalk(const JsonQuery& query) : s_(std::make_unique<State>(make_plan(query))) {}
JsonWalk::~JsonWalk() = default;
bool JsonWalk::read(const char* text, std::size_t size, std::size_t room, JsonRecord& r) {
  return s_->read(text, size, room, r);
}
const std::string& JsonWalk::what() const { return s_->what; }
bool JsonWalk::own_member(std::size_t slot) const { return slot < s_->state.size() && s_->state[slot].from_key; }
std::size_t JsonWalk::where() const { return s_->where; }
InputErrorKind JsonWalk::kind() const { return s_->kind; }
const std::vector<std::string_view>& JsonWalk::root_members() const { return s_->root_members; }

}  // namespace rotconv::io
