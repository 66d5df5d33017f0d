#include "core/algebra.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

namespace rotconv::core {

namespace {

using Matrix4 = std::array<std::array<double, 4>, 4>;

std::string shortest_text(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// The tangent of the Jacobi rotation angle that zeroes the coupling g between diagonal terms
// p and q (Golub and Van Loan, Matrix Computations, 8.5.2): the smaller root of
// t^2 + 2 zeta t - 1 = 0, so |t| <= 1 and the rotation is by at most pi/4.
double jacobi_tangent(double p, double q, double g) {
  const double zeta = (q - p) / (2 * g);
  // For |zeta| > 1e150, zeta^2 would overflow; t = 1 / (2 zeta) to double precision there.
  const double t = std::fabs(zeta) > 1e150 ? 0.5 / std::fabs(zeta) : 1 / (std::fabs(zeta) + std::hypot(1.0, zeta));
  return zeta < 0 ? -t : t;
}

// A power of two near 1 / max|m|: scaling by it is exact and keeps squares from overflowing or
// underflowing.
double exact_scale(double largest) {
  if (largest == 0 || !std::isfinite(largest)) return 1;
  return std::ldexp(1.0, -std::ilogb(largest));
}

// Compensated (Neumaier) sums: the entries of mean's K and align's B stay good to an ulp or two
// however many terms go in, and whatever their sizes.
struct CompensatedSum {
  double sum = 0, carry = 0;
  void add(double x) {
    const double t = sum + x;
    carry += std::fabs(sum) >= std::fabs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  double value() const { return sum + carry; }
};

// A unit vector perpendicular to unit u: normalize(u x e_k), e_k the axis of u's smallest
// |component| (the first of equal ones), so |u x e_k| >= sqrt(2/3).
Vec3 perpendicular(const Vec3& u) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(u[i]) < std::fabs(u[k])) k = i;
  Vec3 e{0, 0, 0};
  e[k] = 1;
  const Vec3 p = cross(u, e);
  return divided(p, norm(p));
}

// Checks weights (empty: all 1) for count and sign; their sum or an error.
Result<double> check_weights(std::span<const double> weights, std::size_t count) {
  if (weights.empty()) return static_cast<double>(count);
  if (weights.size() != count)
    return Error{ErrorKind::Count, "there are " + std::to_string(weights.size()) + " weights for " + std::to_string(count) +
                 (count == 1 ? " item" : " items")};
  double total = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double w = weights[i];
    if (!std::isfinite(w))
      return Error{ErrorKind::NotFinite, "weight " + std::to_string(i + 1) + " is not finite: " + shortest_text(w)};
    if (w < 0) return Error{ErrorKind::Invalid, "weight " + std::to_string(i + 1) + " is negative: " + shortest_text(w)};
    total += w;
  }
  if (total == 0) return Error{ErrorKind::Invalid, "all weights are zero"};
  return total;
}

double weight_at(std::span<const double> weights, std::size_t i) { return weights.empty() ? 1.0 : weights[i]; }

double largest_component(std::span<const Vec3> v) {
  double m = 0;
  for (const Vec3& x : v) m = std::max({m, std::fabs(x[0]), std::fabs(x[1]), std::fabs(x[2])});
  return m;
}

// sum w |s (b - R a)|^2, sum w, and s.
struct ResidualSums {
  double sum, weight, scale;
};
ResidualSums residual_sums(std::span<const Vec3> a, std::span<const Vec3> b, std::span<const double> weights,
                           const Quaternion& q) {
  // Residuals scaled exactly by a power of two near 1 / the largest component, so that their
  // squares neither overflow nor underflow; the sum is scaled back under the square root.
  const Matrix3 r = to_matrix(q);
  const double s = exact_scale(std::max(largest_component(a), largest_component(b)));
  double sum = 0, total = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double w = weight_at(weights, i);
    if (w == 0) continue;
    const Vec3 ra = r * scaled(a[i], s);
    const Vec3 d = {b[i][0] * s - ra[0], b[i][1] * s - ra[1], b[i][2] * s - ra[2]};
    sum += w * dot(d, d);
    total += w;
  }
  return {sum, total, s};
}

Quaternion from_rotation_matrix(const Matrix3& m) {
  return canonical(*normalized(to_quaternion(m)));
}

}  // namespace

// ---------------------------------------------------------------- small pieces

double rotation_angle(const Quaternion& q) {
  return 2 * std::atan2(norm(q.vec()), std::fabs(q.w));
}

Quaternion shortest_rotation(const Vec3& a, const Vec3& b) {
  const Vec3 ua = divided(a, norm(a)), ub = divided(b, norm(b));
  const Vec3 c = cross(ua, ub);
  const double s = norm(c);
  const double angle = std::atan2(s, dot(ua, ub));
  if (s == 0) {
    if (dot(ua, ub) >= 0) return Quaternion{};
    const Vec3 p = perpendicular(ua);  // a half turn: w is 0 exactly, not cos(pi / 2)
    return canonical({0, p[0], p[1], p[2]});
  }
  const Vec3 axis = divided(c, s);
  const double h = std::sin(angle / 2);
  return canonical({std::cos(angle / 2), axis[0] * h, axis[1] * h, axis[2] * h});
}

// ---------------------------------------------------------------- solvers

SymmetricEigen4 symmetric_eigen4(const Matrix4& m) {
  Matrix4 a{};
  for (int i = 0; i < 4; ++i)
    for (int j = i; j < 4; ++j) a[i][j] = a[j][i] = m[i][j];
  Matrix4 v{};  // v[i][k]: component i of the k-th vector
  for (int i = 0; i < 4; ++i) v[i][i] = 1;

  for (int sweep = 0; sweep < kJacobiMaxSweeps; ++sweep) {
    bool rotated = false;
    for (int p = 0; p < 3; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        const double g = a[p][q];
        if (g == 0) continue;
        if (std::fabs(g) <= kJacobiNegligible * std::sqrt(std::fabs(a[p][p])) * std::sqrt(std::fabs(a[q][q]))) {
          a[p][q] = a[q][p] = 0;
          continue;
        }
        rotated = true;
        const double t = jacobi_tangent(a[p][p], a[q][q], g);
        const double c = 1 / std::sqrt(1 + t * t), s = t * c;
        // Rutishauser's updates: the diagonal moves by t g exactly as the rotation implies.
        a[p][p] -= t * g;
        a[q][q] += t * g;
        a[p][q] = a[q][p] = 0;
        for (int r = 0; r < 4; ++r) {
          if (r != p && r != q) {
            const double arp = a[r][p], arq = a[r][q];
            a[r][p] = a[p][r] = c * arp - s * arq;
            a[r][q] = a[q][r] = s * arp + c * arq;
          }
          const double vrp = v[r][p], vrq = v[r][q];
          v[r][p] = c * vrp - s * vrq;
          v[r][q] = s * vrp + c * vrq;
        }
      }
    }
    if (!rotated) break;
  }

  std::array<int, 4> order{0, 1, 2, 3};
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return a[i][i] > a[j][j]; });
  SymmetricEigen4 out{};
  for (int k = 0; k < 4; ++k) {
    out.values[k] = a[order[k]][order[k]];
    for (int i = 0; i < 4; ++i) out.vectors[k][i] = v[i][order[k]];
  }
  return out;
}

Svd3 svd3(const Matrix3& m) {
  double largest = 0;
  for (const auto& row : m)
    for (double x : row) largest = std::max(largest, std::fabs(x));
  const double scale = exact_scale(largest);
  std::array<Vec3, 3> col{};  // the columns of m V, orthogonalised in place
  std::array<Vec3, 3> v{};
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) col[j][i] = m[i][j] * scale;
    v[j][j] = 1;
  }

  for (int sweep = 0; sweep < kJacobiMaxSweeps; ++sweep) {
    bool rotated = false;
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        // The Jacobi rotation of the 2x2 block of m^T m, never formed as a whole.
        const double alpha = dot(col[p], col[p]), beta = dot(col[q], col[q]), gamma = dot(col[p], col[q]);
        if (std::fabs(gamma) <= kSvdOrthogonal * std::sqrt(alpha) * std::sqrt(beta)) continue;
        rotated = true;
        const double t = jacobi_tangent(alpha, beta, gamma);
        const double c = 1 / std::sqrt(1 + t * t), s = t * c;
        for (int i = 0; i < 3; ++i) {
          const double xp = col[p][i], xq = col[q][i];
          col[p][i] = c * xp - s * xq;
          col[q][i] = s * xp + c * xq;
          const double vp = v[p][i], vq = v[q][i];
          v[p][i] = c * vp - s * vq;
          v[q][i] = s * vp + c * vq;
        }
      }
    }
    if (!rotated) break;
  }

  std::array<double, 3> sv{};
  for (int k = 0; k < 3; ++k) sv[k] = norm(col[k]);
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return sv[i] > sv[j]; });
  Svd3 out{};
  for (int k = 0; k < 3; ++k) {
    const int j = order[k];
    out.s[k] = sv[j] / scale;
    out.v[k] = v[j];
  }
  // U from the columns. Where a singular value is at the rounding level of the first, its
  // column is noise (even subnormal) and its direction means nothing: u1 is re-orthogonalised
  // against u0 (a change at rounding level for a healthy column) or, where nothing is left,
  // replaced by a perpendicular; u2 is always u0 x u1, signed as its column, so U is
  // orthonormal to rounding whatever m's rank.
  const Vec3& c0 = col[order[0]];
  const Vec3& c1 = col[order[1]];
  const Vec3& c2 = col[order[2]];
  if (sv[order[0]] == 0) {
    out.u = {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
    return out;
  }
  out.u[0] = divided(c0, sv[order[0]]);
  Vec3 u1{0, 0, 0};
  if (sv[order[1]] > 0) {
    const Vec3 d = divided(c1, sv[order[1]]);
    const double p = dot(d, out.u[0]);
    u1 = {d[0] - p * out.u[0][0], d[1] - p * out.u[0][1], d[2] - p * out.u[0][2]};
  }
  const double n1 = norm(u1);
  out.u[1] = n1 > 0.5 ? divided(u1, n1) : perpendicular(out.u[0]);
  out.u[2] = cross(out.u[0], out.u[1]);
  if (dot(out.u[2], c2) < 0) out.u[2] = scaled(out.u[2], -1);
  return out;
}

// ---------------------------------------------------------------- mean

Result<MeanResult> mean(std::span<const Quaternion> q, std::span<const double> weights) {
  if (q.empty()) return Error{ErrorKind::Count, "there are no rotations to average"};
  for (std::size_t i = 0; i < q.size(); ++i)
    if (!std::isfinite(norm(q[i]))) return Error{ErrorKind::NotFinite, "rotation " + std::to_string(i + 1) + " is not finite"};
  auto total = check_weights(weights, q.size());
  if (!total) return total.error();
  // Weights relative to the largest: K's scale does not matter, and nothing overflows.
  const double wmax = weights.empty() ? 1.0 : *std::max_element(weights.begin(), weights.end());

  std::array<CompensatedSum, 10> k{};  // the upper triangle, row by row
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double w = weight_at(weights, i) / wmax;
    if (w == 0) continue;
    const std::array<double, 4> c = {q[i].w, q[i].x, q[i].y, q[i].z};
    int e = 0;
    for (int r = 0; r < 4; ++r)
      for (int s = r; s < 4; ++s) k[e++].add(w * c[r] * c[s]);
  }
  Matrix4 km{};
  int e = 0;
  for (int r = 0; r < 4; ++r)
    for (int s = r; s < 4; ++s) km[r][s] = k[e++].value();

  const SymmetricEigen4 eig = symmetric_eigen4(km);
  const auto& top = eig.vectors[0];
  MeanResult out;
  out.mean = canonical(*normalized({top[0], top[1], top[2], top[3]}));
  const double l1 = eig.values[0];
  out.relative_gap = l1 > 0 ? std::clamp((l1 - eig.values[1]) / l1, 0.0, 1.0) : 0.0;
  out.unique = out.relative_gap > kMeanNotUnique;
  return out;
}

// ---------------------------------------------------------------- align

namespace {

// The rotation of Wahba's problem for two or more weighted pairs (align's and align_pose's
// solver): R, its note and separation into `out`. `sign_by` signs B's direction when B has
// rank 1 (the first weighted pair's a).
void solve_wahba(std::span<const Vec3> a, std::span<const Vec3> b, std::span<const double> weights, const Vec3& sign_by,
                 AlignResult& out) {
  // The a's, the b's and the weights each scaled exactly by a power of two (R does not
  // change), so that B neither overflows nor underflows for lengths from 1e-300 to 1e300.
  const double wmax = weights.empty() ? 1.0 : *std::max_element(weights.begin(), weights.end());
  const double sa = exact_scale(largest_component(a)), sb = exact_scale(largest_component(b));
  // Compensated, as K in mean: short pairs' terms are not lost beside long ones' (they
  // decide the small singular values, and so the rotation about the long ones).
  std::array<std::array<CompensatedSum, 3>, 3> sums{};
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double w = weight_at(weights, i) / wmax;
    if (w == 0) continue;
    const Vec3 ai = scaled(a[i], sa), bi = scaled(b[i], sb);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) sums[r][c].add(w * bi[r] * ai[c]);
  }
  Matrix3 bm{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) bm[r][c] = sums[r][c].value();
  const Svd3 svd = svd3(bm);
  if (svd.s[0] == 0 || !std::isfinite(svd.s[0])) {
    out.rotation = Quaternion{};
    out.note = AlignNote::kNotUnique;
    out.separation = 0;
  } else if (svd.s[1] <= kAlignRankOne * svd.s[0]) {
    out.separation = svd.s[1] / svd.s[0];
    // B = s0 u0 v0^T: every R with R v0 = u0 is optimal; the shortest, v0 signed as the first
    // pair's a (u0 flips with it).
    const double sign = dot(svd.v[0], sign_by) < 0 ? -1.0 : 1.0;
    out.rotation = shortest_rotation(scaled(svd.v[0], sign), scaled(svd.u[0], sign));
    out.note = AlignNote::kAllParallel;
  } else {
    const Vec3 u2 = cross(svd.u[0], svd.u[1]), v2 = cross(svd.v[0], svd.v[1]);
    const double d = dot(u2, svd.u[2]) * dot(v2, svd.v[2]) < 0 ? -1.0 : 1.0;
    out.separation = std::max(0.0, (svd.s[1] + d * svd.s[2]) / svd.s[0]);
    if (out.separation <= kAlignNotUnique) out.note = AlignNote::kNotUnique;
    // R = U diag(1, 1, d) V^T = u0 v0^T + u1 v1^T + (u0 x u1)(v0 x v1)^T.
    Matrix3 r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r[i][j] = svd.u[0][i] * svd.v[0][j] + svd.u[1][i] * svd.v[1][j] + u2[i] * v2[j];
    out.rotation = from_rotation_matrix(r);
  }
}

}  // namespace

Result<AlignResult> align(std::span<const Vec3> a, std::span<const Vec3> b, std::span<const double> weights) {
  if (a.empty()) return Error{ErrorKind::Count, "there are no vector pairs to align"};
  if (a.size() != b.size())
    return Error{ErrorKind::Count, "there are " + std::to_string(a.size()) + " a vectors but " + std::to_string(b.size()) + " b vectors"};
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (const auto& [name, x] : {std::pair{"a", &a[i]}, std::pair{"b", &b[i]}}) {
      const double n = norm(*x);
      // The message is about the pair; item says which (the caller knows where it came from).
      if (!std::isfinite(n) || n == 0) {
        std::string what = name;  // appended: g++ 12 warns falsely (-Wrestrict) on name + "..."
        what += n == 0 ? " is the zero vector" : " is not finite";
        return Error{.kind = n == 0 ? ErrorKind::ZeroVector : ErrorKind::NotFinite,
                     .message = std::move(what),
                     .item = static_cast<long>(i)};
      }
    }
  }
  auto total = check_weights(weights, a.size());
  if (!total) return total.error();

  std::size_t first = a.size(), active = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (weight_at(weights, i) == 0) continue;
    if (active++ == 0) first = i;
  }

  AlignResult out;
  if (active == 1) {
    out.rotation = shortest_rotation(a[first], b[first]);
    out.note = AlignNote::kOnePair;
  } else {
    solve_wahba(a, b, weights, a[first], out);
  }
  const ResidualSums rs = residual_sums(a, b, weights, out.rotation);
  out.rssd = std::sqrt(rs.sum) / rs.scale;
  out.rms = std::sqrt(rs.sum / rs.weight) / rs.scale;
  return out;
}

Result<AlignPoseResult> align_pose(std::span<const Vec3> a, std::span<const Vec3> b, std::span<const double> weights,
                                   bool fit_scale) {
  if (a.empty()) return Error{ErrorKind::Count, "there are no point pairs to align"};
  if (a.size() != b.size())
    return Error{ErrorKind::Count, "there are " + std::to_string(a.size()) + " a points but " + std::to_string(b.size()) + " b points"};
  for (std::size_t i = 0; i < a.size(); ++i)
    for (const auto& [name, x] : {std::pair{"a", &a[i]}, std::pair{"b", &b[i]}})
      if (!std::isfinite(norm(*x))) {
        std::string what = name;
        what += " is not finite";
        return Error{.kind = ErrorKind::NotFinite, .message = std::move(what), .item = static_cast<long>(i)};
      }
  auto total = check_weights(weights, a.size());
  if (!total) return total.error();

  // The weighted centroids, compensated; the points about them.
  std::array<CompensatedSum, 3> ca{}, cb{};
  CompensatedSum wsum;
  std::size_t active = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double w = weight_at(weights, i);
    if (w == 0) continue;
    ++active;
    wsum.add(w);
    for (int k = 0; k < 3; ++k) {
      ca[k].add(w * a[i][k]);
      cb[k].add(w * b[i][k]);
    }
  }
  const double wt = wsum.value();
  const Vec3 abar{ca[0].value() / wt, ca[1].value() / wt, ca[2].value() / wt};
  const Vec3 bbar{cb[0].value() / wt, cb[1].value() / wt, cb[2].value() / wt};
  std::vector<Vec3> ac(a.size()), bc(b.size());
  Vec3 sign_by{0, 0, 0};
  double spread = 0;  // sum w |a - abar|^2
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      ac[i][k] = a[i][k] - abar[k];
      bc[i][k] = b[i][k] - bbar[k];
    }
    const double w = weight_at(weights, i);
    if (w == 0) continue;
    spread += w * dot(ac[i], ac[i]);
    if (norm(sign_by) == 0) sign_by = ac[i];
  }

  AlignPoseResult out;
  AlignResult r;
  if (active == 1 || spread == 0) {
    // One point (or the a's all one point): no rotation is fixed; the identity moves it.
    r.note = active == 1 ? AlignNote::kOnePair : AlignNote::kNotUnique;
    r.separation = 0;
  } else {
    solve_wahba(ac, bc, weights, sign_by, r);
  }
  out.rotation = r.rotation;
  out.note = r.note;
  out.separation = r.separation;
  if (fit_scale) {
    if (spread == 0)
      return Error{ErrorKind::Undefined, active == 1 ? "one pair of points fixes no scale"
                                                     : "the a points are all the same point: they fix no scale"};
    // Umeyama (1991): s = sum w (b - bbar) . R (a - abar) / sum w |a - abar|^2.
    double along = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double w = weight_at(weights, i);
      if (w != 0) along += w * dot(bc[i], rotate(out.rotation, ac[i]));
    }
    out.scale = along / spread;
  }
  const Vec3 ra = rotate(out.rotation, abar);
  out.translation = {bbar[0] - out.scale * ra[0], bbar[1] - out.scale * ra[1], bbar[2] - out.scale * ra[2]};
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double w = weight_at(weights, i);
    if (w == 0) continue;
    const Vec3 p = rotate(out.rotation, a[i]);
    const Vec3 d{b[i][0] - (out.scale * p[0] + out.translation[0]), b[i][1] - (out.scale * p[1] + out.translation[1]),
                 b[i][2] - (out.scale * p[2] + out.translation[2])};
    sum += w * dot(d, d);
  }
  out.rms = std::sqrt(sum / wt);
  return out;
}

double weighted_rms(std::span<const Vec3> a, std::span<const Vec3> b, std::span<const double> weights,
                    const Quaternion& q) {
  const ResidualSums rs = residual_sums(a, b, weights, q);
  return rs.weight > 0 ? std::sqrt(rs.sum / rs.weight) / rs.scale : 0.0;
}

}  // namespace rotconv::core
