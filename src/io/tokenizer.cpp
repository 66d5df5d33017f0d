#include "io/tokenizer.hpp"

#include <algorithm>

#include "core/decimal.hpp"
#include "io/number.hpp"

namespace rotconv::io {

namespace {

enum class Kind : unsigned char { Text, Space, Open, Close, Delimiter, Quote, Hash };

constexpr Kind kind_of(unsigned char c) {
  switch (c) {
    // '\n' never reaches here from a file's lines; in an argument (a pasted multi-line numpy
    // array) it separates like any white space.
    case ' ': case '\t': case '\r': case '\v': case '\f': case '\n': return Kind::Space;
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

// The separator character of a one-separator delimiter (0 for Any and Space).
char separator_of(Delimiter d) {
  switch (d) {
    case Delimiter::Comma: return ',';
    case Delimiter::Semicolon: return ';';
    case Delimiter::Tab: return '\t';
    default: return 0;
  }
}

// White space around fields of a one-separator line (the separator itself excluded).
inline bool blank(char c, char sep) {
  return c != sep && (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == '\n');
}

inline bool name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
inline bool name_char(char c) { return name_start(c) || (c >= '0' && c <= '9'); }

// The end of a name at p (p itself if none starts there); dots inside with `dotted`.
const char* name_end(const char* p, const char* end, bool dotted) {
  if (p == end || !name_start(*p)) return p;
  while (p < end && (name_char(*p) || (dotted && *p == '.'))) ++p;
  return p;
}

}  // namespace

std::size_t python_call(std::string_view text, bool numbers_too) {
  const char* const begin = text.data();
  const char* const end = begin + text.size();
  const char* p = name_end(begin, end, true);
  if (p == begin || p == end || *p != '(') return 0;
  const std::size_t length = static_cast<std::size_t>(p - begin);
  if (looks_like_number(text.substr(0, length))) return 0;  // nan(1), inf(...): not a call
  ++p;
  while (p < end && (*p == ' ' || *p == '\t')) ++p;
  if (p == end) return 0;
  if (kind(*p) == Kind::Open) return length;
  // The first argument: NAME= or NAME( (its own check comes when the tokenizer reaches it), or a
  // number.
  const char* q = name_end(p, end, true);
  if (q > p && q < end && (*q == '(' || (*q == '=' && std::find(p, q, '.') == q))) return length;
  if (!numbers_too) return 0;
  q = p;
  while (q < end && !ends_field(kind(*q))) ++q;
  return looks_like_number(std::string_view(p, static_cast<std::size_t>(q - p))) ? length : 0;
}

std::optional<NamedField> named_field(std::string_view text) {
  const char* const begin = text.data();
  const char* const end = begin + text.size();
  const char* p = name_end(begin, end, false);
  if (p == begin || p == end || *p != '=') return std::nullopt;
  const std::size_t length = static_cast<std::size_t>(p - begin);
  return NamedField{text.substr(0, length), text.substr(length + 1)};
}

bool gives_number(std::string_view text) {
  if (looks_like_number(text)) return true;
  const auto named = named_field(text);
  return named && looks_like_number(named->value);
}

std::string_view trim_blanks(std::string_view t) {
  while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
  while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.remove_suffix(1);
  return t;
}

Delimiter detect_delimiter(std::string_view line) {
  // A line that starts with a bracket is a pasted array ("[1, 0, 0, 0]", "(20; 0; 0)"): the
  // mixture, as on the command line. CSV lines do not start so.
  const std::size_t first = line.find_first_not_of(" \t\r\v\f");
  if (first != std::string_view::npos &&
      (kind(line[first]) == Kind::Open || python_call(line.substr(first), false) > 0))
    return Delimiter::Any;
  bool in_quote = false, comma = false, semicolon = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quote) {
      in_quote = c != '"';  // "" inside a quoted field closes and reopens it: the same
    } else if (c == '"') {
      in_quote = true;
    } else if (c == '#' && (i == 0 || kind(line[i - 1]) == Kind::Space)) {
      break;
    } else if (c == ',') {
      comma = true;
    } else if (c == ';') {
      semicolon = true;
    }
  }
  if (comma == semicolon) return Delimiter::Any;  // neither, or a mixture of both
  const Delimiter d = comma ? Delimiter::Comma : Delimiter::Semicolon;
  // "1 0 0; 0 1 0; 0 0 1": rows of numbers, white space inside each: the mixture.
  std::vector<Field> fields, words;
  std::string scratch, word_scratch;
  if (!tokenize(line, fields, scratch, true, d).ok) return d;
  for (const Field& f : fields) {
    if (f.quoted || f.text.find_first_of(" \t") == std::string_view::npos) continue;
    tokenize(f.text, words, word_scratch, true, Delimiter::Space);
    bool numbers = !words.empty();
    for (const Field& w : words) numbers = numbers && looks_like_number(w.text);
    if (numbers) return Delimiter::Any;
  }
  return d;
}

namespace {

// simple_numbers, made three times: with the first number's text kept (Keep) or not (no cost to
// the commonest line's numbers), and the first field's text kept and not parsed (Parse false:
// simple_numbers_after_first).
template <bool Keep, bool Parse = true, bool Read = false>
[[gnu::always_inline]] inline bool simple_numbers_of(std::string_view line, int n, double* out, Delimiter delimiter,
                                                     std::string_view* first, core::Decimal* decimal = nullptr,
                                                     bool* read = nullptr) {
  const char sep = separator_of(delimiter);
  const bool any = delimiter == Delimiter::Any || delimiter == Delimiter::Auto;
  const char* p = line.data();
  const char* const end = p + line.size();
  auto skip_blank = [&] {
    while (p < end && (*p == ' ' || *p == '\t') && *p != sep) ++p;
  };
  for (int k = 0; k < n; ++k) {
    skip_blank();
    if (k > 0 && p < end && (sep ? *p == sep : any && (*p == ',' || *p == ';'))) {
      ++p;
      skip_blank();
    } else if (k > 0 && sep) {
      return false;  // one-separator lines: white space alone does not separate
    }
    const char* start = p;
    if constexpr (Read) {
      // The first field read as a common decimal as it is scanned, if it is one (the whole
      // field: what follows ends it); else the field is found as below, and left unparsed.
      if (k == 0) {
        const std::size_t length = core::read_common_decimal(std::string_view(p, static_cast<std::size_t>(end - p)), *decimal);
        p += length;
        *read = length > 0 && (p == end || kind(*p) != Kind::Text);
      }
    }
    while (p < end && kind(*p) == Kind::Text) ++p;
    if (p == start) return false;
    const std::string_view text(start, static_cast<std::size_t>(p - start));
    if ((Parse || k > 0) && parse_number(text, out[k]) != NumberError::None) return false;
    if constexpr (Keep)
      if (k == 0) *first = text;
    // The field must end at white space, a separator or the line's end (not a bracket, quote
    // or '#').
    if (p == end) continue;
    const bool at_separator = sep ? *p == sep : any && (*p == ',' || *p == ';');
    if (!(*p == ' ' || *p == '\t' || (at_separator && k + 1 < n))) return false;
  }
  skip_blank();
  return p == end;
}

}  // namespace

bool simple_numbers(std::string_view line, int n, double* out, Delimiter delimiter, std::string_view* first) {
  return first ? simple_numbers_of<true>(line, n, out, delimiter, first)
               : simple_numbers_of<false>(line, n, out, delimiter, nullptr);
}

bool simple_numbers_after_first(std::string_view line, int n, double* out, Delimiter delimiter,
                                std::string_view& first, core::Decimal* decimal, bool* read) {
  if (decimal) return simple_numbers_of<true, false, true>(line, n, out, delimiter, &first, decimal, read);
  return simple_numbers_of<true, false>(line, n, out, delimiter, &first);
}

namespace {

// Brackets around a number are not part of it ("[1", "0]]"); around anything else they are
// text ("Rotation (X)"). A field of brackets alone is empty.
std::string_view strip_brackets(std::string_view t, char sep) {
  std::size_t b = 0, e = t.size();
  while (b < e && (kind(t[b]) == Kind::Open || blank(t[b], sep))) ++b;
  while (e > b && (kind(t[e - 1]) == Kind::Close || blank(t[e - 1], sep))) --e;
  if (b == 0 && e == t.size()) return t;
  const std::string_view inner = t.substr(b, e - b);
  return inner.empty() || looks_like_number(inner) ? inner : t;
}

// The closing quote of a quoted field whose text starts at p ("" inside is one quote, and sets
// `escaped`), or nullptr if the line ends first.
const char* closing_quote(const char* p, const char* end, bool& escaped) {
  for (; p < end; ++p) {
    if (*p != '"') continue;
    if (p + 1 < end && p[1] == '"') {
      escaped = true;
      ++p;
      continue;
    }
    return p;
  }
  return nullptr;
}

// A quoted field's text with each "" made one quote; scratch never needs more room than the
// field's own text (it was reserved for the whole line).
void unescape_into(std::string& scratch, std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    scratch += text[i];
    if (text[i] == '"') ++i;
  }
}

std::string_view trim_right(const char* start, const char* stop, char sep) {
  while (stop > start && blank(stop[-1], sep)) --stop;
  return std::string_view(start, static_cast<std::size_t>(stop - start));
}

// One separator: every separator ends a field, fields are trimmed.
TokenizeResult tokenize_separated(std::string_view line, std::vector<Field>& fields, std::string& scratch, char sep,
                                  std::size_t max_fields) {
  std::size_t count = 0;
  auto add = [&](Field f) {
    ++count;
    if (fields.size() < max_fields) fields.push_back(f);
  };
  const char* p = line.data();
  const char* const end = p + line.size();
  // A '#' after white space starts a comment ("a,#b" is text, as in the mixture).
  auto comment_at = [&](const char* at) { return *at == '#' && at > line.data() && blank(at[-1], sep); };
  {
    const char* q = p;
    while (q < end && blank(*q, sep)) ++q;
    if (q == end || *q == '#') return {true, 0, 0};  // blank, or a comment line
  }
  for (;;) {
    while (p < end && blank(*p, sep)) ++p;
    bool comment = false;
    if (p < end && *p == '"') {
      const char* start = ++p;
      bool escaped = false;
      p = closing_quote(p, end, escaped);
      if (!p) return {false, static_cast<int>(count) + 1, count};
      std::string_view text(start, static_cast<std::size_t>(p - start));
      const char* after = ++p;  // past the closing quote
      while (p < end && *p != sep && !comment_at(p)) ++p;
      comment = p < end && *p == '#';
      const std::string_view glued = trim_right(after, p, sep);  // "ab"cd is one field
      if (escaped || !glued.empty()) {
        const std::size_t at = scratch.size();
        unescape_into(scratch, text);
        scratch += glued;
        text = std::string_view(scratch.data() + at, scratch.size() - at);
      }
      add({text, true});
    } else {
      const char* start = p;
      while (p < end && *p != sep && !comment_at(p)) ++p;
      comment = p < end && *p == '#';
      add({strip_brackets(trim_right(start, p, sep), sep), false});
    }
    if (comment || p >= end) break;
    ++p;  // the separator: a field follows, if only an empty one
  }
  return {true, 0, count};
}

// A keyword argument of numpy's or torch's print that says how the numbers are held, not what
// they are: "dtype=float32", "device='cuda:0'", "requires_grad=True", "grad_fn=<AddBackward0>".
bool python_keyword(std::string_view text) {
  for (std::string_view k : {"dtype=", "device=", "requires_grad=", "grad_fn="})
    if (text.starts_with(k)) return true;
  return false;
}

}  // namespace

TokenizeResult tokenize(std::string_view line, std::vector<Field>& fields, std::string& scratch,
                        bool csv_empty_fields, Delimiter delimiter, std::size_t max_fields) {
  fields.clear();
  scratch.clear();
  scratch.reserve(line.size());  // string_views into scratch must not move
  if (const char sep = separator_of(delimiter)) return tokenize_separated(line, fields, scratch, sep, max_fields);
  const bool text_delimiters = delimiter == Delimiter::Space;
  std::size_t count = 0;
  auto add = [&](Field f) {
    ++count;
    if (fields.size() < max_fields) fields.push_back(f);
  };
  const char* p = line.data();
  const char* const end = p + line.size();
  bool need_field = true;      // a delimiter (or the line start) is waiting for its field
  bool seen_delimiter = false;
  bool absorb = false;         // a comma right after a closing bracket separates nothing more
  bool after_space = true;     // for comments: '#' counts only at a field's start
  // Space: commas and semicolons are text.
  auto kind_here = [&](char c) {
    const Kind k = kind(c);
    return text_delimiters && k == Kind::Delimiter ? Kind::Text : k;
  };
  auto ends_here = [&](char c) { return ends_field(kind_here(c)); };
  while (p < end) {
    const Kind k = kind_here(*p);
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
        while (p < end && !ends_here(*p)) ++p;
        const std::string_view text(start, static_cast<std::size_t>(p - start));
        // Python's call names, numpy's dtype=... and torch's device=..., requires_grad=... and
        // grad_fn=<...> are ignored like brackets (all start with a letter or '_', which numbers
        // do not: one test for the commonest fields).
        if (name_start(*start) && p < end && *p == '(' &&
            python_call(std::string_view(start, static_cast<std::size_t>(end - start))) > 0) {
          after_space = true;
          break;
        }
        if (name_start(*start) && python_keyword(text)) {  // a field that is no field: "0], dtype=f)" ends none
          need_field = false;
          after_space = true;
          break;
        }
        add({text, false});
        need_field = false;
        absorb = false;
        after_space = false;
        if (!csv_empty_fields) seen_delimiter = false;
        break;
      }
      case Kind::Quote: {
        const char* start = ++p;
        bool escaped = false;
        p = closing_quote(p, end, escaped);
        if (!p) return {false, static_cast<int>(count) + 1, count};
        std::string_view text(start, static_cast<std::size_t>(p - start));
        ++p;  // the closing quote
        const bool glued = p < end && !ends_here(*p);  // "ab"cd is one field
        if (escaped || glued) {
          // Build the field in scratch; it never needs more room than the field's own text.
          const std::size_t at = scratch.size();
          unescape_into(scratch, text);
          while (p < end && !ends_here(*p)) scratch += *p++;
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
