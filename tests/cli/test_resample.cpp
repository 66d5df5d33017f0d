// resample's fast key path (a line of a time and the form's numbers, read by
// io::simple_numbers_after_first, the time read once as an exact decimal and its double made
// from it, core::to_double) against the general one (the fields, as --time-col 1 reads them):
// over random keys whose times are written every way a time may be (trailing zeros, a '+',
// exponents, 17 significant digits, more digits than the exact decimals hold, a bad one among
// them), every sampling and several methods, the same output to the byte, the same messages and
// the same exit status.
#include <doctest/doctest.h>

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "cli/in_process.hpp"

using rotconv::test::Ran;
using rotconv::test::run_rotconv;

namespace {

// Key times in microseconds, written as one of the ways below (the same value but for the 17
// significant digits of its double and the over-long text, which are read as doubles).
std::string time_text(std::int64_t micros, int way) {
  const std::int64_t whole = micros / 1000000, part = micros % 1000000;
  char buf[128];
  switch (way) {
    case 0: std::snprintf(buf, sizeof buf, "%" PRId64 ".%06" PRId64, whole, part); break;  // trailing zeros
    case 1: {  // as short as it goes
      std::snprintf(buf, sizeof buf, "%" PRId64 ".%06" PRId64, whole, part);
      std::string s = buf;
      while (s.back() == '0') s.pop_back();
      if (s.back() == '.') s.pop_back();
      return s;
    }
    case 2: std::snprintf(buf, sizeof buf, "+%" PRId64 ".%06" PRId64, whole, part); break;
    case 3: std::snprintf(buf, sizeof buf, "%" PRId64 "e-6", micros); break;
    case 4: std::snprintf(buf, sizeof buf, "%" PRId64 ".%06" PRId64 "E0", whole, part); break;
    case 5: std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(micros) / 1e6); break;
    default:  // 40 digits and more: beyond the exact decimals, read as a double
      std::snprintf(buf, sizeof buf, "%" PRId64 ".%06" PRId64 "0000000000000000000000000000000000001", whole, part);
      break;
  }
  return buf;
}

std::string random_keys(std::mt19937_64& rng, int count, bool with_bad) {
  std::uniform_int_distribution<std::int64_t> step(1, 400000);
  std::uniform_int_distribution<int> way(0, 6);
  std::normal_distribution<double> gauss;
  std::string text;
  std::int64_t micros = std::uniform_int_distribution<std::int64_t>(0, 3000000)(rng);
  for (int k = 0; k < count; ++k) {
    double q[4], n = 0;
    for (double& x : q) {
      x = gauss(rng);
      n += x * x;
    }
    n = std::sqrt(n);
    char numbers[128];
    std::snprintf(numbers, sizeof numbers, " %.17g %.17g %.17g %.17g\n", q[0] / n, q[1] / n, q[2] / n, q[3] / n);
    if (with_bad && k == count / 2) text += "nan 1 0 0 0\n";
    text += time_text(micros, way(rng)) + numbers;
    micros += step(rng);
  }
  return text;
}

}  // namespace

TEST_SUITE("resample") {
  TEST_CASE("the fast key path writes what the general one writes, to the byte") {
    std::mt19937_64 rng(20261220);
    const std::vector<std::vector<std::string>> samplings = {
        {"--fps", "100"}, {"--fps", "30"}, {"--dt", "0.25"}, {"--count", "57"}, {"--times", "1.5,2.25,3.000001"},
        {"--fps", "7", "--lossless"}, {"--dt", "0.001", "--lossless", "-t", "quat,rotvec"}};
    int compared = 0;
    for (int round = 0; round < 12; ++round) {
      const bool bad = round % 4 == 3;
      const std::string keys = random_keys(rng, 60, bad);
      for (const char* method : {"slerp", "nlerp", "squad"})
        for (const auto& sampling : samplings) {
          std::vector<std::string> args = {"resample", "-f", "quat", "--method", method, "--clamp"};
          args.insert(args.end(), sampling.begin(), sampling.end());
          if (bad) args.push_back("--keep-going");
          const Ran fast = run_rotconv(args, keys);
          args.insert(args.end(), {"--time-col", "1"});
          const Ran general = run_rotconv(args, keys);
          CAPTURE(keys);
          CAPTURE(args);
          CHECK(fast.status == general.status);
          CHECK(fast.err == general.err);
          CHECK(fast.out == general.out);
          if (fast.status == 0 || bad) ++compared;
          if (!bad) CHECK(fast.status == 0);
          CHECK(fast.out.size() > 100);  // samples were written
        }
    }
    CHECK(compared == 12 * 3 * 7);
  }
}
