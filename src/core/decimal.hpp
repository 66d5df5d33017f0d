// Exact decimal and rational numbers, for resample's times: a key's time as it was written, and
// sample times t0 + k * step without rounding.
//
// A Decimal is mantissa / 10^decimals, with `decimals` the number of digits after the point
// once the exponent is applied (never negative): "1.50" is 150 / 10^2, "1.5e-3" is 15 / 10^4,
// "1e3" is 1000 / 10^0. A Rational is num / den with den > 0. Both hold 128-bit integers; a
// value that does not fit (more than kMaxDigits digits or decimals) is reported as such, and
// the caller falls back to doubles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace rotconv::core {

__extension__ typedef __int128 Int128;
__extension__ typedef unsigned __int128 UInt128;

// The most digits of a mantissa and the most decimals: 10^38 < 2^127, so that any mantissa and
// any power of ten used to align two decimals fit a signed 128-bit integer.
inline constexpr int kMaxDigits = 38;

struct Decimal {
  Int128 mantissa = 0;
  int decimals = 0;  // 0..kMaxDigits
};

struct Rational {
  Int128 num = 0;
  Int128 den = 1;  // > 0
};

// The syntax of io/number.hpp: [+-] digits [. digits] [(e|E) [+-] digits], at least one digit
// before or after the point. Nothing if the text is not that, or the value does not fit.
std::optional<Decimal> parse_decimal(std::string_view text);

// The common decimal at the start of text, as parse_decimal reads it: [+-] digits [. digits],
// 1 to 19 digits in all. Its length (what follows it is the caller's to judge: parse_decimal
// takes it where it is the whole text), or 0 if the text does not start so (then *d is
// unchanged).
std::size_t read_common_decimal(std::string_view text, Decimal& d);

// 10^n for 0 <= n <= kMaxDigits.
Int128 power_of_ten(int n);

Rational to_rational(const Decimal& d);

// Exact comparison (-1, 0, 1); never overflows (products are formed in 256 bits).
int compare(const Rational& a, const Rational& b);

// Exact arithmetic, the results reduced; nothing where a result does not fit.
std::optional<Rational> add(const Rational& a, const Rational& b);
std::optional<Rational> subtract(const Rational& a, const Rational& b);
std::optional<Rational> multiply(const Rational& a, Int128 k);
std::optional<Rational> divide(const Rational& a, Int128 k);  // k != 0
std::optional<Rational> reciprocal(const Rational& a);        // a != 0
Rational reduced(const Rational& a);
Rational absolute(const Rational& a);

// The nearest double: correctly rounded where numerator and denominator are below 2^53, or the
// value is a decimal of at most 22 decimals with such a mantissa (every key time in practice);
// within an ulp or two otherwise.
double to_double(const Rational& r);
// The nearest double of a decimal, always correctly rounded (ties to even): the double
// from_chars reads from the decimal's text. In 64-bit integers for a mantissa of at most 19
// digits (every time written with 17 significant digits), by to_double of its rational otherwise.
double to_double(const Decimal& d);

// The number of decimals of the exact value if it is a finite decimal (den divides a power of
// ten), else nothing.
std::optional<int> finite_decimals(const Rational& r);

// floor(log10 |r|) for r != 0, exactly.
int decimal_exponent(const Rational& r);

// Room write_fixed needs: a sign, 38 digits before the point and as many after, the point.
inline constexpr std::size_t kFixedBuffer = 2 * kMaxDigits + 4;

// Writes r in fixed notation rounded to `decimals` digits after the point (0..kMaxDigits; half
// away from zero), then drops trailing zeros after the point and a bare point; never "-0".
// Returns the end, or nullptr (nothing written) if the rounded value does not fit 128 bits.
char* write_fixed(char* p, const Rational& r, int decimals);
// The same of v / 10^decimals exactly (0 <= decimals <= 19): a grid time's digits, made in 64
// bits.
char* write_fixed(char* p, std::int64_t v, int decimals);

}  // namespace rotconv::core
