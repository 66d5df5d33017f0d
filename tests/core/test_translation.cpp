// The translation curves of pose sequences (core/translation.hpp): Catmull-Rom in time against
// scipy's CubicHermiteSpline with the same tangents, and the natural spline (the channels' one,
// on three numbers) against scipy's CubicSpline(bc_type="natural"): values, first and second
// derivatives (tests/data/translation.txt, made by gen_translation.py).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/translation.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::num;
using rotconv::test::read_table;

TEST_SUITE("translation") {
  TEST_CASE("Catmull-Rom and the natural spline against scipy: values and two derivatives") {
    const auto rows = read_table("translation.txt");
    std::vector<double> times;
    std::vector<Vec3> values, tangents, moments;
    std::string method;
    int samples = 0, curves = 0;
    double worst[3] = {0, 0, 0};
    for (const auto& row : rows) {
      if (row[0] == "curve") {
        ++curves;
        method = row[1];
        const std::size_t k = std::stoul(row[2]);
        times.resize(k);
        values.resize(k);
        for (std::size_t i = 0; i < k; ++i) times[i] = num(row[3 + i]);
        for (std::size_t i = 0; i < k; ++i)
          for (int j = 0; j < 3; ++j) values[i][static_cast<std::size_t>(j)] = num(row[3 + k + 3 * i + static_cast<std::size_t>(j)]);
        tangents.assign(k, Vec3{});
        moments.assign(k, Vec3{});
        if (method == "catmull") catmull_rom_tangents(times, values, tangents);
        else natural_spline_moments(times, values, moments);
        continue;
      }
      REQUIRE(row[0] == "sample");
      REQUIRE(row[1] == method);
      ++samples;
      const double t = num(row[2]);
      // The segment scipy evaluates: the last whose start is at or before t (the last one at the end).
      std::size_t seg = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
      seg = std::clamp<std::size_t>(seg, 1, times.size() - 1) - 1;
      const double h = times[seg + 1] - times[seg];
      const ChannelPoint p = method == "catmull"
                                 ? HermiteSegment(values[seg], values[seg + 1], tangents[seg], tangents[seg + 1], h).at(t - times[seg])
                                 : ChannelSegment(values[seg], values[seg + 1], h, moments[seg], moments[seg + 1]).at(t - times[seg]);
      INFO(method << " t = " << row[2] << " segment " << seg);
      for (int j = 0; j < 3; ++j) {
        const std::size_t u = static_cast<std::size_t>(j);
        const double v = num(row[3 + u]), d1 = num(row[6 + u]), d2 = num(row[9 + u]);
        worst[0] = std::max(worst[0], std::fabs(p.value[u] - v));
        worst[1] = std::max(worst[1], std::fabs(p.rate[u] - d1) / std::max(1.0, std::fabs(d1)));
        worst[2] = std::max(worst[2], std::fabs(p.acceleration[u] - d2) / std::max(1.0, std::fabs(d2)));
        // The natural spline's moments solve a tridiagonal system (ours by Thomas' algorithm,
        // scipy's by a banded LU): key spacings from 0.05 to 2 make its condition tens, and the
        // two agree to about 3e-14 of the values; Catmull-Rom is explicit.
        const double tolerance = method == "catmull" ? 1e-14 : 1e-13;
        CHECK(std::fabs(p.value[u] - v) <= tolerance * std::max(1.0, std::fabs(v)));
        CHECK(std::fabs(p.rate[u] - d1) <= 1e-12 * std::max(1.0, std::fabs(d1)));
        CHECK(std::fabs(p.acceleration[u] - d2) <= 1e-11 * std::max(1.0, std::fabs(d2)));
      }
      // A key's time gives the key itself, exactly.
      if (t == times[seg]) CHECK(p.value == values[seg]);
    }
    CHECK(curves == 24);
    CHECK(samples > 300);
    MESSAGE("worst: value " << worst[0] << ", rate " << worst[1] << ", acceleration " << worst[2]);
  }

  TEST_CASE("Catmull-Rom: C1 at the keys, the line through two keys") {
    const double t[] = {0, 1, 3, 3.5};
    const Vec3 p[] = {{0, 0, 0}, {1, 2, 3}, {-1, 0, 4}, {2, 2, 2}};
    Vec3 m[4];
    catmull_rom_tangents(t, p, m);
    for (std::size_t k = 1; k + 1 < 4; ++k) {
      const ChannelPoint left = HermiteSegment(p[k - 1], p[k], m[k - 1], m[k], t[k] - t[k - 1]).at(t[k] - t[k - 1]);
      const ChannelPoint right = HermiteSegment(p[k], p[k + 1], m[k], m[k + 1], t[k + 1] - t[k]).at(0);
      CHECK(left.value == p[k]);
      CHECK(right.value == p[k]);
      for (int i = 0; i < 3; ++i) CHECK(left.rate[static_cast<std::size_t>(i)] == doctest::Approx(right.rate[static_cast<std::size_t>(i)]));
    }
    const double t2[] = {0, 2};
    const Vec3 p2[] = {{0, 0, 0}, {2, 4, 6}};
    Vec3 m2[2];
    catmull_rom_tangents(t2, p2, m2);
    const ChannelPoint mid = HermiteSegment(p2[0], p2[1], m2[0], m2[1], 2).at(0.5);
    CHECK(mid.value[0] == doctest::Approx(0.5));
    CHECK(mid.value[2] == doctest::Approx(1.5));
    CHECK(mid.acceleration[1] == doctest::Approx(0).epsilon(1e-15));
  }
}
