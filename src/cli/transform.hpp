// The transform stage of the record pipeline: the change of frames of --in-frame/--out-frame
// (core/frame.hpp), applied to each value read by its role (core::Role; shared/CLI.md, "Roles").
//
// Every value a command reads passes through it exactly once, between the decoder (numbers to a
// rotation or a vector: decode_rotation, rotation_of and vector_of in cli/records.hpp) and the
// command, and the decoder takes the role from the value's slot of the record schema (Slot::role
// in cli/config.hpp) or, for a fixed operand, from the option that gives it (--left, --right,
// --vector). A command then computes exactly as it does without frames, and each result comes out
// in its own role (core/frame.hpp explains why: the roles compose as the values do):
//
//   command     reads (role)                                   writes (role)
//   convert     the rotation (orientation)                     orientation
//   interp,     keys (orientation)                             samples (orientation), rates
//   resample
//   compose     first operand (orientation), later operands    the product (orientation)
//               and --right (body-relative), --left (world-
//               relative); --running: the first record's
//               product orientation, every later one body-relative
//   inverse     the rotation (orientation)                     inverse orientation
//   diff        both (orientation)                             a^-1 b (body-relative)
//   apply       the rotation (orientation), the vector and     R v (world vector)
//               --vector (body vector)
//   mean        the rotations (orientation)                    orientation
//   align       a (body vector), b (world vector)              R (orientation)
//
// The channel methods interpolate the input's own numbers, so their samples are decoded after
// interpolation, as orientations, and their rates mapped as pseudovectors (apply(Rates)).
// Re-expressing interp's and resample's keys before interpolating is the same as re-expressing
// the samples after: every method is made of products and exp/log of relative rotations
// q_i^-1 q_j, which an orientation's change conjugates (tests/core/test_frame.cpp checks it).
#pragma once

#include <array>
#include <cstddef>

#include "core/form.hpp"
#include "core/frame.hpp"

namespace rotconv::cli {

class Transform {
 public:
  Transform() = default;  // the identity
  explicit Transform(const core::FrameChange& change) {
    for (std::size_t r = 0; r < kRoles; ++r) {
      changes_[r] = change.for_role(static_cast<core::Role>(r));
      identity_[r] = changes_[r].is_identity();
    }
    orientation_identity_ = identity_[0];
  }

  // Whether it leaves every orientation as it is (then numbers read may be written back as read).
  bool identity() const { return orientation_identity_; }
  bool identity(core::Role role) const { return identity_[index(role)]; }
  const core::FrameChange& frame_change(core::Role role = core::Role::Orientation) const { return changes_[index(role)]; }

  // A vector of a vector role: M_b v (BodyVector) or M_w v (WorldVector), exact.
  core::Vec3 apply(const core::Vec3& v, core::Role role) const {
    return identity_[index(role)] ? v : changes_[index(role)].apply_to_translation(v);
  }

  // A moving rotation's rates, as pseudovectors (core/rates.hpp): w -> det(M_w) M_w w,
  // W -> det(M_b) M_b W, likewise the accelerations (core/frame.hpp). The curves of interp and
  // resample are made from keys already transformed, so their rates need no mapping; a curve
  // made in the input's frames (of numbers as read: the channel methods) maps its rates with this.
  core::Rates apply(const core::Rates& rates) const {
    return orientation_identity_ ? rates : changes_[0].apply_to_rates(rates);
  }

  // A rotation of a rotation role, L R R'^T with its translation L t (core::Role): maps the parts
  // of the rotation that are made, each exactly (the quaternion to 1 ulp where the role's two maps
  // differ by a quarter or third turn: core/frame.hpp).
  void apply(core::Rotation& rotation, core::Role role) const {
    const std::size_t r = index(role);
    if (identity_[r]) return;
    const core::FrameChange& change = changes_[r];
    const core::Vec3 t = change.apply_to_translation(rotation.translation);
    if (rotation.has_quaternion() && rotation.has_matrix())
      rotation = core::Rotation(change.apply(rotation.q()), change.apply(rotation.m()), t);
    else if (rotation.has_quaternion())
      rotation = core::Rotation::from_quaternion(change.apply(rotation.q()), t);
    else
      rotation = core::Rotation::from_matrix(change.apply(rotation.m()), t);
  }

 private:
  static constexpr std::size_t kRoles = 6;
  static std::size_t index(core::Role role) { return static_cast<std::size_t>(role); }

  std::array<core::FrameChange, kRoles> changes_{};
  std::array<bool, kRoles> identity_{true, true, true, true, true, true};
  bool orientation_identity_ = true;
};

}  // namespace rotconv::cli
