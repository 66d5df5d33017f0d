// The record layout (io/record_layout.hpp) from plain values: numbers in slot order from the
// columns given by number or by the header's names, the extra number, the fields that pass
// through, the field-count rule, numbers by name; and problems that name no option (the
// caller adds the option's words by the problem's fields).
#include <doctest/doctest.h>

#include <string>
#include <string_view>
#include <vector>

#include "io/record_layout.hpp"

using namespace rotconv;
using namespace rotconv::io;

namespace {

// One quaternion (w x y z by name), and optionally a time or weight column.
LayoutSpec quat_spec() {
  LayoutSpec spec;
  spec.slot_sizes = {4};
  spec.slot_names = {"quat"};
  spec.describe = spec.first_form = "quat";
  spec.single = true;
  spec.names = {"w", "x", "y", "z"};
  return spec;
}

struct Line {
  std::vector<std::string> texts;
  std::vector<Field> fields;
  explicit Line(std::vector<std::string> t) : texts(std::move(t)) {
    for (const auto& s : texts) fields.push_back({s, false});
  }
};

}  // namespace

TEST_SUITE("record_layout") {
  TEST_CASE("columns by header name: the numbers in order, the rest passed through") {
    LayoutSpec spec = quat_spec();
    spec.numbers_columns = "qw, qx,qy,qz";
    RecordLayout layout(spec);
    const std::vector<std::string> header = {"name", "qx", "qy", "qz", "qw"};
    CHECK_FALSE(layout.set_columns(&header, 1));
    Line line({"a", "0.5", "0.25", "0", "1"});
    LayoutRecord r;
    LayoutProblem p;
    REQUIRE(layout.read(line.fields.data(), line.fields.size(), false, 2, r, p));
    CHECK(r.numbers[0] == 1);
    CHECK(r.numbers[1] == 0.5);
    CHECK(r.numbers[2] == 0.25);
    CHECK(r.passthrough == std::vector<std::string_view>{"a"});
    CHECK(layout.field_of_number(0) == 4);
    CHECK(layout.field_names(r) == std::vector<std::string>{"name"});
    CHECK(layout.header_passthrough_names() == std::vector<std::string>{"name"});
    // Every line has the header's count of fields.
    Line short_line({"1", "0", "0", "0"});
    CHECK_FALSE(layout.read(short_line.fields.data(), short_line.fields.size(), false, 3, r, p));
    CHECK(p.what == "4 fields, but the header (line 1) has 5");
    CHECK_FALSE(p.named_by);
  }

  TEST_CASE("a column list's problem says which list, not the option") {
    LayoutSpec spec = quat_spec();
    spec.numbers_columns = "1-3";
    RecordLayout layout(spec);
    const auto e = layout.set_columns(nullptr);
    REQUIRE(e);
    CHECK(e->list == ColumnList::Numbers);
    CHECK(e->what == "quat needs 4 fields, the list names 3");
    spec.numbers_columns = "1-4";
    spec.extra = LayoutSpec::Extra::Weight;
    spec.extra_column = "2";
    const auto overlap = RecordLayout(spec).set_columns(nullptr);
    REQUIRE(overlap);
    CHECK(overlap->list == ColumnList::Extra);
    CHECK(overlap->overlap);
    CHECK(overlap->field == 1);
  }

  TEST_CASE("a time column: first by default; a bad one flags the hint of its option") {
    LayoutSpec spec = quat_spec();
    spec.extra = LayoutSpec::Extra::Time;
    RecordLayout layout(spec);
    CHECK_FALSE(layout.set_columns(nullptr));
    Line line({"0.5", "1", "0", "0", "0"});
    LayoutRecord r;
    LayoutProblem p;
    REQUIRE(layout.read(line.fields.data(), line.fields.size(), false, 1, r, p));
    CHECK(r.extra == 0.5);
    CHECK(r.extra_text == "0.5");
    CHECK(r.numbers[0] == 1);
    Line bad({"t", "1", "0", "0", "0"});
    CHECK_FALSE(layout.read(bad.fields.data(), bad.fields.size(), false, 2, r, p));
    CHECK(p.what == "'t' is not a number; field 1 is taken as the time");
    CHECK(p.time);
    CHECK(p.field == 0);
    // A line of more fields at the first record: the hint that the lists pick them.
    RecordLayout fresh(spec);
    Line wide({"0", "1", "0", "0", "0", "9"});
    CHECK_FALSE(fresh.read(wide.fields.data(), wide.fields.size(), false, 1, r, p));
    CHECK(p.what == "a time and quat's 4 numbers make 5 fields, found 6");
    CHECK(p.pick);
  }

  TEST_CASE("numbers by name, in any order; a weight must be at least 0") {
    LayoutSpec spec = quat_spec();
    spec.extra = LayoutSpec::Extra::Weight;
    spec.extra_column = "5";
    RecordLayout layout(spec);
    CHECK_FALSE(layout.set_columns(nullptr));
    Line named({"x=0", "y=0", "z=1", "w=0", "2"});
    LayoutRecord r;
    LayoutProblem p;
    REQUIRE(layout.read(named.fields.data(), named.fields.size(), false, 1, r, p));
    CHECK(r.named);
    CHECK(r.numbers[0] == 0);
    CHECK(r.numbers[3] == 1);
    CHECK(layout.field_of_number(r, 0) == 3);
    CHECK(r.extra == 2);
    Line negative({"1", "0", "0", "0", "-1"});
    CHECK_FALSE(layout.read(negative.fields.data(), negative.fields.size(), false, 2, r, p));
    CHECK(p.what == "a weight must be a finite number, at least 0, found -1");
    CHECK(p.field == 4);
  }

  TEST_CASE("a comma-separated input's line split by spaces: the separator sentence") {
    LayoutSpec spec = quat_spec();
    RecordLayout layout(spec);
    layout.set_delimiter(Delimiter::Comma);
    CHECK_FALSE(layout.set_columns(nullptr));
    Line line({"1 0 0 0"});
    LayoutRecord r;
    LayoutProblem p;
    CHECK_FALSE(layout.read(line.fields.data(), line.fields.size(), false, 1, r, p));
    CHECK(p.what == "quat needs 4 numbers, found 1");
    CHECK(p.separator == "; only a comma separates fields in this input (its first line has it), so white space does not");
  }
}
