// The numerics of the algebra commands: the mean of rotations, the rotation that best aligns
// two sets of vectors (Wahba's problem), a rotation's angle and the shortest rotation between
// two directions. Random rotations are in core/random.hpp.
//
// Conventions (as everywhere in core): quaternions q = (w, x, y, z), scalar first, acting as
// v' = q v q^-1; matrices act on column vectors, v' = R v. Every quaternion returned here is
// a unit quaternion with the canonical sign of core::canonical() (w >= 0, ...). Weights are
// finite and >= 0; an empty weight list means every weight is 1.
#pragma once

#include <array>
#include <span>

#include "core/matrix.hpp"
#include "core/quaternion.hpp"
#include "core/result.hpp"
#include "core/tolerances.hpp"
#include "core/vector.hpp"

namespace rotconv::core {

// ---------------------------------------------------------------- small pieces

// The rotation's angle in [0, pi] radians, 2 atan2(|v|, |w|): exact to an ulp at 0 and at pi
// alike (acos(w) loses half the digits near 0, asin(|v|) near pi). q need not be unit (any
// non-zero length gives the same angle).
double rotation_angle(const Quaternion& q);

// The shortest rotation taking a's direction to b's (both non-zero and finite, any lengths):
// about a x b by the angle atan2(|a x b|, a . b), with the cosine and sine of the half angle
// taken directly (accurate near 0 and near pi, where 1 + a.b cancels). Antiparallel a and b
// (a x b == 0, a . b < 0): the half turn about normalize(a x e_k), e_k the coordinate axis of
// a's smallest |component| (the first of equal ones): for a = (1, 0, 0), about z; for
// a = (0, 0, 1), about y. Canonical sign.
Quaternion shortest_rotation(const Vec3& a, const Vec3& b);

// ---------------------------------------------------------------- mean

struct MeanResult {
  Quaternion mean;   // canonical
  // False when the largest eigenvalue is not unique (relative gap <= kMeanNotUnique): the data
  // do not fix the mean, e.g. two rotations a half turn apart with equal weights.
  bool unique = true;
  // (lambda1 - lambda2) / lambda1, in [0, 1]: 1 when all rotations are the same.
  double relative_gap = 1;
};

// The weighted chordal L2 mean of unit quaternions (Markley, Cheng, Crassidis and Oshman,
// "Averaging quaternions", J. Guidance Control Dynamics 30(4), 2007; scipy's Rotation.mean):
// the unit eigenvector of the largest eigenvalue of K = sum w_i q_i q_i^T, which is the
// rotation M minimizing sum w_i |R_i - M|_F^2. It does not depend on the signs of the q_i.
// The quaternions should be unit: they are used as given (a longer one weighs more, by its
// squared norm). Errors: no rotations, a non-finite quaternion, weights of another count, a
// negative or non-finite weight (naming it, counted from 1: "weight 2 is negative: -1"), all
// weights zero.
Result<MeanResult> mean(std::span<const Quaternion> q, std::span<const double> weights = {});

// ---------------------------------------------------------------- align (Wahba's problem)

enum class AlignNote {
  kNone,
  // One pair (with weight > 0): every rotation taking a's direction to b's fits it exactly (a
  // turn about b is free); the shortest is given. (scipy warns here too.)
  kOnePair,
  // More than one pair (with weight > 0), and B = sum w b a^T of rank 1: all the a's, or all
  // the b's, on one line (sigma2 <= kAlignRankOne sigma1). Every rotation taking B's right
  // singular direction v to its left one u is optimal; the shortest is given, with v signed as
  // the first weighted pair's a. For pairs that all lie on one line and point the same way,
  // that is the first weighted pair's shortest rotation.
  kAllParallel,
  // Rank 2 or 3 but sigma2 + d sigma3 <= kAlignNotUnique sigma1, or B = 0: the optimum is not
  // unique (B = 0: every rotation is, and the identity is given). The SVD's answer is given.
  kNotUnique,
};

struct AlignResult {
  Quaternion rotation;  // canonical; R minimizing sum w |b - R a|^2
  AlignNote note = AlignNote::kNone;
  // sqrt(sum w |b - R a|^2): scipy's rssd (align_vectors(b, a, w)[1]), here computed from the
  // residuals themselves (scipy's sum(w(|a|^2 + |b|^2)) - 2 sum(s) cancels for good fits).
  double rssd = 0;
  // sqrt(sum w |b - R a|^2 / sum w): the weighted RMS of |b - R a| that the CLI prints.
  double rms = 0;
  // (sigma2 + d sigma3) / sigma1 of B, in [0, 1] (1 for one pair): how well the data fix R.
  // B is formed in double precision, so its entries carry rounding of about 1e-16 of sigma1,
  // and R is good to about 1e-16 / separation rad (pairs within an angle e of one line give
  // about e^2): a unique but poorly determined rotation, which a caller may warn about.
  double separation = 1;
};

// The rotation R minimizing sum w_i |b_i - R a_i|^2 (Wahba's problem), the vectors used as
// given (not normalised: a pair's weight in effect grows with |a||b|, as in scipy 1.10's
// align_vectors, whose argument order is the other way round: align_vectors(b, a, w)).
// By the SVD B = sum w b a^T = U S V^T, R = U diag(1, 1, det U det V) V^T (Kabsch 1976;
// Markley, "Attitude determination using vector observations and the SVD", J. Astronautical
// Sciences 36(3), 1988), formed as u1 v1^T + u2 v2^T + (u1 x u2)(v1 x v2)^T so that a rank-2 B
// (two pairs) needs no third singular vector. One pair with weight > 0: shortest_rotation(a, b)
// exactly. Pairs of weight 0 are ignored (but still checked for zero vectors).
// Errors: no pairs, counts that differ, a zero or non-finite vector ("a is the zero vector",
// Error::item the pair, from 0), a negative or non-finite weight (named, counted from 1 as
// records are: "weight 2 is negative: -1"), all weights zero.
Result<AlignResult> align(std::span<const Vec3> a, std::span<const Vec3> b,
                          std::span<const double> weights = {});

// The pose (R, t), and with fit_scale the scale s, minimizing sum w_i |b_i - (s R a_i + t)|^2
// over pairs of points (s = 1 without fit_scale): Kabsch with centroids (R from the points
// about their weighted centroids by align's solver, t = b_bar - s R a_bar) and Umeyama (1991)
// for s = sum w (b - b_bar) . R (a - a_bar) / sum w |a - a_bar|^2. The note says when R is not
// unique (one pair, the a's or b's collinear about their centroids: kAllParallel, or all one
// point: kNotUnique, the identity given). Errors as align's (points may be zero), and with
// fit_scale one pair, or a's all the same point: no scale (Undefined).
struct AlignPoseResult {
  Quaternion rotation;
  Vec3 translation{0, 0, 0};
  double scale = 1;
  AlignNote note = AlignNote::kNone;
  double separation = 1;
  double rms = 0;  // sqrt(sum w |b - (s R a + t)|^2 / sum w)
};
Result<AlignPoseResult> align_pose(std::span<const Vec3> a, std::span<const Vec3> b, std::span<const double> weights,
                                   bool fit_scale);

// sqrt(sum w |b - R a|^2 / sum w) for the rotation q (unit): the weighted RMS of the residuals
// over the pairs (every weight 1 when the list is empty). 0 for no pairs or zero total weight.
double weighted_rms(std::span<const Vec3> a, std::span<const Vec3> b, std::span<const double> weights,
                    const Quaternion& q);

// ---------------------------------------------------------------- the solvers

// Eigen-decomposition of a symmetric 4x4 matrix by cyclic Jacobi rotations, run to convergence
// (kJacobiNegligible): values in decreasing order, vectors[k] the unit eigenvector of
// values[k]. Only the upper triangle is read.
struct SymmetricEigen4 {
  std::array<double, 4> values;
  std::array<std::array<double, 4>, 4> vectors;
};
SymmetricEigen4 symmetric_eigen4(const std::array<std::array<double, 4>, 4>& m);

// Singular value decomposition m = U diag(s) V^T of a 3x3 matrix by one-sided Jacobi
// (Hestenes 1958; Demmel and Veselic 1992): orthogonalises m's columns by plane rotations
// from the right, which gives each singular value to high relative accuracy, however small.
// s in decreasing order; u[k], v[k] are the k-th left and right singular vectors (the columns
// of U and V). For s[k] == 0, u[k] completes an orthonormal set (u[2] = u[0] x u[1] when only
// s[2] is zero). det U and det V are each +1 or -1.
struct Svd3 {
  std::array<double, 3> s;
  std::array<Vec3, 3> u;
  std::array<Vec3, 3> v;
};
Svd3 svd3(const Matrix3& m);

}  // namespace rotconv::core
