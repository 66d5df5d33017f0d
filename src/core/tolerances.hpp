// Every numerical threshold of rotconv, each with the reason for its value.
#pragma once

#include <cstddef>

namespace rotconv::core {

// Gimbal lock is declared when the middle Euler angle is this close (in radians) to its
// singular value (Tait-Bryan: +-pi/2; proper Euler: 0 or pi). Below it the first and third
// angles cannot be told apart in double precision: a rotation given exactly at the singularity
// and written with 15 significant digits (or rounded to doubles by any other program) lands
// within a few 1e-16 of it, and this bound is about ten times that noise. Forcing the lock
// (third angle 0, middle angle exactly singular) moves the rotation by at most this much, so
// the result is still exact to about 1e-15.
inline constexpr double kGimbalLockTolerance = 1e-14;

// The third Euler angle has two formulas (core/euler.cpp): one exact everywhere, one that keeps
// exact zeros exact; the second is taken where both agree to this (radians), so it never costs
// more than about 1e-15 of accuracy.
inline constexpr double kEulerAgreement = 1e-15;

// Default for --tolerance: how far from orthonormal (largest entry of |R^T R - I|) an input
// matrix, or how far from 1 a quaternion's norm under --strict, may be. Six digits covers
// matrices typed or printed with a handful of decimals, while catching a wrong layout or a
// scaled matrix.
inline constexpr double kDefaultTolerance = 1e-6;

// A matrix whose |R^T R - I| is below this is already orthonormal to double precision;
// --orthonormalize leaves it exactly as given (so exact zeros and ones stay exact).
inline constexpr double kOrthonormalEnough = 4e-16;

// Rodrigues' formula (core/axis_angle.cpp) takes the versine 1 - cos t as 2 sin^2(t/2) where
// cos t is above this: there the subtraction cancels (near t = 0 what is left is mostly cos t's
// rounding error), while at or below it 1 - cos t is at least 1/2 and loses nothing to the
// subtraction. The half-angle form costs a second sine, so it is kept to where it helps.
inline constexpr double kVersineHalfAngle = 0.5;

// Polar decomposition by Newton's iteration stops when an update changes no entry by more
// than this; convergence is quadratic, so the last step is far smaller still.
inline constexpr double kPolarConvergence = 1e-15;
inline constexpr int kPolarMaxIterations = 100;
// Higham's scaling factor g of the polar iteration is dropped (set to 1) once it is this close
// to 1: it then changes the iterate by less than the quadratic step itself, and leaving it in
// would keep the iteration from settling exactly on its fixed point.
inline constexpr double kPolarScalingOff = 1e-3;

// The cubic spline's key rates solve a linear system whose right side holds a small non-linear
// term of the rates themselves, solved by Newton's method (core/interpolation.cpp). Its steps
// shrink quadratically (measured: 5 passes from the start to the rounding noise for random keys
// 0.01 s apart, 2 for smooth motion); once a pass changed no rate by more than kCubicNoise
// (relative), or changed them so much less than the pass before that the next, shrinking at
// least as fast, would be below it, the rates are at their rounding noise and it stops. A pass
// costs little more than a Gauss-Seidel sweep, which about halves the change: a pass that does
// not at least halve it (kCubicNewtonContraction) is no better than sweeps, and Gauss-Seidel
// takes over. Its sweeps converge linearly (the change about halves each sweep for
// random keys a right angle apart, faster for smooth motion), well inside
// kCubicMaxIterations sweeps for any keys less than half a turn apart. They stop when a sweep
// changes no rate at all, which small and smooth key sets reach. Long sequences of large
// rotations do not: the rounding of their sums keeps the changes near 1e-14. So once the
// largest change (relative) is below kCubicNoise, kCubicStaleSweeps sweeps in a row that bring
// no new smallest change end the iteration too: the rates are then at their rounding noise.
inline constexpr int kCubicMaxIterations = 200;
inline constexpr double kCubicNoise = 1e-12;
inline constexpr int kCubicStaleSweeps = 2;
// kCubicNewtonMaxPasses only bounds the work: passes that keep halving the change reach the
// noise well inside it from the initial rates.
inline constexpr int kCubicNewtonMaxPasses = 30;
inline constexpr double kCubicNewtonContraction = 0.5;
// Each Newton pass solves its block-tridiagonal system on blocks of kCubicNewtonBlock keys, each
// widened by kCubicNewtonOverlap keys a side with zero corrections beyond, so that only a window's
// factor is kept (about 1.2 MB), never one a key. The off-diagonal blocks of a row are together
// at most pi/4 of its diagonal (keys less than a half turn apart), so the inverse falls off at
// least as (pi/4)^d d keys away (its Neumann series), and the corrections within a block are
// those of the whole system to (pi/4)^64 / (1 - pi/4), 1e-6, of themselves at worst (random keys:
// far less): the steps still shrink fast down to the noise, and the overlap costs about 3% more
// work.
inline constexpr std::size_t kCubicNewtonBlock = 4096;
inline constexpr std::size_t kCubicNewtonOverlap = 64;

// The cubic spline's arc terms (core/interpolation.cpp: the Jacobian's j1, j2, its inverse's a,
// the acceleration's n1, n2, n3 of the rotation vector's length t) are taken from their Taylor
// series (to t^4) below this many radians, from the closed forms above. Below it the series are
// exact to double precision (measured against 50-digit arithmetic: within 1e-16 relative at
// 1e-2; the first term left out grows as t^6, to 3e-15 at 2e-2 and 5e-11 at 0.1). The closed
// forms cancel as t shrinks: at 1e-2 they are off by 3e-13 (j1) to 2e-6 (n2) relative, at 0.1
// by 1e-14 to 9e-11. So the cut-off is about as high as the series stay exact.
inline constexpr double kArcSeriesBelow = 1e-2;

// The rates of slerps between moving points (squad's outer slerp, Bezier's de Casteljau
// levels; core/interpolation.cpp) are differentiated through the square root of the sine of the
// half angle between the points, |v| of a^-1 b, whose derivative is infinite at 0 (points that
// meet: two keys of squad, keys on one great circle). Below this |v| the derivatives come from
// the series of log and exp in the squared angle instead, exact there to double precision (the
// first term left out is (|v|/w)^10 / 11 < 1e-21). Above it the closed forms lose at most about
// 1e-16 / |v|^2 of the acceleration, 1e-12 at the cut-off.
inline constexpr double kSlerpSeriesBelow = 1e-2;

// resample: a sample time of the --fps/--dt/--count grid within a billionth of a step of a
// key's time is that key (the key is written, as read). The grid itself is exact; this absorbs
// key times printed from doubles with 17 digits (0.029999999999999999 for 0.03, as many
// loggers write them), which the grid would otherwise miss by 1e-18, and the last key with
// it. Taking the key for a sample a billionth of a step away changes the rotation by a
// billionth of the motion over a step: below the 15 digits written.
inline constexpr long kSampleSnapParts = 1'000'000'000;

// resample's pre-filter of grid samples against a key (cli/resample.cpp): their offsets from t0
// in doubles are within an ulp or two of the exact ones, so a margin of 1e-15 of the larger
// offset (about 4.5 ulps) lets through every sample the exact test could take, and only the
// samples right next to the key go on to that test.
inline constexpr double kOffsetRounding = 1e-15;

// resample on inexact times (doubles, cli/resample.cpp): a sample is a key's within a
// kSampleSnapParts-th of a step, or within 8e-16 (about 3.6 ulps) of the larger of t0 and the
// key's time, whichever is more: t0 + k step and the key's time as read are each rounded once
// or twice, so for a step tiny against the times they can miss each other by that much.
inline constexpr double kTimeRounding = 8e-16;

// interp: a generated u = k / (N - 1) within a billionth of a step of a key's u is that key's
// (the key is written, as read). The division may miss a key's u by an ulp; a billionth of a
// step is far above that and, as for resample's kSampleSnapParts, far below what 15 digits
// could show of the motion over a step.
inline constexpr double kInterpSnap = 1e-9;

// A sample that falls on a key writes the key's own numbers in the input's form, as read, if the
// numbers computed back from its rotation are the same numbers (Euler angles up to whole turns)
// within this, relative to max(1, |number|). A round trip through the rotation lands within a few
// 1e-15 of the numbers read (but for Euler angles very near gimbal lock, which lose digits);
// numbers that only name the same rotation (the other Euler triple, the angles split otherwise at
// gimbal lock, a quaternion of norm 2) differ by far more, and are not the same numbers. 1e-9
// stands well clear of both.
inline constexpr double kSameAsRead = 1e-9;

// The fast formatter (io/number.cpp) rounds a double-double product whose error is about 2^-100
// of it; a fraction within 1e-6 of a half is handed to std::to_chars instead, a margin far wider
// than that error (about 1e-15 of a unit in the last digit kept, for 15 digits) yet rare enough,
// about two numbers in a million, to cost nothing.
inline constexpr double kFormatTieMargin = 1e-6;

// ------------------------------------------------------------ the algebra (core/algebra.hpp)

// The mean is reported as not unique when the gap between the two largest eigenvalues of
// K = sum w q q^T is at most this fraction of the largest. K is summed with compensation, so
// its entries are good to a few ulps of the largest; the eigenvalues then carry an error of
// about 1e-16 of it, and the eigenvector moves by about that error / gap. Below 1e-12 the
// mean's direction is set by rounding to 1e-4 rad or worse (two rotations a half turn apart
// with equal weights give a gap of about 1e-16): it is not defined by the data.
inline constexpr double kMeanNotUnique = 1e-12;

// align: B = sum w b a^T is taken as rank 1 (all the a's, or all the b's, on one line) when its
// second singular value is at most this fraction of the first. Parallel vectors rounded to
// doubles, or printed with 15 to 17 digits, give 1e-16 .. 1e-14; above 1e-12 the rotation
// about the common line is fixed by such data to better than about 1e-3 rad.
inline constexpr double kAlignRankOne = 1e-12;
// The same bound on sigma2 + d sigma3 (d = det U det V): at zero the minimum of Wahba's loss is
// reached along a whole family of rotations (Markley 1988), e.g. a = the axes, b = their negatives.
inline constexpr double kAlignNotUnique = 1e-12;

// The eigen solver's Jacobi rotations skip a pair whose coupling is at most this fraction of
// the geometric mean of its two diagonal terms (Demmel and Veselic, "Jacobi's method is more
// accurate than QR", SIAM J. Matrix Anal. Appl. 13(4), 1992): zeroing it then changes the
// eigenvalues by less than an ulp, and vectors by less than an ulp over the gap. The coupling
// is an entry that the rotations carry along, set to 0 exactly when rotated away, so it does
// fall this low: convergence is quadratic (random 4x4: at most 6 sweeps and an empty one).
inline constexpr double kJacobiNegligible = 1e-17;
// The SVD's one-sided rotations instead recompute the coupling as a dot product of two columns,
// whose rounding is up to 3 ulps of |c_p||c_q|: a pair counts as orthogonal once the cosine of
// its angle is below this (about 9 ulps), which the rotations do reach: at most 5 sweeps and an
// empty one for random and nearly rank-deficient 3x3 matrices (with 1e-17 instead, some went on
// turning by rounding to the sweep limit).
inline constexpr double kSvdOrthogonal = 1e-15;
// Only a bound on the work.
inline constexpr int kJacobiMaxSweeps = 60;

// identify: two readings are one (the same function of the numbers) when their quaternions agree
// to this, up to sign, on every probe (core/identify.hpp). The same function computed by other
// routes (another sequence, a change of axes) differs by rounding, a few 1e-16; different
// functions differ on generic probes by 1e-3 or more.
inline constexpr double kIdentifyEquivalent = 1e-12;

// identify's default --tolerance (radians): the largest worst error of a reading that explains
// the data. Numbers good to 1e-6 (six decimals, or float32's 24 bits of degrees: 1e-5 degrees)
// err by 1e-5 rad at most, while a reading a degree off errs by 1.7e-2 rad: 1e-3 is well clear of
// both (about their geometric mean), so it takes data printed with three decimals of degrees
// and refuses a reading a tenth of a degree off or more.
inline constexpr double kIdentifyDefaultTolerance = 1e-3;

}  // namespace rotconv::core
