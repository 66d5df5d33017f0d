// Every numerical threshold of the core, each with the reason for its value.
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

// resample: a sample time of the --fps/--dt/--count grid within a billionth of a step of a
// key's time is that key (the key is written, as read). The grid itself is exact; this absorbs
// key times printed from doubles with 17 digits (0.029999999999999999 for 0.03, as many
// loggers write them), which the grid would otherwise miss by 1e-18, and the last key with
// it. Taking the key for a sample a billionth of a step away changes the rotation by a
// billionth of the motion over a step: below the 15 digits written.
inline constexpr long kSampleSnapParts = 1'000'000'000;

}  // namespace rotconv::core
