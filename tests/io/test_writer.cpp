// The writers: JSON that any parser reads back (nlohmann::json here), CSV that rotconv's own
// tokenizer reads back field for field, and the schema of CLI.md.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/form.hpp"
#include "io/tokenizer.hpp"
#include "io/writer.hpp"

using namespace rotconv;

namespace {

// Writes one record of the given forms, with pass-through fields, and returns the text.
std::string write_one(io::Format format, const std::vector<std::string>& form_names, std::vector<std::string_view> fields,
                      io::IndexKind index = io::IndexKind::None) {
  std::string text;
  io::Output out(&text);
  io::OutputSpec spec;
  for (const auto& n : form_names) spec.forms.push_back(*core::parse_form(n));
  spec.index = index;
  auto writer = io::make_writer(format, spec, out);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < fields.size(); ++i) names.push_back(std::string("f").append(std::to_string(i)));
  writer->set_field_names(names);
  core::FormMaker maker(spec.forms, core::AngleUnit::Degrees, false);
  std::vector<core::FormNumbers> numbers(spec.forms.size());
  const core::Quaternion q = *core::normalized({0.5, 0.5, 0.5, 0.5});
  maker.make(core::Rotation{q, core::to_matrix(q), {1, 2, 3}}, numbers.data());
  io::OutRecord r;
  r.fields = fields;
  r.index = 0.25;
  r.numbers = numbers.data();
  writer->write(r);
  writer->finish();
  out.flush();
  return text;
}

const std::vector<std::string> kTricky = {"plain", "with \"quotes\"", "back\\slash", "tab\there", "new\nline",
                                          std::string("nul\0byte", 8), "\x01\x1f control", "caf\xc3\xa9 \xe2\x82\xac",
                                          "", "a, b; c # d [e]"};

}  // namespace

TEST_SUITE("writer") {
  TEST_CASE("json: valid, an array, the schema of CLI.md, pass-through strings intact") {
    std::vector<std::string_view> fields(kTricky.begin(), kTricky.end());
    const std::string text = write_one(io::Format::Json, {"quat", "euler:ZYX", "rpy", "matrix4:col", "axisangle", "rotvec"},
                                       fields, io::IndexKind::T);
    const nlohmann::json j = nlohmann::json::parse(text);
    REQUIRE(j.is_array());
    REQUIRE(j.size() == 1);
    const auto& r = j[0];
    REQUIRE(r["fields"].size() == kTricky.size());
    for (std::size_t i = 0; i < kTricky.size(); ++i) CHECK(r["fields"][i].get<std::string>() == kTricky[i]);
    CHECK(r["t"].get<double>() == 0.25);
    CHECK(r["quat"]["w"].get<double>() == 0.5);
    CHECK(r["quat"]["z"].get<double>() == 0.5);
    CHECK(r["euler"]["ZYX"].size() == 3);
    CHECK(r["euler"]["rpy"].size() == 3);
    CHECK(r["matrix4"].size() == 4);
    CHECK(r["matrix4"][0][3].get<double>() == 1);  // rows, whatever the storage order
    CHECK(r["matrix4"][2][3].get<double>() == 3);
    CHECK(r["matrix4"][3][3].get<double>() == 1);
    CHECK(r["axisangle"]["angle"].get<double>() == doctest::Approx(120));
    CHECK(r["rotvec"].size() == 3);
    CHECK(r["units"].get<std::string>() == "deg");
  }

  TEST_CASE("json: no units without an angle form; jsonl: one object a line") {
    const nlohmann::json j = nlohmann::json::parse(write_one(io::Format::Json, {"quat", "matrix"}, {}));
    CHECK_FALSE(j[0].contains("units"));
    CHECK_FALSE(j[0].contains("fields"));
    const std::string lines = write_one(io::Format::Jsonl, {"quat"}, {});
    CHECK(lines.back() == '\n');
    CHECK(nlohmann::json::parse(lines)["quat"]["x"].get<double>() == 0.5);
  }

  TEST_CASE("csv: rotconv's own reader gets every field back") {
    std::vector<std::string_view> fields;
    for (const auto& t : kTricky)
      if (t.find('\n') == std::string::npos) fields.push_back(t);  // one record per line
    const std::string text = write_one(io::Format::Csv, {"quat"}, fields);
    const std::size_t nl = text.find('\n');
    const std::string header = text.substr(0, nl), row = text.substr(nl + 1, text.size() - nl - 2);
    std::vector<io::Field> got;
    std::string scratch;
    REQUIRE(io::tokenize(row, got, scratch).ok);
    REQUIRE(got.size() == fields.size() + 4);
    for (std::size_t i = 0; i < fields.size(); ++i) CHECK(got[i].text == fields[i]);
    CHECK(header.ends_with(",qw,qx,qy,qz"));
  }
}
