// MRPs against scipy 1.10 and against the exact value of the formula (tests/data/mrp.txt, made
// by gen_rodrigues.py), and Gibbs vectors from known angles.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/rodrigues.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::num;
using rotconv::test::random_quaternion;
using rotconv::test::read_table;

namespace {

// One unit in the last place of x (the spacing of doubles at |x|).
double ulp(double x) {
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  return std::max(std::ldexp(1.0, std::ilogb(x) - 52), std::numeric_limits<double>::denorm_min());
}

// |got - want| in units of want's ulp.
double ulps(double got, double want) { return std::fabs(got - want) / ulp(want); }

std::vector<double> numbers(const std::vector<std::string>& row, std::size_t from, std::size_t n) {
  std::vector<double> v;
  for (std::size_t i = from; i < from + n; ++i) v.push_back(num(row[i]));
  return v;
}

}  // namespace

TEST_SUITE("rodrigues") {
  TEST_CASE("quaternion to MRP: scipy's as_mrp, and within 2 ulps of the exact p, tiny angles and either side of pi") {
    const auto rows = read_table("mrp.txt");
    double worst_exact = 0, worst_scipy = 0;
    int n = 0;
    for (const auto& row : rows) {
      if (row[0] != "as_mrp") continue;
      ++n;
      INFO(row[1] << " " << row[2] << " " << row[3] << " " << row[4] << " " << row[5]);
      const auto q = numbers(row, 2, 4), scipy = numbers(row, 6, 3), exact = numbers(row, 9, 3);
      const Vec3 p = to_mrp({q[0], q[1], q[2], q[3]});
      CHECK(norm(p) <= 1 + 1e-15);
      for (int k = 0; k < 3; ++k) {
        CHECK(ulps(p[k], exact[k]) <= 2);
        // scipy computes the same quotient, its rounding in another order: within 1e-15 relative.
        CHECK(std::fabs(p[k] - scipy[k]) <= 1e-15 * std::fabs(scipy[k]) + 1e-300);
        worst_exact = std::max(worst_exact, ulps(p[k], exact[k]));
        worst_scipy = std::max(worst_scipy, ulps(p[k], scipy[k]));
      }
    }
    CHECK(n > 250);
    MESSAGE("as_mrp: " << n << " cases, worst " << worst_exact << " ulp from the exact value, " << worst_scipy << " ulp from scipy");
  }

  TEST_CASE("MRP to quaternion: scipy's from_mrp, and the exact value to a few ulps even at |p| = 1") {
    const auto rows = read_table("mrp.txt");
    double worst_exact = 0, worst_scipy_w = 0, worst_w_near_one = 0;
    int n = 0;
    for (const auto& row : rows) {
      if (row[0] != "from_mrp") continue;
      ++n;
      INFO(row[1] << " " << row[2] << " " << row[3] << " " << row[4]);
      const auto p = numbers(row, 2, 3), scipy = numbers(row, 5, 4), exact = numbers(row, 9, 4);
      const Quaternion q = quaternion_from_mrp({p[0], p[1], p[2]});
      const double got[4] = {q.w, q.x, q.y, q.z};
      for (int k = 0; k < 4; ++k) {
        CHECK(ulps(got[k], exact[k]) <= 3);
        worst_exact = std::max(worst_exact, ulps(got[k], exact[k]));
        // scipy's 1 - |p|^2 cancels near |p| = 1: its w is good to 1e-16 absolute only.
        CHECK(std::fabs(got[k] - scipy[k]) <= 1e-15 * std::fabs(scipy[k]) + 4e-16);
      }
      if (row[1] == "near_one" || row[1] == "one") {
        worst_w_near_one = std::max(worst_w_near_one, ulps(q.w, exact[0]));
        if (exact[0] != 0) worst_scipy_w = std::max(worst_scipy_w, std::fabs(scipy[0] - exact[0]) / std::fabs(exact[0]));
      }
      if (row[1] == "tiny")
        for (int k = 1; k < 4; ++k) CHECK(got[k] == 2 * p[k - 1]);  // 2 p / (1 + p.p), exactly
    }
    CHECK(n > 170);
    MESSAGE("from_mrp: " << n << " cases, worst " << worst_exact << " ulp from the exact value; near |p| = 1 w within "
                         << worst_w_near_one << " ulp (scipy's w: " << worst_scipy_w << " relative)");
  }

  TEST_CASE("MRP round trips, the shadow set and the half turn") {
    std::mt19937_64 rng(41);
    for (int i = 0; i < 500; ++i) {
      const Quaternion q = random_quaternion(rng);
      const Vec3 p = to_mrp(q);
      CHECK(norm(p) <= 1 + 1e-15);
      const Quaternion back = quaternion_from_mrp(p);
      CHECK(back.w >= 0);
      CHECK(rotconv::test::rotation_distance(back, q) < 4e-15);
      // The shadow -p / |p|^2 is the same rotation, with w <= 0.
      const double s = dot(p, p);
      const Quaternion shadow = quaternion_from_mrp({-p[0] / s, -p[1] / s, -p[2] / s});
      CHECK(shadow.w <= 1e-16);
      CHECK(rotconv::test::rotation_distance(shadow, q) < 4e-15);
      CHECK(to_mrp(-q) == p);
    }
    // The half turn: p and -p both have norm 1; the one of the canonical quaternion.
    CHECK(to_mrp({0, -1, 0, 0}) == Vec3{1, 0, 0});
    CHECK(to_mrp({-0.0, 0, -0.6, 0.8}) == Vec3{0, 0.6, -0.8});
    CHECK(to_mrp({0, 0, 0.6, -0.8}) == Vec3{0, 0.6, -0.8});
    CHECK(quaternion_from_mrp({0, 0, 1}) == Quaternion{0, 0, 0, 1});
    // The identity and a full turn's shadow at infinity: huge p, beyond scipy (which overflows).
    CHECK(quaternion_from_mrp({0, 0, 0}) == Quaternion{1, 0, 0, 0});
    const Quaternion far = quaternion_from_mrp({1e200, 0, 0});
    CHECK(far.w == -1);
    CHECK(ulps(far.x, 2e-200) <= 2);
    const Quaternion farther = quaternion_from_mrp({0, -1e308, 1e308});
    CHECK(farther.w == -1);
    CHECK(std::isfinite(farther.y));
    CHECK(farther.y < 0);
    CHECK(farther.z > 0);
  }

  TEST_CASE("Gibbs vectors from known angles: g = n tan(theta/2), to 1e-15 relative") {
    std::mt19937_64 rng(42);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> uniform(0, 2 * M_PI);
    std::vector<double> angles = {1e-300, 1e-100, 1e-15, 1e-9, 1e-6, 1e-3, M_PI / 2, M_PI - 1e-3, M_PI - 1e-6, M_PI - 1e-9,
                                  M_PI + 1e-6, 2 * M_PI - 1e-6};
    for (int i = 0; i < 100; ++i) angles.push_back(uniform(rng));
    double worst = 0;
    for (double theta : angles)
      for (int a = 0; a < 4; ++a) {
        Vec3 n = a == 0 ? Vec3{0, 0, 1} : Vec3{normal(rng), normal(rng), normal(rng)};
        n = divided(n, norm(n));
        // q and the reference in long double, q rounded once to doubles.
        const long double h = static_cast<long double>(theta) / 2, c = std::cos(h), s = std::sin(h), t = std::tan(h);
        const Quaternion q{static_cast<double>(c), static_cast<double>(n[0] * s), static_cast<double>(n[1] * s),
                           static_cast<double>(n[2] * s)};
        auto g = to_gibbs(q);
        REQUIRE(g);
        for (int k = 0; k < 3; ++k) {
          const long double want = n[k] * t;
          const double rel = want == 0 ? std::fabs((*g)[k]) : static_cast<double>(std::fabs(((*g)[k] - want) / want));
          CHECK_MESSAGE(rel <= 1e-15, theta);
          worst = std::max(worst, rel);
        }
        // And back: the same quaternion up to sign (w > 0 from a Gibbs vector).
        const Quaternion back = quaternion_from_gibbs(*g);
        CHECK(back.w > 0);
        CHECK(rotconv::test::rotation_distance(back, q) < 4e-15);
      }
    MESSAGE("gibbs: worst relative error " << worst);
  }

  TEST_CASE("Gibbs vectors: the half turn has none; tiny and huge vectors") {
    auto g = to_gibbs({0, 0.6, 0, 0.8});
    REQUIRE_FALSE(g);
    CHECK(g.error().message.find("half turn has no Gibbs vector") != std::string::npos);
    g = to_gibbs({-0.0, 1, 0, 0});
    CHECK_FALSE(g);
    g = to_gibbs({1e-320, 1, 0, 0});  // 1e320: beyond the doubles
    REQUIRE_FALSE(g);
    CHECK(g.error().message.find("too close to a half turn") != std::string::npos);
    g = to_gibbs({1e-300, 0, 1, 0});  // the largest still fine
    REQUIRE(g);
    CHECK(ulps((*g)[1], 1e300) <= 1);
    const Quaternion huge = quaternion_from_gibbs({0, 1e300, 0});
    CHECK(huge.w == 1e-300);
    CHECK(huge.y == 1);
    const Quaternion tiny = quaternion_from_gibbs({3e-300, 0, -4e-300});
    CHECK(tiny == Quaternion{1, 3e-300, 0, -4e-300});
    CHECK(quaternion_from_gibbs({0, 0, 0}) == Quaternion{1, 0, 0, 0});
    // A right angle about (1,1,1)/sqrt 3: tan 45 = 1, |g| = 1.
    const double k = 1 / std::sqrt(3.0);
    const Quaternion q = quaternion_from_gibbs({k, k, k});
    CHECK(std::fabs(q.w - std::sqrt(0.5)) <= 1.2e-16);
    // Gibbs of q and -q agree.
    CHECK(*to_gibbs(q) == *to_gibbs(-q));
  }
}
