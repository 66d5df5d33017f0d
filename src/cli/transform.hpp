// The transform stage of the record pipeline. Every rotation read passes through it exactly
// once, between the decoder (numbers of the input form to a rotation: decode_rotation in
// cli/records.hpp) and the command: each record of convert, on either of its paths, and each
// key of interp and resample, which then interpolate the transformed keys. A command gets it by
// decoding with decode_rotation, with no code of its own.
//
// The transform is the change of frames of --in-frame/--out-frame (core/frame.hpp):
// R -> M_w R M_b^T, and a matrix4's translation t -> M_w t. Re-expressing the keys before
// interpolating is the same as re-expressing the samples after: M_w R M_b^T is R conjugated
// (M_w = M_b), or that times a fixed rotation, and every method commutes with both (slerp,
// squad, Bezier and the cubic are made of products and the exp/log of relative rotations
// q_i^-1 q_j, which both leave alike); tests/core/test_frame.cpp checks it.
#pragma once

#include "core/form.hpp"
#include "core/frame.hpp"

namespace rotconv::cli {

class Transform {
 public:
  Transform() = default;  // the identity
  explicit Transform(const core::FrameChange& change) : change_(change), identity_(change.is_identity()) {}

  // Whether it leaves every rotation as it is (then numbers read may be written back as read).
  bool identity() const { return identity_; }
  const core::FrameChange& frame_change() const { return change_; }

  // A vector in body coordinates (what a rotation turns: apply's and align's a), into the output's
  // body frame: M_b v. (M_w v for one in world coordinates: a matrix4's translation.)
  core::Vec3 apply_to_vector(const core::Vec3& v) const { return identity_ ? v : change_.body() * v; }
  core::Vec3 apply_to_world_vector(const core::Vec3& v) const { return identity_ ? v : change_.world() * v; }

  // A moving rotation's rates (core/rates.hpp), as pseudovectors: w -> det(M_w) M_w w,
  // W -> det(M_b) M_b W, likewise the accelerations (core/frame.hpp). The curves of interp and
  // resample are made from keys already transformed, so their rates need no mapping; a curve
  // made in the input's frames (of numbers as read) maps its rates with this.
  core::Rates apply(const core::Rates& rates) const { return identity_ ? rates : change_.apply_to_rates(rates); }

  // Maps the parts of the rotation that are made, each exactly (the quaternion to 1 ulp where
  // world and body frames differ by a quarter or third turn: core/frame.hpp).
  void apply(core::Rotation& rotation) const {
    if (identity_) return;
    const core::Vec3 t = change_.apply_to_translation(rotation.translation);
    if (rotation.has_quaternion() && rotation.has_matrix())
      rotation = core::Rotation(change_.apply(rotation.q()), change_.apply(rotation.m()), t);
    else if (rotation.has_quaternion())
      rotation = core::Rotation::from_quaternion(change_.apply(rotation.q()), t);
    else
      rotation = core::Rotation::from_matrix(change_.apply(rotation.m()), t);
  }

 private:
  core::FrameChange change_;
  bool identity_ = true;
};

}  // namespace rotconv::cli
