// Per-token cost of rotconv's number parsing and formatting against the standard library's:
// parsing with io::parse_number (std::from_chars and the checks of rotconv's number syntax)
// and bare std::from_chars; formatting with io::format_number (the fast route) and std::to_chars with a
// precision of 15 and shortest. The tokens are those of the benchmark inputs
// (rotconv_bench_generate): quaternion components and angles written with 17 significant
// digits, and the numbers rotconv writes (15 digits).
//
// Usage: rotconv_bench_numbers [TOKENS] [ROUNDS]   (defaults: 3000000, 5)
// Prints the median over ROUNDS rounds of each timing, in ns of CPU time a token (CPU time, not
// wall time, so that other work on a busy machine counts less). Not a test.
#include <time.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "io/number.hpp"

namespace {

using rotconv::io::NumberError;

// Keeps a result alive so that the compiler cannot drop the work.
volatile double g_sink;

double cpu_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

// Median of `rounds` timings of fn over all values, in ns a value.
template <typename Fn>
double ns_per_token(std::size_t count, int rounds, Fn fn) {
  std::vector<double> t;
  for (int r = 0; r < rounds; ++r) {
    const double start = cpu_ns();
    fn();
    t.push_back((cpu_ns() - start) / static_cast<double>(count));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t count = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 3000000;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 5;
  if (count == 0 || rounds <= 0) {
    std::fprintf(stderr, "usage: %s [TOKENS] [ROUNDS]\n", argv[0]);
    return 2;
  }
  // A third each: unit quaternion components, angles in degrees, small values (sines of tiny
  // angles, matrix entries near 0).
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> component(-1, 1), angle(-180, 180), small(-1e-3, 1e-3);
  std::vector<double> values(count);
  for (std::size_t i = 0; i < count; ++i) values[i] = i % 3 == 0 ? component(rng) : i % 3 == 1 ? angle(rng) : small(rng);

  // The tokens, as the benchmark inputs write them (17 digits) and as rotconv writes them (15).
  auto tokens_of = [&](int digits) {
    std::string text;
    std::vector<std::pair<std::size_t, std::size_t>> at;  // offset, length
    char buf[64];
    for (double v : values) {
      const int n = std::snprintf(buf, sizeof buf, "%.*g", digits, v);
      at.emplace_back(text.size(), static_cast<std::size_t>(n));
      text.append(buf, static_cast<std::size_t>(n));
    }
    return std::make_pair(text, at);
  };

  std::printf("%zu tokens, median of %d rounds, ns of CPU time a token\n", count, rounds);
  for (int digits : {17, 15}) {
    // Not a structured binding: clang 14 does not let lambdas capture those.
    const auto made = tokens_of(digits);
    const std::string& text = made.first;
    const auto& at = made.second;
    auto parse_with = [&](auto parse) {
      return ns_per_token(count, rounds, [&] {
        double sum = 0;
        for (const auto& [offset, length] : at) {
          double v = 0;
          parse(std::string_view(text.data() + offset, length), v);
          sum += v;
        }
        g_sink = sum;
      });
    };
    const double from_chars = parse_with([](std::string_view s, double& v) {
      std::from_chars(s.data(), s.data() + s.size(), v);
    });
    const double parse_number = parse_with([](std::string_view s, double& v) {
      if (rotconv::io::parse_number(s, v) != NumberError::None) std::abort();
    });
    std::printf("parse, %d digits:  std::from_chars %6.1f   parse_number %6.1f\n", digits, from_chars, parse_number);
  }

  std::vector<char> out(count * rotconv::io::kNumberBuffer);
  auto format_with = [&](auto format) {
    return ns_per_token(count, rounds, [&] {
      char* p = out.data();
      for (double v : values) p = format(p, v);
      g_sink = static_cast<double>(p - out.data());
    });
  };
  const rotconv::io::NumberFormat fifteen{15, false};
  const double fast = format_with([&](char* p, double v) { return rotconv::io::format_number(p, v, fifteen); });
  const double to_chars15 = format_with([](char* p, double v) {
    return std::to_chars(p, p + 32, v, std::chars_format::general, 15).ptr;
  });
  const double shortest = format_with([](char* p, double v) { return std::to_chars(p, p + 32, v).ptr; });
  std::printf("format:            format_number (15) %6.1f   std::to_chars 15 %6.1f   std::to_chars shortest %6.1f\n", fast,
              to_chars15, shortest);
}
