// One YAML document as JSON (io/yaml_document.hpp): what ros2 topic echo prints, the core
// schema's scalars, the places of values, and bad YAML with its line and column.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "io/yaml_document.hpp"

using rotconv::io::yaml_to_json;
using rotconv::io::YamlDocuments;
using rotconv::io::YamlJson;
using rotconv::io::YamlProblem;

namespace {

std::string json_of(std::string_view yaml) {
  YamlJson out;
  YamlProblem problem;
  REQUIRE_MESSAGE(yaml_to_json(yaml, out, problem), problem.message);
  return out.text;
}

}  // namespace

TEST_SUITE("yaml") {
  TEST_CASE("a PoseStamped as ros2 topic echo prints it") {
    const char* doc =
        "header:\n"
        "  stamp:\n"
        "    sec: 1700000000\n"
        "    nanosec: 250000000\n"
        "  frame_id: map\n"
        "pose:\n"
        "  position:\n"
        "    x: 1.0\n"
        "    y: -2.5\n"
        "    z: 0.0\n"
        "  orientation:\n"
        "    x: 0.0\n"
        "    y: 0.0\n"
        "    z: 0.7071067811865476\n"
        "    w: 0.7071067811865476\n";
    const std::string text = json_of(doc);
    CHECK(text ==
          R"({"header":{"stamp":{"sec":1700000000,"nanosec":250000000},"frame_id":"map"},)"
          R"("pose":{"position":{"x":1.0,"y":-2.5,"z":0.0},)"
          R"("orientation":{"x":0.0,"y":0.0,"z":0.7071067811865476,"w":0.7071067811865476}}})");
    CHECK_NOTHROW((void)nlohmann::json::parse(text));
  }

  TEST_CASE("scalars by the core schema; flow style; quoted text stays text") {
    CHECK(json_of("a: [1, +2, .5, 1., 007, -0.0, 1e3, 2.5E-3, -.5e+2]") ==
          R"({"a":[1,2,0.5,1.0,7,-0.0,1e3,2.5e-3,-0.5e+2]})");
    CHECK(json_of("a: ~\nb: null\nc:\nd: true\ne: False\nf: '1.5'\ng: \"x\\ty\"\nh: .inf\ni: .nan\nj: 0x1F\nk: 1.2.3") ==
          R"({"a":null,"b":null,"c":null,"d":true,"e":false,"f":"1.5","g":"x\ty","h":".inf","i":".nan","j":"0x1F","k":"1.2.3"})");
    CHECK(json_of("{w: 1, x: 0, y: 0, z: 0}") == R"({"w":1,"x":0,"y":0,"z":0})");
    CHECK(json_of("- [1, 0, 0, 0]\n- {q: [0, 1]}\n") == R"([[1,0,0,0],{"q":[0,1]}])");
    // Keys are names, whatever they look like.
    CHECK(json_of("1: a\ntrue: b\n") == R"({"1":"a","true":"b"})");
  }

  TEST_CASE("an empty document is no record") {
    YamlJson out;
    YamlProblem problem;
    REQUIRE(yaml_to_json("# a comment\n\n", out, problem));
    CHECK(out.empty);
    REQUIRE(yaml_to_json("", out, problem));
    CHECK(out.empty);
    REQUIRE(yaml_to_json("a: 1\n", out, problem));
    CHECK(!out.empty);
  }

  TEST_CASE("the YAML place of each JSON value") {
    YamlJson out;
    YamlProblem problem;
    REQUIRE(yaml_to_json("q:\n  w: 1\n  x: oops\n", out, problem));
    // {"q":{"w":1,"x":"oops"}}
    const std::size_t at = out.text.find("\"oops\"");
    REQUIRE(at != std::string::npos);
    CHECK(out.place_of(at).line == 3);
    CHECK(out.place_of(at).column == 6);
    const std::size_t w = out.text.find("\"w\"");
    CHECK(out.place_of(w).line == 2);
    CHECK(out.place_of(w).column == 3);
    CHECK(out.place_of(0).line == 1);
  }

  TEST_CASE("bad YAML: what and where") {
    YamlJson out;
    YamlProblem problem;
    CHECK(!yaml_to_json("a: [1, 2\nb: 3\n", out, problem));
    CHECK(!problem.message.empty());
    CHECK(problem.place.line >= 1);
    CHECK(!yaml_to_json("a: 1\n  b: 2\n", out, problem));
    CHECK(problem.place.line == 2);
    CHECK(!yaml_to_json("a: &x 1\nb: *x\n", out, problem));
    CHECK(problem.message == "an alias (*NAME): rotconv reads no aliases");
    CHECK(problem.place.line == 2);
    CHECK(!yaml_to_json("? [1, 2]\n: 3\n", out, problem));
    CHECK(problem.message == "a mapping key that is a sequence: keys must be names");
    CHECK(!yaml_to_json("a: 1\nb: x\xe0\x9e" "1\n", out, problem));
    CHECK(problem.message == "not valid UTF-8 (the byte 0xE0 here starts no well-formed character)");
    CHECK(problem.place.line == 2);
    CHECK(problem.place.column == 5);
    CHECK(!yaml_to_json(std::string_view("a: 1\nb: \0\0\0x\n", 13), out, problem));
    CHECK(problem.message == "a control character (0x00): YAML text holds none but tab");
    CHECK(problem.place.line == 2);
    CHECK(problem.place.column == 4);
    CHECK(!yaml_to_json("a: 1\nb: \"x\\Ny\"\n", out, problem));
    CHECK(problem.message == "a quoted scalar whose escapes make no valid UTF-8");
    CHECK(problem.place.line == 2);
    CHECK(!yaml_to_json("a: 1\n...\nb: 2\n", out, problem));
    CHECK(problem.message.find("second document") != std::string::npos);
  }

  TEST_CASE("documents cut at their --- lines, as ros2 topic echo prints them") {
    const std::vector<std::string> lines = {"w: 1",       "x: 0", "---",    "w: 0", "x: 1", "---",
                                            "--- {w: 2}", "...",  "# gone", "---",  "w: 3"};
    YamlDocuments docs;
    std::vector<YamlDocuments::Document> got;
    YamlDocuments::Document d;
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (docs.line(lines[i], static_cast<long>(i + 1), d)) got.push_back(d);
    if (docs.finish(d)) got.push_back(d);
    REQUIRE(got.size() == 5);
    CHECK(got[0].text == "w: 1\nx: 0\n");
    CHECK(got[0].first_line == 1);
    CHECK(got[1].text == "\nw: 0\nx: 1\n");
    CHECK(got[1].first_line == 3);
    CHECK(got[2].text == "\n");  // empty: no record
    CHECK(got[3].text == "{w: 2}\n");
    CHECK(got[3].first_line == 7);
    CHECK(got[3].first_column == 5);
    CHECK(got[4].text == "\nw: 3\n");
    CHECK(got[4].first_line == 10);
    // Line numbers of a document's values: the document's first line plus the YAML's line - 1.
    rotconv::io::YamlJson out;
    YamlProblem problem;
    REQUIRE(yaml_to_json(got[4].text, out, problem));
    CHECK(got[4].first_line + out.place_of(out.text.find("3")).line - 1 == 11);
    // "----" and "---x" are text, not separators; CRLF line ends are cut.
    YamlDocuments more;
    CHECK(!more.line("---x", 1, d));
    CHECK(!more.line("----", 2, d));
    CHECK(more.line("---\r", 3, d));
    CHECK(d.text == "---x\n----\n");
  }
}
