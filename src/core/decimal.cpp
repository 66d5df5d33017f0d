#include "core/decimal.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace rotconv::core {

namespace {

struct Powers {
  Int128 p[kMaxDigits + 1];
  constexpr Powers() : p{} {
    Int128 x = 1;
    for (int i = 0; i <= kMaxDigits; ++i) {
      p[i] = x;
      if (i < kMaxDigits) x *= 10;
    }
  }
};
constexpr Powers kPowers;

struct Fives {  // 5^n for n <= 19 (< 2^45)
  std::uint64_t p[20];
  constexpr Fives() : p{} {
    std::uint64_t x = 1;
    for (int i = 0; i < 20; ++i, x *= 5) p[i] = x;
  }
};
constexpr Fives kFives;

UInt128 magnitude(Int128 v) { return v < 0 ? UInt128(0) - static_cast<UInt128>(v) : static_cast<UInt128>(v); }

// Euclid's, in 64 bits once both fit (as times' parts mostly do): a 128-bit remainder costs a
// library call a step.
UInt128 gcd(UInt128 a, UInt128 b) {
  while (b != 0 && (a | b) >> 64 != 0) {
    const UInt128 t = a % b;
    a = b;
    b = t;
  }
  std::uint64_t x = static_cast<std::uint64_t>(a), y = static_cast<std::uint64_t>(b);
  if (b == 0) return a;
  while (y != 0) {
    const std::uint64_t t = x % y;
    x = y;
    y = t;
  }
  return x;
}

// The 256-bit product of two unsigned 128-bit numbers, as (high, low) halves.
struct U256 {
  UInt128 hi, lo;
};
U256 multiply_wide(UInt128 a, UInt128 b) {
  const UInt128 mask = (UInt128(1) << 64) - 1;
  const UInt128 a0 = a & mask, a1 = a >> 64, b0 = b & mask, b1 = b >> 64;
  const UInt128 p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const UInt128 mid = (p00 >> 64) + (p01 & mask) + (p10 & mask);
  return {p11 + (p01 >> 64) + (p10 >> 64) + (mid >> 64), (p00 & mask) | (mid << 64)};
}
int compare_wide(const U256& a, const U256& b) {
  if (a.hi != b.hi) return a.hi < b.hi ? -1 : 1;
  if (a.lo != b.lo) return a.lo < b.lo ? -1 : 1;
  return 0;
}

bool checked_multiply(Int128 a, Int128 b, Int128& r) { return !__builtin_mul_overflow(a, b, &r); }
bool checked_add(Int128 a, Int128 b, Int128& r) { return !__builtin_add_overflow(a, b, &r); }

// A result is kept only while both its parts stay below 10^38 in size, so that two of them can
// always be aligned and compared.
bool fits(const Rational& r) { return magnitude(r.num) < static_cast<UInt128>(kPowers.p[kMaxDigits]) &&
                                      static_cast<UInt128>(r.den) < static_cast<UInt128>(kPowers.p[kMaxDigits]); }

std::optional<Rational> kept(const Rational& r) {
  const Rational c = reduced(r);
  if (!fits(c)) return std::nullopt;
  return c;
}

// The run of digits from text[j]: v becomes v 10^k + their value (k of them, modulo 2^64), and
// the place after them is returned. (Eight at a time, a little-endian word's bytes told digits
// by masks, cost as many instructions for a time's 17 digits: tests/bench/README.md.)
[[gnu::always_inline]] inline std::size_t add_digits(std::string_view text, std::size_t j, std::uint64_t& v) {
  const std::size_t n = text.size();
  for (; j < n && text[j] >= '0' && text[j] <= '9'; ++j) v = v * 10 + static_cast<std::uint64_t>(text[j] - '0');
  return j;
}

}  // namespace

Int128 power_of_ten(int n) { return kPowers.p[n]; }

std::size_t read_common_decimal(std::string_view text, Decimal& d) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  bool negative = false;
  if (i < n && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  // Digits with a point perhaps, at most 19 in all: a 64-bit sum, no digit counting.
  std::uint64_t v = 0;  // wraps past 19 digits, unused then
  std::size_t j = add_digits(text, i, v);
  std::size_t count = j - i, fraction = 0;
  if (j < n && text[j] == '.') {
    const std::size_t point = ++j;
    j = add_digits(text, j, v);
    fraction = j - point;
    count += fraction;
  }
  if (count == 0 || count > 19) return 0;
  const Int128 m = static_cast<Int128>(v);
  d = Decimal{negative ? -m : m, static_cast<int>(fraction)};
  return j;
}

std::optional<Decimal> parse_decimal(std::string_view text) {
  const std::size_t n = text.size();
  {  // The common case, the whole text: the same decimal as the general way below.
    Decimal d;
    if (n > 0 && read_common_decimal(text, d) == n) return d;
  }
  std::size_t i = 0;
  bool negative = false;
  if (i < n && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  Int128 mantissa = 0;
  std::uint64_t low = 0;  // the mantissa while it has at most 19 digits (10^19 < 2^64): cheaper sums
  int digits = 0;       // significant digits in the mantissa (leading zeros not counted)
  int fraction = 0;     // digits after the point
  bool any = false;
  auto digit = [&](char ch) {
    any = true;
    if (digits == 0 && ch == '0') return true;
    if (++digits > kMaxDigits) return false;
    if (digits <= 19) {
      low = low * 10 + static_cast<std::uint64_t>(ch - '0');
    } else {
      if (digits == 20) mantissa = low;
      mantissa = mantissa * 10 + (ch - '0');
    }
    return true;
  };
  for (; i < n && text[i] >= '0' && text[i] <= '9'; ++i)
    if (!digit(text[i])) return std::nullopt;
  if (i < n && text[i] == '.') {
    for (++i; i < n && text[i] >= '0' && text[i] <= '9'; ++i) {
      if (!digit(text[i])) return std::nullopt;
      ++fraction;
    }
  }
  if (!any) return std::nullopt;
  if (digits <= 19) mantissa = low;
  long exponent = 0;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < n && (text[i] == '+' || text[i] == '-')) eneg = text[i++] == '-';
    if (i == n) return std::nullopt;
    for (; i < n && text[i] >= '0' && text[i] <= '9'; ++i) {
      exponent = exponent * 10 + (text[i] - '0');
      if (exponent > 100000) return std::nullopt;
    }
    if (eneg) exponent = -exponent;
  }
  if (i != n) return std::nullopt;
  long decimals = fraction - exponent;
  if (decimals < 0) {  // 1e3: 1000, with no decimals
    if (-decimals > kMaxDigits) return mantissa == 0 ? std::optional<Decimal>(Decimal{0, 0}) : std::nullopt;
    Int128 m;
    if (!checked_multiply(mantissa, kPowers.p[-decimals], m) || m >= kPowers.p[kMaxDigits]) return std::nullopt;
    mantissa = m;
    decimals = 0;
  }
  if (decimals > kMaxDigits) {
    if (mantissa != 0) return std::nullopt;
    decimals = kMaxDigits;
  }
  return Decimal{negative ? -mantissa : mantissa, static_cast<int>(decimals)};
}

Rational to_rational(const Decimal& d) { return {d.mantissa, kPowers.p[d.decimals]}; }

Rational reduced(const Rational& a) {
  const UInt128 g = gcd(magnitude(a.num), static_cast<UInt128>(a.den));
  if (g <= 1) return a;
  return {a.num / static_cast<Int128>(g), a.den / static_cast<Int128>(g)};
}

Rational absolute(const Rational& a) { return {a.num < 0 ? -a.num : a.num, a.den}; }

int compare(const Rational& a, const Rational& b) {
  const int sa = (a.num > 0) - (a.num < 0), sb = (b.num > 0) - (b.num < 0);
  if (sa != sb) return sa < sb ? -1 : 1;
  if (sa == 0) return 0;
  if (a.den == b.den) return a.num < b.num ? -1 : a.num > b.num ? 1 : 0;  // decimals of the same places
  const int c = compare_wide(multiply_wide(magnitude(a.num), static_cast<UInt128>(b.den)),
                             multiply_wide(magnitude(b.num), static_cast<UInt128>(a.den)));
  return sa > 0 ? c : -c;
}

std::optional<Rational> add(const Rational& a, const Rational& b) {
  if (a.den == b.den) {  // decimals of the same places: no alignment
    Int128 num;
    if (!checked_add(a.num, b.num, num)) return std::nullopt;
    return kept({num, a.den});
  }
  const Int128 g = static_cast<Int128>(gcd(static_cast<UInt128>(a.den), static_cast<UInt128>(b.den)));
  const Int128 fa = b.den / g, fb = a.den / g;  // lcm = a.den * fa = b.den * fb
  Int128 den, x, y, num;
  if (!checked_multiply(a.den, fa, den) || !checked_multiply(a.num, fa, x) || !checked_multiply(b.num, fb, y) ||
      !checked_add(x, y, num))
    return std::nullopt;
  return kept({num, den});
}

std::optional<Rational> subtract(const Rational& a, const Rational& b) { return add(a, {-b.num, b.den}); }

std::optional<Rational> multiply(const Rational& a, Int128 k) {
  const Rational r = reduced(a);
  const Int128 g = static_cast<Int128>(gcd(magnitude(k), static_cast<UInt128>(r.den)));
  Int128 num;
  if (g == 0 || !checked_multiply(r.num, k / g, num)) return std::nullopt;
  return kept({num, r.den / g});
}

std::optional<Rational> divide(const Rational& a, Int128 k) {
  if (k == 0) return std::nullopt;
  const Rational r = reduced(a);
  const Int128 g = static_cast<Int128>(gcd(magnitude(r.num), magnitude(k)));
  Int128 den;
  const Int128 kk = k / (g == 0 ? 1 : g);
  if (!checked_multiply(r.den, kk < 0 ? -kk : kk, den)) return std::nullopt;
  const Int128 num = (g == 0 ? r.num : r.num / g) * (kk < 0 ? -1 : 1);
  return kept({num, den});
}

std::optional<Rational> reciprocal(const Rational& a) {
  if (a.num == 0) return std::nullopt;
  return kept(a.num < 0 ? Rational{-a.den, -a.num} : Rational{a.den, a.num});
}

namespace {

// m / 10^d correctly rounded (to nearest, ties to even, as from_chars reads "m e-d"), for a
// 64-bit m and 0 <= d <= 19, in 64-bit integers: m / 10^d = (m / 5^d) 2^-d, and m / 5^d is
// divided out (long division, as many bits a step as the remainder has room for) to a quotient
// of at least 55 bits: its top 53 the significand, the rest and the remainder the rounding.
double quotient_of_power_of_ten(std::uint64_t m, int d) {
  if (m < (std::uint64_t{1} << 53)) {
    // Both exact in a double (10^d for d <= 22): one correctly rounded division.
    return static_cast<double>(m) / static_cast<double>(static_cast<std::uint64_t>(kPowers.p[d]));
  }
  const std::uint64_t five = kFives.p[d];  // < 2^45
  const int room = __builtin_clzll(five);  // a remainder (< five) shifted by this stays in 64 bits
  std::uint64_t q = m / five, r = m % five;  // q >= 2^53 / 5^19 > 0
  int bits = 64 - __builtin_clzll(q), shifted = 0;
  while (bits < 55) {
    const int k = std::min(room, 55 - bits);
    r <<= k;
    q = (q << k) | (r / five);  // r / five < 2^k
    r %= five;
    shifted += k;
    bits += k;
  }
  const int shift = bits - 53;  // >= 2
  std::uint64_t significand = q >> shift;
  const std::uint64_t rest = q & ((std::uint64_t{1} << shift) - 1), half = std::uint64_t{1} << (shift - 1);
  if (rest > half || (rest == half && (r != 0 || (significand & 1) != 0))) ++significand;  // 2^53 at most: exact
  // significand 2^(shift - shifted - d): a normal double (between 2^-11 and 2^64), the power of
  // two made from its bits.
  const int exponent = shift - shifted - d;
  const std::uint64_t scale_bits = static_cast<std::uint64_t>(1023 + exponent) << 52;
  double scale;
  std::memcpy(&scale, &scale_bits, sizeof scale);
  return static_cast<double>(significand) * scale;
}

// The digits of v > 0 (at most 20).
int digit_count(std::uint64_t v) {
  const int t = (64 - __builtin_clzll(v)) * 1233 >> 12;  // floor(log10(2^bits)): the count or one less
  return t + 1 - (v < static_cast<std::uint64_t>(kPowers.p[t]) ? 1 : 0);
}

// v / 10^fraction (v > 0) in fixed notation, trailing zeros after the point dropped and a bare
// point with them: written in place from its length, the last digit first.
char* write_point(char* p, std::uint64_t v, int fraction) {
  while (fraction > 0 && v % 10 == 0) {
    v /= 10;
    --fraction;
  }
  const int digits = digit_count(v);
  const int whole = digits > fraction ? digits - fraction : 1;  // "0" before the point if no digit is
  char* const end = p + whole + (fraction > 0 ? fraction + 1 : 0);
  char* b = end;
  for (int k = 0; k < fraction; ++k, v /= 10) *--b = static_cast<char>('0' + v % 10);  // zeros once v runs out
  if (fraction > 0) *--b = '.';
  for (; b > p; v /= 10) *--b = static_cast<char>('0' + v % 10);
  return end;
}

}  // namespace

double to_double(const Decimal& d) {
  const UInt128 m = magnitude(d.mantissa);
  if (m >> 64 == 0 && d.decimals <= 19) {
    const double v = quotient_of_power_of_ten(static_cast<std::uint64_t>(m), d.decimals);
    return d.mantissa < 0 ? -v : v;
  }
  return to_double(to_rational(d));
}

double to_double(const Rational& r) {
  constexpr Int128 k53 = Int128(1) << 53;
  const UInt128 m = magnitude(r.num);
  if (m < static_cast<UInt128>(k53)) {
    // Both exact in a double (in 64 bits, converted without the 128-bit library call): one
    // correctly rounded division.
    if (r.den < k53) return static_cast<double>(static_cast<std::int64_t>(r.num)) / static_cast<double>(static_cast<std::int64_t>(r.den));
    // Exact powers of ten up to 10^22 in a double: likewise.
    for (int d = 16; d <= 22; ++d)  // 10^15 < 2^53 <= 10^16
      if (r.den == kPowers.p[d]) return static_cast<double>(static_cast<std::int64_t>(r.num)) / static_cast<double>(kPowers.p[d]);
  }
  // A decimal with a 64-bit mantissa (a time written with 17 significant digits): exactly, as
  // from_chars would read its text "mantissa e-d".
  if (m >> 64 == 0 && r.den >> 64 == 0)
    for (int d = 0; d <= 19; ++d)  // 10^19 < 2^64
      if (static_cast<std::uint64_t>(r.den) == static_cast<std::uint64_t>(kPowers.p[d])) {
        const double v = quotient_of_power_of_ten(static_cast<std::uint64_t>(m), d);
        return r.num < 0 ? -v : v;
      }
  if (const auto d = finite_decimals(r); d && *d <= kMaxDigits) {
    char buf[kFixedBuffer];
    if (char* end = write_fixed(buf, r, *d)) {
      double v = 0;
      std::from_chars(buf, end, v);
      return v;
    }
  }
  return static_cast<double>(static_cast<long double>(r.num) / static_cast<long double>(r.den));
}

std::optional<int> finite_decimals(const Rational& r) {
  Rational c = reduced(r);
  Int128 den = c.den;
  int twos = 0, fives = 0;
  while (den % 2 == 0) {
    den /= 2;
    ++twos;
  }
  while (den % 5 == 0) {
    den /= 5;
    ++fives;
  }
  if (den != 1) return std::nullopt;
  return twos > fives ? twos : fives;
}

int decimal_exponent(const Rational& r) {
  const UInt128 m = magnitude(r.num), den = static_cast<UInt128>(r.den);
  // An estimate from the doubles, then corrected exactly: 10^e <= m / den < 10^(e+1).
  int e = static_cast<int>(std::floor(std::log10(static_cast<long double>(m)) - std::log10(static_cast<long double>(den))));
  auto at_least = [&](int x) {  // m / den >= 10^x
    if (x >= 0) return compare_wide(multiply_wide(m, 1), multiply_wide(den, static_cast<UInt128>(kPowers.p[x < kMaxDigits ? x : kMaxDigits]))) >= 0;
    const int y = -x < kMaxDigits ? -x : kMaxDigits;
    return compare_wide(multiply_wide(m, static_cast<UInt128>(kPowers.p[y])), multiply_wide(den, 1)) >= 0;
  };
  while (!at_least(e)) --e;
  while (at_least(e + 1)) ++e;
  return e;
}

char* write_fixed(char* p, std::int64_t v, int decimals) {
  if (v == 0) {  // never "-0"
    *p++ = '0';
    return p;
  }
  if (v < 0) *p++ = '-';
  return write_point(p, v < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v), decimals);
}

char* write_fixed(char* p, const Rational& r, int decimals) {
  const UInt128 m = magnitude(r.num), den = static_cast<UInt128>(r.den);
  // q = round(m 10^decimals / den), half away from zero; exactly m 10^decimals / den when den
  // divides the power of ten (a decimal written with its own decimals, as key times are).
  const UInt128 power = static_cast<UInt128>(kPowers.p[decimals]);
  UInt128 q;
  if (decimals <= 19 && den >> 64 == 0 && m >> 64 == 0) {
    // Both in 64 bits (a time's decimal, a grid's): the same q without 128-bit divisions.
    const std::uint64_t p64 = static_cast<std::uint64_t>(power), d64 = static_cast<std::uint64_t>(den);
    if (p64 % d64 == 0) {
      q = static_cast<UInt128>(static_cast<std::uint64_t>(m)) * (p64 / d64);
    } else {
      const UInt128 scaled = static_cast<UInt128>(static_cast<std::uint64_t>(m)) * p64;
      q = scaled / den;
      const UInt128 rest = scaled % den;
      if (rest >= den - rest) ++q;
    }
  } else if (power % den == 0) {
    if (__builtin_mul_overflow(m, power / den, &q)) return nullptr;
  } else {
    UInt128 scaled;
    if (__builtin_mul_overflow(m, power, &scaled)) return nullptr;
    q = scaled / den;
    const UInt128 rest = scaled % den;
    if (rest >= den - rest) ++q;
  }
  if (q == 0) {  // never "-0"
    *p++ = '0';
    return p;
  }
  if (r.num < 0) *p++ = '-';
  if (q >> 64 == 0) return write_point(p, static_cast<std::uint64_t>(q), decimals);
  // Beyond 64 bits: the trailing zeros after the point dropped, then the digits from the last,
  // the point before the last `fraction` of them (with zeros before the first digit up to one
  // before the point).
  char digits[kFixedBuffer + 2];
  char* const end = digits + sizeof digits;
  char* b = end;
  int fraction = decimals;
  auto write = [&](auto v) {
    while (fraction > 0 && v % 10 == 0) {
      v /= 10;
      --fraction;
    }
    int k = 0;
    do {
      *--b = static_cast<char>('0' + static_cast<int>(v % 10));
      v /= 10;
      if (++k == fraction) *--b = '.';
    } while (v != 0 || k <= fraction);
  };
  write(q);
  return std::copy(b, end, p);
}

}  // namespace rotconv::core
