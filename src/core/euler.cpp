#include "core/euler.hpp"

#include <cctype>
#include <cmath>
#include <numbers>

#include "core/tolerances.hpp"

namespace rotconv::core {

namespace {

constexpr double kPi = std::numbers::pi;

Quaternion elementary_quaternion(int axis, const SinCos& half) {
  Quaternion q{half.cos, 0, 0, 0};
  (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = half.sin;
  return q;
}

// -pi and pi are the same angle; the canonical ranges are written (-pi, pi].
double fold_minus_pi(double a) { return a <= -kPi ? a + 2 * kPi : a; }

}  // namespace

Matrix3 elementary_matrix(int axis, const SinCos& t) {
  const double s = t.sin, c = t.cos;
  switch (axis) {
    case 0: return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
    case 1: return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
    default: return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  }
}

std::string EulerSequence::name() const {
  std::string s(3, ' ');
  for (int n = 0; n < 3; ++n) s[n] = static_cast<char>((intrinsic ? 'X' : 'x') + axes[n]);
  return s;
}

Result<EulerSequence> parse_euler_sequence(std::string_view text) {
  const std::string shown(text);
  std::string_view letters = text;
  std::optional<bool> intrinsic;
  if (text.size() == 4 && (text[0] == 'r' || text[0] == 's')) {
    // transforms3d: r = rotating axes (intrinsic), s = static axes (extrinsic); axes in
    // lower case.
    intrinsic = text[0] == 'r';
    letters = text.substr(1);
    for (char ch : letters)
      if (ch < 'x' || ch > 'z')
        return Error{ErrorKind::Syntax, "'" + shown + "' is not an axis sequence: after r or s, three of x, y, z in lower case"};
  }
  if (letters.size() != 3)
    return Error{ErrorKind::Syntax, "'" + shown + "' is not an axis sequence: expected three of x, y, z (like ZYX or xyz)"};
  EulerSequence seq;
  bool upper = false, lower = false;
  for (int n = 0; n < 3; ++n) {
    const char ch = letters[n];
    if (ch >= 'X' && ch <= 'Z') {
      upper = true;
      seq.axes[n] = ch - 'X';
    } else if (ch >= 'x' && ch <= 'z') {
      lower = true;
      seq.axes[n] = ch - 'x';
    } else {
      return Error{ErrorKind::Syntax, "'" + shown + "' is not an axis sequence: expected three of x, y, z (like ZYX or xyz)"};
    }
  }
  if (upper && lower)
    return Error{ErrorKind::Syntax, "'" + shown + "' mixes upper and lower case: upper case is intrinsic (rotating axes), lower case extrinsic (fixed axes)"};
  if (seq.axes[0] == seq.axes[1] || seq.axes[1] == seq.axes[2])
    return Error{ErrorKind::Syntax, "'" + shown + "' is not an axis sequence: an axis may not follow itself"};
  seq.intrinsic = intrinsic.value_or(upper);
  return seq;
}

Matrix3 matrix_from_euler(const EulerSequence& seq, const Angles3& t, AngleUnit unit) {
  const Matrix3 r0 = elementary_matrix(seq.axes[0], sincos(t[0], unit));
  const Matrix3 r1 = elementary_matrix(seq.axes[1], sincos(t[1], unit));
  const Matrix3 r2 = elementary_matrix(seq.axes[2], sincos(t[2], unit));
  return seq.intrinsic ? r0 * (r1 * r2) : r2 * (r1 * r0);
}

Quaternion quaternion_from_euler(const EulerSequence& seq, const Angles3& t, AngleUnit unit) {
  const Quaternion q0 = elementary_quaternion(seq.axes[0], sincos(t[0] / 2, unit));
  const Quaternion q1 = elementary_quaternion(seq.axes[1], sincos(t[1] / 2, unit));
  const Quaternion q2 = elementary_quaternion(seq.axes[2], sincos(t[2] / 2, unit));
  return seq.intrinsic ? q0 * (q1 * q2) : q2 * (q1 * q0);
}

EulerAngles euler_from_matrix(const EulerSequence& seq, const Matrix3& R) {
  // Work with the intrinsic form R = R_i(a) R_j(b) R_k'(c); an extrinsic sequence is the
  // intrinsic one with axes and angles reversed, and its third angle (the one zeroed at gimbal
  // lock) is then the intrinsic first.
  const int i = seq.intrinsic ? seq.axes[0] : seq.axes[2];
  const int j = seq.axes[1];
  const bool proper = seq.proper();
  const bool zero_first = !seq.intrinsic;
  const int k = 3 - i - j;                        // the axis that is neither i nor j
  const double e = (j == (i + 1) % 3) ? 1 : -1;  // parity of (i, j, k)

  // Derivation (columns and rows of R_i(a) R_j(b) R_k'(c), with R_i(t) e_j = cos t e_j +
  // e sin t e_k and so on cyclically):
  //   Tait-Bryan: R[i][k] = e sin b, R[i][i] = cos b cos c, R[i][j] = -e cos b sin c,
  //               R[j][k] = -e sin a cos b, R[k][k] = cos a cos b.
  //   proper:     R[i][i] = cos b, R[j][i] = sin a sin b, R[k][i] = -e cos a sin b.
  //   both:       row j of R_i(-a) R is row j of R_j(b) R_k'(c), which holds only c.
  EulerAngles out;
  double a = 0, b = 0, c = 0;
  double distance;  // |cos b| (Tait-Bryan) or |sin b| (proper): how far from gimbal lock
  if (!proper) {
    const double cb = std::hypot(R[i][i], R[i][j]);
    const double sb = e * R[i][k];
    b = std::atan2(sb, cb);
    distance = cb;
    if (distance <= kGimbalLockTolerance) {
      b = std::copysign(kPi / 2, sb);
      out.lock_sign = (e * sb > 0) ? 1 : -1;  // R_j(+-pi/2) R_k(c) = R_i(+-e c) R_j(+-pi/2)
    }
  } else {
    const double sb = std::hypot(R[j][i], R[k][i]);
    const double cb = R[i][i];
    b = std::atan2(sb, cb);
    distance = sb;
    if (distance <= kGimbalLockTolerance) {
      b = cb >= 0 ? 0 : kPi;
      out.lock_sign = cb >= 0 ? 1 : -1;  // R_j(pi) R_i(c) = R_i(-c) R_j(pi)
    }
  }
  out.gimbal_lock = distance <= kGimbalLockTolerance;

  if (out.gimbal_lock) {
    if (!zero_first) {
      // c = 0: column j of R_i(a) R_j(b) is cos a e_j + e sin a e_k.
      a = std::atan2(e * R[k][j], R[j][j]);
    } else {
      // a = 0: row j of R_j(b) R_k'(c) is that of R_k'(c).
      c = proper ? std::atan2(-e * R[j][k], R[j][j]) : std::atan2(e * R[j][i], R[j][j]);
    }
  } else {
    const double ya = proper ? R[j][i] : -e * R[j][k];
    const double xa = proper ? -e * R[k][i] : R[k][k];
    a = std::atan2(ya, xa);
    // cos a and sin a from the entries themselves, not from cos(atan2(..)), so exact entries
    // (0, +-1) give exact results.
    const double h = std::hypot(ya, xa);
    const double ca = h > 0 ? xa / h : 1, sa = h > 0 ? ya / h : 0;
    // The third angle is read from the matrix with the first rotation undone, which stays
    // exact however close to the lock. It is also readable directly from row i, accurately
    // only far from the lock, but with exact zeros kept exact ((30, 80, 0) gives 0, not
    // 1e-17): where the two agree to kEulerAgreement the direct one is taken.
    const double nji = ca * R[j][i] + e * sa * R[k][i];
    const double njj = ca * R[j][j] + e * sa * R[k][j];
    const double njk = ca * R[j][k] + e * sa * R[k][k];
    c = proper ? std::atan2(-e * njk, njj) : std::atan2(e * nji, njj);
    const double direct = proper ? std::atan2(R[i][j], e * R[i][k]) : std::atan2(-e * R[i][j], R[i][i]);
    if (std::fabs(std::remainder(direct - c, 2 * kPi)) <= kEulerAgreement) c = direct;
  }
  a = fold_minus_pi(a);
  c = fold_minus_pi(c);
  out.angles = seq.intrinsic ? Angles3{a, b, c} : Angles3{c, b, a};
  return out;
}

Angles3 unwrap_euler(const EulerSequence& seq, const Angles3& cur, const EulerAngles& info,
                     const Angles3& prev, AngleUnit unit) {
  const double turn = unit == AngleUnit::Degrees ? 360.0 : 2 * kPi;
  const double half = turn / 2;
  // The value equal to x modulo a full turn that is nearest p.
  auto nearest = [turn](double x, double p) { return x + turn * std::nearbyint((p - x) / turn); };
  if (info.gimbal_lock) {
    const double s = info.lock_sign;
    const double d = std::remainder((cur[0] + s * cur[2]) - (prev[0] + s * prev[2]), turn);
    return {prev[0] + d / 2, nearest(cur[1], prev[1]), prev[2] + s * d / 2};
  }
  const Angles3 first = {nearest(cur[0], prev[0]), nearest(cur[1], prev[1]), nearest(cur[2], prev[2])};
  const double other_middle = seq.proper() ? -cur[1] : half - cur[1];
  const Angles3 second = {nearest(cur[0] + half, prev[0]), nearest(other_middle, prev[1]),
                          nearest(cur[2] + half, prev[2])};
  auto distance = [&prev](const Angles3& a) {
    return std::fabs(a[0] - prev[0]) + std::fabs(a[1] - prev[1]) + std::fabs(a[2] - prev[2]);
  };
  return distance(second) < distance(first) ? second : first;
}

}  // namespace rotconv::core
