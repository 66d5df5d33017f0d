// The number policy: which spellings are numbers, and how numbers are written.
#include <doctest/doctest.h>

#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

#include "io/number.hpp"

using namespace rotconv::io;

namespace {

NumberError parse(const char* s, double* out = nullptr) {
  double v = -12345;
  const NumberError e = parse_number(s, v);
  if (out) *out = v;
  return e;
}

std::string fmt(double v, int precision = 15, bool lossless = false) {
  char buf[kNumberBuffer];
  return std::string(buf, format_number(buf, v, {precision, lossless}));
}

}  // namespace

TEST_SUITE("number") {
  TEST_CASE("accepted spellings") {
    double v;
    CHECK(parse("5", &v) == NumberError::None);
    CHECK(v == 5);
    CHECK(parse("-90", &v) == NumberError::None);
    CHECK(v == -90);
    CHECK(parse("+.5", &v) == NumberError::None);
    CHECK(v == 0.5);
    CHECK(parse("5.", &v) == NumberError::None);
    CHECK(v == 5);
    CHECK(parse(".5", &v) == NumberError::None);
    CHECK(parse("1e-3", &v) == NumberError::None);
    CHECK(v == 0.001);
    CHECK(parse("2E+5", &v) == NumberError::None);
    CHECK(v == 2e5);
    CHECK(parse("0.70710678118654757", &v) == NumberError::None);
    CHECK(v == std::sqrt(0.5));
    CHECK(parse("1e-400", &v) == NumberError::None);  // rounds to 0, like any decimal to a double
    CHECK(v == 0);
    CHECK(!std::signbit(v));
    CHECK(parse("-1e-400", &v) == NumberError::None);
    CHECK(!std::signbit(v));
    CHECK(parse("-0", &v) == NumberError::None);
    CHECK(!std::signbit(v));
    CHECK(parse("4.9e-324", &v) == NumberError::None);
    CHECK(v > 0);
  }

  TEST_CASE("rejected spellings") {
    for (const char* s : {"abc", "0x10", "1e", "--5", "+-5", "+", "-", ".", "1,5", "1_000", "5e5.5", "1 2", "\xef\xbc\x91"})
      CHECK(parse(s) == NumberError::NotANumber);
    for (const char* s : {"nan", "NaN", "-inf", "inf", "Infinity", "+inf"}) CHECK(parse(s) != NumberError::None);
    CHECK(parse("nan") == NumberError::NotFinite);
    CHECK(parse("-inf") == NumberError::NotFinite);
    CHECK(parse("1e400") == NumberError::OutOfRange);
    CHECK(parse("-1e400") == NumberError::OutOfRange);
    CHECK(parse("") == NumberError::Empty);
  }

  TEST_CASE("parsing ignores the locale") {
    // A locale whose decimal point is a comma. CI generates de_DE.UTF-8 (Debian's locales,
    // locale-gen) and sets ROTCONV_REQUIRE_LOCALE=1, so there the test cannot pass vacuously.
    const char* old = std::setlocale(LC_ALL, nullptr);
    const std::string saved = old ? old : "C";
    const char* got = nullptr;
    for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"})
      if ((got = std::setlocale(LC_ALL, name))) break;
    const char* required = std::getenv("ROTCONV_REQUIRE_LOCALE");
    if (!got) {
      if (required && std::string(required) == "1") FAIL("no de_DE or fr_FR locale, but ROTCONV_REQUIRE_LOCALE=1");
      MESSAGE("no locale with a decimal comma on this machine: the test is skipped");
      return;
    }
    // The locale really is in force: the C library now reads and writes a decimal comma.
    REQUIRE(std::string(std::localeconv()->decimal_point) == ",");
    CHECK(std::strtod("1,5", nullptr) == 1.5);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", 1.5);
    CHECK(std::string(buf) == "1,5");
    // rotconv does not follow it.
    double v = 0;
    CHECK(parse("1.5", &v) == NumberError::None);
    CHECK(v == 1.5);
    CHECK(parse("1,5", &v) == NumberError::NotANumber);
    CHECK(parse("2.25", &v) == NumberError::None);
    CHECK(v == 2.25);
    CHECK(fmt(1.5) == "1.5");
    CHECK(fmt(-0.125, 15, true) == "-0.125");
    CHECK(fmt(1e-7) == "1e-07");
    std::setlocale(LC_ALL, saved.c_str());
  }

  TEST_CASE("messages quote the token, escaped and cut") {
    CHECK(describe(NumberError::NotANumber, "abc") == "'abc' is not a number");
    CHECK(describe(NumberError::NotFinite, "nan") == "'nan' is not a finite number");
    CHECK(describe(NumberError::Empty, "") == "empty field, expected a number");
    CHECK(quote(std::string("a\0b", 3)) == "'a\\x00b'");
    CHECK(quote("\xff") == "'\\xff'");
    const std::string longer(1000, '7');
    CHECK(quote(longer) == "'" + std::string(40, '7') + "'... (1000 characters)");
  }

  TEST_CASE("escaped: whole, no byte that can act on a terminal (issue 20, item 14)") {
    CHECK(escaped("pose.orientation") == "pose.orientation");
    CHECK(escaped("\x1b[31mred") == "\\x1b[31mred");
    CHECK(escaped(std::string("a\0b\x7f", 4)) == "a\\x00b\\x7f");
    CHECK(escaped("caf\xc3\xa9 \xff\xc3") == "caf\xc3\xa9 \\xff\\xc3");  // é kept; broken bytes not
    CHECK(escaped("\xc2\x9b") == "\\xc2\\x9b");  // a C1 control (CSI) is not shown
    CHECK(escaped("a\\b") == "a\\x5cb");
    const std::string longer(1000, '7');
    CHECK(escaped(longer) == longer);  // never cut
    CHECK(!needs_escape("a b\\c"));  // a backslash alone is no reason to escape
    CHECK(needs_escape("a\tb"));
    CHECK(needs_escape("\xff"));
  }

  TEST_CASE("formatting: 15 significant digits, trailing zeros dropped, never -0") {
    CHECK(fmt(0.70710678118654757) == "0.707106781186548");
    CHECK(fmt(90) == "90");
    CHECK(fmt(1) == "1");
    CHECK(fmt(-0.0) == "0");
    CHECK(fmt(0.1) == "0.1");
    CHECK(fmt(1e-5) == "1e-05");
    CHECK(fmt(6.123233995736766e-17) == "6.12323399573677e-17");
    CHECK(fmt(2.0 / 3, 3) == "0.667");
    CHECK(fmt(0.1 + 0.2, 17) == "0.30000000000000004");
    CHECK(fmt(0.1 + 0.2, 15, true) == "0.30000000000000004");
    CHECK(fmt(0.5, 15, true) == "0.5");
    CHECK(fmt(-0.0, 15, true) == "0");
  }
}

TEST_SUITE("number") {
  TEST_CASE("the fast formatter writes exactly what std::to_chars writes") {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> mant(1, 10);
    std::uniform_int_distribution<int> expo(-40, 40);
    std::uniform_int_distribution<std::uint64_t> bits;
    long compared = 0, differ = 0;
    auto compare = [&](double v) {
      for (int precision = 1; precision <= 17; ++precision) {
        char a[kNumberBuffer], b[kNumberBuffer];
        const NumberFormat nf{precision, false};
        const std::string fast(a, format_number(a, v, nf));
        const std::string ref(b, format_number_reference(b, v, nf));
        ++compared;
        if (fast != ref) {
          ++differ;
          if (differ < 10) FAIL_CHECK(fast << " != " << ref << " (precision " << precision << ")");
        }
      }
    };
    for (int n = 0; n < 200000; ++n) {
      const double v = mant(rng) * std::pow(10.0, expo(rng));
      compare(n % 2 ? v : -v);
    }
    for (int n = 0; n < 100000; ++n) {  // any bit pattern that is a finite double
      std::uint64_t b = bits(rng);
      double v;
      std::memcpy(&v, &b, sizeof v);
      if (std::isfinite(v)) compare(v);
    }
    // Powers of ten, values next to them, ties in decimal, integers, the usual suspects.
    for (int e = -30; e <= 30; ++e) {
      const double p = std::pow(10.0, e);
      for (double v : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e300), 9.5 * p, 0.5 * p, 2.5 * p, 9.99999999999999949 * p})
        compare(v);
    }
    for (double v : {0.125, 0.375, 2.5, 0.5, 1.5, 1234567890123455.0, 0.707106781186547524, 6.123233995736766e-17,
                     5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 90.0, 1e15, 1e16, 999999999999999.5})
      compare(v);
    CHECK(differ == 0);
    MESSAGE(compared << " formattings compared");
  }
}

TEST_SUITE("number") {
  TEST_CASE("every double written with 17 digits reads back to itself") {
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<std::uint64_t> bits;
    long compared = 0, differ = 0;
    for (int n = 0; n < 200000; ++n) {
      std::uint64_t bv = bits(rng);
      double v;
      std::memcpy(&v, &bv, 8);
      if (!std::isfinite(v) || v == 0) continue;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      double a = -1;
      ++compared;
      if (parse_number(buf, a) != NumberError::None || std::memcmp(&a, &v, 8) != 0) {
        ++differ;
        if (differ < 10) FAIL_CHECK(buf);
      }
    }
    CHECK(differ == 0);
    MESSAGE(compared << " parses compared");
  }
}
