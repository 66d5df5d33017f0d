// Every numerical threshold of the core, each with the reason for its value.
#pragma once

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
// term of the rates themselves; a fixed-point iteration converges linearly, well inside this
// many steps for any keys less than half a turn apart, and stops when no rate changes by more
// than this (relative), which is the rounding level of the solve.
inline constexpr int kCubicMaxIterations = 100;
inline constexpr double kCubicConvergence = 1e-15;

}  // namespace rotconv::core
