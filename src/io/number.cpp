#include "io/number.hpp"

#include <algorithm>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <locale.h>

#include "core/tolerances.hpp"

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

// std::from_chars, after the checks of the syntax. A hand-written parser in front of it (x87
// extended precision, up to 19 digits) made no whole run faster and most slower, so it went: 1M
// records, --format csv, medians of 7 and 9 alternating runs, quat -> quat 738 and 622 ms with
// it, 717 and 552 without; matrix -> quat 1002 and 988 against 870 and 752 (tests/bench/README.md).
NumberError parse_number(std::string_view text, double& value) {
  if (text.empty()) return NumberError::Empty;
  std::string_view body = text;
  if (body[0] == '+') {
    // from_chars takes no '+'; allow exactly one, before a digit or the point (or inf/nan,
    // which are then rejected as such).
    body.remove_prefix(1);
    if (ieq(body, "inf") || ieq(body, "infinity") || ieq(body, "nan")) return NumberError::NotFinite;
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

bool is_valid_utf8(std::string_view s) { return utf8_error_at(s) == s.size(); }

std::size_t utf8_error_at(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    std::size_t len;
    unsigned min;
    unsigned cp;
    if (c < 0x80) { ++i; continue; }
    if ((c & 0xE0) == 0xC0) { len = 2; min = 0x80; cp = c & 0x1F; }
    else if ((c & 0xF0) == 0xE0) { len = 3; min = 0x800; cp = c & 0x0F; }
    else if ((c & 0xF8) == 0xF0) { len = 4; min = 0x10000; cp = c & 0x07; }
    else return i;
    if (i + len > s.size()) return i;
    for (std::size_t k = 1; k < len; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (d & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
    i += len;
  }
  return s.size();
}

namespace {

// Whether a valid UTF-8 character is one that shows: not a C1 control, a space other than the
// plain one, a zero-width or direction mark, or a byte order mark.
bool visible(std::string_view ch) {
  const auto b = [&](std::size_t i) { return static_cast<unsigned>(static_cast<unsigned char>(ch[i])); };
  unsigned cp = 0;
  if (ch.size() == 2) cp = (b(0) & 0x1F) << 6 | (b(1) & 0x3F);
  else if (ch.size() == 3) cp = (b(0) & 0x0F) << 12 | (b(1) & 0x3F) << 6 | (b(2) & 0x3F);
  else cp = (b(0) & 0x07) << 18 | (b(1) & 0x3F) << 12 | (b(2) & 0x3F) << 6 | (b(3) & 0x3F);
  if (cp <= 0xA0 || cp == 0xAD) return false;
  if ((cp >= 0x2000 && cp <= 0x200F) || (cp >= 0x2028 && cp <= 0x202F) || (cp >= 0x205F && cp <= 0x206F)) return false;
  if (cp == 0x3000 || cp == 0xFEFF || cp >= 0xFFF0) return cp > 0xFFFF && cp < 0xE0000;
  return true;
}

}  // namespace

namespace {

// `text` onto `out`, fit to show inside a one-line message: printable ASCII kept, a whole,
// valid UTF-8 character above ASCII that shows kept as it is (a full-width digit reads better
// than its bytes), every other byte (control characters, DEL, broken UTF-8; the backslash, so
// that \xNN is never ambiguous) as \xNN.
void append_escaped(std::string& out, std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    std::size_t len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
    if (len > 0 && i + len <= text.size() && is_valid_utf8(text.substr(i, len)) && visible(text.substr(i, len))) {
      out.append(text.substr(i, len));
      i += len - 1;
      continue;
    }
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      static const char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
}

}  // namespace

bool needs_escape(std::string_view text) {
  std::string plain(text);
  std::replace(plain.begin(), plain.end(), '\\', 'a');  // a backslash alone is no reason
  std::string shown;
  append_escaped(shown, plain);
  return shown != plain;
}

std::string escaped(std::string_view text) {
  std::string out;
  append_escaped(out, text);
  return out;
}

std::string quote(std::string_view text) {
  constexpr std::size_t kShown = 40;
  const std::size_t n = text.size() > kShown + 10 ? kShown : text.size();
  std::string out = "'";
  append_escaped(out, text.substr(0, n));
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
    case NumberError::OutOfRange: return quote(text) + " is out of range (the largest double is 1.7976931348623157e308)";
  }
  return {};
}

char* format_number_reference(char* p, double v, const NumberFormat& format) {
  if (v == 0) {
    *p = '0';
    return p + 1;
  }
  const auto r = format.lossless ? std::to_chars(p, p + 32, v)
                                 : std::to_chars(p, p + 32, v, std::chars_format::general, format.precision);
  return r.ptr;
}

std::string number_string(double v, const NumberFormat& format) {
  char buf[kNumberBuffer];
  return std::string(buf, format_number(buf, v, format));
}

namespace {
bool g_reference_paths = false;
}  // namespace

bool reference_paths() { return g_reference_paths; }
void force_reference_paths() { g_reference_paths = true; }

namespace {

// Powers of ten as double-double (hi + lo): exact for 10^0..10^27 (the long double
// subtraction is exact there, and lo then rounds only its own last bit away).
struct Powers {
  double hi[28];
  double lo[28];
  Powers() {
    long double x = 1;
    for (int i = 0; i < 28; ++i) {
      hi[i] = static_cast<double>(x);
      lo[i] = static_cast<double>(x - static_cast<long double>(hi[i]));
      x *= 10;
    }
  }
};
const Powers kPowers;

constexpr double kDoublePowers[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

const char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// The rounding error of ph = a * b, exactly: a b - ph (Dekker's product with Veltkamp's split,
// as portable as it gets: no FMA instruction needed).
inline double product_error(double a, double b, double ph) {
  constexpr double split = 134217729.0;  // 2^27 + 1
  const double ta = split * a, tb = split * b;
  const double ah = ta - (ta - a), al = a - ah;
  const double bh = tb - (tb - b), bl = b - bh;
  return ((ah * bh - ph) + ah * bl + al * bh) + al * bl;
}

// printf("%.*g", precision, v) for precision <= 15 and 1e-13 <= |v| < 1e15, v times a power of
// ten in double-double arithmetic (error about 2^-100 of the product), rounded to `precision`
// digits. Where the product is too near a rounding tie to decide (or is one), and outside those
// ranges, it returns nullptr and the caller takes std::to_chars.
char* format_general_fast(char* out, double v, int precision) {
  const double a = std::fabs(v);
  if (precision > 15 || !(a >= 1e-13 && a < 1e15)) return nullptr;
  std::uint64_t bits;
  std::memcpy(&bits, &a, sizeof bits);
  const int e2 = static_cast<int>(bits >> 52) - 1022;  // a = f 2^e2, f in [0.5, 1)
  // floor((e2 - 1) log10 2), which is floor(log10 a) or one less (78913 / 2^18 ~ log10 2).
  int k = ((e2 - 1) * 78913) >> 18;
  const double low = kDoublePowers[precision - 1], high = kDoublePowers[precision];
  // Scale by 10^p so that the rounded product has `precision` digits; if the estimate of k
  // was one off, the rounded product says so and the next attempt corrects it.
  double r = 0;
  for (int attempt = 0;; ++attempt) {
    const int p = precision - 1 - k;
    if (p < 0 || p > 27 || attempt == 3) return nullptr;
    const double hi = kPowers.hi[p];
    const double ph = a * hi;
    const double pl = product_error(a, hi, ph) + a * kPowers.lo[p];  // a 10^p = ph + pl
    // ph < 1e15 + 1 is an integer plus a fraction that doubles carry exactly; adding and
    // taking away 2^52 rounds it to the nearest integer (no libm call).
    r = (ph + 0x1p52) - 0x1p52;
    const double frac = (ph - r) + pl;
    if (std::fabs(std::fabs(frac) - 0.5) < core::kFormatTieMargin) return nullptr;  // too near a tie to tell
    if (frac > 0.5) r += 1;
    if (frac < -0.5) r -= 1;
    if (r >= high) {
      ++k;
    } else if (r < low) {
      --k;
    } else {
      break;
    }
  }
  // The digits, as 16 with leading zeros: two 8-digit halves, each four pairs. (The array is
  // longer so that the block copies below never read past it.)
  char d[40] = {};
  const auto digits = static_cast<std::uint64_t>(r);
  const auto upper = static_cast<std::uint32_t>(digits / 100000000), lower = static_cast<std::uint32_t>(digits % 100000000);
  for (int half = 0; half < 2; ++half) {
    const std::uint32_t x = half ? lower : upper;
    const std::uint32_t a4 = x / 10000, b4 = x % 10000;
    char* q = d + 8 * half;
    std::memcpy(q, kDigitPairs + 2 * (a4 / 100), 2);
    std::memcpy(q + 2, kDigitPairs + 2 * (a4 % 100), 2);
    std::memcpy(q + 4, kDigitPairs + 2 * (b4 / 100), 2);
    std::memcpy(q + 6, kDigitPairs + 2 * (b4 % 100), 2);
  }
  const char* first = d + 16 - precision;
  int n = precision;
  while (n > 1 && first[n - 1] == '0') --n;
  // Copies are of whole 16-byte blocks (the caller's buffer has the room); only n count.
  char* p = out;
  if (v < 0) *p++ = '-';
  if (k < -4 || k >= precision) {
    *p = first[0];
    if (n > 1) {
      p[1] = '.';
      std::memcpy(p + 2, first + 1, 15);
      p += n + 1;
    } else {
      p += 1;
    }
    *p++ = 'e';
    *p++ = k < 0 ? '-' : '+';
    const int x = k < 0 ? -k : k;
    *p++ = kDigitPairs[2 * x];
    *p++ = kDigitPairs[2 * x + 1];
  } else if (k >= 0) {
    // k + 1 digits before the point (zeros where the digits ran out), the rest after it.
    std::memcpy(p, first, 16);
    for (int i = n; i <= k; ++i) p[i] = '0';
    p += k + 1;
    if (n > k + 1) {
      *p = '.';
      std::memcpy(p + 1, first + k + 1, 16);
      p += n - k;
    }
  } else {
    std::memcpy(p, "0.00000", 8);  // k >= -4: at most three zeros after the point
    p += 1 - k;
    std::memcpy(p, first, 16);
    p += n;
  }
  return p;
}

}  // namespace

char* format_number(char* p, double v, const NumberFormat& format) {
  if (v == 0) {
    *p = '0';
    return p + 1;
  }
  if (!format.lossless && !reference_paths())
    if (char* end = format_general_fast(p, v, format.precision)) return end;
  return format_number_reference(p, v, format);
}

bool looks_like_number(std::string_view s) {
  double v;
  const NumberError e = parse_number(s, v);
  if (e == NumberError::None || e == NumberError::NotFinite || e == NumberError::OutOfRange) return true;
  // Written like a number even if it is not one: no column name starts so, and taking such a
  // line for a header would drop it without a word.
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  if (i < s.size() && s[i] == '.') ++i;
  return i < s.size() && s[i] >= '0' && s[i] <= '9';
}

}  // namespace rotconv::io
