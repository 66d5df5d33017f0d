#include "core/identify.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "core/axis_angle.hpp"
#include "core/matrix.hpp"
#include "core/random.hpp"

namespace rotconv::core {

namespace {

constexpr std::array<std::array<int, 3>, 6> kOrders = {
    {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

std::array<Frame, 48> make_frames() {
  std::array<Frame, 48> all;
  std::size_t n = 0;
  constexpr std::array<std::array<int, 3>, 6> perms = kOrders;
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      Frame f;
      for (int i = 0; i < 3; ++i) f.axes[i] = static_cast<Direction>(2 * p[i] + ((signs >> i) & 1));
      all[n++] = f;
    }
  // FLU (the first made) stays first; right-handed frames before left-handed ones.
  std::stable_partition(all.begin(), all.end(), [](const Frame& f) { return f.right_handed(); });
  return all;
}

const std::array<Frame, 48>& frames_table() {
  static const std::array<Frame, 48> frames = make_frames();
  return frames;
}

// The change each frame applies: --in-frame T --out-frame FLU.
const std::array<FrameChange, 48>& changes_table() {
  static const std::array<FrameChange, 48> changes = [] {
    std::array<FrameChange, 48> c;
    const Frame flu;
    for (std::size_t i = 0; i < 48; ++i) {
      const SignedPermutation m = axis_map(frames_table()[i], flu);
      c[i] = *FrameChange::make(m, m);
    }
    return c;
  }();
  return changes;
}

// The readings of the family without a frame change.
std::vector<Reading> plain_readings(Family f) {
  std::vector<Reading> out;
  const AngleUnit units[2] = {AngleUnit::Degrees, AngleUnit::Radians};
  Reading r;
  r.family = f;
  for (bool inverse : {false, true}) {
    r.inverse = inverse;
    switch (f) {
      case Family::Euler:
        for (bool intrinsic : {true, false})
          for (const char* name : kAxisSequences) {
            r.sequence = *parse_euler_sequence(name);
            r.sequence.intrinsic = intrinsic;
            for (int o = 0; o < 6; ++o) {
              r.order = kOrders[static_cast<std::size_t>(o)];
              r.order_index = o;
              for (AngleUnit u : units) {
                r.unit = u;
                out.push_back(r);
              }
            }
          }
        break;
      case Family::Quaternion:
        for (bool last : {false, true}) {
          r.scalar_last = last;
          out.push_back(r);
        }
        break;
      case Family::AxisAngle:
        for (bool first : {false, true})
          for (AngleUnit u : units) {
            r.angle_first = first;
            r.unit = u;
            out.push_back(r);
          }
        break;
      case Family::RotationVector:
        for (AngleUnit u : units) {
          r.unit = u;
          out.push_back(r);
        }
        break;
      case Family::Matrix:
        // Column-major is the transpose: the inverse. No other inverse is listed.
        if (!inverse)
          for (bool col : {false, true}) {
            r.column_major = col;
            out.push_back(r);
          }
        break;
    }
  }
  return out;
}

// The quaternion with the sign that makes its largest component positive (a choice that is
// stable for generic probes, unlike w >= 0 near w = 0).
Quaternion signed_for_comparison(Quaternion q) {
  const double n = norm(q);
  q = {q.w / n, q.x / n, q.y / n, q.z / n};
  const double c[4] = {q.w, q.x, q.y, q.z};
  std::size_t big = 0;
  for (std::size_t k = 1; k < 4; ++k)
    if (std::abs(c[k]) > std::abs(c[big])) big = k;
  return c[big] < 0 ? -q : q;
}

// The probe numbers of the family: kIdentifyProbes records of its size, from a fixed seed.
std::vector<std::array<double, 9>> probes(Family f) {
  Xoshiro256StarStar g(0x1de7'1f1e'5eed'0001ULL);
  // Spreads in both units' typical ranges: small angles in degrees (where readings differ at
  // second order only) and many turns in radians are both present.
  constexpr double kSpread[kIdentifyProbes] = {3, 170, 2, 120};
  std::vector<std::array<double, 9>> out;
  for (int p = 0; p < kIdentifyProbes; ++p) {
    std::array<double, 9> x{};
    if (f == Family::Matrix) {
      const Matrix3 m = to_matrix(random_rotation(g));
      for (int i = 0; i < 9; ++i) x[static_cast<std::size_t>(i)] = m[i / 3][i % 3];
    } else {
      for (double& v : x) v = (2 * g.next_double() - 1) * kSpread[p];
    }
    out.push_back(x);
  }
  return out;
}

// The place of the sequence's axes among kAxisSequences (xyz first).
int sequence_index(const EulerSequence& s) {
  for (int i = 0; i < 12; ++i) {
    const char* n = kAxisSequences[i];
    if (n[0] - 'x' == s.axes[0] && n[1] - 'x' == s.axes[1] && n[2] - 'x' == s.axes[2]) return i;
  }
  return 12;
}

// A change of axes spelt by a frame's name (--in-frame unity) reads better than one spelt by
// letters (BLD), whichever hand either has.
auto spelling_key(const Reading& r) {
  const bool framed = r.frame != 0;
  const bool unnamed = identify_frame_name(r.frame) == nullptr;
  const bool left = !identify_frames()[static_cast<std::size_t>(r.frame)].right_handed();
  return std::tuple(r.inverse, framed, unnamed, left, r.unit == AngleUnit::Radians, r.order_index, !r.sequence.intrinsic,
                    r.frame, sequence_index(r.sequence), r.scalar_last, r.angle_first, r.column_major);
}

}  // namespace

std::optional<Family> parse_family(std::string_view text) {
  for (Family f : {Family::Euler, Family::Quaternion, Family::AxisAngle, Family::RotationVector, Family::Matrix})
    if (text == family_name(f)) return f;
  return std::nullopt;
}

const char* family_name(Family f) {
  switch (f) {
    case Family::Euler: return "euler";
    case Family::Quaternion: return "quat";
    case Family::AxisAngle: return "axisangle";
    case Family::RotationVector: return "rotvec";
    case Family::Matrix: return "matrix";
  }
  return "";
}

int family_size(Family f) {
  switch (f) {
    case Family::Euler: return 3;
    case Family::Quaternion: return 4;
    case Family::AxisAngle: return 4;
    case Family::RotationVector: return 3;
    case Family::Matrix: return 9;
  }
  return 0;
}

bool family_has_angles(Family f) { return f == Family::Euler || f == Family::AxisAngle || f == Family::RotationVector; }

std::span<const Frame> identify_frames() { return frames_table(); }

const char* identify_frame_name(int k) {
  static const std::vector<const char*> names = [] {
    std::vector<const char*> n(frames_table().size(), nullptr);
    for (const NamedFrame& f : named_frames()) {
      if (f.system()) continue;
      const auto frame = parse_frame(f.name, FrameHalf::Body);
      for (std::size_t i = 0; frame && i < n.size(); ++i)
        if (n[i] == nullptr && frames_table()[i] == *frame) n[i] = f.name;
    }
    return n;
  }();
  return k >= 0 && static_cast<std::size_t>(k) < names.size() ? names[static_cast<std::size_t>(k)] : nullptr;
}

std::vector<Reading> readings(Family f, bool frames) {
  std::vector<Reading> plain = plain_readings(f);
  if (!frames) return plain;
  std::vector<Reading> out;
  out.reserve(plain.size() * 48);
  for (int t = 0; t < 48; ++t)
    for (Reading r : plain) {
      r.frame = t;
      out.push_back(r);
    }
  return out;
}

std::optional<Quaternion> evaluate(const Reading& r, const double* x) {
  Quaternion q;
  switch (r.family) {
    case Family::Euler:
      q = quaternion_from_euler(r.sequence, {x[r.order[0]], x[r.order[1]], x[r.order[2]]}, r.unit);
      break;
    case Family::Quaternion:
      q = r.scalar_last ? Quaternion{x[3], x[0], x[1], x[2]} : Quaternion{x[0], x[1], x[2], x[3]};
      if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) return std::nullopt;
      break;
    case Family::AxisAngle: {
      const double* axis = r.angle_first ? x + 1 : x;
      const auto made = quaternion_from_axis_angle({axis[0], axis[1], axis[2]}, r.angle_first ? x[0] : x[3], r.unit);
      if (!made) return std::nullopt;
      q = *made;
      break;
    }
    case Family::RotationVector: q = quaternion_from_rotation_vector({x[0], x[1], x[2]}, r.unit); break;
    case Family::Matrix: {
      Matrix3 m;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[i][j] = r.column_major ? x[3 * j + i] : x[3 * i + j];
      q = to_quaternion(m);
      break;
    }
  }
  if (r.inverse) q = conjugate(q);
  if (r.frame != 0) q = changes_table()[static_cast<std::size_t>(r.frame)].apply(q);
  return q;
}

bool better_spelling(const Reading& a, const Reading& b) { return spelling_key(a) < spelling_key(b); }

std::vector<std::vector<Reading>> group_readings(Family f, bool frames) {
  const std::vector<Reading> all = readings(f, frames);
  const auto numbers = probes(f);
  // Each reading's signature: its quaternion on every probe, signed alike.
  constexpr std::size_t kSig = 4 * kIdentifyProbes;
  std::vector<std::array<double, kSig>> sig(all.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t p = 0; p < numbers.size(); ++p) {
      const auto q = evaluate(all[i], numbers[p].data());
      const Quaternion s = q ? signed_for_comparison(*q) : Quaternion{NAN, NAN, NAN, NAN};
      sig[i][4 * p] = s.w;
      sig[i][4 * p + 1] = s.x;
      sig[i][4 * p + 2] = s.y;
      sig[i][4 * p + 3] = s.z;
    }
  // Sorted by the first component, equivalent readings are next to one another (within the
  // tolerance of it): each unassigned reading starts a group of those near it that agree on all.
  std::vector<std::size_t> idx(all.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return sig[a][0] < sig[b][0]; });
  std::vector<bool> taken(all.size(), false);
  std::vector<std::vector<Reading>> groups;
  for (std::size_t a = 0; a < idx.size(); ++a) {
    if (taken[idx[a]]) continue;
    std::vector<Reading> g{all[idx[a]]};
    taken[idx[a]] = true;
    for (std::size_t b = a + 1; b < idx.size() && sig[idx[b]][0] - sig[idx[a]][0] <= kIdentifyEquivalent; ++b) {
      if (taken[idx[b]]) continue;
      bool same = true;
      for (std::size_t k = 0; k < kSig && same; ++k)
        same = std::abs(sig[idx[a]][k] - sig[idx[b]][k]) <= kIdentifyEquivalent;
      if (same) {
        g.push_back(all[idx[b]]);
        taken[idx[b]] = true;
      }
    }
    std::sort(g.begin(), g.end(), better_spelling);
    groups.push_back(std::move(g));
  }
  std::sort(groups.begin(), groups.end(),
            [](const std::vector<Reading>& a, const std::vector<Reading>& b) { return better_spelling(a[0], b[0]); });
  return groups;
}

}  // namespace rotconv::core
