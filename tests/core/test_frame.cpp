// Frames: parsing, handedness, and R -> M_w R M_b^T for quaternions and matrices, checked
// against an independent computation (M built here from the letters, plain matrix products).
#include <doctest/doctest.h>

#include <cctype>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/frame.hpp"
#include "core/matrix.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::max_abs_diff;
using rotconv::test::random_quaternion;

namespace {

// ---- the independent side: letters -> unit vectors in FLU, plain matrix products

Vec3 direction_in_flu(char c) {
  switch (c >= 'a' ? static_cast<char>(c - 'a' + 'A') : c) {
    case 'F': case 'N': return {1, 0, 0};
    case 'B': case 'S': return {-1, 0, 0};
    case 'L': case 'W': return {0, 1, 0};
    case 'R': case 'E': return {0, -1, 0};
    case 'U': return {0, 0, 1};
    case 'D': return {0, 0, -1};
  }
  FAIL("not a letter");
  return {};
}

// Columns: where the frame's axes point in FLU, so v_FLU = A v_frame.
Matrix3 frame_matrix(const std::string& letters) {
  Matrix3 a{};
  for (int j = 0; j < 3; ++j) {
    const Vec3 d = direction_in_flu(letters[j]);
    for (int i = 0; i < 3; ++i) a[i][j] = d[i];
  }
  return a;
}

Matrix3 mul(const Matrix3& a, const Matrix3& b) {
  Matrix3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

Matrix3 tr(const Matrix3& a) {
  Matrix3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
  return t;
}

double det(const Matrix3& a) { return dot(Vec3{a[0][0], a[1][0], a[2][0]}, cross({a[0][1], a[1][1], a[2][1]}, {a[0][2], a[1][2], a[2][2]})); }

Vec3 mul(const Matrix3& m, const Vec3& v) {
  Vec3 r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return r;
}

// v_out = A_out^T A_in v_in.
Matrix3 map_by_hand(const std::string& in, const std::string& out) { return mul(tr(frame_matrix(out)), frame_matrix(in)); }

// The 48 frames: each pair in each position, either letter.
std::vector<std::string> all_frames() {
  const char* pairs[3] = {"FB", "LR", "UD"};
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::vector<std::string> v;
  for (const auto& p : perms)
    for (int s = 0; s < 8; ++s) {
      std::string f;
      for (int i = 0; i < 3; ++i) f += pairs[p[i]][(s >> i) & 1];
      v.push_back(f);
    }
  return v;
}

// The 48 signed permutations, directly.
std::vector<SignedPermutation> all_signed_permutations() {
  std::vector<SignedPermutation> v;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms)
    for (int s = 0; s < 8; ++s)
      v.push_back({{p[0], p[1], p[2]}, {(s & 1) ? -1 : 1, (s & 2) ? -1 : 1, (s & 4) ? -1 : 1}});
  return v;
}

Frame frame(const std::string& text) {
  auto f = parse_frame(text, FrameHalf::World);
  REQUIRE_MESSAGE(f, text);
  return *f;
}

FrameChange change(const std::string& in, const std::string& out) {
  auto si = parse_frame_spec(in), so = parse_frame_spec(out);
  REQUIRE(si);
  REQUIRE(so);
  auto c = frame_change(*si, *so);
  REQUIRE_MESSAGE(c, in << " -> " << out);
  return *c;
}

// ---- a quad precision reference (113-bit significand; g++'s __float128, arithmetic from
// libgcc) for the 1-ulp claim: sums of four doubles are exact in it, up to 1e-34.

using Quad = __float128;

Quad qsqrt(Quad x) {
  const Quad s = std::sqrt(static_cast<long double>(x));
  return (s + x / s) / 2;  // one Newton step from 64 bits: good to 1e-34
}

struct QuatQ {
  Quad w, x, y, z;
};

QuatQ mul(const QuatQ& a, const QuatQ& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// Shepperd's method on an exact integer rotation matrix, in quad precision.
QuatQ quaternion_of(const Matrix3& c) {
  const Quad t = c[0][0] + c[1][1] + c[2][2];
  int i = 0;
  for (int k = 1; k < 3; ++k)
    if (c[k][k] > c[i][i]) i = k;
  if (t >= c[i][i]) {
    const Quad w = qsqrt(1 + t) / 2;
    return {w, (c[2][1] - c[1][2]) / (4 * w), (c[0][2] - c[2][0]) / (4 * w), (c[1][0] - c[0][1]) / (4 * w)};
  }
  const int j = (i + 1) % 3, k = (i + 2) % 3;
  Quad v[3];
  v[i] = qsqrt(static_cast<Quad>(1 + c[i][i] - c[j][j] - c[k][k])) / 2;
  v[j] = (c[j][i] + c[i][j]) / (4 * v[i]);
  v[k] = (c[k][i] + c[i][k]) / (4 * v[i]);
  return {(c[k][j] - c[j][k]) / (4 * v[i]), v[0], v[1], v[2]};
}

}  // namespace

TEST_SUITE("frame") {
  TEST_CASE("the 48 frames: letters, handedness, and the map between any two, against M built by hand") {
    const auto frames = all_frames();
    REQUIRE(frames.size() == 48);
    int right = 0;
    for (const auto& f : frames) {
      const Frame parsed = frame(f);
      CHECK(parsed.letters() == f);
      const bool by_hand = det(frame_matrix(f)) > 0;
      CHECK_MESSAGE(parsed.right_handed() == by_hand, f);
      right += by_hand;
    }
    CHECK(right == 24);
    for (const auto& in : frames)
      for (const auto& out : frames) {
        const SignedPermutation m = axis_map(frame(in), frame(out));
        const Matrix3 want = map_by_hand(in, out);
        CHECK_MESSAGE(m.matrix() == want, in << " -> " << out);
        CHECK(m.determinant() == static_cast<int>(det(want)));
        CHECK(transpose(m).matrix() == tr(want));
        const Vec3 v{0.25, -1.5, 3};
        CHECK(m * v == mul(want, v));
      }
  }

  TEST_CASE("one frame each side: R -> M R M^T, matrices and quaternions exact, for all 48 x 48") {
    std::mt19937_64 rng(103);
    const auto frames = all_frames();
    double worst = 0;
    for (const auto& in : frames)
      for (const auto& out : frames) {
        const FrameChange c = change(in, out);
        CHECK(c.exact_for_quaternions());
        const Matrix3 m = map_by_hand(in, out);
        const double d = det(m);
        for (int n = 0; n < 3; ++n) {
          const Quaternion q = random_quaternion(rng);
          const Matrix3 r = to_matrix(q);
          // The matrix: exactly M R M^T (plain products with 0 and +-1 are exact).
          CHECK(c.apply(r) == mul(mul(m, r), tr(m)));
          // The quaternion: exactly (w, det M * M v), and the same rotation as M R M^T.
          const Quaternion got = c.apply(q);
          const Vec3 mv = mul(m, q.vec());
          CHECK(got == Quaternion{q.w, d * mv[0], d * mv[1], d * mv[2]});
          worst = std::max(worst, max_abs_diff(to_matrix(got), mul(mul(m, r), tr(m))));
        }
      }
    CHECK(worst < 1e-15);
    MESSAGE("M R M^T: quaternion route against the matrix product, worst entry " << worst);
  }

  TEST_CASE("a det -1 map turns the rotation by theta about n into the one by -theta about M n") {
    // FLU -> FRU (Unreal's axes): M = diag(1, -1, 1). 30 degrees about z (yaw left in FLU) is
    // 30 degrees about z by the left hand in FRU: -30 about M z = z by the right-hand rule.
    const FrameChange c = change("flu", "unreal");
    const double h = 15 * M_PI / 180;
    const Quaternion got = c.apply(Quaternion{std::cos(h), 0, 0, std::sin(h)});
    CHECK(got == Quaternion{std::cos(h), 0, 0, -std::sin(h)});
    // About x (roll): M x = x, the angle negated too.
    CHECK(c.apply(Quaternion{std::cos(h), std::sin(h), 0, 0}) == Quaternion{std::cos(h), -std::sin(h), 0, 0});
    // About y: M y = -y and the angle negated: the same quaternion.
    CHECK(c.apply(Quaternion{std::cos(h), 0, std::sin(h), 0}) == Quaternion{std::cos(h), 0, std::sin(h), 0});
  }

  TEST_CASE("separate world and body maps: every pair of the same determinant, for random rotations") {
    std::mt19937_64 rng(105);
    const auto maps = all_signed_permutations();
    double worst_matrix = 0, worst_ulps = 0;
    int exact = 0, pairs = 0;
    for (const auto& mw : maps)
      for (const auto& mb : maps) {
        auto c = FrameChange::make(mw, mb);
        if (mw.determinant() != mb.determinant()) {
          REQUIRE_FALSE(c);
          CHECK(c.error().message.find("reflection") != std::string::npos);
          continue;
        }
        REQUIRE(c);
        ++pairs;
        const Matrix3 w = mw.matrix(), b = mb.matrix(), junction = mul(w, tr(b));
        exact += c->exact_for_quaternions();
        const QuatQ cj = quaternion_of(junction);
        for (int n = 0; n < 4; ++n) {
          const Quaternion q = random_quaternion(rng);
          const Matrix3 r = to_matrix(q);
          const Matrix3 want = mul(mul(w, r), tr(b));
          CHECK(c->apply(r) == want);
          const Quaternion got = c->apply(q);
          worst_matrix = std::max(worst_matrix, max_abs_diff(to_matrix(got), want));
          // (w, d M_w v) * c in quad precision: the exact value to 1e-34.
          const Vec3 mv = mul(w, q.vec());
          const double d = mw.determinant();
          QuatQ ref = mul(QuatQ{q.w, d * mv[0], d * mv[1], d * mv[2]}, cj);
          if (ref.w * got.w + ref.x * got.x + ref.y * got.y + ref.z * got.z < 0) ref = {-ref.w, -ref.x, -ref.y, -ref.z};
          const double gv[4] = {got.w, got.x, got.y, got.z};
          const Quad rv[4] = {ref.w, ref.x, ref.y, ref.z};
          for (int k = 0; k < 4; ++k) {
            const Quad ulp = std::ldexp(1.0, std::ilogb(static_cast<double>(rv[k])) - 52);
            const Quad diff = gv[k] - rv[k];
            const Quad err = diff < 0 ? -diff : diff;
            CHECK(static_cast<double>(err) <= static_cast<double>(ulp + static_cast<Quad>(1e-30)));
            if (rv[k] != 0) worst_ulps = std::max(worst_ulps, static_cast<double>(err / ulp));
          }
          if (c->exact_for_quaternions())
            for (int k = 0; k < 4; ++k) CHECK(gv[k] == static_cast<double>(rv[k]));
        }
      }
    CHECK(pairs == 1152);
    // 4 of the 24 junctions (identity, half turns about x, y, z) for each M_w.
    CHECK(exact == 48 * 4);
    CHECK(worst_matrix < 1e-15);
    MESSAGE("M_w R M_b^T: quaternion within " << worst_ulps << " ulp of the exact value; as a matrix within " << worst_matrix);
  }

  TEST_CASE("ROS (ENU world, FLU body) to PX4 (NED world, FRD body): REP 103 and the PX4 docs") {
    // A vehicle with yaw 90 degrees in ENU (counter-clockwise seen from above, from east)
    // faces north. In NED/FRD, facing north with the body level is the identity: yaw_NED =
    // 90 - yaw_ENU, as PX4 and MAVROS convert headings.
    const FrameChange c = change("enu/flu", "ned/frd");
    CHECK_FALSE(c.exact_for_quaternions());
    const Matrix3 yaw90 = {{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
    CHECK(c.apply(yaw90) == kIdentity3);
    const double k = std::sqrt(0.5);
    const Quaternion q = c.apply(Quaternion{k, 0, 0, k});
    CHECK(std::fabs(q.w - 1) <= 2.3e-16);
    CHECK(q.x == 0);
    CHECK(q.y == 0);
    CHECK(std::fabs(q.z) <= 1e-16);
    // Facing east (yaw 0 in ENU) is yaw +90 about down in NED: body forward = +y (east).
    const Matrix3 east = c.apply(kIdentity3);
    CHECK(east == Matrix3{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}});
    const Quaternion qe = c.apply(Quaternion{1, 0, 0, 0});
    CHECK(qe.w == k);
    CHECK(qe.z == k);
    CHECK(qe.x == 0);
    CHECK(qe.y == 0);
    // A pitch up by 10 degrees in FLU (nose up: -10 about the left axis y) while facing north
    // in ENU is a nose-up pitch of +10 about the right axis y in FRD, facing north in NED.
    const double h = 5 * M_PI / 180;
    const Quaternion facing_north{k, 0, 0, k};
    const Quaternion nose_up = facing_north * Quaternion{std::cos(h), 0, -std::sin(h), 0};
    const Quaternion got = c.apply(nose_up);
    const Quaternion want{std::cos(h), 0, std::sin(h), 0};
    CHECK(rotconv::test::rotation_distance(got, want) < 1e-15);
    // Positions: ENU (east 1, north 2, up 3) is NED (north 2, east 1, down -3).
    CHECK(c.apply_to_translation({1, 2, 3}) == Vec3{2, 1, -3});
  }

  TEST_CASE("a plain FRAME is world and body; FRAME/BODY sets each") {
    auto s = parse_frame_spec("enu");
    REQUIRE(s);
    CHECK(s->world == s->body);
    s = parse_frame_spec("ENU/flu");
    REQUIRE(s);
    CHECK(s->world.letters() == "RFU");
    CHECK(s->body.letters() == "FLU");
    // The same frame on both sides: the identity, bit for bit.
    const FrameChange same = change("ned/frd", "NED/FRD");
    CHECK(same.is_identity());
    const Quaternion q{0.5, -0.5, 0.5, 0.5};
    CHECK(same.apply(q) == q);
  }

  TEST_CASE("the named frames: letters and hand as in shared/CLI.md") {
    const std::map<std::string, std::pair<std::string, bool>> table = {
        {"flu", {"FLU", true}},    {"enu", {"ENU", true}},    {"ned", {"NED", true}},
        {"frd", {"FRD", true}},    {"opencv", {"RDF", true}}, {"opengl", {"RUB", true}},
        {"gltf", {"LUF", true}},   {"unity", {"RUF", false}}, {"unreal", {"FRU", false}},
    };
    int singles = 0;
    for (const NamedFrame& n : named_frames()) {
      INFO(n.name);
      if (n.system()) continue;
      ++singles;
      REQUIRE(table.count(n.name) == 1);
      const auto& [letters, right] = table.at(n.name);
      CHECK(n.world == letters);
      CHECK(n.body == letters);
      const Frame f = frame(n.name);
      CHECK(f == frame(letters));
      CHECK(*parse_frame(n.name, FrameHalf::Body) == f);
      CHECK(f.right_handed() == right);
      CHECK(f.right_handed() == (det(frame_matrix(letters)) > 0));
      std::string upper = n.name;
      for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      CHECK(frame(upper) == f);
      // A single frame's name is world and body.
      const FrameSpec s = *parse_frame_spec(n.name);
      CHECK(s.world == f);
      CHECK(s.body == f);
    }
    CHECK(singles == static_cast<int>(table.size()));
    CHECK(frame("ENU").letters() == "RFU");
    CHECK(frame("NED").letters() == "FRD");
    CHECK(frame("nwu") == frame("FLU"));
    CHECK(frame("dSe").letters() == "DBR");
    CHECK(frame("OpenCV") == frame("rdf"));
  }

  TEST_CASE("a system's name is its world/body pair: ros = enu/flu (REP 103), px4 = ned/frd") {
    // shared/CLI.md, "System names" (the second release read ros as FLU for the world too).
    const std::map<std::string, std::pair<std::string, std::string>> systems = {{"ros", {"ENU", "FLU"}},
                                                                                {"px4", {"NED", "FRD"}}};
    int count = 0;
    for (const NamedFrame& n : named_frames()) {
      if (!n.system()) continue;
      INFO(n.name);
      ++count;
      REQUIRE(systems.count(n.name) == 1);
      CHECK(n.world == systems.at(n.name).first);
      CHECK(n.body == systems.at(n.name).second);
    }
    CHECK(count == 2);
    auto spec = [](const char* text) {
      auto s = parse_frame_spec(text);
      REQUIRE_MESSAGE(s, text);
      return *s;
    };
    CHECK(spec("ros") == spec("enu/flu"));
    CHECK(spec("ROS") == spec("ENU/FLU"));
    CHECK(spec("px4") == spec("ned/frd"));
    CHECK(spec("PX4") == spec("NED/FRD"));
    // In a pair, the world half on the left, the body half on the right.
    CHECK(spec("ros/opencv") == spec("enu/opencv"));
    CHECK(spec("px4/flu") == spec("ned/flu"));
    CHECK(spec("flu/ros") == spec("flu/flu"));
    CHECK(spec("ros/px4") == spec("enu/frd"));
    CHECK(spec("px4/ros") == spec("ned/flu"));
    CHECK(spec("ros/ros") == spec("ros"));
    CHECK(spec("unity/ros") == spec("unity/flu"));
    // ROS orientations to PX4 ones: yaw 90 (facing north in ENU) is yaw 0 in NED.
    const FrameChange c = change("ros", "px4");
    CHECK(c.world() == axis_map(frame("ENU"), frame("NED")));
    CHECK(c.body() == axis_map(frame("FLU"), frame("FRD")));
    const double k = std::sqrt(0.5);
    CHECK(rotconv::test::rotation_distance(c.apply(Quaternion{k, 0, 0, k}), Quaternion{1, 0, 0, 0}) < 1e-15);
    // ros to flu: the world ENU re-expressed as FLU, the body unchanged.
    const FrameChange d = change("ros", "flu");
    CHECK(d.world() == axis_map(frame("ENU"), frame("FLU")));
    CHECK(d.body().is_identity());
  }

  TEST_CASE("parser errors say what is wrong, explain the letters and list the names") {
    auto error_of = [](const char* text) {
      auto f = parse_frame_spec(text);
      REQUIRE_FALSE_MESSAGE(f, text);
      const std::string m = f.error().message;
      CHECK(m.rfind("rotconv", 0) == std::string::npos);
      return m;
    };
    auto explains = [](const std::string& m) {
      CHECK(m.find("one of each pair F/B, L/R, U/D") != std::string::npos);
      CHECK(m.find("E/W/N/S for R/L/F/B") != std::string::npos);
      CHECK(m.find("flu, enu, ned, frd, opencv, opengl, gltf, unity, unreal") != std::string::npos);
      CHECK(m.find("ros (enu/flu), px4 (ned/frd)") != std::string::npos);
    };
    // Each error of a frame: what is wrong first, then how a frame is written.
    const std::pair<const char*, const char*> frame_errors[] = {
        {"opencv2", "unknown frame 'opencv2'"},
        {"FFU", "'FFU' is not a frame: 'F' is repeated"},
        {"fbu", "'fbu' is not a frame: 'f' and 'b' are on the same axis"},
        {"NSU", "'NSU' is not a frame: 'N' and 'S' are on the same axis"},  // north, south: F/B
        {"ENE", "'ENE' is not a frame: 'E' is repeated"},
        {"FXU", "'FXU' is not a frame: 'X' is not one of F B L R U D (or E W N S)"},
        {"FL", "'FL' is not a frame: 2 letters, not 3"},
        {"FLUB", "'FLUB' is not a frame: 4 letters, not 3"},
        {"", "an empty frame"},
    };
    for (const auto& e : frame_errors) {  // (not a structured binding: INFO's lambda captures it)
      const char* text = e.first;
      const char* start = e.second;
      INFO(text);
      const std::string m = error_of(text);
      CHECK(m.rfind(start, 0) == 0);
      explains(m);
    }
    CHECK(error_of("enu/").rfind("'enu/' lacks the body frame: expected FRAME or FRAME/BODY", 0) == 0);
    CHECK(error_of("/flu").rfind("'/flu' lacks the world frame", 0) == 0);
    CHECK(error_of("enu/flu/x").rfind("'enu/flu/x' has more than one '/'", 0) == 0);
    CHECK(error_of("enu/flx").rfind("'flx' is not a frame: 'x' is not one of", 0) == 0);
    CHECK(error_of("unty/flu").rfind("unknown frame 'unty'", 0) == 0);
  }

  TEST_CASE("in and out specs whose world and body maps differ in hand are refused, saying why") {
    auto in = parse_frame_spec("enu/flu"), out = parse_frame_spec("ned/unity");
    REQUIRE(in);
    REQUIRE(out);
    auto c = frame_change(*in, *out);
    REQUIRE_FALSE(c);
    CHECK(c.error().message ==
          "the body frames change hand and the world frames do not (det M_w = +1, det M_b = -1): M_w R M_b^T would be a "
          "reflection, not a rotation");
    out = parse_frame_spec("unity/frd");
    REQUIRE(out);
    c = frame_change(*in, *out);
    REQUIRE_FALSE(c);
    CHECK(c.error().message.rfind("the world frames change hand and the body frames do not (det M_w = -1, det M_b = +1)", 0) == 0);
    // Both flipping is a rotation: a plain left-handed frame on one side.
    CHECK(frame_change(*parse_frame_spec("unity"), *parse_frame_spec("ros")));
  }
}
