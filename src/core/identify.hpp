// identify: the readings of numbers in an unknown convention, and which of them are one and
// the same function of the numbers (shared/CLI.md, "identify").
//
// A family is what the numbers are, without their convention: euler (3 numbers), quat (4),
// axisangle (4), rotvec (3), matrix (9). A reading is one way of turning them into a rotation:
//
//   euler      the 24 conventions x the 6 orders in which the three angles may be listed
//              x degrees or radians x the rotation or its inverse                        576
//   quat       scalar first or last x the rotation or its conjugate                        4
//   axisangle  angle last or first x degrees or radians x the rotation or its inverse      8
//   rotvec     degrees or radians x the rotation or its inverse                            4
//   matrix     row-major, or column-major (which is also the inverse)                      2
//
// and, with frames, each of them under each of the 48 frames T (24 of each hand): the rotation
// R read becomes M R M^T, M = axis_map(T, FLU), as `--in-frame T --out-frame FLU` applies it
// (core/frame.hpp). T and the frame with every axis reversed (FLU and BRD) give the same
// change, M and -M.
//
// Equivalence. Two readings are equivalent when they are the same function of the numbers,
// such as euler:XYZ and euler:zyx with the angles listed in reverse, or any change of frame and
// its opposite. It is decided numerically, once per family, without the data: each reading is
// evaluated on a fixed set of pseudo-random probe numbers (kIdentifyProbes of them, from a
// fixed seed; for matrix, random rotation matrices), and readings whose quaternions agree up to
// sign within kIdentifyEquivalent on every probe are one group. Euler: 288 groups of the 576
// readings, 864 of the 27648 with frames; the other families: each reading is its own group,
// and with frames its 48 make 24 groups, a frame with its opposite. Probes are generic:
// readings that are different functions differ by far more (order 1e-3 or more: angles of a
// few degrees and of over a hundred are both among them, so even second-order differences show).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "core/angles.hpp"
#include "core/euler.hpp"
#include "core/frame.hpp"
#include "core/quaternion.hpp"
#include "core/tolerances.hpp"

namespace rotconv::core {

enum class Family { Euler, Quaternion, AxisAngle, RotationVector, Matrix };

// "euler", "quat", "axisangle", "rotvec", "matrix"; nothing for any other word.
std::optional<Family> parse_family(std::string_view text);
const char* family_name(Family f);
int family_size(Family f);
bool family_has_angles(Family f);

// Probes per family (how closely equivalent readings agree on them: kIdentifyEquivalent, in
// core/tolerances.hpp).
inline constexpr int kIdentifyProbes = 4;

// The 48 frames, FLU first, then the other right-handed ones, then the left-handed ones.
std::span<const Frame> identify_frames();
// The name of frame k of identify_frames() when one names it (opencv, unity, ...; never a
// system's pair such as ros, whose world and body frames differ), else nullptr.
const char* identify_frame_name(int k);

struct Reading {
  Family family = Family::Euler;
  EulerSequence sequence;               // euler
  std::array<int, 3> order{0, 1, 2};    // euler: the number (0-based) that holds the sequence's k-th angle
  int order_index = 0;                  // euler: which of the 6 orders (0: as listed)
  AngleUnit unit = AngleUnit::Degrees;  // euler, axisangle, rotvec
  bool scalar_last = false;             // quat
  bool angle_first = false;             // axisangle
  bool column_major = false;            // matrix (the inverse of row-major)
  bool inverse = false;                 // the rotation's inverse (quat: the conjugate)
  int frame = 0;                        // index into identify_frames(); 0 is FLU: no change
};

// Every reading of the family (with the frames: times 48).
std::vector<Reading> readings(Family f, bool frames);

// The rotation the reading makes of the numbers (family_size of them), not necessarily unit;
// nothing if it makes none (a zero quaternion, an axis of zeros with an angle).
std::optional<Quaternion> evaluate(const Reading& r, const double* numbers);

// Whether a is a better spelling than b (of the same group): no inverse, no frame change (else
// a right-handed frame), degrees, the angles in the order listed, intrinsic, then the order of
// enumeration.
bool better_spelling(const Reading& a, const Reading& b);

// The readings of the family in groups of equivalent ones; each group's best spelling first,
// the groups ordered by their best spelling.
std::vector<std::vector<Reading>> group_readings(Family f, bool frames);

}  // namespace rotconv::core
