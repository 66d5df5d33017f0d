// Benchmark inputs with a fixed seed: N records of a form, 17 significant digits.
// Usage: rotconv_bench_generate FORM N [timed]   (FORM: euler, quat, matrix)
// With "timed", each line starts with a time (0, 0.01, 0.02, ...) for resample.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

#include "core/matrix.hpp"
#include "core/quaternion.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s euler|quat|matrix N [timed]\n", argv[0]);
    return 2;
  }
  const char* form = argv[1];
  const long n = std::atol(argv[2]);
  const bool timed = argc > 3 && std::strcmp(argv[3], "timed") == 0;
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> angle(-180, 180), pitch(-90, 90);
  std::normal_distribution<double> g;
  for (long i = 0; i < n; ++i) {
    if (timed) std::printf("%.17g ", 0.01 * static_cast<double>(i));
    if (std::strcmp(form, "euler") == 0) {
      std::printf("%.17g %.17g %.17g\n", angle(rng), pitch(rng), angle(rng));
      continue;
    }
    const auto q = *rotconv::core::normalized({g(rng), g(rng), g(rng), g(rng)});
    if (std::strcmp(form, "quat") == 0) {
      std::printf("%.17g %.17g %.17g %.17g\n", q.w, q.x, q.y, q.z);
    } else {
      const auto m = rotconv::core::to_matrix(q);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) std::printf("%.17g%c", m[r][c], r == 2 && c == 2 ? '\n' : ' ');
    }
  }
}
