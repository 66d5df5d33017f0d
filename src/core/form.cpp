#include "core/form.hpp"

#include <algorithm>
#include <cmath>

namespace rotconv::core {

Form FormDescriptor::form() const {
  Form f;
  f.kind = kind;
  f.scalar_last = scalar_last;
  f.column_major = column_major;
  f.alias = alias;
  f.sequence = sequence;
  return f;
}

std::vector<std::string_view> words(const char* list) {
  std::vector<std::string_view> v;
  if (!list) return v;
  std::string_view rest = list;
  while (!rest.empty()) {
    const std::size_t space = rest.find(' ');
    v.push_back(rest.substr(0, space));
    if (space == std::string_view::npos) break;
    rest.remove_prefix(space + 1);
  }
  return v;
}

std::string Form::euler_key() const {
  const FormDescriptor& d = descriptor();
  return d.euler_key ? d.euler_key : sequence.name();
}

std::vector<std::string> Form::column_names() const {
  std::vector<std::string> names;
  for (std::string_view w : words(descriptor().csv_names))
    names.push_back(w.starts_with("SEQ") ? sequence.name() + std::string(w.substr(3)) : std::string(w));
  return names;
}

std::string Form::name() const {
  const FormDescriptor& d = descriptor();
  return d.parse ? std::string(d.prefix) + ":" + sequence.name() : d.name;
}

Result<Form> parse_form(std::string_view text) {
  const auto table = form_table();
  for (const FormDescriptor& d : table)
    if (!d.parse && (text == d.name || (d.also[0] && text == d.also[0]) || (d.also[1] && text == d.also[1])))
      return d.form();
  for (const FormDescriptor& family : table) {
    if (!family.parse) continue;
    const std::string_view prefix = family.prefix;
    // A row spelled with the family's prefix, in other case (euler:Unreal): not a sequence.
    for (const FormDescriptor& d : table) {
      const std::string_view e = d.name;
      if (d.parse || !e.starts_with(prefix) || e.size() <= prefix.size() || e[prefix.size()] != ':') continue;
      bool same = text.size() == e.size();
      for (std::size_t i = 0; same && i < e.size(); ++i)
        same = text[i] == e[i] || (text[i] >= 'A' && text[i] <= 'Z' && text[i] - 'A' + 'a' == e[i]);
      if (same)
        return Error{ErrorKind::Syntax, "unknown form '" + std::string(text) + "' (the engines' Euler forms are written " + d.name + ")"};
    }
    if (text == prefix || (text.starts_with(prefix) && text.size() > prefix.size() && text[prefix.size()] == ':'))
      return family.parse(text);
  }
  return Error{ErrorKind::Syntax, "unknown form '" + std::string(text) + "' (forms: " + form_list() + ")"};
}

std::vector<std::string> form_spellings() {
  std::vector<std::string> v;
  for (const FormDescriptor& d : form_table()) {
    if (d.parse) continue;
    v.emplace_back(d.name);
    for (const char* also : d.also)
      if (also) v.emplace_back(also);
  }
  for (const FormDescriptor& d : form_table())
    if (d.spellings) d.spellings(v);
  return v;
}

namespace {

// "a, b, c or d" (and "a and b" with the word given).
std::string joined(const std::vector<std::string>& items, const char* last) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) s += i + 1 == items.size() ? std::string(" ") + last + " " : ", ";
    s += items[i];
  }
  return s;
}

}  // namespace

std::string form_list() {
  std::string s;
  const auto table = form_table();
  for (std::size_t k = 0; k < table.size();) {
    // One kind's rows: those spelled as the kind (euler:...) first, then its aliases (rpy).
    std::size_t end = k;
    while (end < table.size() && table[end].kind == table[k].kind) ++end;
    for (bool own : {true, false})
      for (std::size_t i = k; i < end; ++i)
        if (std::string_view(table[i].name).starts_with(table[i].json_key) == own) {
          if (!s.empty()) s += ", ";
          s += table[i].name;
        }
    k = end;
  }
  return s;
}

std::string form_list(FormKind kind) {
  std::vector<std::string> names;
  for (const FormDescriptor& d : form_table())
    if (d.kind == kind) names.emplace_back(d.name);
  return joined(names, "or");
}

std::string named_forms() {
  // The forms grouped by the set of their names, each group's names as its first form has them.
  std::vector<std::pair<std::vector<std::string>, std::string>> groups;  // forms, names
  std::vector<std::vector<std::string_view>> sets;
  for (const FormDescriptor& d : form_table()) {
    if (!d.by_name) continue;
    auto set = words(d.by_name);
    std::sort(set.begin(), set.end());
    std::size_t g = 0;
    while (g < sets.size() && sets[g] != set) ++g;
    if (g == sets.size()) {
      sets.push_back(set);
      groups.push_back({{}, d.by_name});
    }
    groups[g].first.emplace_back(d.name);
  }
  std::string s;
  for (const auto& [forms, names] : groups) {
    const bool first = s.empty();
    if (!first) s += "; ";
    // The first group says "take(s)"; the others leave it understood.
    s += joined(forms, "and") + (!first ? " " : forms.size() > 1 ? " take " : " takes ") + names;
  }
  return s;
}

Result<Rotation> rotation_from_numbers(const Form& form, const double* v, const InputPolicy& policy) {
  for (int n = 0; n < form.size(); ++n)
    if (!std::isfinite(v[n])) return Error{ErrorKind::NotFinite, "expected a finite number", n};
  Result<Rotation> r = form.descriptor().decode(form, v, policy);
  if (!r) return r;
  // Finite numbers can still overflow on the way (a rotation vector of length 1e308 * sqrt 3).
  if (!r->finite()) return Error{ErrorKind::NotFinite, "the numbers are too large to make a rotation"};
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
    const bool q = f.descriptor().from_quaternion;
    n.quaternion = n.quaternion || q;
    n.matrix = n.matrix || !q;
  }
  return n;
}

FormMaker::FormMaker(std::vector<Form> forms, AngleUnit unit, bool continuity, double noise)
    : forms_(std::move(forms)), unit_(unit), continuity_(continuity), noise_(noise), previous_euler_(forms_.size()) {
  for (const Form& f : forms_) rows_.push_back(&f.descriptor());
}

namespace {

// The canonical quaternion of the numbers as written (see FormMaker): where w is noise beside
// the largest part, the sign of w = 0 on x, y, z with their noise zeroed, and w as |w|.
Quaternion canonical_written(const Quaternion& q, double ratio) {
  // |w| >= 2 ratio is never noise: no part of a unit quaternion reaches 2.
  if (ratio > 0 && std::fabs(q.w) < 2 * ratio) {
    const double largest = std::max({std::fabs(q.w), std::fabs(q.x), std::fabs(q.y), std::fabs(q.z)});
    if (is_noise(q.w, largest, ratio)) {
      double v[3] = {q.x, q.y, q.z};
      zero_noise(v, 0b111, ratio);  // the largest part is among them: the quaternion's floor
      const double first = v[0] != 0 ? v[0] : v[1] != 0 ? v[1] : v[2];
      const double s = first < 0 ? -1.0 : 1.0;
      return {std::fabs(q.w), s * v[0] + 0.0, s * v[1] + 0.0, s * v[2] + 0.0};
    }
  }
  return canonical(q);
}

}  // namespace

void FormMaker::make(const Rotation& rotation, FormNumbers* out) {
  Quaternion q = canonical_written(rotation.q(), noise_);
  if (continuity_ && has_previous_ && dot(q, previous_q_) < 0) q = -q;
  for (std::size_t f = 0; f < forms_.size(); ++f) {
    const Form& form = forms_[f];
    FormNumbers& o = out[f];
    o.n = form.size();
    o.gimbal_lock = false;
    o.lock_split = false;
    o.failure = nullptr;
    const EncodeContext context{&rotation, q, unit_, continuity_ && has_previous_, &previous_euler_[f], noise_};
    rows_[f]->encode(form, context, o);
  }
  previous_q_ = q;
  has_previous_ = true;
}

}  // namespace rotconv::core
