#include "core/quaternion.hpp"

#include <cmath>

namespace rotconv::core {

Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Quaternion conjugate_product(const Quaternion& a, const Quaternion& b) {
  const double s = dot(a, b) < 0 ? -1.0 : 1.0;
  const Quaternion c{s * b.w, s * b.x, s * b.y, s * b.z};
  const Vec3 av = a.vec();
  const Vec3 dv = {c.x - a.x, c.y - a.y, c.z - a.z};
  const double dw = c.w - a.w;
  const Vec3 k = cross(av, dv);
  const Quaternion r{dot(a, c), a.w * dv[0] - dw * a.x - k[0], a.w * dv[1] - dw * a.y - k[1],
                     a.w * dv[2] - dw * a.z - k[2]};
  return s < 0 ? -r : r;
}

double norm(const Quaternion& q) { return norm(std::array<double, 4>{q.w, q.x, q.y, q.z}); }

std::optional<Quaternion> normalized(const Quaternion& q) {
  const auto u = unit(std::array<double, 4>{q.w, q.x, q.y, q.z});
  if (!u) return std::nullopt;
  return Quaternion{(*u)[0], (*u)[1], (*u)[2], (*u)[3]};
}

Quaternion inverse(const Quaternion& q) {
  const double n2 = dot(q, q);
  return {q.w / n2, -q.x / n2, -q.y / n2, -q.z / n2};
}

Quaternion canonical(const Quaternion& q) {
  bool flip = false;
  if (q.w != 0) {
    flip = q.w < 0;
  } else if (q.x != 0) {
    flip = q.x < 0;
  } else if (q.y != 0) {
    flip = q.y < 0;
  } else {
    flip = q.z < 0;
  }
  const Quaternion r = flip ? -q : q;
  return {r.w + 0.0, r.x + 0.0, r.y + 0.0, r.z + 0.0};
}

Vec3 rotate(const Quaternion& q, const Vec3& v) {
  // v' = v + 2 u x (u x v + w v), with u the vector part: q v q* expanded for unit q.
  const Vec3 u = q.vec();
  const Vec3 t = cross(u, v);
  const Vec3 t2 = {t[0] + q.w * v[0], t[1] + q.w * v[1], t[2] + q.w * v[2]};
  const Vec3 c = cross(u, t2);
  return {v[0] + 2 * c[0], v[1] + 2 * c[1], v[2] + 2 * c[2]};
}

}  // namespace rotconv::core
