// The number policy: which spellings are numbers, and how numbers are written.
#include <doctest/doctest.h>

#include <clocale>
#include <cmath>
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
  char buf[40];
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
    const char* old = std::setlocale(LC_ALL, nullptr);
    const std::string saved = old ? old : "C";
    if (std::setlocale(LC_ALL, "de_DE.UTF-8") || std::setlocale(LC_ALL, "fr_FR.UTF-8")) {
      double v;
      CHECK(parse("1.5", &v) == NumberError::None);
      CHECK(v == 1.5);
      CHECK(fmt(1.5) == "1.5");
    }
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
