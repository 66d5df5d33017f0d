// The algebra core: the mean of rotations, Wahba's problem, uniform random rotations, and the
// solvers under them. Reference values from scipy 1.10 (tests/data/algebra_*.txt, made by
// gen_algebra.py), known cases by hand, and statistics at fixed seeds.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/algebra.hpp"
#include "core/axis_angle.hpp"
#include "core/random.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::max_abs_diff;
using rotconv::test::num;
using rotconv::test::random_quaternion;
using rotconv::test::read_table;
using rotconv::test::rotation_distance;

namespace {

constexpr double kPi = std::numbers::pi;

Vec3 random_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return {n(rng), n(rng), n(rng)};
}

double direction_error(const Vec3& got, const Vec3& want) {
  const Vec3 c = cross(got, want);
  return std::atan2(norm(c), dot(got, want));
}

// One reference set: "set LABEL N", then N rows, then the answer row.
struct RefSet {
  std::string label;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> answer;
};

std::vector<RefSet> read_sets(const std::string& name) {
  const auto table = read_table(name);
  std::vector<RefSet> sets;
  for (std::size_t i = 0; i < table.size();) {
    REQUIRE(table[i][0] == "set");
    RefSet s{table[i][1], {}, {}};
    const auto n = static_cast<std::size_t>(std::stoul(table[i][2]));
    s.rows.assign(table.begin() + static_cast<long>(i) + 1, table.begin() + static_cast<long>(i + 1 + n));
    s.answer = table[i + 1 + n];
    sets.push_back(s);
    i += n + 2;
  }
  return sets;
}

Quaternion quat_at(const std::vector<std::string>& row, std::size_t i) {
  return {num(row[i]), num(row[i + 1]), num(row[i + 2]), num(row[i + 3])};
}

}  // namespace

TEST_SUITE("algebra") {
  TEST_CASE("rotation_angle: exact near 0 and near pi, any length, either sign") {
    for (double angle : {0.0, 1e-300, 1e-20, 1e-9, 1e-3, 1.0, 2.0, kPi - 1e-3, kPi - 1e-9, kPi - 1e-15, kPi}) {
      const Quaternion q = *quaternion_from_axis_angle({1, 2, 3}, angle, AngleUnit::Radians);
      CHECK(std::fabs(rotation_angle(q) - angle) <= 4e-16 * std::max(angle, 1e-300) + 1e-320);
      CHECK(rotation_angle(-q) == rotation_angle(q));
      CHECK(rotation_angle({q.w * 1e10, q.x * 1e10, q.y * 1e10, q.z * 1e10}) ==
            doctest::Approx(angle).epsilon(1e-15));
    }
    CHECK(rotation_angle({0, 0, 0, 1}) == kPi);
    CHECK(rotation_angle({1, 0, 0, 0}) == 0);
  }

  TEST_CASE("shortest_rotation: takes a's direction to b's by the angle between them") {
    std::mt19937_64 rng(3001);
    double worst = 0;
    for (int i = 0; i < 2000; ++i) {
      const Vec3 a = scaled(random_vector(rng), std::pow(10.0, i % 13 - 6));
      const Vec3 b = scaled(random_vector(rng), std::pow(10.0, i % 7 - 3));
      const Quaternion q = shortest_rotation(a, b);
      CHECK(q.w >= 0);
      worst = std::max(worst, direction_error(rotate(q, a), b));
      // the axis is perpendicular to both: the angle is the angle between them
      CHECK(rotation_angle(q) == doctest::Approx(direction_error(a, b)).epsilon(1e-14));
    }
    CHECK(worst < 1e-15);
    MESSAGE("shortest_rotation: worst direction error " << worst);

    CHECK(shortest_rotation({1, 0, 0}, {3, 0, 0}) == Quaternion{1, 0, 0, 0});
    // a quarter turn about z, to the ulp
    const Quaternion z90 = shortest_rotation({2, 0, 0}, {0, 5, 0});
    CHECK(rotation_distance(z90, {std::sqrt(0.5), 0, 0, std::sqrt(0.5)}) < 3e-16);
    // nearly antiparallel: the angle pi - 1e-9 exactly as atan2 gives it, about z
    const Quaternion near = shortest_rotation({1, 0, 0}, {-1, 1e-9, 0});
    CHECK(rotation_angle(near) == doctest::Approx(kPi - 1e-9).epsilon(1e-16));
    CHECK(near.z > 0.999999);
  }

  TEST_CASE("shortest_rotation: antiparallel vectors give the documented half turn") {
    CHECK(shortest_rotation({1, 0, 0}, {-1, 0, 0}) == Quaternion{0, 0, 0, 1});   // about z
    CHECK(shortest_rotation({0, 0, 2}, {0, 0, -1}) == Quaternion{0, 0, 1, 0});   // about y
    CHECK(shortest_rotation({0, 1, 0}, {0, -1, 0}) == Quaternion{0, 0, 0, 1});   // about -z = z
    const Vec3 a = {1, 2, 3};
    const Quaternion q = shortest_rotation(a, scaled(a, -0.5));
    CHECK(q.w == 0);
    CHECK(std::fabs(dot(q.vec(), a)) < 1e-15);  // about an axis perpendicular to a
    CHECK(direction_error(rotate(q, a), scaled(a, -1)) < 1e-15);
  }

  TEST_CASE("symmetric_eigen4: residuals and orthonormality at rounding level") {
    std::mt19937_64 rng(3002);
    std::normal_distribution<double> n;
    double worst_res = 0, worst_orth = 0;
    for (int t = 0; t < 500; ++t) {
      std::array<std::array<double, 4>, 4> m{};
      for (int i = 0; i < 4; ++i)
        for (int j = i; j < 4; ++j) m[i][j] = m[j][i] = n(rng) * (t % 5 == 0 ? 1e-200 : 1.0);
      if (t % 7 == 0) m[0][1] = m[1][0] = m[2][3] = m[3][2] = 0;  // already partly diagonal
      const SymmetricEigen4 e = symmetric_eigen4(m);
      double scale = 0;
      for (double v : e.values) scale = std::max(scale, std::fabs(v));
      for (int k = 0; k < 4; ++k) {
        if (k > 0) CHECK(e.values[k] <= e.values[k - 1]);
        for (int i = 0; i < 4; ++i) {
          double r = -e.values[k] * e.vectors[k][i];
          for (int j = 0; j < 4; ++j) r += m[i][j] * e.vectors[k][j];
          worst_res = std::max(worst_res, std::fabs(r) / scale);
        }
        for (int l = 0; l < 4; ++l) {
          double d = 0;
          for (int i = 0; i < 4; ++i) d += e.vectors[k][i] * e.vectors[l][i];
          worst_orth = std::max(worst_orth, std::fabs(d - (k == l ? 1 : 0)));
        }
      }
    }
    CHECK(worst_res < 2e-15);
    CHECK(worst_orth < 4e-15);
    MESSAGE("eigen4: worst residual " << worst_res << ", worst orthonormality " << worst_orth);
  }

  TEST_CASE("svd3: reconstruction, orthonormal factors, small singular values, rank-deficient input") {
    std::mt19937_64 rng(3003);
    double worst_rec = 0, worst_orth = 0, worst_small = 0;
    for (int t = 0; t < 1000; ++t) {
      Matrix3 m{};
      const Vec3 c0 = random_vector(rng), c1 = random_vector(rng), c2 = random_vector(rng);
      const double eps = t % 4 == 0 ? 0.0 : std::pow(10.0, -(t % 16));
      for (int i = 0; i < 3; ++i) {
        m[i][0] = c0[i];
        m[i][1] = c1[i];
        // t % 4 == 0: rank 2 exactly (third column a combination); otherwise nearly so
        m[i][2] = t % 4 == 0 ? 0.5 * c0[i] - 2 * c1[i] : 0.5 * c0[i] - 2 * c1[i] + eps * c2[i];
      }
      if (t % 100 == 1) m = {{{c0[0], c0[1], c0[2]}, {0, 0, 0}, {0, 0, 0}}};  // rank 1
      const double scale = t % 3 == 0 ? 1e150 : (t % 3 == 1 ? 1e-150 : 1.0);
      for (auto& row : m)
        for (double& x : row) x *= scale;
      const Svd3 d = svd3(m);
      Matrix3 rec{};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k) rec[i][j] += d.u[k][i] * d.s[k] * d.v[k][j];
      worst_rec = std::max(worst_rec, max_abs_diff(rec, m) / d.s[0]);
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          worst_orth = std::max(worst_orth, std::fabs(dot(d.u[k], d.u[l]) - (k == l)));
          worst_orth = std::max(worst_orth, std::fabs(dot(d.v[k], d.v[l]) - (k == l)));
        }
      CHECK(d.s[0] >= d.s[1]);
      CHECK(d.s[1] >= d.s[2]);
    }
    // Graded columns, m = X diag(1, 2^-30, 2^-60) with X well conditioned: one-sided Jacobi
    // keeps every singular value to high relative accuracy, so their product is |det X| 2^-90
    // (det X well conditioned itself) to a few ulps, although s2 is 1e-18 of s0.
    for (int t = 0; t < 200; ++t) {
      const Quaternion q = random_quaternion(rng);
      Matrix3 x = to_matrix(q);
      for (int i = 0; i < 3; ++i) x[i][i] += 0.5;  // not orthogonal, still well conditioned
      Matrix3 m = x;
      for (int i = 0; i < 3; ++i) {
        m[i][1] = std::ldexp(x[i][1], -30);
        m[i][2] = std::ldexp(x[i][2], -60);
      }
      const Svd3 d = svd3(m);
      const double want = std::ldexp(std::fabs(determinant(x)), -90);
      worst_small = std::max(worst_small, std::fabs(d.s[0] * d.s[1] * d.s[2] - want) / want);
    }
    CHECK(worst_rec < 3e-15);
    CHECK(worst_orth < 3e-15);
    CHECK(worst_small < 1e-14);
    MESSAGE("svd3: worst reconstruction " << worst_rec << " of s0, orthonormality " << worst_orth
                                          << ", graded product of values (relative) " << worst_small);
    const Svd3 zero = svd3(Matrix3{});
    CHECK(zero.s[0] == 0);
    CHECK(zero.u[0] == Vec3{1, 0, 0});
  }

  TEST_CASE("mean: agrees with scipy 1.10 Rotation.mean") {
    const auto sets = read_sets("algebra_mean.txt");
    REQUIRE(sets.size() >= 30);
    double worst = 0;
    for (const auto& s : sets) {
      std::vector<Quaternion> q;
      std::vector<double> w;
      for (const auto& row : s.rows) {
        q.push_back(quat_at(row, 0));
        w.push_back(num(row[4]));
      }
      const auto m = mean(q, w);
      REQUIRE(m);
      CHECK(m->mean.w >= 0);
      CHECK(m->unique);
      const double d = rotation_distance(m->mean, quat_at(s.answer, 1));
      CHECK_MESSAGE(d < 1e-12, s.label << " of " << q.size());
      worst = std::max(worst, d);
      // the signs of the inputs do not matter
      for (std::size_t i = 0; i < q.size(); i += 2) q[i] = -q[i];
      CHECK(rotation_distance(mean(q, w)->mean, m->mean) < 1e-15);
    }
    MESSAGE("mean vs scipy: worst rotation distance " << worst << " rad over " << sets.size() << " sets");
  }

  TEST_CASE("mean: one rotation, equal weights by default, and a weight of zero") {
    const Quaternion q = canonical(*quaternion_from_axis_angle({1, -2, 0.5}, 2.5, AngleUnit::Radians));
    const Quaternion one[] = {-q};
    const auto m = mean(one);
    REQUIRE(m);
    CHECK(rotation_distance(m->mean, q) < 1e-15);
    CHECK(m->relative_gap == doctest::Approx(1).epsilon(1e-15));

    std::mt19937_64 rng(3004);
    std::vector<Quaternion> qs;
    for (int i = 0; i < 7; ++i) qs.push_back(random_quaternion(rng));
    const std::vector<double> ones(7, 1.0);
    CHECK(rotation_distance(mean(qs)->mean, mean(qs, ones)->mean) < 1e-15);
    std::vector<double> w(7, 2.0);
    w[3] = 0;
    std::vector<Quaternion> without = qs;
    without.erase(without.begin() + 3);
    CHECK(rotation_distance(mean(qs, w)->mean, mean(without)->mean) < 1e-15);
  }

  TEST_CASE("mean: not unique when the largest eigenvalue is double") {
    // two rotations a half turn apart (about x from each other), equal weights
    const Quaternion a = *quaternion_from_axis_angle({0, 0, 1}, 0.3, AngleUnit::Radians);
    const Quaternion b = a * Quaternion{0, 1, 0, 0};
    const Quaternion two[] = {a, b};
    const auto m = mean(two);
    REQUIRE(m);
    CHECK_FALSE(m->unique);
    CHECK(m->relative_gap < 1e-15);
    // unequal weights: unique again, the heavier one
    const double w[] = {1, 1.001};
    const auto m2 = mean(two, w);
    CHECK(m2->unique);
    CHECK(rotation_distance(m2->mean, b) < 1e-14);
    // a quarter turn apart: the mean is half way
    const Quaternion c = a * *quaternion_from_axis_angle({0, 1, 0}, kPi / 2, AngleUnit::Radians);
    const Quaternion ac[] = {a, c};
    const auto m3 = mean(ac);
    CHECK(m3->unique);
    CHECK(rotation_distance(m3->mean, a * *quaternion_from_axis_angle({0, 1, 0}, kPi / 4, AngleUnit::Radians)) < 1e-15);
  }

  TEST_CASE("mean: errors") {
    const Quaternion q[] = {{1, 0, 0, 0}, {0, 1, 0, 0}};
    CHECK(mean(std::span<const Quaternion>{}).error().message == "there are no rotations to average");
    const double neg[] = {1, -1};
    CHECK(mean(q, neg).error().message == "weight 2 is negative: -1");
    const double zero[] = {0, 0};
    CHECK(mean(q, zero).error().message == "all weights are zero");
    const double nan[] = {std::nan(""), 1};
    CHECK(mean(q, nan).error().message == "weight 1 is not finite: nan");
    const double three[] = {1, 2, 3};
    CHECK(mean(q, three).error().message == "there are 3 weights for 2 items");
    const Quaternion bad[] = {{1, 0, 0, 0}, {0, HUGE_VAL, 0, 0}};
    CHECK(mean(bad).error().message == "rotation 2 is not finite");
  }

  TEST_CASE("align: agrees with scipy 1.10 align_vectors") {
    const auto sets = read_sets("algebra_align.txt");
    REQUIRE(sets.size() > 25);
    double worst = 0, worst_rssd = 0;
    for (const auto& s : sets) {
      std::vector<Vec3> a, b;
      std::vector<double> w;
      double size = 0;  // scipy's rssd is good to about 1e-8 of sqrt(sum w (|a|^2 + |b|^2))
      for (const auto& row : s.rows) {
        a.push_back({num(row[0]), num(row[1]), num(row[2])});
        b.push_back({num(row[3]), num(row[4]), num(row[5])});
        w.push_back(num(row[6]));
        size += w.back() * (dot(a.back(), a.back()) + dot(b.back(), b.back()));
      }
      const auto r = align(a, b, w);
      REQUIRE(r);
      CHECK(r->note == AlignNote::kNone);
      CHECK(r->rotation.w >= 0);
      const double d = rotation_distance(r->rotation, quat_at(s.answer, 1));
      CHECK_MESSAGE(d < 1e-12, s.label << " of " << a.size());
      worst = std::max(worst, d);
      const double rssd_err = std::fabs(r->rssd - num(s.answer[5])) / std::sqrt(size);
      CHECK(rssd_err < 1e-7);
      worst_rssd = std::max(worst_rssd, rssd_err);
      double wsum = 0;
      for (double x : w) wsum += x;
      CHECK(r->rms == doctest::Approx(r->rssd / std::sqrt(wsum)).epsilon(1e-14));
      CHECK(weighted_rms(a, b, w, r->rotation) == r->rms);
    }
    MESSAGE("align vs scipy: worst rotation distance " << worst << " rad over " << sets.size()
                                                       << " sets; rssd worst " << worst_rssd << " of its scale");
  }

  TEST_CASE("align: exact pairs give the rotation back, at any scale") {
    std::mt19937_64 rng(3005);
    double worst = 0;
    for (int t = 0; t < 300; ++t) {
      const Quaternion q = canonical(random_quaternion(rng));
      const int n = 2 + t % 5;
      std::vector<Vec3> a, b;
      const double scale = std::pow(10.0, (t % 9) * 75 - 300);  // 1e-300 .. 1e300
      for (int i = 0; i < n; ++i) {
        a.push_back(scaled(random_vector(rng), scale));
        b.push_back(rotate(q, a.back()));
      }
      const auto r = align(a, b);
      REQUIRE(r);
      CHECK(r->note == AlignNote::kNone);
      worst = std::max(worst, rotation_distance(r->rotation, q));
      CHECK(r->rms <= 1e-15 * scale * 10);
    }
    CHECK(worst < 1e-14);
    MESSAGE("align, exact pairs: worst rotation distance " << worst);
  }

  TEST_CASE("align: nearly parallel pairs are solved as well as B allows, and say how well") {
    // a's within an angle e of one line: sigma2 / sigma1 ~ e^2, and B's rounding (1e-16 of
    // sigma1) leaves R good to about 1e-16 / e^2, the bound of every method that forms B
    // (scipy's too). separation reports it.
    std::mt19937_64 rng(3006);
    for (double spread : {1e-3, 1e-5}) {
      double worst = 0, least = 1;
      for (int t = 0; t < 50; ++t) {
        const Quaternion q = canonical(random_quaternion(rng));
        std::vector<Vec3> a, b;
        for (int i = 0; i < 4; ++i) {
          const Vec3 n = random_vector(rng);
          a.push_back({1 + spread * n[0], 2 + spread * n[1], -1 + spread * n[2]});
          b.push_back(rotate(q, a.back()));
        }
        const auto r = align(a, b);
        REQUIRE(r);
        CHECK(r->note == AlignNote::kNone);
        const double d = rotation_distance(r->rotation, q);
        CHECK(d < 3e-15 / r->separation);
        worst = std::max(worst, d);
        least = std::min(least, r->separation);
      }
      CHECK(worst < 2e-15 / (spread * spread));
      MESSAGE("align, pairs within " << spread << " of one line: worst rotation distance " << worst
                                     << ", least separation " << least);
    }
  }

  TEST_CASE("align: one pair is the shortest rotation, flagged; all pairs parallel are flagged") {
    const Vec3 a[] = {{1, 2, 3}};
    const Vec3 b[] = {{-3, 0.5, 2}};
    const auto one = align(a, b);
    REQUIRE(one);
    CHECK(one->note == AlignNote::kOnePair);  // the turn about b is free (scipy warns too)
    CHECK(one->rotation == shortest_rotation(a[0], b[0]));
    CHECK(one->separation == 1);
    const Vec3 anti[] = {{-2, -4, -6}};
    CHECK(align(a, anti)->rotation == shortest_rotation(a[0], anti[0]));

    // pairs along one line, pointing the same way: the first pair's shortest rotation
    const Vec3 pa[] = {{1, 2, 3}, {2, 4, 6}, {-0.5, -1, -1.5}};
    const Vec3 pb[] = {{0, 1, 1}, {0, 3, 3}, {0, -0.25, -0.25}};
    const auto par = align(pa, pb);
    REQUIRE(par);
    CHECK(par->note == AlignNote::kAllParallel);
    CHECK(rotation_distance(par->rotation, shortest_rotation(pa[0], pb[0])) < 1e-15);
    // a pair of weight 0 does not count: the first weighted pair is the second
    const double w[] = {0, 1, 1};
    const auto par2 = align(pa, pb, w);
    CHECK(par2->note == AlignNote::kAllParallel);
    CHECK(rotation_distance(par2->rotation, shortest_rotation(pa[1], pb[1])) < 1e-15);
    // only one pair has weight: that pair, as one pair alone
    const double w1[] = {0, 0, 1};
    CHECK(align(pa, pb, w1)->note == AlignNote::kOnePair);
    CHECK(align(pa, pb, w1)->rotation == shortest_rotation(pa[2], pb[2]));
  }

  TEST_CASE("align: an optimum that is not unique") {
    // the axes onto their negatives: det U det V = -1 and sigma2 + d sigma3 = 0
    const Vec3 a[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const Vec3 b[] = {{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    const auto r = align(a, b);
    REQUIRE(r);
    CHECK(r->note == AlignNote::kNotUnique);
    CHECK(r->rssd == doctest::Approx(2.0));  // a half turn: as scipy's rssd
    // pairs that cancel: B = 0, every rotation is as good
    const Vec3 c[] = {{1, 0, 0}, {1, 0, 0}};
    const Vec3 d[] = {{1, 0, 0}, {-1, 0, 0}};
    const auto z = align(c, d);
    CHECK(z->note == AlignNote::kNotUnique);
    CHECK(z->rotation == Quaternion{1, 0, 0, 0});
  }

  TEST_CASE("align: errors name the pair") {
    const Vec3 a[] = {{1, 0, 0}, {0, 0, 0}};
    const Vec3 b[] = {{1, 0, 0}, {0, 1, 0}};
    // The pair by its index (the caller says where it came from), not in the message's text.
    const auto za = align(a, b), zb = align(b, a);
    CHECK(za.error().message == "a is the zero vector");
    CHECK(za.error().kind == ErrorKind::ZeroVector);
    CHECK(za.error().item == 1);
    CHECK(zb.error().message == "b is the zero vector");
    CHECK(zb.error().item == 1);
    const Vec3 inf[] = {{1, 0, 0}, {HUGE_VAL, 0, 0}};
    const auto nf = align(inf, b);
    CHECK(nf.error().message == "a is not finite");
    CHECK(nf.error().kind == ErrorKind::NotFinite);
    CHECK(nf.error().item == 1);
    CHECK(align(std::span<const Vec3>{}, std::span<const Vec3>{}).error().item == -1);
    CHECK(align(std::span<const Vec3>{}, std::span<const Vec3>{}).error().message ==
          "there are no vector pairs to align");
    CHECK(align(std::span(a, 1), b).error().message == "there are 1 a vectors but 2 b vectors");
    const double neg[] = {-0.5, 1};
    CHECK(align(b, b, neg).error().message == "weight 1 is negative: -0.5");
    const double zero[] = {0, 0};
    CHECK(align(b, b, zero).error().message == "all weights are zero");
  }

  TEST_CASE("align_pose: exact data give back the pose and scale; noisy data meet the optimum's conditions") {
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> d(-1, 1);
    for (int trial = 0; trial < 300; ++trial) {
      const Quaternion q = random_quaternion(rng);
      const Vec3 t{100 * d(rng), 100 * d(rng), 100 * d(rng)};
      const double s = trial % 3 == 0 ? 1.0 : std::exp(2 * d(rng));
      const bool fit_scale = trial % 3 != 0;
      const bool noisy = trial % 2 == 0;
      const std::size_t n = 3 + static_cast<std::size_t>(trial % 20);
      std::vector<Vec3> a(n), b(n);
      std::vector<double> w(n);
      for (std::size_t i = 0; i < n; ++i) {
        a[i] = {10 * d(rng) + 1000, 10 * d(rng), 10 * d(rng)};  // offset: the centroid matters
        const Vec3 ra = rotate(q, a[i]);
        const double e = noisy ? 0.01 : 0;
        b[i] = {s * ra[0] + t[0] + e * d(rng), s * ra[1] + t[1] + e * d(rng), s * ra[2] + t[2] + e * d(rng)};
        w[i] = 0.5 + d(rng) * 0.4;
      }
      const auto r = align_pose(a, b, w, fit_scale);
      REQUIRE(r);
      CHECK(r->note == AlignNote::kNone);
      if (!noisy) {
        CHECK(rotation_distance(r->rotation, q) <= 1e-13);
        CHECK(std::fabs(r->scale - s) <= 1e-13 * s);
        for (int k = 0; k < 3; ++k) CHECK(std::fabs(r->translation[k] - t[k]) <= 1e-10 * (1 + s) * 1000);
        CHECK(r->rms <= 1e-10);
        continue;
      }
      // The optimum's first-order conditions, independent of how it was found: the weighted
      // residuals sum to zero (t), their torque about the fitted points' centroid is zero (R),
      // and with the scale their component along the fitted points is zero (s).
      Vec3 force{0, 0, 0}, torque{0, 0, 0};
      double along = 0, sum = 0, wt = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 p = rotate(r->rotation, a[i]);
        const Vec3 fit{r->scale * p[0] + r->translation[0], r->scale * p[1] + r->translation[1],
                       r->scale * p[2] + r->translation[2]};
        const Vec3 res{b[i][0] - fit[0], b[i][1] - fit[1], b[i][2] - fit[2]};
        for (int k = 0; k < 3; ++k) force[k] += w[i] * res[k];
        const Vec3 arm = rotate(r->rotation, {a[i][0] - 1000, a[i][1], a[i][2]});
        const Vec3 c = cross(arm, res);
        for (int k = 0; k < 3; ++k) torque[k] += w[i] * c[k];
        along += w[i] * dot(res, p);
        sum += w[i] * dot(res, res);
        wt += w[i];
      }
      for (int k = 0; k < 3; ++k) CHECK(std::fabs(force[k]) <= 1e-9);
      for (int k = 0; k < 3; ++k) CHECK(std::fabs(torque[k]) <= 1e-8);
      if (fit_scale) CHECK(std::fabs(along) <= 1e-6);
      CHECK(r->rms == doctest::Approx(std::sqrt(sum / wt)).epsilon(1e-12));
    }
  }

  TEST_CASE("align_pose: one pair, collinear and coincident points, errors") {
    const Vec3 a1[] = {{1, 2, 3}}, b1[] = {{4, 6, 8}};
    const auto one = align_pose(a1, b1, {}, false);
    REQUIRE(one);
    CHECK(one->note == AlignNote::kOnePair);
    CHECK(one->rotation == Quaternion{});
    CHECK(one->translation == Vec3{3, 4, 5});
    CHECK(align_pose(a1, b1, {}, true).error().kind == ErrorKind::Undefined);
    // Points on one line: the turn about it is free (kAllParallel), the fit still exact.
    const Vec3 al[] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, bl[] = {{5, 0, 0}, {5, 1, 0}, {5, 2, 0}};
    const auto line = align_pose(al, bl, {}, false);
    REQUIRE(line);
    CHECK(line->note == AlignNote::kAllParallel);
    CHECK(line->rms <= 1e-15);
    const Vec3 same[] = {{1, 1, 1}, {1, 1, 1}};
    const Vec3 other[] = {{0, 0, 0}, {2, 0, 0}};
    CHECK(align_pose(same, other, {}, true).error().message == "the a points are all the same point: they fix no scale");
    const auto co = align_pose(same, other, {}, false);
    REQUIRE(co);
    CHECK(co->note == AlignNote::kNotUnique);
    // Errors name the pair; zero points are points like any other.
    const Vec3 inf[] = {{0, 0, 0}, {HUGE_VAL, 0, 0}};
    const auto nf = align_pose(inf, other, {}, false);
    CHECK(nf.error().kind == ErrorKind::NotFinite);
    CHECK(nf.error().item == 1);
    CHECK(align_pose(std::span(inf, 1), other, {}, false).error().message == "there are 1 a points but 2 b points");
    const double zero[] = {0, 0};
    CHECK(align_pose(other, other, zero, false).error().message == "all weights are zero");
  }

  TEST_CASE("random: SplitMix64 and xoshiro256** reproduce the reference outputs") {
    // Published values: SplitMix64 from 0 starts 0xe220a8397b1dcdaf; xoshiro256** from the
    // state {1, 2, 3, 4} starts 11520, 0, 1509978240, 1215971899390074240.
    SplitMix64 sm(0);
    CHECK(sm.next() == 0xe220a8397b1dcdafULL);
    auto x = Xoshiro256StarStar::from_state({1, 2, 3, 4});
    CHECK(x.next() == 11520);
    CHECK(x.next() == 0);
    CHECK(x.next() == 1509978240);
    CHECK(x.next() == 1215971899390074240ULL);

    int lines = 0;
    for (const auto& row : read_table("algebra_random.txt")) {
      if (row[0] == "splitmix64") {
        SplitMix64 g(std::stoull(row[1]));
        for (std::size_t i = 2; i < row.size(); ++i) CHECK(g.next() == std::stoull(row[i]));
        ++lines;
      } else if (row[0] == "xoshiro") {
        auto g = Xoshiro256StarStar::from_state(
            {std::stoull(row[1]), std::stoull(row[2]), std::stoull(row[3]), std::stoull(row[4])});
        for (std::size_t i = 5; i < row.size(); ++i) CHECK(g.next() == std::stoull(row[i]));
        ++lines;
      }
    }
    CHECK(lines == 6);
  }

  TEST_CASE("random: the same rotations for the same seed (golden values)") {
    // seed 42, written out: xoshiro256** seeded by SplitMix64(42), Shoemake's construction
    Xoshiro256StarStar g(42);
    const Quaternion want[] = {
        {0.6596716711350086, -0.6935202341980102, -0.26206343011177075, -0.12323039259020162},
        {0.014125772792030386, -0.27405750713607596, 0.9542229988417525, -0.11895971505867044},
        {0.4286414357045322, -0.3114609794488577, 0.8459262122388618, -0.06055923814850718},
    };
    for (const Quaternion& q : want) CHECK(rotation_distance(random_rotation(g), q) < 1e-15);

    // the file's streams for several seeds (an ulp allowed for another libm's sin and cos)
    std::string seed;
    Xoshiro256StarStar h(0);
    int count = 0;
    double worst = 0;
    for (const auto& row : read_table("algebra_random.txt")) {
      if (row[0] != "rotation") continue;
      if (row[1] != seed) {
        seed = row[1];
        h = Xoshiro256StarStar(std::stoull(seed));
      }
      const Quaternion q = random_rotation(h), r = quat_at(row, 2);
      worst = std::max({worst, std::fabs(q.w - r.w), std::fabs(q.x - r.x), std::fabs(q.y - r.y), std::fabs(q.z - r.z)});
      ++count;
    }
    CHECK(count == 80);
    CHECK(worst <= 2.3e-16);
    MESSAGE("random: worst component difference from the Python port " << worst);
  }

  TEST_CASE("random: uniform on SO(3) (angle histogram, moments) at a fixed seed") {
    Xoshiro256StarStar g(20261217);
    constexpr int kN = 200000, kBins = 20;
    std::array<int, kBins> bins{};
    double mean_abs_w = 0;
    std::array<double, 4> m1{}, m2{};
    for (int i = 0; i < kN; ++i) {
      const Quaternion q = random_rotation(g);
      CHECK_MESSAGE(std::fabs(norm(q) - 1) < 5e-16, i);
      REQUIRE(q.w >= 0);
      const double theta = rotation_angle(q);
      bins[std::min(kBins - 1, static_cast<int>(theta / kPi * kBins))]++;
      mean_abs_w += q.w / kN;
      const double c[] = {q.w, q.x, q.y, q.z};
      for (int k = 0; k < 4; ++k) {
        m1[k] += c[k] / kN;
        m2[k] += c[k] * c[k] / kN;
      }
    }
    // density (1 - cos theta) / pi: P(theta < t) = (t - sin t) / pi
    auto cdf = [](double t) { return (t - std::sin(t)) / kPi; };
    double chi2 = 0;
    for (int k = 0; k < kBins; ++k) {
      const double expected = kN * (cdf((k + 1) * kPi / kBins) - cdf(k * kPi / kBins));
      chi2 += (bins[k] - expected) * (bins[k] - expected) / expected;
    }
    CHECK(chi2 < 43.8);  // 19 degrees of freedom: exceeded with probability 0.001
    // E|w| = 4 / (3 pi) (w's density on S^3 is (2/pi) sqrt(1 - w^2)); sd of the mean ~ 6e-4
    CHECK(std::fabs(mean_abs_w - 4 / (3 * kPi)) < 3e-3);
    for (int k = 1; k < 4; ++k) CHECK(std::fabs(m1[k]) < 5e-3);  // x, y, z symmetric about 0
    for (int k = 0; k < 4; ++k) CHECK(std::fabs(m2[k] - 0.25) < 3e-3);
    MESSAGE("random: chi-square " << chi2 << " (19 dof), E|w| " << mean_abs_w << " vs " << 4 / (3 * kPi));
  }
}
