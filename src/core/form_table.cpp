// The form table: one row a form (core/form.hpp, FormDescriptor), and each form's maths, its
// decode (numbers to a rotation) and encode (a rotation to numbers). A new form is a row here
// and its two functions; parsing, listing, naming, the units rescale and the writers read the row.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "core/form.hpp"
#include "core/rodrigues.hpp"

namespace rotconv::core {

namespace {

// A number in a message with as few digits as tell the truth about it: at least 6, and more
// until the text read back is still on the same side of the tolerance as the number itself
// (so a message never says "norm is 1, not 1"). Messages use the C locale (rotconv never sets
// another).
template <class Verdict>
std::string fmt_number(double v, Verdict same_side) {
  char buf[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (same_side(std::strtod(buf, nullptr))) break;
  }
  return buf;
}

std::string fmt_number(double v) { return message_number(v); }

// v, shown so that |shown - target| > tolerance exactly when |v - target| > tolerance.
std::string fmt_off(double v, double target, double tolerance) {
  const bool off = std::fabs(v - target) > tolerance;
  return fmt_number(v, [&](double shown) { return (std::fabs(shown - target) > tolerance) == off; });
}

// ------------------------------------------------------------------------------------ decode

Result<Rotation> decode_quaternion(const Form& form, const double* v, const InputPolicy& policy) {
  const Quaternion raw = form.scalar_last ? Quaternion{v[3], v[0], v[1], v[2]} : Quaternion{v[0], v[1], v[2], v[3]};
  const auto q = normalized(raw);
  if (!q) return Error{ErrorKind::ZeroVector, "a zero quaternion is not a rotation"};
  if (policy.strict) {
    const double n = norm(raw);
    if (std::fabs(n - 1) > policy.tolerance)
      return Error{.kind = ErrorKind::NotUnit,
                   .message = "quaternion norm is " + fmt_off(n, 1, policy.tolerance) + ", not 1",
                   .limit = policy.tolerance};
  }
  return policy.need_matrix ? Rotation(*q, to_matrix(*q)) : Rotation::from_quaternion(*q);
}

Result<Rotation> decode_euler(const Form& form, const double* v, const InputPolicy& policy) {
  const AngleUnit unit = policy.unit;
  const Angles3 a = {form.angle_sign(0) * v[form.angle_number(0)], form.angle_sign(1) * v[form.angle_number(1)],
                     form.angle_sign(2) * v[form.angle_number(2)]};
  if (!policy.need_matrix) return Rotation::from_quaternion(quaternion_from_euler(form.sequence, a, unit));
  if (!policy.need_quaternion) return Rotation::from_matrix(matrix_from_euler(form.sequence, a, unit));
  return Rotation(quaternion_from_euler(form.sequence, a, unit), matrix_from_euler(form.sequence, a, unit));
}

Result<Rotation> decode_axis_angle(const Form&, const double* v, const InputPolicy& policy) {
  const Vec3 axis = {v[0], v[1], v[2]};
  const double length = norm(axis);
  if (length == 0 && v[3] != 0) return Error{ErrorKind::ZeroVector, "the axis is zero but the angle is not"};
  if (policy.strict && std::fabs(length - 1) > policy.tolerance)
    return Error{.kind = ErrorKind::NotUnit,
                 .message = "axis length is " + fmt_off(length, 1, policy.tolerance) + ", not 1",
                 .limit = policy.tolerance};
  // The matrix from the quaternion: as accurate as Rodrigues' formula, and exact in more of
  // the symmetric cases (120 degrees about (1, 1, 1)).
  return Rotation::from_quaternion(*quaternion_from_axis_angle(axis, v[3], policy.unit));
}

Result<Rotation> decode_rotation_vector(const Form&, const double* v, const InputPolicy& policy) {
  return Rotation::from_quaternion(quaternion_from_rotation_vector({v[0], v[1], v[2]}, policy.unit));
}

Result<Rotation> decode_mrp(const Form&, const double* v, const InputPolicy&) {
  return Rotation::from_quaternion(quaternion_from_mrp({v[0], v[1], v[2]}));
}

Result<Rotation> decode_gibbs(const Form&, const double* v, const InputPolicy&) {
  return Rotation::from_quaternion(quaternion_from_gibbs({v[0], v[1], v[2]}));
}

Result<Rotation> rotation_from_matrix(const Matrix3& m, const InputPolicy& policy) {
  // The determinant's sign, safe from underflow: of the matrix divided by its largest entry.
  double largest = 0;
  for (const auto& row : m)
    for (double v : row) largest = std::fmax(largest, std::fabs(v));
  Matrix3 unit = m;
  if (largest > 0)
    for (auto& row : unit)
      for (double& v : row) v /= largest;
  if (determinant(unit) < 0) {
    const double det = determinant(m);
    return Error{ErrorKind::NotRotation, "not a rotation: the determinant is " + (det < 0 ? fmt_number(det) : std::string("negative")) +
                 " (a reflection)"};
  }
  Matrix3 r = m;
  if (policy.orthonormalize) {
    const auto nearest = nearest_rotation(m);
    if (!nearest) return Error{ErrorKind::NotRotation, "the matrix is singular: there is no nearest rotation"};
    r = *nearest;
  } else {
    const double err = orthonormality_error(m);
    if (err > policy.tolerance)
      return Error{.kind = ErrorKind::NotOrthonormal,
                   .message = "not a rotation matrix: max |R^T R - I| is " + fmt_off(err, 0, policy.tolerance) +
                              ", above the tolerance " + fmt_number(policy.tolerance),
                   .limit = policy.tolerance};
  }
  return policy.need_quaternion ? Rotation(to_quaternion(r), r) : Rotation::from_matrix(r);
}

// matrix and matrix4 (3 or 4 rows; row- or column-major).
Result<Rotation> decode_matrix(const Form& form, const double* v, const InputPolicy& policy) {
  const int n = form.size() == 9 ? 3 : 4;
  auto at = [&](int row, int col) { return form.column_major ? v[col * n + row] : v[row * n + col]; };
  if (n == 4) {
    const double last[4] = {at(3, 0), at(3, 1), at(3, 2), at(3, 3)};
    if (std::fabs(last[0]) > policy.tolerance || std::fabs(last[1]) > policy.tolerance ||
        std::fabs(last[2]) > policy.tolerance || std::fabs(last[3] - 1) > policy.tolerance)
      return Error{ErrorKind::NotRotation, "the last row of a matrix4 must be 0 0 0 1, found " + fmt_off(last[0], 0, policy.tolerance) + " " +
                   fmt_off(last[1], 0, policy.tolerance) + " " + fmt_off(last[2], 0, policy.tolerance) + " " +
                   fmt_off(last[3], 1, policy.tolerance)};
  }
  const Matrix3 m = {{{at(0, 0), at(0, 1), at(0, 2)}, {at(1, 0), at(1, 1), at(1, 2)}, {at(2, 0), at(2, 1), at(2, 2)}}};
  auto r = rotation_from_matrix(m, policy);
  if (r && n == 4) r->translation = {at(0, 3), at(1, 3), at(2, 3)};
  return r;
}

// ------------------------------------------------------------------------------------ encode

double angle_scale(AngleUnit unit) { return unit == AngleUnit::Degrees ? kDegreesPerRadian : 1.0; }

void encode_quaternion(const Form& form, const EncodeContext& c, FormNumbers& o) {
  const Quaternion& q = c.q;
  double* v = o.v.data();
  if (form.scalar_last) {
    v[0] = q.x; v[1] = q.y; v[2] = q.z; v[3] = q.w;
  } else {
    v[0] = q.w; v[1] = q.x; v[2] = q.y; v[3] = q.z;
  }
}

void encode_euler(const Form& form, const EncodeContext& c, FormNumbers& o) {
  const AngleUnit unit = c.unit;
  EulerAngles e = euler_from_matrix(form.sequence, c.rotation->m());
  Angles3 a = {from_radians(e.angles[0], unit), from_radians(e.angles[1], unit), from_radians(e.angles[2], unit)};
  // A proper sequence's middle angle (in [0, pi]) that is rounding noise is written 0: the set
  // is then at gimbal lock, and takes its rule (third angle 0, the first their sum, in range).
  if (c.noise > 0 && !e.gimbal_lock && form.sequence.proper() &&
      is_noise(a[1], std::max({std::fabs(a[0]), a[1], std::fabs(a[2])}), c.noise)) {
    const double turn = 2 * from_radians(std::numbers::pi, unit);
    const double first = std::remainder(a[0] + a[2], turn);  // in [-half, half]
    a = {first == -turn / 2 ? turn / 2 : first + 0.0, 0.0, 0.0};
    e.gimbal_lock = true;
    e.lock_sign = 1;  // R_i(a) R_j(0) R_i(c) = R_i(a + c)
  }
  if (c.unwrap) a = unwrap_euler(form.sequence, a, e, *c.previous, unit);
  *c.previous = a;
  for (int k = 0; k < 3; ++k) {
    double x = a[static_cast<std::size_t>(k)];
    if (form.angle_sign(k) < 0) {
      // Negated, (-pi, pi] becomes [-pi, pi): a half turn is written +pi again, and 0 not -0.
      const double half = from_radians(std::numbers::pi, unit);
      x = x == 0 ? 0.0 : (!c.unwrap && x == half) ? half : -x;
    }
    o.v[static_cast<std::size_t>(form.angle_number(k))] = x;
  }
  o.gimbal_lock = e.gimbal_lock;
  o.lock_split = e.gimbal_lock && c.unwrap;
}

void encode_axis_angle(const Form&, const EncodeContext& c, FormNumbers& o) {
  const AxisAngle aa = to_axis_angle(c.q);
  double* v = o.v.data();
  v[0] = aa.axis[0]; v[1] = aa.axis[1]; v[2] = aa.axis[2];
  v[3] = aa.angle * angle_scale(c.unit);
}

void encode_rotation_vector(const Form&, const EncodeContext& c, FormNumbers& o) {
  const Vec3 r = to_rotation_vector(c.q);
  const double scale = angle_scale(c.unit);
  double* v = o.v.data();
  v[0] = r[0] * scale; v[1] = r[1] * scale; v[2] = r[2] * scale;
}

void encode_mrp(const Form&, const EncodeContext& c, FormNumbers& o) {
  const Vec3 p = to_mrp(c.q);
  std::copy(p.begin(), p.end(), o.v.begin());
}

void encode_gibbs(const Form&, const EncodeContext& c, FormNumbers& o) {
  const auto g = to_gibbs(c.q);
  if (!g) {
    o.failure = c.q.w == 0 ? "a half turn (180 degrees) has no Gibbs vector: g = n tan(angle/2) is infinite"
                           : "so near a half turn that its Gibbs vector g = n tan(angle/2) is beyond the doubles";
    o.v[0] = o.v[1] = o.v[2] = 0;
    return;
  }
  std::copy(g->begin(), g->end(), o.v.begin());
}

void encode_matrix(const Form& form, const EncodeContext& c, FormNumbers& o) {
  const int n = form.size() == 9 ? 3 : 4;
  double* v = o.v.data();
  auto put = [&](int row, int col, double x) { v[form.column_major ? col * n + row : row * n + col] = x; };
  const Matrix3& m = c.rotation->m();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) put(i, j, m[i][j]);
  if (n == 4) {
    for (int i = 0; i < 3; ++i) put(i, 3, c.rotation->translation[i]);
    put(3, 0, 0); put(3, 1, 0); put(3, 2, 0); put(3, 3, 1);
  }
}

// ---------------------------------------------------------------------------- the Euler family

// euler:SEQ: the 24 sequences, ZYX (intrinsic) and zyx (extrinsic), also rZYX / sZYX style
// (core/euler.hpp parse_euler_sequence).
Result<Form> parse_euler(std::string_view text) {
  if (text == "euler")
    return Error{ErrorKind::Syntax, "'euler' needs an axis sequence, like euler:ZYX (intrinsic) or euler:xyz (extrinsic)"};
  auto seq = parse_euler_sequence(text.substr(6));
  if (!seq) return seq.error();
  Form f;
  f.kind = FormKind::Euler;
  f.sequence = *seq;
  return f;
}

void euler_spellings(std::vector<std::string>& v) {
  for (const char* s : kAxisSequences) {
    std::string upper(s);
    for (char& ch : upper) ch = static_cast<char>(ch - 'a' + 'A');
    v.push_back("euler:" + upper);
    v.push_back(std::string("euler:") + s);
  }
  for (const char* s : kAxisSequences) {
    v.push_back(std::string("euler:r") + s);
    v.push_back(std::string("euler:s") + s);
  }
}

// ----------------------------------------------------------------------------------- the rows

constexpr JsonWay way(std::initializer_list<JsonMember> members) {
  JsonWay w;
  for (const JsonMember& m : members) w.members[static_cast<std::size_t>(w.count++)] = m;
  return w;
}
constexpr JsonWay kOwnKey = way({{nullptr, 0, 3}});  // an Euler form's "SEQ": [a, b, c]
constexpr JsonWay kRollPitchYaw = way({{"roll", 0}, {"pitch", 1}, {"yaw", 2}});

using K = FormKind;
using A = EulerAlias;

// The table's order is --list-forms' (form_spellings) and the Euler forms' in messages;
// form_list() lists each kind's own spellings before its aliases.
constexpr FormDescriptor kTable[] = {
    {.name = "quat", .also = {"quat:wxyz"}, .kind = K::Quaternion,
     .size = 4, .angles = 0, .turns = 0, .translation = 0, .noise = {0b1111},
     .csv_names = "qw qx qy qz", .by_name = "w x y z",
     .json_key = "quat", .euler_key = nullptr, .layout = Layout::Quaternion,
     .json_ways = {way({{"w", 0}, {"x", 1}, {"y", 2}, {"z", 3}})}, .json_way_count = 1,
     .from_quaternion = true, .decode = decode_quaternion, .encode = encode_quaternion},
    {.name = "quat:xyzw", .also = {}, .kind = K::Quaternion, .scalar_last = true,
     .size = 4, .angles = 0, .turns = 0, .translation = 0, .noise = {0b1111},
     .csv_names = "qx qy qz qw", .by_name = "x y z w",
     .json_key = "quat", .euler_key = nullptr, .layout = Layout::Quaternion,
     .json_ways = {way({{"w", 3}, {"x", 0}, {"y", 1}, {"z", 2}})}, .json_way_count = 1,
     .from_quaternion = true, .decode = decode_quaternion, .encode = encode_quaternion},
    {.name = "euler:SEQ", .also = {}, .kind = K::Euler,
     .parse = parse_euler, .spellings = euler_spellings, .prefix = "euler",
     .size = 3, .angles = 0b111, .turns = 0b111, .translation = 0, .noise = {0b111},
     .csv_names = "SEQ_1 SEQ_2 SEQ_3", .by_name = nullptr,
     .json_key = "euler", .euler_key = nullptr, .layout = Layout::Euler,
     .json_ways = {kOwnKey}, .json_way_count = 1,
     .from_quaternion = false, .decode = decode_euler, .encode = encode_euler},
    {.name = "rpy", .also = {}, .kind = K::Euler, .alias = A::Rpy, .sequence = {{0, 1, 2}, false},
     .size = 3, .angles = 0b111, .turns = 0b111, .translation = 0, .noise = {0b111},
     .csv_names = "roll pitch yaw", .by_name = "roll pitch yaw",
     .json_key = "euler", .euler_key = "rpy", .layout = Layout::Euler,
     .json_ways = {kOwnKey, kRollPitchYaw}, .json_way_count = 2,
     .from_quaternion = false, .decode = decode_euler, .encode = encode_euler},
    {.name = "ypr", .also = {}, .kind = K::Euler, .alias = A::Ypr, .sequence = {{2, 1, 0}, true},
     .size = 3, .angles = 0b111, .turns = 0b111, .translation = 0, .noise = {0b111},
     .csv_names = "yaw pitch roll", .by_name = "yaw pitch roll",
     .json_key = "euler", .euler_key = "ypr", .layout = Layout::Euler,
     .json_ways = {kOwnKey, way({{"yaw", 0}, {"pitch", 1}, {"roll", 2}})}, .json_way_count = 2,
     .from_quaternion = false, .decode = decode_euler, .encode = encode_euler},
    {.name = "euler:unity", .also = {}, .kind = K::Euler, .alias = A::Unity, .sequence = {{2, 0, 1}, false},
     .size = 3, .angles = 0b111, .turns = 0b111, .translation = 0, .noise = {0b111},
     .csv_names = "x y z", .by_name = nullptr,
     .json_key = "euler", .euler_key = "unity", .layout = Layout::Euler,
     .json_ways = {kOwnKey}, .json_way_count = 1,
     .from_quaternion = false, .decode = decode_euler, .encode = encode_euler},
    // Not roll pitch yaw in CSV: next to rpy's in one header they would name other angles.
    {.name = "euler:unreal", .also = {}, .kind = K::Euler, .alias = A::Unreal, .sequence = {{2, 1, 0}, true},
     .size = 3, .angles = 0b111, .turns = 0b111, .translation = 0, .noise = {0b111},
     .csv_names = "unreal_roll unreal_pitch unreal_yaw", .by_name = "roll pitch yaw",
     .json_key = "euler", .euler_key = "unreal", .layout = Layout::Euler,
     .json_ways = {kOwnKey, kRollPitchYaw}, .json_way_count = 2,
     .from_quaternion = false, .decode = decode_euler, .encode = encode_euler},
    {.name = "axisangle", .also = {}, .kind = K::AxisAngle,
     .size = 4, .angles = 0b1000, .turns = 0, .translation = 0, .noise = {0b0111},
     .csv_names = "ax ay az angle", .by_name = nullptr,
     .json_key = "axisangle", .euler_key = nullptr, .layout = Layout::AxisAngle,
     .json_ways = {way({{"axis", 0, 3}, {"angle", 3}})}, .json_way_count = 1,
     .from_quaternion = true, .decode = decode_axis_angle, .encode = encode_axis_angle},
    {.name = "rotvec", .also = {}, .kind = K::RotationVector,
     .size = 3, .angles = 0b111, .turns = 0, .translation = 0, .noise = {0b111},
     .csv_names = "rx ry rz", .by_name = nullptr,
     .json_key = "rotvec", .euler_key = nullptr, .layout = Layout::Array,
     .json_ways = {}, .json_way_count = 0,
     .from_quaternion = true, .decode = decode_rotation_vector, .encode = encode_rotation_vector},
    {.name = "mrp", .also = {}, .kind = K::Mrp,
     .size = 3, .angles = 0, .turns = 0, .translation = 0, .noise = {0b111},
     .csv_names = "p1 p2 p3", .by_name = nullptr,
     .json_key = "mrp", .euler_key = nullptr, .layout = Layout::Array,
     .json_ways = {}, .json_way_count = 0,
     .from_quaternion = true, .decode = decode_mrp, .encode = encode_mrp},
    {.name = "gibbs", .also = {}, .kind = K::Gibbs,
     .size = 3, .angles = 0, .turns = 0, .translation = 0, .noise = {0b111},
     .csv_names = "g1 g2 g3", .by_name = nullptr,
     .json_key = "gibbs", .euler_key = nullptr, .layout = Layout::Array,
     .json_ways = {}, .json_way_count = 0,
     .from_quaternion = true, .decode = decode_gibbs, .encode = encode_gibbs},
    {.name = "matrix", .also = {"matrix:row"}, .kind = K::Matrix,
     .size = 9, .angles = 0, .turns = 0, .translation = 0, .noise = {0x1ff},
     .csv_names = "m00 m01 m02 m10 m11 m12 m20 m21 m22", .by_name = nullptr,
     .json_key = "matrix", .euler_key = nullptr, .layout = Layout::Matrix,
     .json_ways = {}, .json_way_count = 0,
     .from_quaternion = false, .decode = decode_matrix, .encode = encode_matrix},
    {.name = "matrix:col", .also = {}, .kind = K::Matrix, .column_major = true,
     .size = 9, .angles = 0, .turns = 0, .translation = 0, .noise = {0x1ff},
     .csv_names = "m00 m10 m20 m01 m11 m21 m02 m12 m22", .by_name = nullptr,
     .json_key = "matrix", .euler_key = nullptr, .layout = Layout::Matrix,
     .json_ways = {}, .json_way_count = 0,
     .from_quaternion = false, .decode = decode_matrix, .encode = encode_matrix},
    {.name = "matrix4", .also = {"matrix4:row"}, .kind = K::Matrix4,
     .size = 16, .angles = 0, .turns = 0, .translation = 1u << 3 | 1u << 7 | 1u << 11,
     .noise = {0x777, 1u << 3 | 1u << 7 | 1u << 11},  // the 3x3, the translation
     .csv_names = "m00 m01 m02 m03 m10 m11 m12 m13 m20 m21 m22 m23 m30 m31 m32 m33", .by_name = nullptr,
     .json_key = "matrix4", .euler_key = nullptr, .layout = Layout::Matrix,
     .json_ways = {}, .json_way_count = 0,
     .from_quaternion = false, .decode = decode_matrix, .encode = encode_matrix},
    {.name = "matrix4:col", .also = {}, .kind = K::Matrix4, .column_major = true,
     .size = 16, .angles = 0, .turns = 0, .translation = 1u << 12 | 1u << 13 | 1u << 14,
     .noise = {0x777, 1u << 12 | 1u << 13 | 1u << 14},
     .csv_names = "m00 m10 m20 m30 m01 m11 m21 m31 m02 m12 m22 m32 m03 m13 m23 m33", .by_name = nullptr,
     .json_key = "matrix4", .euler_key = nullptr, .layout = Layout::Matrix,
     .json_ways = {}, .json_way_count = 0,
     .from_quaternion = false, .decode = decode_matrix, .encode = encode_matrix},
};

}  // namespace

std::span<const FormDescriptor> form_table() { return kTable; }

constinit const std::array<const FormDescriptor*, kFormVariants> kFormRows = [] {
  std::array<const FormDescriptor*, kFormVariants> rows{};
  for (const FormDescriptor& d : kTable) rows[form_variant(d.kind, d.alias, d.scalar_last, d.column_major)] = &d;
  for (auto& row : rows)
    if (!row) row = &kTable[0];  // no Form parse_form makes
  return rows;
}();

}  // namespace rotconv::core
