// Frames: the same rotation written in another convention of axes.
//
// A frame says where its +x, +y and +z point, as three letters, one from each pair F/B
// (forward, back), L/R (left, right), U/D (up, down), in any order and either case: FLU is
// x forward, y left, z up. E, W, N, S may be written for R, L, F, B (east = right, north =
// forward), so ENU = RFU and NED = FRD. There are 48 frames, 24 right-handed and 24
// left-handed (RUF).
//
// Convention (shared/CLI.md, "Frames"). Let M be the signed permutation matrix with
// v_out = M v_in for the coordinates of one vector in the frames `in` and `out`. A rotation R
// (v' = R v, core/matrix.hpp) becomes
//
//     R_out = M R_in M^T,
//
// a proper rotation even when det M = -1: the rotation by theta about n becomes the rotation by
// theta about M n, or by -theta about M n when det M = -1 (M = -P with P proper, and
// M R M^T = P R P^T turns by theta about P n = -M n). An orientation with separate world and
// body frames maps body coordinates to world ones (v_world = R v_body) and becomes
//
//     R_out = M_w R_in M_b^T,
//
// a rotation only when det M_w = det M_b (else its determinant is -1: frame_change refuses).
// A matrix4's translation, a world vector, maps as t_out = M_w t_in.
//
// Rates (core/rates.hpp) are pseudovectors: from R_out = M_w R M_b^T,
// dR_out/dt R_out^T = M_w [w]x M_w^T and R_out^T dR_out/dt = M_b [W]x M_b^T, and
// M [a]x M^T = [det(M) M a]x for an orthogonal M, so
//
//     w_out = det(M_w) M_w w,     W_out = det(M_b) M_b W,
//
// and the accelerations alike (they are the rates' derivatives; M is constant). In a
// left-handed output frame a turn counter-clockwise by the right-hand rule is read by the left
// hand's: the axis maps, and the sign flips with the hand.
//
// Quaternions, q = (w, v) with v = n sin(theta/2) (core/quaternion.hpp), d = det M_w = det M_b:
//
//     M R M^T          ->  (w, d M v)                                   exact
//     M_w R M_b^T      ->  (w, d M_w v) * c,  c the quaternion of C = M_w M_b^T
//
// since M_w R M_b^T = (M_w R M_w^T)(M_w M_b^T). C is one of the 24 rotations of the cube and c
// is a constant times an integer quaternion: 1, or e_i (identity and the half turns about x, y,
// z: the product only permutes and negates components, exact), or (1/sqrt 2)(two of +-1) (quarter
// turns about an axis, half turns about a face diagonal), or (1/2)(four +-1) (thirds of a turn
// about a body diagonal). In the last two cases a component of the result is (a +- b)/sqrt 2
// or (+-a +- b +- c +- d)/2 of the input's components, which a double cannot hold in general:
// it is computed with error-free sums (Knuth's TwoSum, Ogita, Rump and Oishi's Sum2, 2005) and a
// double-double 1/sqrt 2, so each component is within one rounding of the exact value of the
// input's (w, d M_w v) * c: at most 1 ulp, 1.2e-16 relative plus 1e-30 absolute (measured
// against quad precision for all 1152 pairs of maps: half an ulp, correctly rounded). Matrices
// are always exact: every entry of M_w R M_b^T is +-one entry of R.
//
// Named frames (sources: the documents themselves; shared/REFERENCES.md):
//
//   name         axes  hand   used by, source
//   flu          FLU   right  ROS body frames (base_link): REP 103, "x forward, y left, z up"
//   enu          ENU   right  ROS world frames (map, odom): REP 103, "x east, y north, z up"
//   ned          NED   right  aerospace and PX4 world frames: PX4 docs, "Coordinate Frames"
//                             (local frame NED: x north, y east, z down)
//   frd          FRD   right  aerospace and PX4 body frames: PX4 docs (x forward, y right, z down)
//   opencv       RDF   right  OpenCV pinhole camera model (x right, y down, z forward into the
//                             scene); REP 103 `_optical` frames ("z forward, x right, y down")
//   opengl       RUB   right  OpenGL eye space (camera looks down -z, y up, x right); three.js
//                             and Blender cameras
//   gltf         LUF   right  glTF 2.0 spec, "Coordinate System and Units": "+Y up, +Z
//                             forward, -X right"
//   unity        RUF   left   Unity manual: left-handed, +X right, +Y up, +Z forward
//   unreal       FRU   left   Unreal Engine docs: left-handed, +X forward, +Y right, +Z up
//
// A system's name stands for its world/body pair (shared/CLI.md, "System names"; the second
// release read ros as FLU for the world too):
//
//   ros          ENU/FLU      REP 103: world frames ENU, body frames FLU
//   px4          NED/FRD      PX4 docs: world NED, body FRD
//
// so `ros` alone is enu/flu, and in a FRAME/BODY pair a system's name stands for its world half
// on the left and its body half on the right (ros/opencv = enu/opencv, px4/flu = ned/flu,
// flu/ros = flu/flu).
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>

#include "core/matrix.hpp"
#include "core/quaternion.hpp"
#include "core/rates.hpp"
#include "core/result.hpp"

namespace rotconv::core {

// Where one axis of a frame points. The order matters (core/frame.cpp): the pairs F/B, L/R, U/D,
// the positive direction of the reference frame FLU first in each.
enum class Direction { Forward, Back, Left, Right, Up, Down };

struct Frame {
  // Where +x, +y, +z point (from different pairs).
  std::array<Direction, 3> axes{Direction::Forward, Direction::Left, Direction::Up};

  bool right_handed() const;
  // The canonical spelling with F B L R U D: "FLU", "RFU" (for ENU), ...
  std::string letters() const;
  friend bool operator==(const Frame&, const Frame&) = default;
};

// A signed permutation matrix M: row i has its only non-zero entry, sign[i] = +-1, in column
// from[i], so (M v)_i = sign[i] v[from[i]].
struct SignedPermutation {
  std::array<int, 3> from{0, 1, 2};
  std::array<int, 3> sign{1, 1, 1};

  int determinant() const;  // +1 or -1
  bool is_identity() const { return *this == SignedPermutation{}; }
  Matrix3 matrix() const;
  // M v, exact.
  Vec3 operator*(const Vec3& v) const;
  friend bool operator==(const SignedPermutation&, const SignedPermutation&) = default;
};

// M^T (= M^-1).
SignedPermutation transpose(const SignedPermutation& m);
// The product a b (b acts first).
SignedPermutation operator*(const SignedPermutation& a, const SignedPermutation& b);

// M with v_to = M v_from for the coordinates of one vector in the two frames.
SignedPermutation axis_map(const Frame& from, const Frame& to);

// A named frame of the tables above: one frame (world and body alike) or a system's pair.
struct NamedFrame {
  const char* name;
  const char* world;  // the letters of the frame it stands for as a world frame ...
  const char* body;   // ... and as a body frame: the same but for a system's name
  bool system() const { return std::string_view(world) != body; }
};
// In the order of the tables (the single frames, then the systems).
std::span<const NamedFrame> named_frames();

// Which half of a world/body pair a frame is read for (a system's name differs in the two).
enum class FrameHalf { World, Body };

// A frame from three letters or a name (either case); a system's name gives its world or its
// body frame, as `half` says. Errors say what is wrong and then how a frame is written, with
// the names.
Result<Frame> parse_frame(std::string_view text, FrameHalf half);

// The value of --in-frame / --out-frame: FRAME or FRAME/BODY. A plain FRAME is world and body
// (a system's name: its world frame and its body frame).
struct FrameSpec {
  Frame world;
  Frame body;
  friend bool operator==(const FrameSpec&, const FrameSpec&) = default;
};
Result<FrameSpec> parse_frame_spec(std::string_view text);

// The role of a value read or written under a change of frames (shared/CLI.md, "Roles"): what
// the value is decides how it is re-expressed. With M_w mapping world coordinates and M_b body
// coordinates from the input's frames to the output's:
//
//   role                  what it is                                 re-expressed as
//   Orientation           body to world (v_world = R v_body)         M_w R M_b^T, t -> M_w t
//   BodyRelative          a turn of the body in its own axes         M_b R M_b^T, t -> M_b t
//   WorldRelative         a turn of the world                        M_w R M_w^T, t -> M_w t
//   InverseOrientation    world to body (the inverse of an orientation)  M_b R M_w^T, t -> M_b t
//   BodyVector            a vector in body coordinates               M_b v
//   WorldVector           a vector or point in world coordinates     M_w v
//
// Each rotation role is R -> L R R'^T for a pair (L, R') of the two maps, and a pose's
// translation (p_left = R p_right + t) maps by L. The roles compose as the values do: an
// orientation times a body-relative turn is an orientation (M_w a M_b^T M_b b M_b^T =
// M_w (a b) M_b^T), the inverse of an orientation is an inverse orientation, a^-1 b of two
// orientations is body-relative, R v of a body vector is a world vector. So a command that reads
// each value in its role and computes as it would without frames writes each result in the
// result's role: it gives what it gives in the input's frames followed by the re-expression of
// its result. Rates are pseudovectors: det(M_w) M_w w and det(M_b) M_b W (below).
enum class Role { Orientation, BodyRelative, WorldRelative, InverseOrientation, BodyVector, WorldVector };

constexpr bool is_vector_role(Role r) { return r == Role::BodyVector || r == Role::WorldVector; }

// The change from the frames of the input to those of the output: R -> M_w R M_b^T.
class FrameChange {
 public:
  FrameChange() = default;  // the identity

  // Nothing (an error saying why) when the two maps differ in determinant: M_w R M_b^T would
  // then be a reflection, not a rotation.
  static Result<FrameChange> make(const SignedPermutation& world, const SignedPermutation& body);

  const SignedPermutation& world() const { return world_; }  // M_w
  const SignedPermutation& body() const { return body_; }    // M_b
  bool is_identity() const { return world_.is_identity() && body_.is_identity(); }
  // Whether quaternions map exactly (C = M_w M_b^T is the identity or a half turn about x, y
  // or z; always so when world and body change alike).
  bool exact_for_quaternions() const { return junction_terms_ == 1; }

  // M_w q M_b^T as a quaternion (the rule above). Keeps w's sign when M_w = M_b; not
  // canonicalised otherwise. Exact, or 1 ulp per component (see the top of this file).
  Quaternion apply(const Quaternion& q) const;
  // M_w R M_b^T, exact.
  Matrix3 apply(const Matrix3& m) const;
  // M_w t, exact: a matrix4's translation, or any vector in world coordinates.
  Vec3 apply_to_translation(const Vec3& t) const { return world_ * t; }
  // A moving rotation's rates, as pseudovectors (the rule above), exact.
  Rates apply_to_rates(const Rates& r) const;

  // The change of a rotation role (the table above Role): the FrameChange whose world and body
  // maps are the role's pair (L, R'), so that its apply() is L R R'^T and its translation L t.
  // For a vector role, L = R' = the role's map (apply_to_translation is then M v).
  FrameChange for_role(Role role) const;

 private:
  SignedPermutation world_, body_;
  // c = junction_ / sqrt(junction_terms_): the quaternion of C = M_w M_b^T, from an integer
  // quaternion with 1, 2 or 4 non-zero components of +-1.
  std::array<int, 4> junction_{1, 0, 0, 0};
  int junction_terms_ = 1;
};

// The change from the frames `in` to the frames `out` (M_w from in.world to out.world, M_b from
// in.body to out.body), or an error when it changes the hand of one but not the other.
Result<FrameChange> frame_change(const FrameSpec& in, const FrameSpec& out);

}  // namespace rotconv::core
