// Forms: the ways a rotation is written as numbers, and the conversions between numbers and
// rotations (the whole of what `convert` computes, without any I/O).
//
//   quat, quat:wxyz   4   w x y z, scalar first: q = (cos t/2, n sin t/2)
//   quat:xyzw         4   x y z w, scalar last (ROS, scipy, Unity, Eigen's coeffs)
//   euler:SEQ         3   three angles in the order of SEQ (core/euler.hpp)
//   rpy               3   roll pitch yaw about fixed X, Y, Z (ROS REP 103) = euler:xyz
//   ypr               3   yaw pitch roll, intrinsic Z-Y'-X'' (aerospace) = euler:ZYX
//   euler:unity       3   x y z of Unity's Transform.eulerAngles and Quaternion.Euler(x, y, z):
//                         z about z, then x about x, then y about y, about the fixed axes,
//                         R = R_y(y) R_x(x) R_z(z) = euler:zxy with its angles listed x y z
//   euler:unreal      3   roll pitch yaw of Unreal's FRotator, as its editor's X Y Z fields,
//                         Blueprint's Make Rotator and Python's unreal.Rotator(roll, pitch, yaw):
//                         the quaternion of Epic's FRotator::Quaternion() (half angles' s, c)
//                           x = cr sp sy - sr cp cy     y = -cr sp cy - sr cp sy
//                           z = cr cp sy - sr sp cy     w = cr cp cy + sr sp sy
//                         = euler:ZYX of (yaw, -pitch, -roll): in Unreal's left-handed axes
//                         (FRU) yaw follows the left-hand rule, pitch and roll the right-hand
//                         rule (Epic's TRotator docs), so pitch 30 is nose up. Written with
//                         pitch in [-90, 90], roll and yaw in (-180, 180]; it names angles, not
//                         a frame (--in-frame unreal re-expresses the rotation).
//   axisangle         4   axis x y z, then the angle
//   rotvec            3   rotation vector: unit axis times angle
//   matrix, :row      9   3x3 rotation matrix, row-major
//   matrix:col        9   3x3, column-major (OpenGL, GLM, Eigen storage)
//   matrix4, :row    16   4x4 homogeneous matrix [R t; 0 0 0 1], row-major
//   matrix4:col      16   4x4, column-major
//   mrp               3   modified Rodrigues parameters p = n tan(t/4), written with |p| <= 1
//   gibbs             3   Gibbs vector g = n tan(t/2); a half turn has none (core/rodrigues.hpp)
//
// Angles (Euler angles, the axis-angle angle, the rotation vector's length) are in degrees or
// radians as the AngleUnit says; mrp and gibbs hold no angle.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/axis_angle.hpp"
#include "core/euler.hpp"
#include "core/matrix.hpp"
#include "core/noise.hpp"
#include "core/quaternion.hpp"
#include "core/result.hpp"
#include "core/tolerances.hpp"

namespace rotconv::core {

enum class FormKind { Quaternion, Euler, AxisAngle, RotationVector, Matrix, Matrix4, Mrp, Gibbs };
enum class EulerAlias { None, Rpy, Ypr, Unity, Unreal };

// How a group of output numbers is laid out in JSON and pretty output (io/writer.cpp writes
// each layout one way, whatever the form or pseudo-form behind it):
//   Quaternion  {"w","x","y","z"} object          Euler   {"SEQ": [a, b, c]}, sequences merged
//   AxisAngle   {"axis": [..], "angle": a}         Array   [..] (a vector)
//   Matrix      rows of rows                       Scalar  one number
enum class Layout { Quaternion, Euler, AxisAngle, Array, Matrix, Scalar };

struct FormDescriptor;

struct Form {
  FormKind kind = FormKind::Quaternion;
  bool scalar_last = false;   // quat:xyzw
  bool column_major = false;  // matrix:col, matrix4:col
  EulerSequence sequence;     // euler, rpy, ypr, euler:unity, euler:unreal
  EulerAlias alias = EulerAlias::None;

  // Its row of the form table (core/form_table.cpp): everything about the form but its
  // sequence.
  const FormDescriptor& descriptor() const;
  // How many numbers the form takes.
  int size() const;
  // Whether any of its numbers is an angle (so that units matter).
  bool has_angles() const;
  // The canonical spelling: quat, quat:xyzw, euler:ZYX, rpy, matrix:col, ...
  std::string name() const;
  // The CSV column names of its numbers, in the order written: qw qx qy qz, m00 m01 ...,
  // ZYX_1 ZYX_2 ZYX_3, roll pitch yaw, unreal_roll unreal_pitch unreal_yaw, ax ay az angle,
  // rx ry rz.
  std::vector<std::string> column_names() const;
  // Its key under "euler" in JSON (ZYX, xyz, rpy, ypr, unity, unreal); Euler forms only.
  std::string euler_key() const;
  // Euler forms: the sequence's k-th angle (k = 0, 1, 2: first, middle, last) is
  // angle_sign(k) times the form's number angle_number(k). The number k itself, but for
  // euler:unity (x y z for the sequence z x y) and euler:unreal (roll pitch yaw for ZYX's
  // yaw, -pitch, -roll).
  int angle_number(int k) const {
    constexpr int unity[3] = {2, 0, 1}, unreal[3] = {2, 1, 0};
    return alias == EulerAlias::Unity ? unity[k] : alias == EulerAlias::Unreal ? unreal[k] : k;
  }
  int angle_sign(int k) const { return alias == EulerAlias::Unreal && k > 0 ? -1 : 1; }
  // Whether two Euler forms write the same angles in the same places (rpy and euler:xyz do).
  bool same_angles(const Form& o) const {
    if (kind != FormKind::Euler || o.kind != FormKind::Euler || !(sequence == o.sequence)) return false;
    for (int k = 0; k < 3; ++k)
      if (angle_number(k) != o.angle_number(k) || angle_sign(k) != o.angle_sign(k)) return false;
    return true;
  }
  friend bool operator==(const Form&, const Form&) = default;
};

Result<Form> parse_form(std::string_view text);

// Every spelling parse_form accepts (for --list-forms, completions and their tests): each row's,
// in the table's order, then the families' (euler:ZYX, euler:zyx, ...).
std::vector<std::string> form_spellings();
// The forms for help and messages: "quat, quat:xyzw, euler:SEQ, euler:unity, ..., matrix4:col"
// (each kind's own spellings before its aliases: euler:SEQ, euler:unity, euler:unreal, rpy, ypr).
std::string form_list();
// The forms of one kind in the table's order, joined "a, b, c or d" (Euler: "euler:SEQ, rpy,
// ypr, euler:unity or euler:unreal").
std::string form_list(FormKind kind);
// Which forms take their numbers by name (NAME=NUMBER, JSON members), for a message: "quat and
// quat:xyzw take w x y z; rpy, ypr and euler:unreal roll pitch yaw".
std::string named_forms();

// A rotation as both a unit quaternion and a matrix, each computed from the input by its most
// accurate route (so that exact input gives exact matrix entries, and a quaternion need not be
// squared out of a matrix or the other way), plus the translation of a matrix4. It is always
// complete: a part that was not made (InputPolicy says which are needed) is computed from the
// other on first use, so no reader ever sees a stand-in. (The cache makes a const Rotation
// unfit to share between threads: every thread reads its own copy, e.g. compose's --left and
// --right, copied from the Config by each thread's mapper. And has_quaternion()/has_matrix()
// turn true once that part is made: ask them before the first use of q() or m().)
class Rotation {
 public:
  Rotation() = default;  // the identity
  Rotation(const Quaternion& q, const Matrix3& m, const Vec3& t = {0, 0, 0}) : translation(t), q_(q), m_(m) {}
  // Only one part; the other is made on first use.
  static Rotation from_quaternion(const Quaternion& q, const Vec3& t = {0, 0, 0}) {
    Rotation r(q, kIdentity3, t);
    r.has_m_ = false;
    return r;
  }
  static Rotation from_matrix(const Matrix3& m, const Vec3& t = {0, 0, 0}) {
    Rotation r(Quaternion{}, m, t);
    r.has_q_ = false;
    return r;
  }

  const Quaternion& q() const {
    if (!has_q_) {
      q_ = to_quaternion(m_);
      has_q_ = true;
    }
    return q_;
  }
  const Matrix3& m() const {
    if (!has_m_) {
      m_ = to_matrix(q_);
      has_m_ = true;
    }
    return m_;
  }

  // Which parts are made (a transform maps those alone, each exactly).
  bool has_quaternion() const { return has_q_; }
  bool has_matrix() const { return has_m_; }

  // Whether the parts made so far are finite (a part made from a finite one is finite too).
  bool finite() const;

  Vec3 translation{0, 0, 0};

 private:
  mutable Quaternion q_;
  mutable Matrix3 m_ = kIdentity3;
  mutable bool has_q_ = true;
  mutable bool has_m_ = true;
};

struct InputPolicy {
  AngleUnit unit = AngleUnit::Degrees;
  bool strict = false;          // a quaternion (or axis) norm away from 1 is an error
  double tolerance = kDefaultTolerance;
  bool orthonormalize = false;  // replace a matrix by the nearest rotation
  // Which parts of the Rotation the caller will use (see needs()); the others are left to be
  // made on first use, which saves the trigonometry of a route nobody takes.
  bool need_quaternion = true;
  bool need_matrix = true;
};

// The rotation written by `numbers` (form.size() of them). Errors name the offending number
// (Error::number) or the record as a whole.
Result<Rotation> rotation_from_numbers(const Form& form, const double* numbers, const InputPolicy& policy);

// Whether writing these forms reads the rotation's quaternion (quat, axisangle, rotvec) and its
// matrix (matrix, matrix4, Euler angles).
struct Needs {
  bool quaternion = false;
  bool matrix = false;
};
Needs needs(const std::vector<Form>& forms);

struct FormNumbers {
  std::array<double, 16> v{};
  int n = 0;
  bool gimbal_lock = false;  // Euler angles at gimbal lock: third angle set to 0 ...
  bool lock_split = false;   // ... or, with continuity, the first and third split to follow the last
  const char* failure = nullptr;  // the rotation has no numbers in this form (a half turn's Gibbs
                                  // vector): why, and the numbers are not to be written
};

// Writes rotations in a list of forms, optionally with continuity from one record to the next:
// quaternions keep the sign nearest the previous one (and axis-angle and rotation vectors follow
// that quaternion, so their angle runs past pi rather than flipping the axis), Euler angles take
// the equivalent set nearest the previous one. Without continuity the outputs are canonical:
// quaternion w >= 0 (w = 0: first non-zero of x, y, z positive), Euler angles in scipy's
// ranges, axis-angle angle in [0, pi].
//
// With a noise ratio (core/noise.hpp: 10^(1-p) at p digits; 0: none), the canonical rules are
// those of the numbers as written, after zeroing: a quaternion whose w is noise beside its
// largest part is a half turn to the precision written, and takes the sign of w = 0 (the first
// non-zero of x, y, z, its noise zeroed, positive; w itself kept as |w|, so that every form made
// from it is canonical too); a proper Euler set whose middle angle is noise is at gimbal lock.
// The numbers themselves are zeroed by the caller (cli::Emitter), group by group.
class FormMaker {
 public:
  FormMaker(std::vector<Form> forms, AngleUnit unit, bool continuity, double noise = 0);

  const std::vector<Form>& forms() const { return forms_; }
  // out must have forms().size() elements.
  void make(const Rotation& rotation, FormNumbers* out);
  // Whether a record was made before (so the next one is made continuous with it).
  bool has_previous() const { return has_previous_; }

 private:
  std::vector<Form> forms_;
  AngleUnit unit_;
  bool continuity_;
  double noise_;
  bool has_previous_ = false;
  Quaternion previous_q_;
  std::vector<Angles3> previous_euler_;
  std::vector<const FormDescriptor*> rows_;
};

// ---------------------------------------------------------------------------------------------
// The form table (core/form_table.cpp): one FormDescriptor a form, the one place where a form is
// written down. Parsing (parse_form, form_spellings, form_list), the CSV, NAME= and JSON names of
// its numbers, the units rescale of a JSON record's "units", the writers' layout and the
// conversions all read it. A new form is a row there and its decode and encode; nothing else.
//
// A form whose numbers are more than a rotation fits a row as it is: a pose of 7 numbers
// "x y z qw qx qy qz" is size 7, its translation mask 0b0000111 says which numbers are the
// translation (not rotated by a frame change, not rescaled by "units", never wrapped), its angle
// mask 0 (or an Euler pose's three angle bits), its noise groups the translation and the
// rotation's numbers (two masks), its names the seven CSV, NAME= and JSON names,
// its JSON ways the members "position" (an array of 3 at number 0) and "orientation" (4 at 3),
// its decode a Rotation with its translation (as matrix4's is), its encode the numbers of
// Rotation::translation and of the quaternion. (matrix4 is such a form already: its translation
// mask names m03 m13 m23.) Only a new Layout, if a pose is to be written in its own JSON shape,
// would touch the writers.

// One member of a JSON object that holds a form's numbers ({"w": 1, "x": 0, ...}, at a record's
// root or under the form's member, "quat"; {"axis": [..], "angle": a}): its name, the first of
// the form's numbers it holds, and how many (1: a number; more: an array of them).
struct JsonMember {
  const char* name = nullptr;  // nullptr: the form's own key (euler:ZYX's "ZYX", rpy's "rpy")
  int first = 0;
  int count = 1;
};

// One way of writing a form as members of an object (w x y z; roll pitch yaw; "ZYX": [..]).
struct JsonWay {
  std::array<JsonMember, 4> members{};
  int count = 0;
};

// What a form's encode reads beside the rotation.
struct EncodeContext {
  const Rotation* rotation;
  Quaternion q;           // the rotation's quaternion, the sign chosen (canonical or continuous)
  AngleUnit unit;         // of the angles written
  bool unwrap = false;    // continuous with the previous record (continuity, and there is one)
  Angles3* previous;      // the form's own memory of the previous record (Euler: its angles)
  double noise = 0;       // the rounding noise ratio (core/noise.hpp; 0: none)
};

using Decode = Result<Rotation> (*)(const Form& form, const double* numbers, const InputPolicy& policy);
using Encode = void (*)(const Form& form, const EncodeContext& context, FormNumbers& out);

struct FormDescriptor {
  // The form: its canonical spelling (a family's pattern: "euler:SEQ"), its other spellings, and
  // the Form it parses to.
  const char* name;
  std::array<const char*, 2> also;  // nullptr where there are fewer
  FormKind kind;
  bool scalar_last = false;
  bool column_major = false;
  EulerAlias alias = EulerAlias::None;
  EulerSequence sequence = {};  // an Euler form's, but a family's (where the spelling says it)
  // A family of forms (euler:SEQ: 24 of them, one a sequence): parse reads its spellings (and
  // says what is wrong with a near miss), spellings lists them. nullptr for a single form.
  Result<Form> (*parse)(std::string_view text) = nullptr;
  void (*spellings)(std::vector<std::string>& out) = nullptr;
  const char* prefix = nullptr;  // a family's spellings begin so ("euler"), or are it alone

  // Its numbers: how many, and a bit each (bit n: number n) for what they are.
  int size;
  std::uint32_t angles;       // angles: the angle unit applies (--in-units, a JSON record's "units")
  std::uint32_t turns;        // angles that may differ by whole turns and say the same rotation
  std::uint32_t translation;  // a translation (matrix4's last column)
  NoiseGroups noise;          // the groups its rounding noise is zeroed in (core/noise.hpp)
  // Their names, space-separated, in the numbers' order: in a CSV header ("SEQ" stands for a
  // family's sequence: ZYX_1 ZYX_2 ZYX_3), and as NAME=NUMBER (nullptr: not by name).
  const char* csv_names;
  const char* by_name;

  // JSON: its member of a record, the key under it of an Euler form (nullptr: the sequence's
  // name), its layout in JSON and pretty output, and the objects of bare members it may be
  // written as (the first is how a Quaternion or AxisAngle layout writes it).
  const char* json_key;
  const char* euler_key;
  Layout layout;
  std::array<JsonWay, 2> json_ways;
  int json_way_count;

  // The maths: encode reads the quaternion (else the matrix); decode makes the rotation.
  bool from_quaternion;
  Decode decode;
  Encode encode;

  // Whether number n is an angle, a translation, an angle up to whole turns.
  bool angle(int n) const { return (angles >> n & 1u) != 0; }
  bool turn(int n) const { return (turns >> n & 1u) != 0; }
  // The Form it is (a family's: with its default sequence).
  Form form() const;
};

// Every row, in the table's order.
std::span<const FormDescriptor> form_table();

// The words of a space-separated list (a row's names).
std::vector<std::string_view> words(const char* list);

// The row of each Form by its kind and variant (alias, scalar_last, column_major), made from the
// table (form_table.cpp); inline, for Form::size() is asked for several times a record.
constexpr std::size_t form_variant(FormKind kind, EulerAlias alias, bool scalar_last, bool column_major) {
  return ((static_cast<std::size_t>(kind) * (static_cast<std::size_t>(EulerAlias::Unreal) + 1) +
           static_cast<std::size_t>(alias)) * 2 + scalar_last) * 2 + column_major;
}
inline constexpr std::size_t kFormVariants = form_variant(FormKind::Gibbs, EulerAlias::Unreal, true, true) + 1;
extern const std::array<const FormDescriptor*, kFormVariants> kFormRows;

inline const FormDescriptor& Form::descriptor() const {
  return *kFormRows[form_variant(kind, alias, scalar_last, column_major)];
}
inline int Form::size() const { return descriptor().size; }
inline bool Form::has_angles() const { return descriptor().angles != 0; }

}  // namespace rotconv::core
