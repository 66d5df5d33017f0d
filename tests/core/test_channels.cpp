// Euler channel curves against scipy's CubicSpline (natural ends), the linear channels, and the
// Euler kinematics (rates from angle derivatives) against finite differences of the rotation.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "core/channels.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::num;

namespace {

struct ChannelSet {
  std::string label;
  std::vector<double> times;
  std::vector<Angles3> keys;
  std::vector<double> query_times;
  std::vector<std::array<double, 9>> expected;  // value, first, second derivative
};

std::vector<ChannelSet> read_channel_sets() {
  const auto rows = rotconv::test::read_table("channels.txt");
  std::vector<ChannelSet> sets;
  for (std::size_t i = 0; i < rows.size();) {
    ChannelSet s;
    REQUIRE(rows[i][0] == "set");
    s.label = rows[i][1];
    REQUIRE(rows[i + 1][0] == "keys");
    const std::size_t n = std::stoul(rows[i + 1][1]);
    i += 2;
    for (std::size_t k = 0; k < n; ++k, ++i) {
      s.times.push_back(num(rows[i][0]));
      s.keys.push_back({num(rows[i][1]), num(rows[i][2]), num(rows[i][3])});
    }
    REQUIRE(rows[i][0] == "queries");
    const std::size_t m = std::stoul(rows[i][1]);
    ++i;
    for (std::size_t k = 0; k < m; ++k, ++i) {
      s.query_times.push_back(num(rows[i][0]));
      std::array<double, 9> e;
      for (int j = 0; j < 9; ++j) e[j] = num(rows[i][1 + j]);
      s.expected.push_back(e);
    }
    sets.push_back(s);
  }
  return sets;
}

// The channels of a key set at time t (the segment holding it), natural cubic or linear.
ChannelPoint channels_at(const ChannelSet& s, const std::vector<Angles3>& moments, double t) {
  std::size_t k = static_cast<std::size_t>(std::upper_bound(s.times.begin(), s.times.end(), t) - s.times.begin());
  k = std::min(k == 0 ? 0 : k - 1, s.times.size() - 2);
  const ChannelSegment segment(s.keys[k], s.keys[k + 1], s.times[k + 1] - s.times[k], moments[k], moments[k + 1]);
  return segment.at(t - s.times[k]);
}

// [v]x's vector from a matrix that is nearly skew: the mean of its two halves.
Vec3 vee(const Matrix3& m) {
  return {(m[2][1] - m[1][2]) / 2, (m[0][2] - m[2][0]) / 2, (m[1][0] - m[0][1]) / 2};
}

Matrix3 combine(const Matrix3& a, double x, const Matrix3& b, double y) {
  Matrix3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = x * a[i][j] + y * b[i][j];
  return r;
}

Matrix3 cross_squared(const Vec3& w) {  // [w]x^2 = w w^T - |w|^2 I
  Matrix3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = w[i] * w[j] - (i == j ? dot(w, w) : 0);
  return r;
}

double relative(const Vec3& got, const Vec3& want) {
  const Vec3 d{got[0] - want[0], got[1] - want[1], got[2] - want[2]};
  return norm(d) / std::max(norm(want), 1e-3);
}

// Checks the rates e of R(tau) at tau = 0 against central differences of rotation(tau) (step hv
// for the velocity, 1e-4 for the acceleration): relative differences below 1e-6 and 1e-3, the
// worst kept.
template <class RotationAt>
void check_against_differences(const EulerRates& e, RotationAt rotation, double hv, double& worst_velocity,
                               double& worst_acceleration) {
  const Matrix3 r = rotation(0), rt = transpose(r);
  const double ha = 1e-4;
  const Matrix3 dr = combine(rotation(hv), 1 / (2 * hv), rotation(-hv), -1 / (2 * hv));
  const Matrix3 ddr = combine(combine(rotation(ha), 1, rotation(-ha), 1), 1 / (ha * ha), r, -2 / (ha * ha));
  const Vec3 w = vee(dr * rt), body = vee(rt * dr);
  const Vec3 dw = vee(combine(ddr * rt, 1, cross_squared(w), -1));
  const Vec3 dbody = vee(combine(rt * ddr, 1, cross_squared(body), -1));
  for (double v : {relative(e.velocity, w), relative(e.body_velocity, body)}) {
    worst_velocity = std::max(worst_velocity, v);
    CHECK(v < 1e-6);
  }
  for (double v : {relative(e.acceleration, dw), relative(e.body_acceleration, dbody)}) {
    worst_acceleration = std::max(worst_acceleration, v);
    CHECK(v < 1e-3);
  }
}

}  // namespace

TEST_SUITE("channels") {
  TEST_CASE("natural cubic channels agree with scipy's CubicSpline(bc_type='natural')") {
    const auto sets = read_channel_sets();
    REQUIRE(sets.size() == 6);
    for (const ChannelSet& s : sets) {
      CAPTURE(s.label);
      std::vector<Angles3> moments(s.keys.size());
      natural_spline_moments(s.times, s.keys, moments);
      // Each quantity is compared relative to its largest value in the set.
      std::array<double, 9> scale{};
      for (const auto& e : s.expected)
        for (int j = 0; j < 9; ++j) scale[j] = std::max(scale[j], std::fabs(e[j]));
      double worst = 0;
      for (std::size_t q = 0; q < s.query_times.size(); ++q) {
        const ChannelPoint p = channels_at(s, moments, s.query_times[q]);
        for (int c = 0; c < 3; ++c) {
          const double got[3] = {p.value[c], p.rate[c], p.acceleration[c]};
          for (int d = 0; d < 3; ++d) {
            const int j = 3 * d + c;
            worst = std::max(worst, std::fabs(got[d] - s.expected[q][j]) / std::max(scale[j], 1e-300));
          }
        }
      }
      MESSAGE(s.label << ": worst relative difference " << worst);
      CHECK(worst < 1e-12);
    }
  }

  TEST_CASE("each key's values come back exactly at its own time; two keys give the line") {
    for (const ChannelSet& s : read_channel_sets()) {
      std::vector<Angles3> moments(s.keys.size());
      natural_spline_moments(s.times, s.keys, moments);
      CHECK(moments.front() == Angles3{0, 0, 0});
      CHECK(moments.back() == Angles3{0, 0, 0});
      for (std::size_t k = 0; k + 1 < s.keys.size(); ++k) {
        const ChannelSegment segment(s.keys[k], s.keys[k + 1], s.times[k + 1] - s.times[k], moments[k], moments[k + 1]);
        CHECK(segment.at(0).value == s.keys[k]);
      }
    }
    const ChannelSegment line({0, 10, -90}, {270, 30, 90}, 2);
    const ChannelPoint p = line.at(0.5);
    CHECK(p.value[0] == doctest::Approx(67.5));
    CHECK(p.value[1] == doctest::Approx(15));
    CHECK(p.value[2] == doctest::Approx(-45));
    CHECK(p.rate[0] == doctest::Approx(135));
    CHECK(p.acceleration[0] == 0);
  }

  TEST_CASE("Euler kinematics agree with finite differences of the rotation, every convention") {
    std::mt19937_64 rng(15);
    std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-2.0, 2.0);
    double worst_velocity = 0, worst_acceleration = 0;
    for (const char* s : kAxisSequences) {
      for (bool intrinsic : {true, false}) {
        std::string name(s);
        if (intrinsic)
          for (char& ch : name) ch = static_cast<char>(ch - 'a' + 'A');
        const EulerSequence seq = *parse_euler_sequence(name);
        CAPTURE(name);
        const double singular = seq.proper() ? 0 : std::numbers::pi / 2;
        for (int trial = 0; trial < 40; ++trial) {
          Angles3 a{angle(rng), angle(rng), angle(rng)}, d1{rate(rng), rate(rng), rate(rng)},
              d2{rate(rng), rate(rng), rate(rng)};
          // Half the trials near (not at) gimbal lock: the middle angle 1e-3 to 1e-6 from it.
          if (trial % 2 == 1) a[1] = singular + (trial % 4 == 1 ? 1 : -1) * std::pow(10.0, -3 - trial % 4);
          auto rotation = [&](double tau) {
            Angles3 t;
            for (int i = 0; i < 3; ++i) t[i] = a[i] + d1[i] * tau + d2[i] * tau * tau / 2;
            return matrix_from_euler(seq, t, AngleUnit::Radians);
          };
          check_against_differences(euler_rates(seq, a, d1, d2), rotation, 1e-5, worst_velocity, worst_acceleration);
        }
      }
    }
    MESSAGE("worst relative difference: velocity " << worst_velocity << ", acceleration " << worst_acceleration);
  }

  TEST_CASE("channel_rates: the form's order (euler:unity's x y z) and unit") {
    const ChannelPoint p{{30, 45, 10}, {90, -20, 5}, {1, 2, 3}};  // x y z of euler:unity, degrees
    const EulerRates got = channel_rates(*parse_form("euler:unity"), p, AngleUnit::Degrees);
    const double d = std::numbers::pi / 180;
    const EulerRates want = euler_rates(*parse_euler_sequence("zxy"), {10 * d, 30 * d, 45 * d}, {5 * d, 90 * d, -20 * d},
                                        {3 * d, 1 * d, 2 * d});
    for (int i = 0; i < 3; ++i) {
      CHECK(got.velocity[i] == doctest::Approx(want.velocity[i]));
      CHECK(got.body_acceleration[i] == doctest::Approx(want.body_acceleration[i]));
    }
  }

  TEST_CASE("channel_rates of euler:unreal (roll pitch yaw: ZYX's yaw, -pitch, -roll) against finite differences") {
    // The channels are Unreal's numbers; the rates must be those of the rotation they make,
    // whatever the reordering and the signs of pitch and roll.
    const Form unreal = *parse_form("euler:unreal");
    std::mt19937_64 rng(20);
    std::uniform_real_distribution<double> angle(-170.0, 170.0), rate(-120.0, 120.0);
    double worst_velocity = 0, worst_acceleration = 0;
    for (AngleUnit unit : {AngleUnit::Degrees, AngleUnit::Radians}) {
      const double scale = unit == AngleUnit::Degrees ? 1 : kRadiansPerDegree;
      for (int trial = 0; trial < 60; ++trial) {
        ChannelPoint p;
        for (int i = 0; i < 3; ++i) {
          p.value[i] = angle(rng) * scale;
          p.rate[i] = rate(rng) * scale;
          p.acceleration[i] = rate(rng) * scale;
        }
        if (trial % 3 == 1) p.value[1] = (trial % 2 ? 89.99 : -89.99) * scale;  // near the lock
        auto rotation = [&](double tau) {
          double v[3];
          for (int i = 0; i < 3; ++i) v[i] = p.value[i] + p.rate[i] * tau + p.acceleration[i] * tau * tau / 2;
          InputPolicy policy;
          policy.unit = unit;
          return rotation_from_numbers(unreal, v, policy)->m();
        };
        CAPTURE(trial);
        check_against_differences(channel_rates(unreal, p, unit), rotation, 1e-6, worst_velocity, worst_acceleration);
      }
    }
    MESSAGE("euler:unreal: worst relative difference: velocity " << worst_velocity << ", acceleration "
                                                                  << worst_acceleration);
    // And by hand: a yaw rate alone turns about +z at that rate (ZYX's first angle is +yaw), a
    // roll or a pitch rate about the body x or y at minus it (ZYX's -roll and -pitch).
    const double d = kRadiansPerDegree;
    const EulerRates yaw = channel_rates(unreal, ChannelPoint{{0, 0, 0}, {0, 0, 10}, {0, 0, 0}}, AngleUnit::Degrees);
    CHECK(yaw.velocity[2] == doctest::Approx(10 * d));
    const EulerRates roll = channel_rates(unreal, ChannelPoint{{0, 0, 0}, {10, 0, 0}, {0, 0, 0}}, AngleUnit::Degrees);
    CHECK(roll.body_velocity[0] == doctest::Approx(-10 * d));
    const EulerRates pitch = channel_rates(unreal, ChannelPoint{{0, 0, 0}, {0, 10, 0}, {0, 0, 0}}, AngleUnit::Degrees);
    CHECK(pitch.body_velocity[1] == doctest::Approx(-10 * d));
  }

  TEST_CASE("Euler kinematics: one channel about a fixed axis, and the body rate is R^T w") {
    const EulerSequence zyx = *parse_euler_sequence("ZYX");
    const EulerRates e = euler_rates(zyx, {0.3, 0, 0}, {2, 0, 0}, {0.5, 0, 0});
    CHECK(e.velocity[2] == doctest::Approx(2));
    CHECK(e.body_velocity[2] == doctest::Approx(2));
    CHECK(e.acceleration[2] == doctest::Approx(0.5));
    CHECK(std::fabs(e.velocity[0]) + std::fabs(e.velocity[1]) < 1e-15);
  }
}
