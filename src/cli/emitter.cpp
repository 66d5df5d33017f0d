#include "cli/emitter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>

#include "cli/records.hpp"
#include "core/algebra.hpp"
#include "io/number.hpp"

namespace rotconv::cli {

std::vector<core::Form> every_form() {
  std::vector<core::Form> forms;
  for (const char* name : {"quat", "quat:xyzw", "axisangle", "rotvec", "matrix"}) forms.push_back(*core::parse_form(name));
  for (const char* s : core::kAxisSequences) {
    std::string upper(s);
    for (char& ch : upper) ch = static_cast<char>(ch - 'a' + 'A');
    forms.push_back(*core::parse_form("euler:" + upper));
    forms.push_back(*core::parse_form(std::string("euler:") + s));
  }
  return forms;
}

namespace {

// An output item other than a form, as a column provider: its column, its numbers made from the
// output record, and what it means when one of them is not finite (the refusal's words). A new
// output item is an OutputItem::Kind (cli/config.hpp), its -t spelling, and a row here.
struct Provider {
  io::Column (*column)(io::IndexKind index);
  void (*numbers)(const OutputRecord& r, core::AngleUnit unit, core::FormNumbers& n);
  const char* not_finite;
  core::NoiseGroups noise = {};  // the groups its rounding noise is zeroed in (core/noise.hpp)
};

// The rates' columns (shared/CLI.md, "Rates for sequences"): per second (resample) or per unit of
// u (interp), squared for an acceleration.
io::Column rate_column(const char* key, std::vector<std::string> names, bool squared, io::IndexKind index) {
  std::string per = std::string(index == io::IndexKind::U ? "/u" : "/s") + (squared ? "^2" : "");
  return io::Column::value(core::Layout::Array, key, std::move(names), true, std::move(per));
}

// A vector of the record's rates, radians per time unit, in the output's unit (zeros without
// rates).
template <core::Vec3 core::Rates::*Member>
void rate_numbers(const OutputRecord& r, core::AngleUnit unit, core::FormNumbers& n) {
  n.n = 3;
  const core::Vec3 v = r.rates ? r.rates->*Member : core::Vec3{0, 0, 0};
  for (std::size_t k = 0; k < 3; ++k) n.v[k] = core::from_radians(v[k], unit);
}

constexpr const char* kVelocityNotFinite =
    "the angular velocity is not finite (beyond the doubles: above 1.8e308 per time unit)";
constexpr const char* kAccelerationNotFinite =
    "the angular acceleration is not finite (beyond the doubles: above 1.8e308 per time unit squared)";

const Provider& provider(OutputItem::Kind kind) {
  static const Provider kAngle{
      [](io::IndexKind) { return io::Column::value(core::Layout::Scalar, "angle", {"rotation_angle"}, true); },
      [](const OutputRecord& r, core::AngleUnit unit, core::FormNumbers& n) {
        n.n = 1;
        n.v[0] = core::from_radians(core::rotation_angle(r.rotation.q()), unit);
      },
      "the rotation's angle is not finite"};
  static const Provider kVector{
      [](io::IndexKind) { return io::Column::value(core::Layout::Array, "vector", {"vx", "vy", "vz"}, false); },
      [](const OutputRecord& r, core::AngleUnit, core::FormNumbers& n) {
        n.n = 3;
        const core::Vec3 v = r.vector ? *r.vector : core::Vec3{0, 0, 0};
        std::copy(v.begin(), v.end(), n.v.begin());
      },
      "the rotated vector is not finite (beyond the doubles: |v| > 1.8e308)", {0b111}};
  static const Provider kRms{
      [](io::IndexKind) { return io::Column::value(core::Layout::Scalar, "rms", {"rms"}, false); },
      [](const OutputRecord& r, core::AngleUnit, core::FormNumbers& n) {
        n.n = 1;
        n.v[0] = r.rms;
      },
      "the RMS of |b - R a| is not finite (beyond the doubles: above 1.8e308)"};
  static const Provider kVelocity{
      [](io::IndexKind i) { return rate_column("angvel", {"wx", "wy", "wz"}, false, i); },
      rate_numbers<&core::Rates::velocity>, kVelocityNotFinite, {0b111}};
  static const Provider kBodyVelocity{
      [](io::IndexKind i) { return rate_column("angvel:body", {"Wx", "Wy", "Wz"}, false, i); },
      rate_numbers<&core::Rates::body_velocity>, kVelocityNotFinite, {0b111}};
  static const Provider kAcceleration{
      [](io::IndexKind i) { return rate_column("angacc", {"dwx", "dwy", "dwz"}, true, i); },
      rate_numbers<&core::Rates::acceleration>, kAccelerationNotFinite, {0b111}};
  static const Provider kBodyAcceleration{
      [](io::IndexKind i) { return rate_column("angacc:body", {"dWx", "dWy", "dWz"}, true, i); },
      rate_numbers<&core::Rates::body_acceleration>, kAccelerationNotFinite, {0b111}};
  switch (kind) {
    case OutputItem::Kind::Form:  // the forms are made by core::FormMaker, not here
    case OutputItem::Kind::Angle: return kAngle;
    case OutputItem::Kind::Vector: return kVector;
    case OutputItem::Kind::Rms: return kRms;
    case OutputItem::Kind::Velocity: return kVelocity;
    case OutputItem::Kind::BodyVelocity: return kBodyVelocity;
    case OutputItem::Kind::Acceleration: return kAcceleration;
    case OutputItem::Kind::BodyAcceleration: return kBodyAcceleration;
  }
  return kAngle;
}

// The rounding noise ratio of the numbers written (core/noise.hpp): none with --lossless.
double noise_ratio(const io::NumberFormat& number) {
  return number.lossless ? 0.0 : core::noise_ratio(number.precision);
}

std::vector<core::Form> forms_of(const std::vector<OutputItem>& items) {
  std::vector<core::Form> forms;
  for (const OutputItem& i : items)
    if (i.kind == OutputItem::Kind::Form) forms.push_back(i.form);
  return forms;
}

}  // namespace

Emitter::Emitter(const Config& c, io::Output& out, Diagnostics& diag, const std::vector<OutputItem>& items,
                 io::IndexKind index)
    : c_(c), out_(out), diag_(diag), all_forms_(items.empty()),
      maker_(all_forms_ ? every_form() : forms_of(items), c.out_unit, c.unwrap, noise_ratio(c.number)),
      noise_(noise_ratio(c.number)), items_(items) {
  if (all_forms_)
    for (const core::Form& f : maker_.forms()) items_.push_back({OutputItem::Kind::Form, f});
  int form = 0;
  for (const OutputItem& item : items_) {
    if (item.kind == OutputItem::Kind::Form) {
      spec_.columns.push_back(io::Column::of(item.form));
      form_of_item_.push_back(form++);
      add_noise_groups(form_of_item_.size() - 1, item.form.descriptor().noise);
    } else {
      spec_.columns.push_back(provider(item.kind).column(index));
      form_of_item_.push_back(-1);
      add_noise_groups(form_of_item_.size() - 1, provider(item.kind).noise);
      pseudo_ = true;
    }
  }
  rate_order_ = cli::rate_order(items_);
  spec_.unit = c.out_unit;
  spec_.number = c.number;
  spec_.index = index;
  spec_.csv_header = c.csv_header;
  writer_ = io::make_writer(c.format, spec_, out_);
  numbers_.resize(maker_.forms().size());
  item_numbers_.resize(items_.size());
}

void Emitter::add_noise_groups(std::size_t item, const core::NoiseGroups& groups) {
  for (std::uint32_t g : groups)
    if (g != 0) noise_groups_.emplace_back(item, g);
}

void Emitter::set_field_names(std::vector<std::string> names, bool from_header) {
  if (!names_sent_) writer_->set_field_names(std::move(names), from_header);
  names_sent_ = true;
}

void Emitter::continue_after_records() {
  // The names are still to be sent: a thread's chunk names its JSON members as the first does.
  writer_->continue_after_records();
}

Emitter::Emitted Emitter::emit(const OutputRecord& record) {
  const core::Rotation& rotation = record.rotation;
  continued_ = maker_.has_previous();
  maker_.make(rotation, numbers_.data());
  refusal_ = nullptr;
  for (const core::FormNumbers& n : numbers_)
    if (n.failure) {
      refusal_ = n.failure;
      return Emitted::Refused;
    }
  if (record.as_read && c_.transform.identity()) {  // the numbers read say the rotation before the transform
    const bool channels = core::channels(c_.method);  // same_angles: Euler forms alone
    for (std::size_t f = 0; f < maker_.forms().size(); ++f) {
      const core::Form& form = maker_.forms()[f];
      if (channels && form.same_angles(c_.from)) write_channels(numbers_[f], record.as_read);
      else if (form == c_.from) keep_as_read(form, numbers_[f], record.as_read);
    }
  }
  io::OutRecord r;
  r.fields = record.fields;
  r.index = record.index;
  r.index_text = record.index_text;
  r.members = record.members;
  core::FormNumbers* written = numbers_.data();
  if (pseudo_) {
    for (std::size_t i = 0; i < items_.size(); ++i) {
      if (form_of_item_[i] >= 0) item_numbers_[i] = numbers_[static_cast<std::size_t>(form_of_item_[i])];
      else provider(items_[i].kind).numbers(record, c_.out_unit, item_numbers_[i]);
    }
    written = item_numbers_.data();
  }
  // Rounding noise (core/noise.hpp), the one place every number written passes: each item's
  // groups, after the numbers kept as read and the channels (which are written too).
  if (noise_ > 0)
    for (const auto& [item, group] : noise_groups_) core::zero_noise(written[item].v.data(), group, noise_);
  r.numbers = written;
  r.label = record.label;
  // The one check of every number written, whatever the command and the format: a result
  // beyond the doubles (an overflow: every input number is finite) is refused, never written as
  // inf or nan (which no reader takes, and JSON cannot hold).
  if (const char* what = not_finite(r, rotation)) {
    refusal_ = what;
    return Emitted::Refused;
  }
  writer_->write(r);
  out_.maybe_flush();
  const bool locked = std::any_of(numbers_.begin(), numbers_.end(), [](const auto& n) { return n.gimbal_lock; });
  return locked && !c_.quiet ? Emitted::GimbalLock : Emitted::Written;
}

const char* Emitter::not_finite(const io::OutRecord& r, const core::Rotation& rotation) const {
  if (spec_.index != io::IndexKind::None && r.index_text.empty() && !std::isfinite(r.index))
    return spec_.index == io::IndexKind::U ? "the sample's u is not finite (beyond the doubles)"
                                           : "the sample's time is not finite (beyond the doubles)";
  for (std::size_t i = 0; i < items_.size(); ++i) {
    const core::FormNumbers& n = r.numbers[i];
    if (std::all_of(n.v.begin(), n.v.begin() + n.n, [](double x) { return std::isfinite(x); })) continue;
    if (items_[i].kind != OutputItem::Kind::Form) return provider(items_[i].kind).not_finite;
    const core::Vec3& t = rotation.translation;
    if (items_[i].form.descriptor().translation != 0 &&
        !(std::isfinite(t[0]) && std::isfinite(t[1]) && std::isfinite(t[2])))
      return "the result's translation is not finite (beyond the doubles: |t| > 1.8e308)";
    return "the result's rotation is not finite (beyond the doubles)";
  }
  return nullptr;
}

void Emitter::write_channels(core::FormNumbers& n, const double* values) const {
  const bool same_unit = c_.policy.unit == c_.out_unit;
  for (int i = 0; i < n.n; ++i)
    n.v[i] = same_unit ? values[i] : core::from_radians(core::to_radians(values[i], c_.policy.unit), c_.out_unit);
  n.gimbal_lock = n.lock_split = false;  // the channels are written, not angles made from the rotation
}

void Emitter::set_input_names(const std::string& time, const std::vector<std::string>& rotation) {
  spec_.index_name = time;
  if (rotation.empty() || items_.size() != 1 || items_[0].kind != OutputItem::Kind::Form || !(items_[0].form == c_.from))
    return;
  // Only names that make a header on their own: none empty, none twice.
  for (std::size_t i = 0; i < rotation.size(); ++i) {
    if (rotation[i].empty() || rotation[i] == time) return;
    for (std::size_t j = 0; j < i; ++j)
      if (rotation[i] == rotation[j]) return;
  }
  if (rotation.size() == spec_.columns[0].names.size()) spec_.columns[0].names = rotation;
}

void Emitter::keep_as_read(const core::Form& form, core::FormNumbers& n, const double* as_read) const {
  if (c_.policy.unit != c_.out_unit && form.has_angles()) return;  // the numbers read are in other units
  // Euler angles may differ by whole turns (continuity adds them); anything else must agree.
  const core::FormDescriptor& d = form.descriptor();
  const double turn = c_.out_unit == core::AngleUnit::Degrees ? 360.0 : 2 * 3.14159265358979323846;
  double out[16];
  for (int i = 0; i < n.n; ++i) {
    const double wraps = d.turn(i) ? std::nearbyint((n.v[i] - as_read[i]) / turn) : 0;
    const double candidate = as_read[i] + wraps * turn;
    if (!(std::fabs(candidate - n.v[i]) <= core::kSameAsRead * std::max(1.0, std::fabs(n.v[i])))) return;
    out[i] = candidate;
  }
  std::copy(out, out + n.n, n.v.begin());
}

void Emitter::warn(const std::string& where) {
  // The all-forms table marks each locked set with '*' already.
  if (all_forms_ && c_.format == io::Format::Pretty) return;
  int locked = 0;
  for (std::size_t f = 0; f < maker_.forms().size(); ++f) {
    if (!numbers_[f].gimbal_lock) continue;
    ++locked;
    if (all_forms_) continue;
    const core::Form& form = maker_.forms()[f];
    const std::string middle =
        io::number_string(numbers_[f].v[static_cast<std::size_t>(form.angle_number(1))], c_.number);
    // euler:unity and euler:unreal name their angles (unity: x is the middle one, z the first,
    // y the third; unreal: pitch the middle, yaw the first, roll the third).
    const bool unity = form.alias == core::EulerAlias::Unity, unreal = form.alias == core::EulerAlias::Unreal;
    const std::string lock = unity    ? fmt::format("x {}", middle)
                             : unreal ? fmt::format("pitch {}", middle)
                                      : fmt::format("middle angle {}", middle);
    if (continued_ && c_.unwrap)
      diag_.warning(where, fmt::format("{} is at gimbal lock ({}): {} split to follow the previous record", form.name(),
                                       lock, unity ? "z and y" : unreal ? "yaw and roll" : "first and third angles"),
                    "gimbal-lock");
    else
      diag_.warning(where, fmt::format("{} is at gimbal lock ({}): {} set to 0", form.name(), lock,
                                       unity ? "y" : unreal ? "roll" : "third angle"),
                    "gimbal-lock");
  }
  if (all_forms_ && locked > 0)
    diag_.warning(where, fmt::format("{} of the 24 Euler conventions are at gimbal lock: their third angle is set to 0",
                                     locked),
                  "gimbal-lock");
}

void Emitter::finish() {
  writer_->finish();
  out_.flush();
}

}  // namespace rotconv::cli
