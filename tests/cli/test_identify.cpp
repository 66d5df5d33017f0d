// identify (cli/identify.cpp, core/identify.hpp): the printed command is the answer. For every
// family, readings drawn at random (fixed seeds; with and without --frames, inverse ones among
// them) write the unknown numbers of random rotations, the known side is written in some form,
// identify runs on the records, and its first command, run on the same records (its --cols pick
// the unknown numbers), must write the known rotations within the error identify reported.
// With the numbers rounded as other programs print them (float32, six decimals) too; and a
// reading a degree off must not fit.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "cli/options.hpp"
#include "cli/in_process.hpp"
#include "cli/pipeline.hpp"
#include "core/algebra.hpp"
#include "core/frame.hpp"
#include "core/identify.hpp"
#include "core/random.hpp"
#include "support.hpp"

using namespace rotconv;

namespace {

using test::Ran;
using test::run_rotconv;

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

enum class Noise { None, Float32, SixDecimals };

std::string number(double v, Noise noise) {
  char buf[64];
  if (noise == Noise::Float32)
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(static_cast<float>(v)));
  else if (noise == Noise::SixDecimals)
    std::snprintf(buf, sizeof buf, "%.6f", v);
  else
    std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Unknown numbers of the family, in the units of `r` (uniformly spread over their usual ranges).
std::array<double, 9> draw_numbers(const core::Reading& r, core::Xoshiro256StarStar& g) {
  std::array<double, 9> x{};
  const double turn = r.unit == core::AngleUnit::Degrees ? 180 : M_PI;
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * g.next_double(); };
  const core::Quaternion q = core::random_rotation(g);
  const core::Vec3 axis{q.x, q.y, q.z};
  const double len = std::sqrt(core::dot(axis, axis));
  const core::Vec3 n = len > 0 ? core::divided(axis, len) : core::Vec3{1, 0, 0};
  switch (r.family) {
    case core::Family::Euler:
      for (int k = 0; k < 3; ++k) x[k] = uniform(-turn, turn);
      break;
    case core::Family::Quaternion: {
      const double s = g.next_double() < 0.5 ? -1 : 1;
      x = {s * q.w, s * q.x, s * q.y, s * q.z};
      break;
    }
    case core::Family::AxisAngle: {
      const double angle = uniform(0, turn);
      if (r.angle_first)
        x = {angle, n[0], n[1], n[2]};
      else
        x = {n[0], n[1], n[2], angle};
      break;
    }
    case core::Family::RotationVector: {
      const double angle = uniform(0, turn);
      x = {n[0] * angle, n[1] * angle, n[2] * angle};
      break;
    }
    case core::Family::Matrix: {
      const core::Matrix3 m = core::to_matrix(q);
      for (int i = 0; i < 9; ++i) x[static_cast<std::size_t>(i)] = m[i / 3][i % 3];
      break;
    }
  }
  return x;
}

const char* const kKnownForms[] = {"quat",      "quat:xyzw", "matrix",    "matrix:col", "euler:ZYX",
                                   "euler:zxz", "rotvec",    "axisangle", "rpy"};

struct Case {
  std::string records;                  // the identify input
  std::vector<core::Quaternion> known;  // each record's known rotation, as written (rounded)
  core::Form known_form;
  core::AngleUnit known_unit;
};

// Records of `reading` on random rotations; the known side in a form drawn from kKnownForms,
// rotated further by `offset` (a wrong reading that should not fit) when given.
Case make_case(const core::Reading& reading, core::Xoshiro256StarStar& g, int records, Noise noise,
               const core::Quaternion& offset = {}) {
  Case c;
  c.known_form = *core::parse_form(kKnownForms[g.next() % std::size(kKnownForms)]);
  c.known_unit = g.next_double() < 0.5 ? core::AngleUnit::Degrees : core::AngleUnit::Radians;
  core::FormMaker maker({c.known_form}, c.known_unit, false);
  const int n = core::family_size(reading.family);
  for (int r = 0; r < records; ++r) {
    const auto x = draw_numbers(reading, g);
    const core::Quaternion q = *core::normalized(*core::evaluate(reading, x.data()) * offset);
    core::FormNumbers out;
    maker.make(core::Rotation::from_quaternion(q), &out);
    std::string line;
    for (int k = 0; k < n; ++k) line += number(x[static_cast<std::size_t>(k)], noise) + " ";
    std::vector<double> written;
    for (int k = 0; k < out.n; ++k) {
      const std::string t = number(out.v[static_cast<std::size_t>(k)], noise);
      written.push_back(std::stod(t));
      line += t + (k + 1 < out.n ? " " : "\n");
    }
    core::InputPolicy policy;
    policy.unit = c.known_unit;
    policy.tolerance = 1e-3;
    c.known.push_back(core::rotation_from_numbers(c.known_form, written.data(), policy)->q());
    c.records += line;
  }
  return c;
}

std::vector<std::string> identify_args(const core::Reading& r, const Case& c, bool frames) {
  std::vector<std::string> a = {"identify",
                                "-f",
                                core::family_name(r.family),
                                "-k",
                                c.known_form.name(),
                                "--in-units",
                                c.known_unit == core::AngleUnit::Degrees ? "deg" : "rad"};
  if (frames) a.push_back("--frames");
  return a;
}

// Runs identify on the case, then its first command on the same records: the rotations it
// writes are the known ones within the error it reported. Returns that command.
std::string check_answer(const core::Reading& reading, const Case& c, bool frames) {
  const Ran id = run_rotconv(identify_args(reading, c, frames), c.records);
  INFO("records:\n" << c.records << "identify said:\n" << id.out << id.err);
  REQUIRE(id.status == 0);
  const std::string first = id.out.substr(0, id.out.find('\n'));
  // WORST_ERROR  COMMAND  # N equivalent spellings
  const std::size_t gap = first.find("  "), hash = first.find("  # ");
  REQUIRE(gap != std::string::npos);
  REQUIRE(hash != std::string::npos);
  const double reported = std::stod(first.substr(0, gap));
  std::vector<std::string> command = words(first.substr(gap + 2, hash - gap - 2));
  REQUIRE(command.size() > 2);
  REQUIRE(command[0] == "rotconv");
  command.erase(command.begin());
  // Its frames are one change of axes for world and body alike: never a system's name, which
  // stands for a world/body pair (shared/CLI.md, "System names"); letters only for a frame
  // that no name stands for (issue 22: --in-frame unity, not RUF).
  for (std::size_t i = 0; i + 1 < command.size(); ++i)
    if (command[i] == "--in-frame" || command[i] == "--out-frame") {
      const std::string& frame = command[i + 1];
      CHECK(frame != "ros");
      CHECK(frame != "px4");
      const auto spec = core::parse_frame_spec(frame);
      REQUIRE(spec);
      CHECK(spec->world == spec->body);
      const auto names = core::named_frames();
      const bool named = std::any_of(names.begin(), names.end(), [&](const core::NamedFrame& n) { return frame == n.name; });
      if (command[i] == "--in-frame" && !named)
        for (const core::NamedFrame& n : core::named_frames()) {
          INFO("named frame: " << n.name);
          CHECK((n.system() || *core::parse_frame(n.name, core::FrameHalf::Body) != spec->world));
        }
    }
  // With four random records, one group of readings fits, not several.
  CHECK(id.out.find("\n#") == std::string::npos);
  const Ran ran = run_rotconv(command, c.records);
  INFO("the command wrote:\n" << ran.out << ran.err);
  REQUIRE(ran.status == 0);
  std::istringstream lines(ran.out);
  std::string line;
  std::size_t k = 0;
  core::InputPolicy policy;
  policy.unit = c.known_unit;
  for (; std::getline(lines, line); ++k) {
    REQUIRE(k < c.known.size());
    const auto w = words(line);
    const int size = c.known_form.size();
    REQUIRE(static_cast<int>(w.size()) >= size);
    std::vector<double> v;
    for (std::size_t i = w.size() - static_cast<std::size_t>(size); i < w.size(); ++i) v.push_back(std::stod(w[i]));
    const auto got = core::rotation_from_numbers(c.known_form, v.data(), policy);
    REQUIRE(got);
    CHECK(test::rotation_distance(got->q(), c.known[k]) <= reported * 1.01 + 1e-12);
  }
  CHECK(k == c.known.size());
  return first;
}

const core::Family kFamilies[] = {core::Family::Euler, core::Family::Quaternion, core::Family::AxisAngle,
                                  core::Family::RotationVector, core::Family::Matrix};

}  // namespace

TEST_SUITE("identify") {
  TEST_CASE("readings and their groups") {
    CHECK(core::readings(core::Family::Euler, false).size() == 576);
    CHECK(core::readings(core::Family::Euler, true).size() == 576 * 48);
    CHECK(core::readings(core::Family::Quaternion, false).size() == 4);
    CHECK(core::readings(core::Family::AxisAngle, false).size() == 8);
    CHECK(core::readings(core::Family::RotationVector, false).size() == 4);
    CHECK(core::readings(core::Family::Matrix, false).size() == 2);
    // Without frames the only equivalence is intrinsic SEQ = extrinsic reversed SEQ with the
    // angles listed in reverse: pairs, spelled with the angles in the order listed if either is.
    const auto groups = core::group_readings(core::Family::Euler, false);
    CHECK(groups.size() == 288);
    for (const auto& g : groups) {
      REQUIRE(g.size() == 2);
      CHECK(g[0].sequence.intrinsic != g[1].sequence.intrinsic);
      CHECK(g[0].order_index <= g[1].order_index);
      if (g[0].order_index == g[1].order_index) CHECK(g[0].sequence.intrinsic);
    }
    for (core::Family f :
         {core::Family::Quaternion, core::Family::AxisAngle, core::Family::RotationVector, core::Family::Matrix}) {
      CHECK(core::group_readings(f, false).size() == core::readings(f, false).size());
      // With frames: a reading under the 24 rotations of the cube (each frame is one with its opposite).
      CHECK(core::group_readings(f, true).size() == 24 * core::readings(f, false).size());
    }
    CHECK(core::group_readings(core::Family::Euler, true).size() == 864);
    // With frames every member of a group is the same function: check on other numbers than
    // the probes.
    core::Xoshiro256StarStar g(7);
    for (core::Family f : kFamilies) {
      for (const auto& group : core::group_readings(f, true)) {
        const auto x = draw_numbers(group[0], g);
        const core::Quaternion a = *core::evaluate(group[0], x.data());
        for (const auto& r : group)
          CHECK(core::rotation_angle(*core::evaluate(r, x.data()) * core::conjugate(a)) < 1e-12);
        // A frame and its opposite (FLU, BRD) are one change: every framed group is even.
        CHECK(group.size() % 2 == 0);
      }
    }
  }

  TEST_CASE("the printed command reproduces the known rotations: every family, random readings") {
    core::Xoshiro256StarStar g(20261217);
    int inverse = 0, framed = 0;
    for (core::Family f : kFamilies)
      for (int trial = 0; trial < 16; ++trial) {
        const bool frames = trial % 2 == 1;
        const auto all = core::readings(f, frames);
        const core::Reading reading = all[g.next() % all.size()];
        inverse += reading.inverse || reading.column_major;
        framed += reading.frame != 0;
        const Noise noise = trial % 4 == 1 ? Noise::Float32 : trial % 4 == 3 ? Noise::SixDecimals : Noise::None;
        CAPTURE(core::family_name(f));
        CAPTURE(trial);
        const Case c = make_case(reading, g, 4, noise);
        check_answer(reading, c, frames);
      }
    CHECK(inverse >= 10);
    CHECK(framed >= 10);
  }

  TEST_CASE("inverse and framed readings, each family") {
    core::Xoshiro256StarStar g(13);
    for (core::Family f : kFamilies) {
      int checked = 0;
      for (const auto& r : core::readings(f, true))
        if ((r.inverse || r.column_major) && r.frame == 17 && r.order_index == 0 &&
            (f != core::Family::Euler || r.unit == core::AngleUnit::Radians)) {
          CAPTURE(core::family_name(f));
          check_answer(r, make_case(r, g, 3, Noise::SixDecimals), true);
          ++checked;
        }
      // A filter that matches nothing would check nothing: each family has such readings.
      CAPTURE(core::family_name(f));
      CHECK(checked > 0);
    }
  }

  TEST_CASE("a reading a degree off does not fit") {
    core::Xoshiro256StarStar g(99);
    // One degree about a fixed, generic axis, on every record.
    const core::Quaternion offset = *core::quaternion_from_axis_angle({0.3, -0.5, 0.8}, 1, core::AngleUnit::Degrees);
    for (core::Family f : kFamilies)
      for (bool frames : {false, true}) {
        const auto all = core::readings(f, frames);
        const core::Reading reading = all[g.next() % all.size()];
        const Case c = make_case(reading, g, 5, Noise::None, offset);
        const Ran id = run_rotconv(identify_args(reading, c, frames), c.records);
        INFO(id.out << id.err);
        CHECK(id.status == 1);
        CHECK(id.err.find("no reading") != std::string::npos);
        // ... yet the right reading is the closest, at about a degree.
        REQUIRE(id.out.starts_with("# no reading explains the data within 0.001 rad; the "));
        const std::string first = id.out.substr(id.out.find('\n') + 1);
        const double closest = std::stod(first.substr(0, first.find(' ')));
        CHECK(closest == doctest::Approx(M_PI / 180).epsilon(0.01));
      }
  }

  // Its speed is measured in instructions (tests/bench), not asserted in seconds here: a
  // wall-clock bound fails on a loaded machine or under sanitizers and proves nothing about speed.
  TEST_CASE("--frames on 100 Euler records finds the reading") {
    core::Xoshiro256StarStar g(5);
    const auto all = core::readings(core::Family::Euler, true);
    const core::Reading reading = all[12345];
    const Case c = make_case(reading, g, 100, Noise::SixDecimals);
    check_answer(reading, c, true);
  }
}
