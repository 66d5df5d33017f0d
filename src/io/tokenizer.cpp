#include "io/tokenizer.hpp"

#include "io/number.hpp"

namespace rotconv::io {

namespace {

enum class Kind : unsigned char { Text, Space, Open, Close, Delimiter, Quote, Hash };

constexpr Kind kind_of(unsigned char c) {
  switch (c) {
    case ' ': case '\t': case '\r': case '\v': case '\f': return Kind::Space;
    case '[': case '(': case '{': return Kind::Open;
    case ']': case ')': case '}': return Kind::Close;
    case ',': case ';': return Kind::Delimiter;
    case '"': return Kind::Quote;
    case '#': return Kind::Hash;
    default: return Kind::Text;
  }
}

struct KindTable {
  Kind k[256];
  constexpr KindTable() : k{} {
    for (int c = 0; c < 256; ++c) k[c] = kind_of(static_cast<unsigned char>(c));
  }
};
constexpr KindTable kKinds;

inline Kind kind(char c) { return kKinds.k[static_cast<unsigned char>(c)]; }

// A field ends at white space, a bracket or a delimiter. '#' and '"' inside a field are text.
inline bool ends_field(Kind k) { return k == Kind::Space || k == Kind::Open || k == Kind::Close || k == Kind::Delimiter; }

}  // namespace

bool simple_numbers(std::string_view line, int n, double* out) {
  const char* p = line.data();
  const char* const end = p + line.size();
  for (int k = 0; k < n; ++k) {
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    if (k > 0 && p < end && (*p == ',' || *p == ';')) {
      ++p;
      while (p < end && (*p == ' ' || *p == '\t')) ++p;
    }
    const char* start = p;
    while (p < end && kind(*p) == Kind::Text) ++p;
    if (p == start) return false;
    if (parse_number(std::string_view(start, static_cast<std::size_t>(p - start)), out[k]) != NumberError::None)
      return false;
    // The field must end at white space, a delimiter or the line's end (not a bracket, quote
    // or '#').
    if (p < end && !(*p == ' ' || *p == '\t' || ((*p == ',' || *p == ';') && k + 1 < n))) return false;
  }
  while (p < end && (*p == ' ' || *p == '\t')) ++p;
  return p == end;
}

TokenizeResult tokenize(std::string_view line, std::vector<Field>& fields, std::string& scratch,
                        bool csv_empty_fields, std::size_t max_fields) {
  std::size_t count = 0;
  auto add = [&](Field f) {
    ++count;
    if (fields.size() < max_fields) fields.push_back(f);
  };
  fields.clear();
  scratch.clear();
  scratch.reserve(line.size());  // string_views into scratch must not move
  const char* p = line.data();
  const char* const end = p + line.size();
  bool need_field = true;      // a delimiter (or the line start) is waiting for its field
  bool seen_delimiter = false;
  bool absorb = false;         // a comma right after a closing bracket separates nothing more
  bool after_space = true;     // for comments: '#' counts only at a field's start
  while (p < end) {
    const Kind k = kind(*p);
    switch (k) {
      case Kind::Space:
      case Kind::Open:
        ++p;
        after_space = true;
        break;
      case Kind::Close:
        ++p;
        absorb = true;
        after_space = true;
        break;
      case Kind::Delimiter:
        ++p;
        after_space = false;  // "a,#b": the '#' is text
        if (absorb) {
          absorb = false;
          break;
        }
        // On the command line only a delimiter right after another one ("1,,2") makes an
        // empty field; one at the start or end of an argument ("1," "0," ...) is a separator.
        if (need_field && (csv_empty_fields || seen_delimiter)) add({std::string_view(p - 1, 0), false});
        seen_delimiter = true;
        need_field = true;
        break;
      case Kind::Hash:
        if (after_space) {
          p = end;
          break;
        }
        [[fallthrough]];
      case Kind::Text: {
        const char* start = p;
        while (p < end && !ends_field(kind(*p))) ++p;
        add({std::string_view(start, static_cast<std::size_t>(p - start)), false});
        need_field = false;
        absorb = false;
        after_space = false;
        if (!csv_empty_fields) seen_delimiter = false;
        break;
      }
      case Kind::Quote: {
        const char* start = ++p;
        bool escaped = false;
        for (;;) {
          if (p >= end) return {false, static_cast<int>(count) + 1, count};
          if (*p == '"') {
            if (p + 1 < end && p[1] == '"') {
              escaped = true;
              p += 2;
              continue;
            }
            break;
          }
          ++p;
        }
        std::string_view text(start, static_cast<std::size_t>(p - start));
        ++p;  // the closing quote
        const bool glued = p < end && !ends_field(kind(*p));  // "ab"cd is one field
        if (escaped || glued) {
          // Build the field in scratch; it never needs more room than the field's own text.
          const std::size_t at = scratch.size();
          for (std::size_t i = 0; i < text.size(); ++i) {
            scratch += text[i];
            if (text[i] == '"') ++i;
          }
          while (p < end && !ends_field(kind(*p))) scratch += *p++;
          text = std::string_view(scratch.data() + at, scratch.size() - at);
        }
        add({text, true});
        need_field = false;
        absorb = false;
        after_space = false;
        if (!csv_empty_fields) seen_delimiter = false;
        break;
      }
    }
  }
  if (need_field && seen_delimiter && csv_empty_fields) add({std::string_view(end, 0), false});
  return {true, 0, count};
}

}  // namespace rotconv::io
