// Roles under frames (shared/CLI.md, "Roles"; cli/transform.hpp): every command with
// --in-frame W_in/B_in --out-frame W_out/B_out gives what the same command gives without frames,
// followed by the frame change of its result's role. Over random pairs of world and body frames
// (both hands; world and body changing differently), random records, and every command with its
// operand options: convert, interp and resample (every method, rates too), compose (-f A,B,
// -f A,B,C, --left, --right, --running, mixed), inverse, diff (two operands, --consecutive),
// apply (the record's vector, --vector, --direction), mean and align.
//
// The maps are made here from the frames' letters, not by core/frame.cpp: M = A_out^T A_in, where
// column i of A is where the frame's axis i points in FLU. The role's change is applied here to
// the numbers the command wrote without frames:
//   orientation R -> M_w R M_b^T, t -> M_w t      body-relative R -> M_b R M_b^T, t -> M_b t
//   inverse orientation R -> M_b R M_w^T, t -> M_b t   world vector v -> M_w v
//   rates: w -> det(M_w) M_w w, W -> det(M_b) M_b W
#include <doctest/doctest.h>

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli/options.hpp"
#include "cli/pipeline.hpp"
#include "cli/in_process.hpp"
#include "support.hpp"

using namespace rotconv;

namespace {

using M3 = std::array<std::array<double, 3>, 3>;

using test::Ran;
using test::run_rotconv;

// The 48 frames, as letters (one of F/B, L/R, U/D in each place, in any order).
std::vector<std::string> all_frames() {
  std::vector<std::string> frames;
  const char pairs[3][2] = {{'F', 'B'}, {'L', 'R'}, {'U', 'D'}};
  const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& o : orders)
    for (int s = 0; s < 8; ++s) {
      std::string f;
      for (int i = 0; i < 3; ++i) f += pairs[o[i]][(s >> i) & 1];
      frames.push_back(f);
    }
  return frames;
}

// A: column i is where axis i of the frame points in FLU.
M3 frame_matrix(const std::string& letters) {
  M3 a{};
  for (int i = 0; i < 3; ++i) {
    const char c = letters[static_cast<std::size_t>(i)];
    const int axis = (c == 'F' || c == 'B') ? 0 : (c == 'L' || c == 'R') ? 1 : 2;
    const double sign = (c == 'F' || c == 'L' || c == 'U') ? 1 : -1;
    a[static_cast<std::size_t>(axis)][static_cast<std::size_t>(i)] = sign;
  }
  return a;
}

M3 mul(const M3& a, const M3& b) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}
M3 tr(const M3& a) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[j][i];
  return r;
}
std::array<double, 3> mul(const M3& a, const std::array<double, 3>& v) {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r[i] += a[i][k] * v[k];
  return r;
}
double det(const M3& a) {
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

// From the frames `from` to `to`: v_to = M v_from.
M3 axis_map(const std::string& from, const std::string& to) { return mul(tr(frame_matrix(to)), frame_matrix(from)); }

// What a group of written numbers is.
enum class Kind { Plain, Orientation, BodyRelative, InverseOrientation, WorldVector, WorldRate, BodyRate };

struct Item {
  Kind kind;
  int size;  // 16 for a matrix4, 3 for a vector or rate, 1 for u or t
};

struct Frames {
  std::string w_in, b_in, w_out, b_out;
  M3 mw, mb;
};

// The role's change of one written group (a matrix4 row-major, or a vector).
std::vector<double> change(const Frames& f, Kind kind, const std::vector<double>& x) {
  if (kind == Kind::Plain) return x;
  if (kind == Kind::WorldVector || kind == Kind::WorldRate || kind == Kind::BodyRate) {
    const M3& m = kind == Kind::BodyRate ? f.mb : f.mw;
    auto v = mul(m, std::array<double, 3>{x[0], x[1], x[2]});
    const double s = kind == Kind::WorldVector ? 1 : det(m);
    return {s * v[0], s * v[1], s * v[2]};
  }
  const M3& left = kind == Kind::Orientation ? f.mw : f.mb;
  const M3& right = kind == Kind::InverseOrientation ? f.mw : f.mb;
  M3 r{};
  std::array<double, 3> t{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i][j] = x[static_cast<std::size_t>(4 * i + j)];
    t[static_cast<std::size_t>(i)] = x[static_cast<std::size_t>(4 * i + 3)];
  }
  const M3 rr = mul(mul(left, r), tr(right));
  const auto tt = mul(left, t);
  std::vector<double> y(16, 0.0);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) y[static_cast<std::size_t>(4 * i + j)] = rr[i][j];
    y[static_cast<std::size_t>(4 * i + 3)] = tt[static_cast<std::size_t>(i)];
  }
  y[15] = 1;
  return y;
}

std::vector<std::vector<double>> lines_of_numbers(const std::string& text) {
  std::vector<std::vector<double>> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ss(line);
    std::vector<double> v;
    for (std::string w; ss >> w;) v.push_back(std::stod(w));
    lines.push_back(v);
  }
  return lines;
}

std::string fmt17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

struct Case {
  std::string name;
  std::vector<std::string> args;  // without frames, with -t, --lossless
  std::string input;              // records, one a line
  std::vector<Item> layout;       // of each output line
};

// Runs the case with and without the frames, and checks framed == role change of unframed.
void check(const Case& k, const Frames& f) {
  std::vector<std::string> framed = k.args;
  framed.insert(framed.end(), {"--in-frame", f.w_in + "/" + f.b_in, "--out-frame", f.w_out + "/" + f.b_out});
  const Ran plain = run_rotconv(k.args, k.input);
  const Ran under = run_rotconv(framed, k.input);
  INFO(k.name << " under --in-frame " << f.w_in << "/" << f.b_in << " --out-frame " << f.w_out << "/" << f.b_out);
  INFO("stderr without frames: " << plain.err << "\nwith: " << under.err);
  REQUIRE(plain.status == 0);
  REQUIRE(under.status == 0);
  const auto a = lines_of_numbers(plain.out), b = lines_of_numbers(under.out);
  REQUIRE(a.size() == b.size());
  REQUIRE(!a.empty());
  int width = 0;
  for (const Item& it : k.layout) width += it.size;
  // Each item's scale: the largest magnitude it takes over the output (rates near zero at a
  // curve's ends carry the rounding of their neighbours' magnitudes, about 1e-15 of them).
  std::vector<double> scales(k.layout.size(), 1.0);
  for (const auto& line : a) {
    REQUIRE(line.size() == static_cast<std::size_t>(width));
    std::size_t at = 0;
    for (std::size_t i = 0; i < k.layout.size(); ++i) {
      for (int j = 0; j < k.layout[i].size; ++j) scales[i] = std::max(scales[i], std::fabs(line[at + static_cast<std::size_t>(j)]));
      at += static_cast<std::size_t>(k.layout[i].size);
    }
  }
  for (std::size_t l = 0; l < a.size(); ++l) {
    REQUIRE(b[l].size() == static_cast<std::size_t>(width));
    std::size_t at = 0;
    for (std::size_t n = 0; n < k.layout.size(); ++n) {
      const Item& it = k.layout[n];
      const std::vector<double> x(a[l].begin() + static_cast<long>(at), a[l].begin() + static_cast<long>(at) + it.size);
      const std::vector<double> want = change(f, it.kind, x);
      const double scale = scales[n];
      for (int i = 0; i < it.size; ++i) {
        const double e = std::fabs(b[l][at + static_cast<std::size_t>(i)] - want[static_cast<std::size_t>(i)]) / scale;
        INFO("line " << l + 1 << ", number " << at + static_cast<std::size_t>(i) + 1 << ": " << b[l][at + static_cast<std::size_t>(i)]
                     << " written, " << want[static_cast<std::size_t>(i)] << " expected");
        CHECK(e <= 1e-12);
      }
      at += static_cast<std::size_t>(it.size);
    }
  }
}

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(std::uint64_t seed) : rng(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  // A quaternion record's numbers, w x y z.
  std::string quat() {
    const core::Quaternion q = test::random_quaternion(rng);
    return fmt17(q.w) + " " + fmt17(q.x) + " " + fmt17(q.y) + " " + fmt17(q.z);
  }
  // A matrix4 with a rotation and a translation, row-major.
  std::string matrix4() {
    const core::Matrix3 m = core::to_matrix(test::random_quaternion(rng));
    std::string s;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) s += fmt17(m[i][j]) + " ";
      s += fmt17(uniform(-10, 10)) + " ";
    }
    return s + "0 0 0 1";
  }
  std::string euler() { return fmt17(uniform(-170, 170)) + " " + fmt17(uniform(-80, 80)) + " " + fmt17(uniform(-170, 170)); }
  std::string vector() { return fmt17(uniform(-5, 5)) + " " + fmt17(uniform(-5, 5)) + " " + fmt17(uniform(-5, 5)); }
  std::string lines(int n, std::string (Gen::*record)()) {
    std::string s;
    for (int i = 0; i < n; ++i) s += (this->*record)() + "\n";
    return s;
  }
  std::string joined(int n, const std::vector<std::string (Gen::*)()>& parts, bool timed = false) {
    std::string s;
    double t = uniform(-3, 3);
    for (int i = 0; i < n; ++i) {
      if (timed) {
        s += fmt17(t) + " ";
        t += uniform(0.2, 1.5);
      }
      for (std::size_t p = 0; p < parts.size(); ++p) {
        if (p) s += ' ';
        s += (this->*parts[p])();
      }
      s += "\n";
    }
    return s;
  }
};

const Item kM4{Kind::Orientation, 16};

std::vector<Case> cases(Gen& g) {
  using G = Gen;
  std::vector<Case> cs;
  const std::vector<std::string> to = {"-t", "matrix4", "--lossless"};
  auto with = [&](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  cs.push_back({"convert quat", with({"convert", "-f", "quat"}, to), g.lines(5, &G::quat), {kM4}});
  cs.push_back({"convert matrix4", with({"convert", "-f", "matrix4"}, to), g.lines(5, &G::matrix4), {kM4}});
  cs.push_back({"convert euler", with({"convert", "-f", "euler:zxz"}, to), g.lines(5, &G::euler), {kM4}});

  const std::vector<std::string> rates = {"-t", "matrix4,angvel,angvel:body,angacc,angacc:body", "--lossless"};
  const std::vector<Item> rate_layout = {
      {Kind::Plain, 1}, kM4, {Kind::WorldRate, 3}, {Kind::BodyRate, 3}, {Kind::WorldRate, 3}, {Kind::BodyRate, 3}};
  for (const char* m : {"slerp", "nlerp", "squad", "bezier"}) {
    cs.push_back({std::string("interp ") + m, with({"interp", "-f", "quat", "--steps", "9", "--method", m}, rates),
                  g.lines(4, &G::quat), rate_layout});
  }
  for (const char* m : {"slerp", "nlerp", "squad", "bezier", "cubic", "cubic:symmetric"}) {
    cs.push_back({std::string("resample ") + m, with({"resample", "-f", "quat", "--count", "11", "--method", m}, rates),
                  g.joined(5, {&G::quat}, true), rate_layout});
  }
  for (const char* m : {"channels:linear", "channels:cubic"}) {
    cs.push_back({std::string("resample ") + m,
                  with({"resample", "-f", "euler:ZYX", "--count", "11", "--method", m}, rates),
                  g.joined(5, {&G::euler}, true), rate_layout});
    cs.push_back({std::string("interp ") + m, with({"interp", "-f", "euler:xyz", "--steps", "7", "--method", m}, rates),
                  g.lines(4, &G::euler), rate_layout});
  }
  // resample of matrix4 keys: the translation too.
  cs.push_back({"resample matrix4", with({"resample", "-f", "matrix4", "--count", "7"}, to), g.joined(3, {&G::matrix4}, true),
                {{Kind::Plain, 1}, kM4}});

  cs.push_back({"compose -f quat,quat", with({"compose", "-f", "quat,quat"}, to), g.joined(5, {&G::quat, &G::quat}), {kM4}});
  cs.push_back({"compose -f matrix4,quat,matrix4", with({"compose", "-f", "matrix4,quat,matrix4"}, to),
                g.joined(4, {&G::matrix4, &G::quat, &G::matrix4}), {kM4}});
  cs.push_back({"compose --right", with({"compose", "-f", "quat", "--right", "quat " + g.quat()}, to), g.lines(4, &G::quat), {kM4}});
  cs.push_back({"compose --left", with({"compose", "-f", "quat", "--left", "quat " + g.quat()}, to), g.lines(4, &G::quat), {kM4}});
  cs.push_back({"compose --left --right -f matrix4,quat",
                with({"compose", "-f", "matrix4,quat", "--left", "matrix4 " + g.matrix4(), "--right", "matrix4 " + g.matrix4()}, to),
                g.joined(4, {&G::matrix4, &G::quat}), {kM4}});
  cs.push_back({"compose --running", with({"compose", "-f", "matrix4", "--running"}, to), g.lines(6, &G::matrix4), {kM4}});
  cs.push_back({"compose --running -f quat,quat --left --right",
                with({"compose", "-f", "quat,quat", "--running", "--left", "quat " + g.quat(), "--right", "quat " + g.quat()}, to),
                g.joined(5, {&G::quat, &G::quat}), {kM4}});

  cs.push_back({"inverse quat", with({"inverse", "-f", "quat"}, to), g.lines(5, &G::quat), {{Kind::InverseOrientation, 16}}});
  cs.push_back({"inverse matrix4", with({"inverse", "-f", "matrix4"}, to), g.lines(5, &G::matrix4), {{Kind::InverseOrientation, 16}}});

  cs.push_back({"diff -f quat", with({"diff", "-f", "quat"}, to), g.joined(5, {&G::quat, &G::quat}), {{Kind::BodyRelative, 16}}});
  cs.push_back({"diff -f matrix4,quat", with({"diff", "-f", "matrix4,quat"}, to), g.joined(5, {&G::matrix4, &G::quat}),
                {{Kind::BodyRelative, 16}}});
  cs.push_back({"diff --consecutive", with({"diff", "-f", "matrix4", "--consecutive"}, to), g.lines(6, &G::matrix4),
                {{Kind::BodyRelative, 16}}});

  cs.push_back({"apply", {"apply", "-f", "quat", "-t", "vector,matrix4", "--lossless"}, g.joined(5, {&G::quat, &G::vector}),
                {{Kind::WorldVector, 3}, kM4}});
  cs.push_back({"apply matrix4", {"apply", "-f", "matrix4", "-t", "vector", "--lossless"}, g.joined(5, {&G::matrix4, &G::vector}),
                {{Kind::WorldVector, 3}}});
  cs.push_back({"apply --direction", {"apply", "-f", "matrix4", "--direction", "-t", "vector", "--lossless"},
                g.joined(5, {&G::matrix4, &G::vector}), {{Kind::WorldVector, 3}}});
  cs.push_back({"apply --vector", {"apply", "-f", "matrix4", "--vector", "1.5,-2,0.25", "-t", "vector", "--lossless"},
                g.lines(5, &G::matrix4), {{Kind::WorldVector, 3}}});

  cs.push_back({"mean", with({"mean", "-f", "quat"}, to), g.lines(7, &G::quat), {kM4}});
  cs.push_back({"align", with({"align"}, to), g.joined(6, {&G::vector, &G::vector}), {kM4}});
  return cs;
}

}  // namespace

TEST_SUITE("roles") {
  TEST_CASE("every command under frames = the command, then its result's role's change of frames") {
    const std::vector<std::string> frames = all_frames();
    Gen g(20261219);
    int trials = 0, left_handed = 0;
    for (int round = 0; round < 12; ++round) {
      Frames f;
      auto pick = [&] { return frames[std::uniform_int_distribution<std::size_t>(0, frames.size() - 1)(g.rng)]; };
      f.w_in = pick();
      f.w_out = pick();
      f.mw = axis_map(f.w_in, f.w_out);
      // A body pair changing hand as the world pair does (else the change is refused), and, in
      // most rounds, different from the world pair.
      do {
        f.b_in = pick();
        f.b_out = pick();
        f.mb = axis_map(f.b_in, f.b_out);
      } while (det(f.mb) != det(f.mw));
      left_handed += det(f.mw) < 0;
      for (const Case& k : cases(g)) {
        check(k, f);
        ++trials;
      }
    }
    CHECK(left_handed > 0);
    CHECK(trials > 0);
  }

  TEST_CASE("the issue's vehicle and camera: compose under ENU/FLU -> NED/FRD") {
    // A ROS vehicle at yaw 90 (facing north) with a camera pitched up 30 (ypr 0 -30 0 in FLU):
    // scipy's M_w R_v R_m M_b^T, and compose then convert, give ypr 0 30 0.
    const Ran r = run_rotconv({"compose", "-f", "ypr", "-t", "ypr", "--right", "ypr 0 -30 0", "--in-frame", "enu/flu",
                               "--out-frame", "ned/frd", "90", "0", "0"},
                              "");
    CHECK(r.status == 0);
    CHECK(r.out == "0 30 0\n");
  }
}
