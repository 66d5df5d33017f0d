// Exact decimals and sample times: parsing as written, exact comparison and arithmetic, the
// text of key and grid times (core/sampling.hpp's rule), and the grid itself.
#include <doctest/doctest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "core/decimal.hpp"
#include "core/sampling.hpp"

using namespace rotconv::core;

namespace {

Rational dec(const char* text) {
  const auto d = parse_decimal(text);
  REQUIRE(d);
  return to_rational(*d);
}

std::string fixed(const Rational& r, int decimals) {
  char buf[kFixedBuffer];
  char* end = write_fixed(buf, r, decimals);
  REQUIRE(end);
  return std::string(buf, end);
}

// A key time written as read.
std::string as_read(const char* text) {
  const auto d = parse_decimal(text);
  REQUIRE(d);
  return fixed(to_rational(*d), d->decimals);
}

std::string sample_text(const Rational& t, int key_decimals, int precision = 15) {
  char buf[kFixedBuffer];
  char* end = write_time(buf, t, key_decimals, precision);
  REQUIRE(end);
  return std::string(buf, end);
}

// A small random generator of 64-bit words (xorshift), the same numbers on every machine.
struct XorShift {
  std::uint64_t state;
  std::uint64_t operator()() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  }
};

}  // namespace

TEST_SUITE("decimal") {
  TEST_CASE("parsing keeps the value and the decimals as written") {
    struct Case {
      const char* text;
      long long mantissa;
      int decimals;
    } cases[] = {{"1700000000.123456", 1700000000123456, 6}, {"1.5e-3", 15, 4}, {"1e3", 1000, 0}, {"1.50", 150, 2},
                 {"+1", 1, 0}, {".5", 5, 1}, {"5.", 5, 0}, {"-0.25", -25, 2}, {"1.50e1", 150, 1}, {"-0", 0, 0},
                 {"0.000", 0, 3}, {"1700000000123456789", 1700000000123456789LL, 0}, {"12E+2", 1200, 0}};
    for (const auto& c : cases) {
      CAPTURE(c.text);
      const auto d = parse_decimal(c.text);
      REQUIRE(d);
      CHECK(d->mantissa == c.mantissa);
      CHECK(d->decimals == c.decimals);
    }
    for (const char* bad : {"", "+", "-", ".", "e3", "1e", "1e+", "1x", "0x10", "inf", "1,5", "1e-400", "1e300",
                            "123456789012345678901234567890123456789"})
      CHECK_MESSAGE(!parse_decimal(bad), bad);
    CHECK(parse_decimal("12345678901234567890123456789012345678"));  // 38 digits fit
    CHECK(parse_decimal("0e999"));                                   // zero fits whatever the exponent
  }

  TEST_CASE("key times are written as read: fixed, trailing zeros dropped, never -0") {
    CHECK(as_read("1.50") == "1.5");
    CHECK(as_read("+1") == "1");
    CHECK(as_read(".5") == "0.5");
    CHECK(as_read("1e3") == "1000");
    CHECK(as_read("1.5e-3") == "0.0015");
    CHECK(as_read("-0.000") == "0");
    CHECK(as_read("-2.50") == "-2.5");
    CHECK(as_read("1700000000.123456") == "1700000000.123456");
    CHECK(as_read("1700000000123456789") == "1700000000123456789");
    CHECK(as_read("1e-20") == "0.00000000000000000001");
  }

  TEST_CASE("exact comparison, even where doubles are equal, and arithmetic") {
    CHECK(compare(dec("1700000000123456789"), dec("1700000000123456790")) < 0);
    CHECK(compare(dec("1.50"), dec("1.5")) == 0);
    CHECK(compare(dec("-1"), dec("0.5")) < 0);
    CHECK(compare(dec("0.1"), Rational{1, 10}) == 0);
    // Products beyond 128 bits: 10^37 against a number with 37 decimals.
    CHECK(compare(dec("10000000000000000000000000000000000000"), dec("1.0000000000000000000000000000000000001")) > 0);
    CHECK(compare(Rational{1, 3}, Rational{333333333333, 1000000000000}) > 0);
    const auto d = subtract(dec("1700000000.153456"), dec("1700000000.123456"));
    REQUIRE(d);
    CHECK(compare(*d, dec("0.03")) == 0);
    CHECK(to_double(*d) == 0.03);
    CHECK(to_double(dec("1700000000123456789")) == 1700000000123456789.0);
    CHECK(to_double(Rational{1, 3}) == 1.0 / 3);
    CHECK(finite_decimals(Rational{1, 8}) == 3);
    CHECK(!finite_decimals(Rational{1, 30}));
    CHECK(finite_decimals(Rational{3, 30}) == 1);
    CHECK(decimal_exponent(Rational{1, 30}) == -2);
    CHECK(decimal_exponent(dec("1700000000.5")) == 9);
    CHECK(decimal_exponent(dec("0.001")) == -3);
    CHECK(decimal_exponent(dec("999.999")) == 2);
    CHECK(!multiply(dec("10000000000000000000000000000000000000"), 100));  // does not fit
  }

  TEST_CASE("to_double is correctly rounded for every mantissa size, and gcd reduces wide parts") {
    // 17 significant digits (mantissas above 2^53, below 2^64), as from_chars reads the text.
    for (const char* text : {"0.70000000000000007", "-0.70000000000000007", "1700000000.1234567", "9007199254740993",
                             "18446744073709551615e-19", "0.30000000000000004", "12345678901234567890e-38"}) {
      double expected = 0;
      std::from_chars(text, text + std::strlen(text), expected);
      CHECK(to_double(dec(text)) == expected);
    }
    // Beyond 64 bits: the general way.
    CHECK(to_double(dec("123456789012345678901234567890")) == 123456789012345678901234567890.0);
    // gcd across the 64-bit boundary: (2^70 3) / (2^66 9) = 16 / 3.
    const Int128 two70 = Int128(1) << 70, two66 = Int128(1) << 66;
    const Rational r = reduced(Rational{two70 * 3, two66 * 9});
    CHECK((r.num == 16 && r.den == 3));
    CHECK(compare(reduced(Rational{two66 * 5, two66 * 10}), Rational{1, 2}) == 0);
    CHECK(reduced(Rational{0, 7}).den == 1);
  }

  TEST_CASE("a decimal's double is the one from_chars reads from its text, ties and all") {
    auto check = [](const std::string& text) {
      CAPTURE(text);
      const auto d = parse_decimal(text);
      REQUIRE(d);
      double expected = 0;
      const auto r = std::from_chars(text.data(), text.data() + text.size(), expected);
      REQUIRE(r.ptr == text.data() + text.size());
      const double got = to_double(*d);
      CHECK(got == expected);
      if (got == 0) CHECK(!std::signbit(got));  // -0 is read as 0, as io::parse_number does
      CHECK(to_double(to_rational(*d)) == expected);
    };
    // Exact ties between two doubles: odd integers in [2^53, 2^54) (any d with 5^d folded in:
    // (2^53 + odd) 5^d / 10^d is the tie halved d times), rounded to the even neighbour.
    XorShift next{0x9E3779B97F4A7C15ULL};
    for (int d = 0; d <= 4; ++d) {
      std::uint64_t five = 1;
      for (int i = 0; i < d; ++i) five *= 5;
      for (int k = 0; k < 200; ++k) {
        const std::uint64_t odd = (std::uint64_t{1} << 53) + ((next() % (std::uint64_t{1} << 52)) | 1);
        const std::string digits = std::to_string(odd * five);
        const std::size_t point = digits.size() - static_cast<std::size_t>(d);
        const std::string text = d > 0 ? digits.substr(0, point) + "." + digits.substr(point) : digits;
        check(text);
        check("-" + text);
      }
    }
    // Every digit count up to 19, every place of the point, and times as the doubles are
    // written (17 significant digits).
    for (int k = 0; k < 20000; ++k) {
      const int digits = 1 + static_cast<int>(next() % 19);
      std::string whole, fraction;
      const int point = static_cast<int>(next() % static_cast<std::uint64_t>(digits + 1));
      for (int i = 0; i < digits; ++i) (i < point ? whole : fraction) += static_cast<char>('0' + next() % 10);
      std::string text = whole + "." + fraction;
      if (next() % 4 == 0) text = "-" + text;
      check(text);
      double v = 0;
      std::uint64_t bits = next() >> 2;  // finite, positive: below 2^62 as bits
      std::memcpy(&v, &bits, sizeof v);
      if (v < 1e-4 || v > 1e15) continue;
      char buf[64];
      const auto end = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 17 - 1 - static_cast<int>(std::floor(std::log10(v)))).ptr;
      if (parse_decimal(std::string_view(buf, static_cast<std::size_t>(end - buf)))) check(std::string(buf, end));
    }
    char buf[kFixedBuffer];
    CHECK(std::string(buf, write_fixed(buf, std::int64_t{0}, 3)) == "0");
    CHECK(std::string(buf, write_fixed(buf, INT64_MIN, 19)) == "-0.9223372036854775808");
    check("0");
    check("-0.000");
    check("18446744073709551615");
    check("1.8446744073709551615");
    check("9007199254740993");
    check("0.9007199254740993");
  }

  TEST_CASE("the common decimals' quick ways agree with the general ones") {
    XorShift next{0x2545F4914F6CDD1DULL};
    for (int k = 0; k < 20000; ++k) {
      // Parsing: digits and a point (eight at a time where they can be), against the same
      // text with "e0", which the general way reads.
      const int digits = 1 + static_cast<int>(next() % 24);
      std::string whole, fraction;
      const int point = static_cast<int>(next() % static_cast<std::uint64_t>(digits + 1));
      for (int i = 0; i < digits; ++i) (i < point ? whole : fraction) += static_cast<char>('0' + next() % 10);
      std::string text = (next() % 3 == 0 ? "-" : "") + whole + (next() % 8 == 0 && fraction.empty() ? "" : ".") + fraction;
      if (next() % 16 == 0) text[next() % text.size()] = static_cast<char>("/:;?a. \xff\xfa\x01"[next() % 10]);  // now and then not one
      CAPTURE(text);
      const auto quick = parse_decimal(text), general = parse_decimal(text + "e0");
      REQUIRE(quick.has_value() == general.has_value());
      if (!quick) continue;
      CHECK(quick->mantissa == general->mantissa);
      CHECK(quick->decimals == general->decimals);
      // Writing: the digits in place against the text made by hand (the point put in, trailing
      // zeros and a bare point dropped, a zero before the point).
      const int places = static_cast<int>(next() % 39);
      const Rational r{quick->mantissa, 1};
      if (quick->mantissa == 0) continue;
      const UInt128 m = quick->mantissa < 0 ? UInt128(0) - static_cast<UInt128>(quick->mantissa) : static_cast<UInt128>(quick->mantissa);
      std::string integer;  // m's digits, the last first, then the right way round
      for (UInt128 v = m; v != 0; v /= 10) integer += static_cast<char>('0' + static_cast<int>(v % 10));
      std::reverse(integer.begin(), integer.end());
      const std::string all =
          std::string(static_cast<std::size_t>(std::max(0, places + 1 - static_cast<int>(integer.size()))), '0') + integer;
      std::string expected = all.substr(0, all.size() - static_cast<std::size_t>(places));
      std::string after = all.substr(all.size() - static_cast<std::size_t>(places));
      while (!after.empty() && after.back() == '0') after.pop_back();
      if (!after.empty()) expected += "." + after;
      if (quick->mantissa < 0) expected = "-" + expected;
      CHECK(fixed(Rational{quick->mantissa, power_of_ten(places)}, places) == expected);
      if (quick->mantissa >= INT64_MIN && quick->mantissa <= INT64_MAX && places <= 19) {  // in 64 bits, the same
        char buf[kFixedBuffer];
        CHECK(std::string(buf, write_fixed(buf, static_cast<std::int64_t>(quick->mantissa), places)) == expected);
      }
      CHECK(fixed(r, 0) == (quick->mantissa < 0 ? "-" : "") + integer);
    }
  }

  TEST_CASE("rounding is to nearest, half away from zero") {
    CHECK(fixed(dec("0.125"), 2) == "0.13");
    CHECK(fixed(dec("-0.125"), 2) == "-0.13");
    CHECK(fixed(dec("0.124"), 2) == "0.12");
    CHECK(fixed(dec("-0.004"), 2) == "0");
    CHECK(fixed(dec("9.999"), 2) == "10");
    CHECK(fixed(Rational{2, 3}, 0) == "1");
  }

  TEST_CASE("sample times: exact where finite, else the larger of the keys' decimals and 15 digits") {
    CHECK(sample_text(Rational{1, 30}, 0) == "0.0333333333333333");
    CHECK(sample_text(Rational{31, 30}, 0) == "1.03333333333333");
    CHECK(sample_text(Rational{1, 3}, 0, 17) == "0.33333333333333333");
    CHECK(sample_text(Rational{1, 3}, 0, 3) == "0.333");
    // Epoch seconds with microseconds at 30 per second: six decimals, not 15 digits' five.
    const auto t = add(dec("1700000000.123456"), Rational{1, 30});
    REQUIRE(t);
    CHECK(sample_text(*t, 6) == "1700000000.156789");
    CHECK(sample_text(*t, 0) == "1700000000.15679");
    // Nanoseconds at 30 per second: whole nanoseconds.
    const auto ns = add(dec("1700000000123456789"), Rational{1000000000, 30});
    REQUIRE(ns);
    CHECK(sample_text(*ns, 0) == "1700000000156790122");
    // Finite: exact, whatever the precision.
    CHECK(sample_text(dec("1700000000.12345"), 6, 3) == "1700000000.12345");
    CHECK(sample_text(dec("0.00001"), 0) == "0.00001");
  }

  TEST_CASE("the grid: t0 + k s exactly, never drifting, with its decimals") {
    const auto grid = TimeGrid::make(dec("1700000000.123456"), *reciprocal(dec("100")));
    REQUIRE(grid);
    CHECK(grid->decimals() == 6);
    const auto t = grid->at(1000000000);  // ten million seconds later
    REQUIRE(t);
    CHECK(compare(*t, dec("1710000000.123456")) == 0);
    CHECK(grid->offset(3) == 0.03);
    const auto thirty = TimeGrid::make(dec("0"), *reciprocal(dec("30")));
    REQUIRE(thirty);
    CHECK(!thirty->decimals());
    CHECK(compare(*thirty->at(30), dec("1")) == 0);
    const auto fps = TimeGrid::make(dec("0"), *reciprocal(dec("29.97")));
    REQUIRE(fps);
    CHECK(compare(*fps->at(2997), dec("100")) == 0);
    CHECK(!TimeGrid::make(dec("0"), Rational{0, 1}));
  }

  TEST_CASE("a grid time within a billionth of a step of a key's time snaps to it, no further") {
    const Rational step{1, 100};
    CHECK(snaps(dec("0.03"), dec("0.029999999999999999"), step));
    CHECK(snaps(dec("4999.99"), dec("4999.9899999999998"), step));
    CHECK(!snaps(dec("0.03"), dec("0.0300001"), step));
    // Nanosecond keys 1 ns apart, sampled every half nanosecond: never merged.
    CHECK(!snaps(dec("1700000000123456789.5"), dec("1700000000123456790"), Rational{1, 2}));
  }
}
