#include "core/frame.hpp"

#include <cmath>
#include <initializer_list>
#include <optional>

namespace rotconv::core {
namespace {

constexpr NamedFrame kNamedFrames[] = {
    {"flu", "FLU", "FLU"},    {"enu", "ENU", "ENU"},       {"ned", "NED", "NED"},   {"frd", "FRD", "FRD"},
    {"opencv", "RDF", "RDF"}, {"opengl", "RUB", "RUB"},    {"gltf", "LUF", "LUF"},  {"unity", "RUF", "RUF"},
    {"unreal", "FRU", "FRU"}, {"ros", "ENU", "FLU"},       {"px4", "NED", "FRD"},
};

constexpr const char* kHowToWrite =
    " (a frame is three letters saying where +x, +y, +z point, one of each pair F/B, L/R, U/D"
    " (forward/back, left/right, up/down) in any order, E/W/N/S for R/L/F/B, like FLU or NED;"
    " or a name: flu, enu, ned, frd, opencv, opengl, gltf, unity, unreal; or a system's world/body"
    " pair: ros (enu/flu), px4 (ned/frd))";

// Directions as signed axes of the reference frame FLU: (axis, sign).
constexpr int axis_of(Direction d) { return static_cast<int>(d) / 2; }
constexpr int sign_of(Direction d) { return static_cast<int>(d) % 2 == 0 ? 1 : -1; }

char upper(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }

std::optional<Direction> direction_of_letter(char c) {
  switch (upper(c)) {
    case 'F': case 'N': return Direction::Forward;
    case 'B': case 'S': return Direction::Back;
    case 'L': case 'W': return Direction::Left;
    case 'R': case 'E': return Direction::Right;
    case 'U': return Direction::Up;
    case 'D': return Direction::Down;
    default: return std::nullopt;
  }
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (upper(a[i]) != upper(b[i])) return false;
  return true;
}

// The pieces joined (appending, which also keeps g++ 12's -Wrestrict false alarm on chains of
// std::string + away).
std::string join(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (std::string_view p : parts) s += p;
  return s;
}

Error frame_error(std::string_view text, std::string_view what) {
  return Error{ErrorKind::Syntax, join({"'", text, "' is not a frame: ", what, kHowToWrite})};
}

// The reference frame's matrix of a frame: column i is where its axis i points in FLU, so
// v_FLU = A v_frame; as a signed permutation, row axis_of(axes[i]) takes component i.
SignedPermutation to_reference(const Frame& f) {
  SignedPermutation a;
  for (int i = 0; i < 3; ++i) {
    a.from[axis_of(f.axes[i])] = i;
    a.sign[axis_of(f.axes[i])] = sign_of(f.axes[i]);
  }
  return a;
}

// The quaternion of a proper signed permutation C, as an integer quaternion a and the number
// of its non-zero components (c = a / sqrt(terms)). From trace t = 1 + 2 cos(theta):
//   t = 3   identity
//   t = 1   quarter turn: w = 1/sqrt 2, v_i = (C_kj - C_jk) / (4 w), the differences +-2
//   t = 0   third of a turn: w = 1/2, v_i = (C_kj - C_jk) / (4 w), the differences +-1
//   t = -1  half turn about n: n n^T = (C + I) / 2, an axis (C_ii = 1) or a face diagonal.
void junction_quaternion(const Matrix3& c, std::array<int, 4>* a, int* terms) {
  auto at = [&](int i, int j) { return static_cast<int>(c[i][j]); };
  const int t = at(0, 0) + at(1, 1) + at(2, 2);
  if (t == 3) {
    *a = {1, 0, 0, 0};
    *terms = 1;
  } else if (t >= 0) {
    const int div = t == 1 ? 2 : 1;
    *a = {1, (at(2, 1) - at(1, 2)) / div, (at(0, 2) - at(2, 0)) / div, (at(1, 0) - at(0, 1)) / div};
    *terms = t == 1 ? 2 : 4;
  } else {
    *a = {0, 0, 0, 0};
    int axis = -1;
    for (int i = 0; i < 3; ++i)
      if (at(i, i) == 1) axis = i;
    if (axis >= 0) {
      (*a)[1 + axis] = 1;
      *terms = 1;
    } else {
      // The one diagonal entry -1 is the axis the diagonal is perpendicular to; the other two
      // components are 1/sqrt 2 and C_kj / sqrt 2 (their product is C_jk / 2).
      int j = -1, k = -1;
      for (int i = 0; i < 3; ++i)
        if (at(i, i) != -1) (j < 0 ? j : k) = i;
      (*a)[1 + j] = 1;
      (*a)[1 + k] = at(k, j);
      *terms = 2;
    }
  }
}

// s = hi + lo exactly (Knuth's TwoSum; no assumption on the magnitudes).
void two_sum(double a, double b, double* hi, double* lo) {
  const double s = a + b;
  const double bb = s - a;
  *hi = s;
  *lo = (a - (s - bb)) + (b - bb);
}

// 1/sqrt 2 as a double-double: kInvSqrt2Hi + kInvSqrt2Lo equals it to 1e-33.
constexpr double kInvSqrt2Hi = 0x1.6a09e667f3bcdp-1;
constexpr double kInvSqrt2Lo = -0x1.bdd3413b26456p-55;

// The four signed terms of one component of q * a (a integer), summed error-free (Sum2 of
// Ogita, Rump and Oishi, "Accurate sum and dot product", SIAM J. Sci. Comput. 26(6), 2005) and
// scaled by 1/sqrt(terms): within one rounding of the exact value.
double combine(double t0, double t1, double t2, double t3, int terms) {
  double s = t0, err = 0, e = 0;
  two_sum(s, t1, &s, &e);
  err += e;
  two_sum(s, t2, &s, &e);
  err += e;
  two_sum(s, t3, &s, &e);
  err += e;
  if (terms == 1) return s + err;  // one non-zero term: s is it, err is 0
  if (terms == 4) return (s + err) * 0.5;
  // (s + err) / sqrt 2 with the constant in two parts; err * lo is below 1e-32 of the result.
  return std::fma(s, kInvSqrt2Hi, std::fma(s, kInvSqrt2Lo, err * kInvSqrt2Hi));
}

}  // namespace

bool Frame::right_handed() const { return to_reference(*this).determinant() > 0; }

std::string Frame::letters() const {
  static constexpr char kLetters[] = {'F', 'B', 'L', 'R', 'U', 'D'};
  std::string s;
  for (Direction d : axes) s += kLetters[static_cast<int>(d)];
  return s;
}

int SignedPermutation::determinant() const {
  // The permutation's sign from its ascending pairs: 3 for the identity, 1 for a 3-cycle
  // (even), 2 or 0 for a transposition (odd).
  const int ascending = (from[0] < from[1]) + (from[0] < from[2]) + (from[1] < from[2]);
  const int perm = ascending % 2 == 1 ? 1 : -1;
  return perm * sign[0] * sign[1] * sign[2];
}

Matrix3 SignedPermutation::matrix() const {
  Matrix3 m{};
  for (int i = 0; i < 3; ++i) m[i][from[i]] = sign[i];
  return m;
}

Vec3 SignedPermutation::operator*(const Vec3& v) const {
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = sign[i] > 0 ? v[from[i]] : -v[from[i]];
  return r;
}

SignedPermutation transpose(const SignedPermutation& m) {
  SignedPermutation t;
  for (int i = 0; i < 3; ++i) {
    t.from[m.from[i]] = i;
    t.sign[m.from[i]] = m.sign[i];
  }
  return t;
}

SignedPermutation operator*(const SignedPermutation& a, const SignedPermutation& b) {
  // (a b v)_i = a.sign[i] (b v)[a.from[i]] = a.sign[i] b.sign[a.from[i]] v[b.from[a.from[i]]].
  SignedPermutation p;
  for (int i = 0; i < 3; ++i) {
    p.from[i] = b.from[a.from[i]];
    p.sign[i] = a.sign[i] * b.sign[a.from[i]];
  }
  return p;
}

SignedPermutation axis_map(const Frame& from, const Frame& to) {
  // v_to = A_to^T A_from v_from, with A the frames' matrices in the reference FLU.
  return transpose(to_reference(to)) * to_reference(from);
}

std::span<const NamedFrame> named_frames() { return kNamedFrames; }

Result<Frame> parse_frame(std::string_view text, FrameHalf half) {
  for (const NamedFrame& n : kNamedFrames)
    if (equal_ignoring_case(text, n.name)) {
      text = half == FrameHalf::World ? n.world : n.body;  // valid letters: the loop below accepts them
      break;
    }
  if (text.empty()) return Error{ErrorKind::Syntax, join({"an empty frame", kHowToWrite})};
  for (char c : text)
    if (!direction_of_letter(c)) {
      // Not letters at all: most likely a mistyped name.
      if (text.size() != 3) return Error{ErrorKind::Syntax, join({"unknown frame '", text, "'", kHowToWrite})};
      return frame_error(text, join({"'", std::string_view(&c, 1), "' is not one of F B L R U D (or E W N S)"}));
    }
  if (text.size() != 3)
    return frame_error(text, join({std::to_string(text.size()), text.size() == 1 ? " letter" : " letters", ", not 3"}));
  Frame f;
  for (std::size_t i = 0; i < 3; ++i) {
    f.axes[i] = *direction_of_letter(text[i]);
    for (std::size_t j = 0; j < i; ++j)
      if (axis_of(f.axes[i]) == axis_of(f.axes[j])) {
        const std::string_view a = text.substr(j, 1), b = text.substr(i, 1);
        return frame_error(text, upper(text[i]) == upper(text[j]) ? join({"'", b, "' is repeated"})
                                                                  : join({"'", a, "' and '", b, "' are on the same axis"}));
      }
  }
  return f;
}

Result<FrameSpec> parse_frame_spec(std::string_view text) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) {
    auto w = parse_frame(text, FrameHalf::World);
    if (!w) return w.error();
    return FrameSpec{*w, *parse_frame(text, FrameHalf::Body)};  // valid as a world frame: valid as a body
  }
  const std::string_view world = text.substr(0, slash), body = text.substr(slash + 1);
  if (body.find('/') != std::string_view::npos)
    return Error{ErrorKind::Syntax, join({"'", text, "' has more than one '/': expected FRAME or FRAME/BODY"})};
  if (world.empty() || body.empty())
    return Error{ErrorKind::Syntax, join({"'", text, "' lacks the ", world.empty() ? "world" : "body", " frame: expected FRAME or FRAME/BODY"})};
  auto w = parse_frame(world, FrameHalf::World);
  if (!w) return w.error();
  auto b = parse_frame(body, FrameHalf::Body);
  if (!b) return b.error();
  return FrameSpec{*w, *b};
}

Result<FrameChange> FrameChange::make(const SignedPermutation& world, const SignedPermutation& body) {
  const int dw = world.determinant(), db = body.determinant();
  if (dw != db)
    return Error{ErrorKind::Invalid, join({"the ", dw < 0 ? "world" : "body", " frames change hand and the ", dw < 0 ? "body" : "world",
                       " frames do not (det M_w = ", dw < 0 ? "-1" : "+1", ", det M_b = ", db < 0 ? "-1" : "+1",
                       "): M_w R M_b^T would be a reflection, not a rotation"})};
  FrameChange c;
  c.world_ = world;
  c.body_ = body;
  junction_quaternion((world * transpose(body)).matrix(), &c.junction_, &c.junction_terms_);
  return c;
}

Result<FrameChange> frame_change(const FrameSpec& in, const FrameSpec& out) {
  return FrameChange::make(axis_map(in.world, out.world), axis_map(in.body, out.body));
}

FrameChange FrameChange::for_role(Role role) const {
  auto pair = [](const SignedPermutation& left, const SignedPermutation& right) {
    // det L = det R' always: the role pairs are (M_w, M_b), which make() checked, or one map twice.
    return *make(left, right);
  };
  switch (role) {
    case Role::Orientation: return *this;
    case Role::BodyRelative: return pair(body_, body_);
    case Role::WorldRelative: return pair(world_, world_);
    case Role::InverseOrientation: return pair(body_, world_);
    case Role::BodyVector: return pair(body_, body_);
    case Role::WorldVector: return pair(world_, world_);
  }
  return *this;
}

Quaternion FrameChange::apply(const Quaternion& q) const {
  // q1 = (w, d M_w v): M_w R M_w^T, exact.
  const Vec3 mv = world_ * q.vec();
  const bool flip = world_.determinant() < 0;
  const Quaternion p{q.w, flip ? -mv[0] : mv[0], flip ? -mv[1] : mv[1], flip ? -mv[2] : mv[2]};
  if (junction_terms_ == 1 && junction_[0] == 1) return p;
  // p * c with c = a / sqrt(terms); the products by a's 0 and +-1 are exact.
  const double a0 = junction_[0], a1 = junction_[1], a2 = junction_[2], a3 = junction_[3];
  const int n = junction_terms_;
  return {combine(p.w * a0, -p.x * a1, -p.y * a2, -p.z * a3, n),
          combine(p.w * a1, p.x * a0, p.y * a3, -p.z * a2, n),
          combine(p.w * a2, -p.x * a3, p.y * a0, p.z * a1, n),
          combine(p.w * a3, p.x * a2, -p.y * a1, p.z * a0, n)};
}

Matrix3 FrameChange::apply(const Matrix3& m) const {
  // (M_w R M_b^T)_ij = sw_i sb_j R[fw_i][fb_j].
  Matrix3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double e = m[world_.from[i]][body_.from[j]];
      r[i][j] = world_.sign[i] * body_.sign[j] > 0 ? e : -e;
    }
  return r;
}

Rates FrameChange::apply_to_rates(const Rates& r) const {
  // det(M) M a, exact: M only permutes and negates.
  auto pseudo = [](const SignedPermutation& m, const Vec3& a) {
    const Vec3 v = m * a;
    return m.determinant() > 0 ? v : Vec3{-v[0], -v[1], -v[2]};
  };
  return {pseudo(world_, r.velocity), pseudo(body_, r.body_velocity), pseudo(world_, r.acceleration),
          pseudo(body_, r.body_acceleration)};
}

}  // namespace rotconv::core
