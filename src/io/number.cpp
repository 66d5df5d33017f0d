#include "io/number.hpp"

#include <charconv>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <locale.h>

namespace rotconv::io {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool ieq(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char c = a[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != b[i]) return false;
  }
  return true;
}

// Whether a number that std::from_chars found out of range is too large (not too small), by
// asking strtod in the C locale; only this rare path needs it.
bool overflows(std::string_view text) {
  static locale_t c_locale = newlocale(LC_ALL_MASK, "C", nullptr);
  const std::string s(text);
  const double v = strtod_l(s.c_str(), nullptr, c_locale);
  return std::isinf(v);
}

}  // namespace

NumberError parse_number(std::string_view text, double& value) {
  if (text.empty()) return NumberError::Empty;
  std::string_view body = text;
  if (body[0] == '+') {
    // from_chars takes no '+'; allow exactly one, before a digit or the point.
    body.remove_prefix(1);
    if (body.empty() || !(is_digit(body[0]) || body[0] == '.')) return NumberError::NotANumber;
  }
  std::string_view unsigned_part = body[0] == '-' ? body.substr(1) : body;
  if (unsigned_part.empty()) return NumberError::NotANumber;
  const char first = unsigned_part[0];
  if (!is_digit(first) && first != '.') {
    if (ieq(unsigned_part, "inf") || ieq(unsigned_part, "infinity") || ieq(unsigned_part, "nan"))
      return NumberError::NotFinite;
    return NumberError::NotANumber;
  }
  double v = 0;
  const auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), v, std::chars_format::general);
  if (end != body.data() + body.size()) return NumberError::NotANumber;
  if (ec == std::errc::result_out_of_range) {
    if (overflows(body)) return NumberError::OutOfRange;
    v = body[0] == '-' ? -0.0 : 0.0;
  } else if (ec != std::errc{}) {
    return NumberError::NotANumber;
  }
  value = v + 0.0;  // no -0 inside
  return NumberError::None;
}

std::string quote(std::string_view text) {
  constexpr std::size_t kShown = 40;
  std::string out = "'";
  const std::size_t n = text.size() > kShown + 10 ? kShown : text.size();
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      static const char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  out += '\'';
  if (n < text.size()) out += "... (" + std::to_string(text.size()) + " characters)";
  return out;
}

std::string describe(NumberError error, std::string_view text) {
  switch (error) {
    case NumberError::None: return {};
    case NumberError::Empty: return "empty field, expected a number";
    case NumberError::NotANumber: return quote(text) + " is not a number";
    case NumberError::NotFinite: return quote(text) + " is not a finite number";
    case NumberError::OutOfRange: return quote(text) + " is out of range (beyond 1.8e308)";
  }
  return {};
}

char* format_number(char* p, double v, const NumberFormat& format) {
  if (v == 0) {
    *p = '0';
    return p + 1;
  }
  const auto r = format.lossless ? std::to_chars(p, p + 32, v)
                                 : std::to_chars(p, p + 32, v, std::chars_format::general, format.precision);
  return r.ptr;
}

}  // namespace rotconv::io
