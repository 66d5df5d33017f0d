// Splitting lines into fields.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "io/tokenizer.hpp"

using namespace rotconv::io;

namespace {

std::vector<std::string> split(std::string_view line, bool csv = true) {
  std::vector<Field> fields;
  std::string scratch;
  const auto r = tokenize(line, fields, scratch, csv);
  REQUIRE(r.ok);
  std::vector<std::string> out;
  for (const auto& f : fields) out.emplace_back(f.text);
  return out;
}

using V = std::vector<std::string>;

}  // namespace

TEST_SUITE("tokenizer") {
  TEST_CASE("white space, commas and semicolons") {
    CHECK(split("1 2 3") == V{"1", "2", "3"});
    CHECK(split("  1\t2   3  ") == V{"1", "2", "3"});
    CHECK(split("1,2,3") == V{"1", "2", "3"});
    CHECK(split("1, 2 ,3") == V{"1", "2", "3"});
    CHECK(split("1;2;3") == V{"1", "2", "3"});
    CHECK(split("1 0 0; 0 1 0") == V{"1", "0", "0", "0", "1", "0"});
    CHECK(split("") == V{});
    CHECK(split("   ") == V{});
  }

  TEST_CASE("empty CSV fields keep their place") {
    CHECK(split("a,,b") == V{"a", "", "b"});
    CHECK(split(",a") == V{"", "a"});
    CHECK(split("a,") == V{"a", ""});
    CHECK(split("a, ,b") == V{"a", "", "b"});
    // On the command line a comma at either end is only a separator; two in a row still
    // enclose an empty field.
    CHECK(split("1,", false) == V{"1"});
    CHECK(split(",1", false) == V{"1"});
    CHECK(split("[1,0,0],[0,1,0]", false) == V{"1", "0", "0", "0", "1", "0"});
    CHECK(split("1,,2,", false) == V{"1", "", "2"});
  }

  TEST_CASE("brackets are separators; pasted arrays work") {
    CHECK(split("[[1,0,0],[0,1,0],[0,0,1]]") == V{"1", "0", "0", "0", "1", "0", "0", "0", "1"});
    CHECK(split("[1, 0, 0, 0],") == V{"1", "0", "0", "0"});
    CHECK(split("(1 2) {3}") == V{"1", "2", "3"});
    CHECK(split("[1. 0. 0.]") == V{"1.", "0.", "0."});
  }

  TEST_CASE("comments") {
    CHECK(split("# a comment") == V{});
    CHECK(split("  #") == V{});
    CHECK(split("1 2 # three") == V{"1", "2"});
    CHECK(split("a,#b") == V{"a", "#b"});
    CHECK(split("x#y 1") == V{"x#y", "1"});
  }

  TEST_CASE("quoted fields") {
    CHECK(split("\"a, b\",1") == V{"a, b", "1"});
    CHECK(split("\"say \"\"hi\"\"\" 2") == V{"say \"hi\"", "2"});
    CHECK(split("\"\",1") == V{"", "1"});
    CHECK(split("\"ab\"cd e") == V{"abcd", "e"});
    std::vector<Field> fields;
    std::string scratch;
    const auto r = tokenize("1,\"open", fields, scratch);
    CHECK_FALSE(r.ok);
    CHECK(r.field == 2);
  }

  TEST_CASE("odd bytes are just text") {
    CHECK(split(std::string("a\0b 1", 5)) == V{std::string("a\0b", 3), "1"});
    CHECK(split("\xff\xfe 2") == V{"\xff\xfe", "2"});
  }
}
