#include "core/form.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "core/rodrigues.hpp"

namespace rotconv::core {

namespace {

// The forms' traits (FormInfo), in FormKind's order.
constexpr FormInfo kForms[] = {
    {FormKind::Quaternion, "quat", 4, false, true, Layout::Quaternion},
    {FormKind::Euler, "euler", 3, true, false, Layout::Euler},
    {FormKind::AxisAngle, "axisangle", 4, true, true, Layout::AxisAngle},
    {FormKind::RotationVector, "rotvec", 3, true, true, Layout::Array},
    {FormKind::Matrix, "matrix", 9, false, false, Layout::Matrix},
    {FormKind::Matrix4, "matrix4", 16, false, false, Layout::Matrix},
    {FormKind::Mrp, "mrp", 3, false, true, Layout::Array},
    {FormKind::Gibbs, "gibbs", 3, false, true, Layout::Array},
};

}  // namespace

const FormInfo& info(FormKind kind) {
  static_assert(sizeof kForms / sizeof kForms[0] == static_cast<std::size_t>(FormKind::Gibbs) + 1);
  return kForms[static_cast<std::size_t>(kind)];
}

int Form::size() const { return info(kind).size; }

bool Form::has_angles() const { return info(kind).angles; }

std::string Form::euler_key() const {
  if (alias == EulerAlias::Rpy) return "rpy";
  if (alias == EulerAlias::Ypr) return "ypr";
  if (alias == EulerAlias::Unity) return "unity";
  if (alias == EulerAlias::Unreal) return "unreal";
  return sequence.name();
}

std::vector<std::string> Form::column_names() const {
  switch (kind) {
    case FormKind::Quaternion:
      if (scalar_last) return {"qx", "qy", "qz", "qw"};
      return {"qw", "qx", "qy", "qz"};
    case FormKind::Euler:
      if (alias == EulerAlias::Rpy) return {"roll", "pitch", "yaw"};
      if (alias == EulerAlias::Ypr) return {"yaw", "pitch", "roll"};
      if (alias == EulerAlias::Unity) return {"x", "y", "z"};
      // Not roll pitch yaw: next to rpy's in one header they would name other angles.
      if (alias == EulerAlias::Unreal) return {"unreal_roll", "unreal_pitch", "unreal_yaw"};
      return {sequence.name() + "_1", sequence.name() + "_2", sequence.name() + "_3"};
    case FormKind::AxisAngle: return {"ax", "ay", "az", "angle"};
    case FormKind::RotationVector: return {"rx", "ry", "rz"};
    case FormKind::Mrp: return {"p1", "p2", "p3"};
    case FormKind::Gibbs: return {"g1", "g2", "g3"};
    case FormKind::Matrix:
    case FormKind::Matrix4: {
      const int n = kind == FormKind::Matrix ? 3 : 4;
      std::vector<std::string> names;
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          const int row = column_major ? b : a, col = column_major ? a : b;
          const char name[] = {'m', static_cast<char>('0' + row), static_cast<char>('0' + col)};
          names.emplace_back(name, 3);
        }
      return names;
    }
  }
  return {};
}

std::string Form::name() const {
  switch (kind) {
    case FormKind::Quaternion: return scalar_last ? "quat:xyzw" : "quat";
    case FormKind::Euler:
      if (alias == EulerAlias::Rpy) return "rpy";
      if (alias == EulerAlias::Ypr) return "ypr";
      if (alias == EulerAlias::Unity) return "euler:unity";
      if (alias == EulerAlias::Unreal) return "euler:unreal";
      return "euler:" + sequence.name();
    case FormKind::AxisAngle: return "axisangle";
    case FormKind::RotationVector: return "rotvec";
    case FormKind::Mrp: return "mrp";
    case FormKind::Gibbs: return "gibbs";
    case FormKind::Matrix: return column_major ? "matrix:col" : "matrix";
    case FormKind::Matrix4: return column_major ? "matrix4:col" : "matrix4";
  }
  return {};
}

namespace {

const char* const kFormList =
    "quat, quat:xyzw, euler:SEQ, euler:unity, euler:unreal, rpy, ypr, axisangle, rotvec, mrp, gibbs, matrix, "
    "matrix:col, matrix4, matrix4:col";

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

std::string fmt_number(double v) {
  return fmt_number(v, [](double) { return true; });
}

// v, shown so that |shown - target| > tolerance exactly when |v - target| > tolerance.
std::string fmt_off(double v, double target, double tolerance) {
  const bool off = std::fabs(v - target) > tolerance;
  return fmt_number(v, [&](double shown) { return (std::fabs(shown - target) > tolerance) == off; });
}

}  // namespace

Result<Form> parse_form(std::string_view text) {
  Form f;
  if (text == "quat" || text == "quat:wxyz") return f;
  if (text == "quat:xyzw") {
    f.scalar_last = true;
    return f;
  }
  if (text == "axisangle") {
    f.kind = FormKind::AxisAngle;
    return f;
  }
  if (text == "rotvec") {
    f.kind = FormKind::RotationVector;
    return f;
  }
  if (text == "mrp" || text == "gibbs") {
    f.kind = text == "mrp" ? FormKind::Mrp : FormKind::Gibbs;
    return f;
  }
  if (text == "matrix" || text == "matrix:row" || text == "matrix:col") {
    f.kind = FormKind::Matrix;
    f.column_major = text == "matrix:col";
    return f;
  }
  if (text == "matrix4" || text == "matrix4:row" || text == "matrix4:col") {
    f.kind = FormKind::Matrix4;
    f.column_major = text == "matrix4:col";
    return f;
  }
  if (text == "rpy" || text == "ypr") {
    f.kind = FormKind::Euler;
    f.alias = text == "rpy" ? EulerAlias::Rpy : EulerAlias::Ypr;
    f.sequence = text == "rpy" ? EulerSequence{{0, 1, 2}, false} : EulerSequence{{2, 1, 0}, true};
    return f;
  }
  if (text == "euler:unity") {
    f.kind = FormKind::Euler;
    f.alias = EulerAlias::Unity;
    f.sequence = EulerSequence{{2, 0, 1}, false};
    return f;
  }
  if (text == "euler:unreal") {
    f.kind = FormKind::Euler;
    f.alias = EulerAlias::Unreal;
    f.sequence = EulerSequence{{2, 1, 0}, true};
    return f;
  }
  for (const char* engine : {"euler:unity", "euler:unreal"}) {  // euler:Unreal: not an axis sequence
    const std::string_view e = engine;
    bool same = text.size() == e.size();
    for (std::size_t i = 0; same && i < e.size(); ++i)
      same = text[i] == e[i] || (text[i] >= 'A' && text[i] <= 'Z' && text[i] - 'A' + 'a' == e[i]);
    if (same) return Error{"unknown form '" + std::string(text) + "' (the engines' Euler forms are written " + engine + ")"};
  }
  if (text == "euler") return Error{"'euler' needs an axis sequence, like euler:ZYX (intrinsic) or euler:xyz (extrinsic)"};
  if (text.starts_with("euler:")) {
    auto seq = parse_euler_sequence(text.substr(6));
    if (!seq) return Error{seq.error().message};
    f.kind = FormKind::Euler;
    f.sequence = *seq;
    return f;
  }
  return Error{"unknown form '" + std::string(text) + "' (forms: " + kFormList + ")"};
}

std::vector<std::string> form_spellings() {
  std::vector<std::string> v = {"quat", "quat:wxyz", "quat:xyzw", "rpy", "ypr", "euler:unity", "euler:unreal",
                                "axisangle", "rotvec", "mrp", "gibbs", "matrix", "matrix:row", "matrix:col",
                                "matrix4", "matrix4:row", "matrix4:col"};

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
  return v;
}

namespace {

Result<Rotation> from_quaternion(const double* v, bool scalar_last, const InputPolicy& policy) {
  const Quaternion raw = scalar_last ? Quaternion{v[3], v[0], v[1], v[2]} : Quaternion{v[0], v[1], v[2], v[3]};
  const auto q = normalized(raw);
  if (!q) return Error{"a zero quaternion is not a rotation"};
  if (policy.strict) {
    const double n = norm(raw);
    if (std::fabs(n - 1) > policy.tolerance)
      return Error{"quaternion norm is " + fmt_off(n, 1, policy.tolerance) + ", not 1 (--strict, tolerance " +
                   fmt_number(policy.tolerance) + ")"};
  }
  return policy.need_matrix ? Rotation(*q, to_matrix(*q)) : Rotation::from_quaternion(*q);
}

Result<Rotation> from_matrix(const Matrix3& m, const InputPolicy& policy) {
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
    return Error{"not a rotation: the determinant is " + (det < 0 ? fmt_number(det) : std::string("negative")) +
                 " (a reflection)"};
  }
  Matrix3 r = m;
  if (policy.orthonormalize) {
    const auto nearest = nearest_rotation(m);
    if (!nearest) return Error{"the matrix is singular: there is no nearest rotation"};
    r = *nearest;
  } else {
    const double err = orthonormality_error(m);
    if (err > policy.tolerance)
      return Error{"not a rotation matrix: max |R^T R - I| is " + fmt_off(err, 0, policy.tolerance) + ", above the tolerance " +
                   fmt_number(policy.tolerance) + " (--orthonormalize uses the nearest rotation)"};
  }
  return policy.need_quaternion ? Rotation(to_quaternion(r), r) : Rotation::from_matrix(r);
}

}  // namespace

Result<Rotation> rotation_from_numbers(const Form& form, const double* v, const InputPolicy& policy) {
  for (int n = 0; n < form.size(); ++n)
    if (!std::isfinite(v[n])) return Error{"expected a finite number", n};
  const AngleUnit unit = policy.unit;
  Result<Rotation> r = Rotation{};
  switch (form.kind) {
    case FormKind::Quaternion:
      r = from_quaternion(v, form.scalar_last, policy);
      break;
    case FormKind::Euler: {
      const Angles3 a = {form.angle_sign(0) * v[form.angle_number(0)], form.angle_sign(1) * v[form.angle_number(1)],
                         form.angle_sign(2) * v[form.angle_number(2)]};
      if (!policy.need_matrix)
        r = Rotation::from_quaternion(quaternion_from_euler(form.sequence, a, unit));
      else if (!policy.need_quaternion)
        r = Rotation::from_matrix(matrix_from_euler(form.sequence, a, unit));
      else
        r = Rotation(quaternion_from_euler(form.sequence, a, unit), matrix_from_euler(form.sequence, a, unit));
      break;
    }
    case FormKind::AxisAngle: {
      const Vec3 axis = {v[0], v[1], v[2]};
      const double length = norm(axis);
      if (length == 0 && v[3] != 0) return Error{"the axis is zero but the angle is not"};
      if (policy.strict && std::fabs(length - 1) > policy.tolerance)
        return Error{"axis length is " + fmt_off(length, 1, policy.tolerance) + ", not 1 (--strict, tolerance " +
                     fmt_number(policy.tolerance) + ")"};
      // The matrix from the quaternion: as accurate as Rodrigues' formula, and exact in more of
      // the symmetric cases (120 degrees about (1, 1, 1)).
      r = Rotation::from_quaternion(*quaternion_from_axis_angle(axis, v[3], unit));
      break;
    }
    case FormKind::RotationVector: {
      const Vec3 rv = {v[0], v[1], v[2]};
      r = Rotation::from_quaternion(quaternion_from_rotation_vector(rv, unit));
      break;
    }
    case FormKind::Mrp:
      r = Rotation::from_quaternion(quaternion_from_mrp({v[0], v[1], v[2]}));
      break;
    case FormKind::Gibbs:
      r = Rotation::from_quaternion(quaternion_from_gibbs({v[0], v[1], v[2]}));
      break;
    case FormKind::Matrix:
    case FormKind::Matrix4: {
      const int n = form.kind == FormKind::Matrix ? 3 : 4;
      auto at = [&](int row, int col) { return form.column_major ? v[col * n + row] : v[row * n + col]; };
      if (n == 4) {
        const double last[4] = {at(3, 0), at(3, 1), at(3, 2), at(3, 3)};
        if (std::fabs(last[0]) > policy.tolerance || std::fabs(last[1]) > policy.tolerance ||
            std::fabs(last[2]) > policy.tolerance || std::fabs(last[3] - 1) > policy.tolerance)
          return Error{"the last row of a matrix4 must be 0 0 0 1, found " + fmt_off(last[0], 0, policy.tolerance) +
                       " " + fmt_off(last[1], 0, policy.tolerance) + " " + fmt_off(last[2], 0, policy.tolerance) + " " +
                       fmt_off(last[3], 1, policy.tolerance)};
      }
      const Matrix3 m = {{{at(0, 0), at(0, 1), at(0, 2)}, {at(1, 0), at(1, 1), at(1, 2)}, {at(2, 0), at(2, 1), at(2, 2)}}};
      r = from_matrix(m, policy);
      if (r && n == 4) r->translation = {at(0, 3), at(1, 3), at(2, 3)};
      break;
    }
  }
  if (!r) return r;
  // Finite numbers can still overflow on the way (a rotation vector of length 1e308 * sqrt 3).
  if (!r->finite()) return Error{"the numbers are too large to make a rotation"};
  return r;
}

bool Rotation::finite() const {
  bool ok = true;
  if (has_q_) ok = std::isfinite(q_.w) && std::isfinite(q_.x) && std::isfinite(q_.y) && std::isfinite(q_.z);
  if (has_m_)
    for (const auto& row : m_)
      for (double x : row) ok = ok && std::isfinite(x);
  return ok;
}

Needs needs(const std::vector<Form>& forms) {
  Needs n;
  for (const Form& f : forms) {
    const bool q = info(f.kind).from_quaternion;
    n.quaternion = n.quaternion || q;
    n.matrix = n.matrix || !q;
  }
  return n;
}

FormMaker::FormMaker(std::vector<Form> forms, AngleUnit unit, bool continuity)
    : forms_(std::move(forms)), unit_(unit), continuity_(continuity), previous_euler_(forms_.size()) {}

void FormMaker::make(const Rotation& rotation, FormNumbers* out) {
  Quaternion q = canonical(rotation.q());
  if (continuity_ && has_previous_ && dot(q, previous_q_) < 0) q = -q;
  const double angle_scale = unit_ == AngleUnit::Degrees ? kDegreesPerRadian : 1.0;
  for (std::size_t f = 0; f < forms_.size(); ++f) {
    const Form& form = forms_[f];
    FormNumbers& o = out[f];
    o.n = form.size();
    o.gimbal_lock = false;
    o.lock_split = false;
    o.failure = nullptr;
    double* v = o.v.data();
    switch (form.kind) {
      case FormKind::Quaternion:
        if (form.scalar_last) {
          v[0] = q.x; v[1] = q.y; v[2] = q.z; v[3] = q.w;
        } else {
          v[0] = q.w; v[1] = q.x; v[2] = q.y; v[3] = q.z;
        }
        break;
      case FormKind::Euler: {
        const EulerAngles e = euler_from_matrix(form.sequence, rotation.m());
        Angles3 a = {from_radians(e.angles[0], unit_), from_radians(e.angles[1], unit_),
                     from_radians(e.angles[2], unit_)};
        const bool unwrap = continuity_ && has_previous_;
        if (unwrap) a = unwrap_euler(form.sequence, a, e, previous_euler_[f], unit_);
        previous_euler_[f] = a;
        for (int k = 0; k < 3; ++k) {
          double x = a[static_cast<std::size_t>(k)];
          if (form.angle_sign(k) < 0) {
            // Negated, (-pi, pi] becomes [-pi, pi): a half turn is written +pi again, and 0 not -0.
            const double half = from_radians(std::numbers::pi, unit_);
            x = x == 0 ? 0.0 : (!unwrap && x == half) ? half : -x;
          }
          v[form.angle_number(k)] = x;
        }
        o.gimbal_lock = e.gimbal_lock;
        o.lock_split = e.gimbal_lock && unwrap;
        break;
      }
      case FormKind::AxisAngle: {
        const AxisAngle aa = to_axis_angle(q);
        v[0] = aa.axis[0]; v[1] = aa.axis[1]; v[2] = aa.axis[2];
        v[3] = aa.angle * angle_scale;
        break;
      }
      case FormKind::RotationVector: {
        const Vec3 r = to_rotation_vector(q);
        v[0] = r[0] * angle_scale; v[1] = r[1] * angle_scale; v[2] = r[2] * angle_scale;
        break;
      }
      case FormKind::Mrp: {
        const Vec3 p = to_mrp(q);
        v[0] = p[0]; v[1] = p[1]; v[2] = p[2];
        break;
      }
      case FormKind::Gibbs: {
        const auto g = to_gibbs(q);
        if (!g) {
          o.failure = q.w == 0 ? "a half turn (180 degrees) has no Gibbs vector: g = n tan(angle/2) is infinite"
                               : "so near a half turn that its Gibbs vector g = n tan(angle/2) is beyond the doubles";
          v[0] = v[1] = v[2] = 0;
          break;
        }
        v[0] = (*g)[0]; v[1] = (*g)[1]; v[2] = (*g)[2];
        break;
      }
      case FormKind::Matrix:
      case FormKind::Matrix4: {
        const int n = form.kind == FormKind::Matrix ? 3 : 4;
        auto put = [&](int row, int col, double x) { v[form.column_major ? col * n + row : row * n + col] = x; };
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) put(i, j, rotation.m()[i][j]);
        if (n == 4) {
          for (int i = 0; i < 3; ++i) put(i, 3, rotation.translation[i]);
          put(3, 0, 0); put(3, 1, 0); put(3, 2, 0); put(3, 3, 1);
        }
        break;
      }
    }
  }
  previous_q_ = q;
  has_previous_ = true;
}

}  // namespace rotconv::core
