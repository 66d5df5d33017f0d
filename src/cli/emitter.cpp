#include "cli/emitter.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "cli/records.hpp"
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

Emitter::Emitter(const Config& c, io::Output& out, Diagnostics& diag, std::vector<core::Form> forms,
                 io::IndexKind index)
    : c_(c), out_(out), diag_(diag), all_forms_(forms.empty()),
      maker_(all_forms_ ? every_form() : std::move(forms), c.out_unit, c.unwrap) {
  spec_.forms = maker_.forms();
  spec_.unit = c.out_unit;
  spec_.number = c.number;
  spec_.index = index;
  spec_.csv_header = c.csv_header;
  writer_ = io::make_writer(c.format, spec_, out_);
  numbers_.resize(spec_.forms.size());
}

void Emitter::set_field_names(std::vector<std::string> names) {
  if (!names_sent_) writer_->set_field_names(std::move(names));
  names_sent_ = true;
}

void Emitter::continue_after_records() {
  names_sent_ = true;
  writer_->continue_after_records();
}

bool Emitter::emit(const core::Rotation& rotation, std::span<const std::string_view> fields, double index,
                   std::string_view label, const double* as_read, std::string_view index_text) {
  continued_ = maker_.has_previous();
  maker_.make(rotation, numbers_.data());
  if (as_read)
    for (std::size_t f = 0; f < spec_.forms.size(); ++f)
      if (spec_.forms[f] == c_.from) keep_as_read(spec_.forms[f], numbers_[f], as_read);
  io::OutRecord r;
  r.fields = fields;
  r.index = index;
  r.index_text = index_text;
  r.numbers = numbers_.data();
  r.label = label;
  writer_->write(r);
  out_.maybe_flush();
  return !c_.quiet && std::any_of(numbers_.begin(), numbers_.end(), [](const auto& n) { return n.gimbal_lock; });
}

void Emitter::keep_as_read(const core::Form& form, core::FormNumbers& n, const double* as_read) const {
  if (c_.policy.unit != c_.out_unit && form.has_angles()) return;  // the numbers read are in other units
  // Euler angles may differ by whole turns (continuity adds them); anything else must agree.
  const bool angles = form.kind == core::FormKind::Euler;
  const double turn = c_.out_unit == core::AngleUnit::Degrees ? 360.0 : 2 * 3.14159265358979323846;
  double out[16];
  for (int i = 0; i < n.n; ++i) {
    const double wraps = angles ? std::nearbyint((n.v[i] - as_read[i]) / turn) : 0;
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
  for (std::size_t f = 0; f < spec_.forms.size(); ++f) {
    if (!numbers_[f].gimbal_lock) continue;
    ++locked;
    if (all_forms_) continue;
    const std::string middle = io::number_string(numbers_[f].v[1], c_.number);
    if (continued_ && c_.unwrap)
      diag_.warning(where, fmt::format("{} is at gimbal lock (middle angle {}): first and third angles split to "
                                       "follow the previous record",
                                       spec_.forms[f].name(), middle),
                    "gimbal-lock");
    else
      diag_.warning(where, fmt::format("{} is at gimbal lock (middle angle {}): third angle set to 0",
                                       spec_.forms[f].name(), middle),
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
