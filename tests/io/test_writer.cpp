// The writers: JSON that any parser reads back (nlohmann::json here), CSV that rotconv's own
// tokenizer reads back field for field, and the record schema of the man page (OUTPUT).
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
  std::vector<core::Form> forms;
  for (const auto& n : form_names) forms.push_back(*core::parse_form(n));
  for (const auto& f : forms) spec.columns.push_back(io::Column::of(f));
  spec.index = index;
  auto writer = io::make_writer(format, spec, out);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < fields.size(); ++i) names.push_back(std::string("f").append(std::to_string(i)));
  writer->set_field_names(names, false);
  core::FormMaker maker(forms, core::AngleUnit::Degrees, false);
  std::vector<core::FormNumbers> numbers(spec.columns.size());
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
  TEST_CASE("json: valid, an array, the schema of the man page, pass-through strings intact") {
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
    // q = (1, 1, 1, 1)/2 is 120 degrees about (1, 1, 1): x -> y -> z -> x (values from scipy
    // 1.10: as_euler("ZYX") = as_euler("xyz") = [90, 0, 90], as_rotvec = 69.28203230275508 each).
    using V = std::vector<double>;
    CHECK(r["euler"]["ZYX"].get<V>() == V{90, 0, 90});
    CHECK(r["euler"]["rpy"].get<V>() == V{90, 0, 90});
    // matrix4:col is written as rows, whatever the storage order, with the translation.
    CHECK(r["matrix4"].get<std::vector<V>>() == std::vector<V>{{0, 0, 1, 1}, {1, 0, 0, 2}, {0, 1, 0, 3}, {0, 0, 0, 1}});
    const double third = 0.577350269189626;  // 1/sqrt(3) to 15 digits, as written
    CHECK(r["axisangle"]["axis"].get<V>() == V{third, third, third});
    CHECK(r["axisangle"]["angle"].get<double>() == 120);
    for (int i = 0; i < 3; ++i) CHECK(r["rotvec"][i].get<double>() == 69.2820323027551);
    CHECK(r["quat"]["x"].get<double>() == 0.5);
    CHECK(r["quat"]["y"].get<double>() == 0.5);
    CHECK(r.size() == 8);  // fields, t, quat, euler, matrix4, axisangle, rotvec, units: and nothing else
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
    for (std::size_t i = 0; i < 4; ++i) CHECK(got[fields.size() + i].text == "0.5");
    CHECK(header == "f0,f1,f2,f3,f4,f5,f6,f7,f8,qw,qx,qy,qz");
  }

  TEST_CASE("text: passed-through fields with separators are quoted and read back") {
    std::vector<std::string_view> fields;
    for (const auto& t : kTricky)
      if (t.find('\n') == std::string::npos) fields.push_back(t);
    const std::string text = write_one(io::Format::Text, {"rpy"}, fields);
    CHECK(text.starts_with("plain \"with \"\"quotes\"\"\" back\\slash \"tab\there\" "));
    CHECK(text.ends_with(" 90 0 90\n"));
    std::vector<io::Field> got;
    std::string scratch;
    REQUIRE(io::tokenize(std::string_view(text).substr(0, text.size() - 1), got, scratch).ok);
    REQUIRE(got.size() == fields.size() + 3);
    for (std::size_t i = 0; i < fields.size(); ++i) CHECK(got[i].text == fields[i]);
  }

  TEST_CASE("typed columns: a vector and a scalar beside a form, in every format, with no writer of their own") {
    std::string text;
    auto write = [&](io::Format format) {
      text.clear();
      io::Output out(&text);
      io::OutputSpec spec;
      spec.columns.push_back(io::Column::of(*core::parse_form("quat")));
      spec.columns.push_back(io::Column::value(core::Layout::Array, "vector", {"vx", "vy", "vz"}, false));
      spec.columns.push_back(io::Column::value(core::Layout::Scalar, "angle", {"rotation_angle"}, true));
      auto writer = io::make_writer(format, spec, out);
      core::FormNumbers n[3];
      n[0].n = 4;
      n[0].v = {1, 0, 0, 0};
      n[1].n = 3;
      n[1].v = {0.5, -2, 3e-20};
      n[2].n = 1;
      n[2].v = {120};
      io::OutRecord r;
      r.numbers = n;
      writer->write(r);
      writer->finish();
      out.flush();
    };
    write(io::Format::Csv);
    CHECK(text == "qw,qx,qy,qz,vx,vy,vz,rotation_angle\n1,0,0,0,0.5,-2,3e-20,120\n");
    write(io::Format::Text);
    CHECK(text == "1 0 0 0 0.5 -2 3e-20 120\n");
    write(io::Format::Jsonl);
    CHECK(text == "{\"quat\":{\"w\":1,\"x\":0,\"y\":0,\"z\":0},\"vector\":[0.5,-2,3e-20],\"angle\":120,"
                  "\"units\":\"deg\"}\n");
    write(io::Format::Pretty);
    CHECK(text == "quat (w x y z)  1  0  0  0\nvector          0.5  -2  3e-20\nangle (deg)     120\n");
  }
}
