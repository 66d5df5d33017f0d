// The form table (core/form_table.cpp) walked row by row: every spelling parses to its row, the
// names are whole and unique, the masks say what the numbers are (checked against the maths, not
// against the masks' readers), the JSON ways cover the numbers, and the lists made from the
// table are the ones the docs and the golden cases show.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include "core/form.hpp"
#include "support.hpp"

using namespace rotconv::core;
using rotconv::test::rotation_distance;

namespace {

// A rotation with no special angle (every Euler convention away from gimbal lock).
const Quaternion kGeneric = *normalized(Quaternion{0.8, 0.3, -0.4, 0.25});
const Vec3 kShift = {1.5, -2.25, 3.125};

FormNumbers encode(const Form& form, AngleUnit unit, const Rotation& r) {
  FormMaker maker({form}, unit, false);
  FormNumbers n;
  maker.make(r, &n);
  return n;
}

Rotation decode(const Form& form, const double* v, AngleUnit unit) {
  InputPolicy policy;
  policy.unit = unit;
  auto r = rotation_from_numbers(form, v, policy);
  REQUIRE_MESSAGE(r, form.name() << ": " << (r ? "" : r.error().message));
  return *r;
}

// Each row's Forms: a single form's own, a family's for each of its spellings.
std::vector<Form> forms_of(const FormDescriptor& d) {
  if (!d.parse) return {d.form()};
  std::vector<std::string> spellings;
  d.spellings(spellings);
  std::vector<Form> forms;
  for (const auto& s : spellings) forms.push_back(*parse_form(s));
  return forms;
}

bool plain_name(std::string_view name) {
  if (name.empty()) return false;
  for (char ch : name)
    if (!((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_')) return false;
  return true;
}

}  // namespace

TEST_SUITE("forms") {
  TEST_CASE("every row parses by each of its spellings, to itself") {
    std::set<std::string> seen;
    for (const FormDescriptor& d : form_table()) {
      const std::string row = d.name;
      CAPTURE(row);
      if (d.parse) {
        REQUIRE(static_cast<bool>(d.spellings));
        REQUIRE(d.prefix);
        std::vector<std::string> spellings;
        d.spellings(spellings);
        CHECK(spellings.size() >= 24);
        for (const auto& s : spellings) {
          CAPTURE(s);
          CHECK(seen.insert(s).second);
          const auto f = parse_form(s);
          REQUIRE(f);
          CHECK(&f->descriptor() == &d);
          CHECK(parse_form(f->name()));  // its canonical name reads back as the same form
          CHECK(*parse_form(f->name()) == *f);
        }
        CHECK_FALSE(parse_form(d.prefix));  // the bare prefix names no form
        continue;
      }
        const bool lists = d.spellings != nullptr;
        CHECK_FALSE(lists);
      CHECK(&d.form().descriptor() == &d);
      CHECK(d.form().name() == d.name);
      for (const char* s : {d.name, d.also[0], d.also[1]}) {
        if (!s) continue;
        CAPTURE(s);
        CHECK(seen.insert(s).second);
        const auto f = parse_form(s);
        REQUIRE(f);
        CHECK(*f == d.form());
      }
    }
    // form_spellings() lists exactly those, each once.
    const auto all = form_spellings();
    CHECK(std::set<std::string>(all.begin(), all.end()) == seen);
    CHECK(all.size() == seen.size());
    CHECK(all.size() == 65);
    for (const char* bad : {"quaternion", "QUAT", "euler:ZyX", "euler:Unreal", "matrix3", ""}) CHECK_FALSE(parse_form(bad));
  }

  TEST_CASE("the lists made from the table") {
    // As the golden cases (error_forms) and --help show them.
    CHECK(form_list() ==
          "quat, quat:xyzw, euler:SEQ, euler:unity, euler:unreal, rpy, ypr, axisangle, rotvec, mrp, gibbs, matrix, "
          "matrix:col, matrix4, matrix4:col");
    CHECK(form_list(FormKind::Euler) == "euler:SEQ, rpy, ypr, euler:unity or euler:unreal");
    CHECK(named_forms() == "quat and quat:xyzw take w x y z; rpy, ypr and euler:unreal roll pitch yaw");
    const auto all = form_spellings();
    REQUIRE(all.size() > 17);
    CHECK(all[0] == "quat");
    CHECK(all[16] == "matrix4:col");
    CHECK(all[17] == "euler:XYZ");
    CHECK(parse_form("bogus").error().message == "unknown form 'bogus' (forms: " + form_list() + ")");
  }

  TEST_CASE("names: one a number, none twice, shared only within a kind") {
    // Two rows share a name only when it names the same number of the same rotation (quat and
    // quat:xyzw; matrix, matrix4 and :col; rpy and ypr): the values written under it agree.
    std::map<std::string, double> value;
    const Rotation r = Rotation::from_quaternion(kGeneric, kShift);
    for (const FormDescriptor& d : form_table()) {
      const std::string row = d.name;
      CAPTURE(row);
      for (const Form& f : forms_of(d)) {
        const auto names = f.column_names();
        const FormNumbers numbers = encode(f, AngleUnit::Degrees, r);
        CHECK(static_cast<int>(names.size()) == d.size);
        CHECK(std::set<std::string>(names.begin(), names.end()).size() == names.size());
        for (std::size_t k = 0; k < names.size(); ++k) {
          CHECK(plain_name(names[k]));
          auto [it, fresh] = value.emplace(names[k], numbers.v[k]);
          if (!fresh) CHECK_MESSAGE(numbers.v[k] == doctest::Approx(it->second).epsilon(1e-12), names[k]);
        }
      }
      const auto by_name = words(d.by_name);
      if (d.by_name) {
        CHECK(static_cast<int>(by_name.size()) == d.size);
        CHECK(std::set<std::string_view>(by_name.begin(), by_name.end()).size() == by_name.size());
      }
      if (d.layout == Layout::Quaternion) CHECK(d.by_name);
      if (d.layout == Layout::Euler) CHECK(d.kind == FormKind::Euler);
    }
    // The matrices' names say the storage order: m<row><col>.
    for (const char* name : {"matrix", "matrix:col", "matrix4", "matrix4:col"}) {
      const Form f = *parse_form(name);
      const int n = f.size() == 9 ? 3 : 4;
      const auto names = f.column_names();
      for (int k = 0; k < f.size(); ++k) {
        const int row = f.column_major ? k % n : k / n, col = f.column_major ? k / n : k % n;
        CHECK(names[static_cast<std::size_t>(k)] == "m" + std::to_string(row) + std::to_string(col));
      }
    }
  }

  TEST_CASE("the angle mask: the numbers that change with the unit, and no other") {
    // The units rescale (a JSON record's "units") multiplies the mask's numbers: it is right
    // exactly when the same rotation written in radians differs from it in degrees by that
    // factor there and nowhere else.
    const Rotation r = Rotation::from_quaternion(kGeneric, kShift);
    for (const FormDescriptor& d : form_table()) {
      const std::string row = d.name;
      CAPTURE(row);
      CHECK((d.turns & ~d.angles) == 0);
      CHECK((d.angles & d.translation) == 0);
      CHECK((d.angles >> d.size) == 0);
      CHECK((d.translation >> d.size) == 0);
      for (const Form& f : forms_of(d)) {
        CAPTURE(f.name());
        const FormNumbers deg = encode(f, AngleUnit::Degrees, r), rad = encode(f, AngleUnit::Radians, r);
        REQUIRE(deg.n == d.size);
        for (int k = 0; k < d.size; ++k) {
          CAPTURE(k);
          const double x = deg.v[static_cast<std::size_t>(k)], y = rad.v[static_cast<std::size_t>(k)];
          if (d.angle(k)) CHECK(y == doctest::Approx(x * std::numbers::pi / 180).epsilon(1e-12));
          else CHECK(y == x);
          if (d.angle(k)) CHECK(std::fabs(x) > 1e-6);  // a number that shows the difference
        }
        CHECK(f.has_angles() == (d.angles != 0));
      }
    }
  }

  TEST_CASE("the turn and translation masks") {
    const Rotation r = Rotation::from_quaternion(kGeneric, kShift);
    for (const FormDescriptor& d : form_table()) {
      const std::string row = d.name;
      CAPTURE(row);
      for (const Form& f : forms_of(d)) {
        CAPTURE(f.name());
        const FormNumbers n = encode(f, AngleUnit::Degrees, r);
        // A whole turn added to a turn number is the same rotation.
        for (int k = 0; k < d.size; ++k) {
          if (!d.turn(k)) continue;
          std::array<double, 16> v = n.v;
          v[static_cast<std::size_t>(k)] += 360;
          CHECK(rotation_distance(decode(f, v.data(), AngleUnit::Degrees).q(), kGeneric) < 1e-12);
        }
        // The translation numbers hold the translation, in order.
        int t = 0;
        for (int k = 0; k < d.size; ++k)
          if (d.translation >> k & 1u) CHECK(n.v[static_cast<std::size_t>(k)] == kShift[static_cast<std::size_t>(t++)]);
        CHECK((t == 0 || t == 3));
        if (t == 3) {
          const Vec3 back = decode(f, n.v.data(), AngleUnit::Degrees).translation;
          CHECK(back == kShift);
        }
      }
    }
  }

  TEST_CASE("decode undoes encode, in either unit") {
    const Rotation r = Rotation::from_quaternion(kGeneric);
    for (const FormDescriptor& d : form_table())
      for (const Form& f : forms_of(d))
        for (AngleUnit unit : {AngleUnit::Degrees, AngleUnit::Radians}) {
          CAPTURE(f.name());
          const FormNumbers n = encode(f, unit, r);
          CHECK(rotation_distance(decode(f, n.v.data(), unit).q(), kGeneric) < 1e-12);
          CHECK(d.from_quaternion == (d.layout != Layout::Euler && d.layout != Layout::Matrix));
        }
  }

  TEST_CASE("decode errors: a kind and the tolerance, and no option's name") {
    InputPolicy strict;
    strict.strict = true;
    const double q[] = {1.1, 0, 0, 0};
    const auto n = rotation_from_numbers(*parse_form("quat"), q, strict);
    CHECK(n.error().kind == ErrorKind::NotUnit);
    CHECK(n.error().message == "quaternion norm is 1.1, not 1");
    CHECK(n.error().limit == strict.tolerance);
    const double axis[] = {0, 0, 2, 90};
    CHECK(rotation_from_numbers(*parse_form("axisangle"), axis, strict).error().kind == ErrorKind::NotUnit);
    const double m[] = {1, 0, 0, 0, 1, 0, 0, 0, 1.5};
    const auto o = rotation_from_numbers(*parse_form("matrix"), m, InputPolicy{});
    CHECK(o.error().kind == ErrorKind::NotOrthonormal);
    CHECK(o.error().message.find("--") == std::string::npos);
    const double nan[] = {1, 0, NAN, 0};
    const auto f = rotation_from_numbers(*parse_form("quat"), nan, InputPolicy{});
    CHECK(f.error().kind == ErrorKind::NotFinite);
    CHECK(f.error().number == 2);
    CHECK(parse_form("bogus").error().kind == ErrorKind::Syntax);
    CHECK(message_number(1e-6) == "1e-06");
  }

  TEST_CASE("JSON: the ways cover the numbers, each once, by plain names") {
    for (const FormDescriptor& d : form_table()) {
      const std::string row = d.name;
      CAPTURE(row);
      CHECK(plain_name(d.json_key));
      CHECK((d.euler_key != nullptr) == (d.kind == FormKind::Euler && !d.parse));
      if (d.euler_key) CHECK(plain_name(d.euler_key));
      REQUIRE(d.json_way_count >= 0);
      REQUIRE(d.json_way_count <= static_cast<int>(d.json_ways.size()));
      if (d.layout == Layout::Quaternion || d.layout == Layout::AxisAngle) CHECK(d.json_way_count >= 1);
      const auto by_name = words(d.by_name);
      for (int w = 0; w < d.json_way_count; ++w) {
        const JsonWay& way = d.json_ways[static_cast<std::size_t>(w)];
        std::vector<int> covered(static_cast<std::size_t>(d.size), 0);
        std::set<std::string> names;
        for (int m = 0; m < way.count; ++m) {
          const JsonMember& jm = way.members[static_cast<std::size_t>(m)];
          if (jm.name) {
            CHECK(plain_name(jm.name));
            CHECK(names.insert(jm.name).second);
          } else {
            CHECK(d.kind == FormKind::Euler);  // the form's own key: euler_key
          }
          REQUIRE(jm.count >= 1);
          REQUIRE(jm.first >= 0);
          REQUIRE(jm.first + jm.count <= d.size);
          for (int k = jm.first; k < jm.first + jm.count; ++k) ++covered[static_cast<std::size_t>(k)];
          // A member named as a NAME= name is the same number.
          if (jm.name && jm.count == 1)
            for (std::size_t k = 0; k < by_name.size(); ++k)
              if (by_name[k] == jm.name) CHECK(static_cast<int>(k) == jm.first);
        }
        for (int c : covered) CHECK(c == 1);
      }
    }
  }
}
