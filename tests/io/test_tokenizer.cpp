// Splitting lines into fields.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "core/decimal.hpp"
#include "io/tokenizer.hpp"

using namespace rotconv::io;

namespace {

std::vector<std::string> split(std::string_view line, bool csv = true, Delimiter d = Delimiter::Any) {
  std::vector<Field> fields;
  std::string scratch;
  const auto r = tokenize(line, fields, scratch, csv, d);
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

  TEST_CASE("one separator: only it separates, fields trimmed") {
    const auto comma = [](std::string_view l) { return split(l, true, Delimiter::Comma); };
    CHECK(comma("joint name,qw,qx") == V{"joint name", "qw", "qx"});
    CHECK(comma("  left arm  ,  1 , 0 ") == V{"left arm", "1", "0"});
    CHECK(comma("a,,b") == V{"a", "", "b"});
    CHECK(comma("a,") == V{"a", ""});
    CHECK(comma(",a") == V{"", "a"});
    CHECK(comma("a, ,b") == V{"a", "", "b"});
    CHECK(comma("1 2,3") == V{"1 2", "3"});
    CHECK(comma("a;b,c") == V{"a;b", "c"});
    // Brackets around numbers go, other brackets stay.
    CHECK(comma("[1, 0, 0, 0]") == V{"1", "0", "0", "0"});
    CHECK(comma("[[1,0],[0,1]]") == V{"1", "0", "0", "1"});
    CHECK(comma("Rotation (X),(a),[deg]") == V{"Rotation (X)", "(a)", "[deg]"});
    CHECK(comma("[inf,-nan]") == V{"inf", "-nan"});
    CHECK(comma("1,[],2") == V{"1", "", "2"});
    // Quotes and comments as in the mixture.
    CHECK(comma("\"a, b\" ,1") == V{"a, b", "1"});
    CHECK(comma("\"say \"\"hi\"\"\",2") == V{"say \"hi\"", "2"});
    CHECK(comma("\"ab\"cd,e") == V{"abcd", "e"});
    CHECK(comma("1,2 # note") == V{"1", "2"});
    CHECK(comma("1,2, # note") == V{"1", "2", ""});
    CHECK(comma("a,#b") == V{"a", "#b"});
    CHECK(comma("# all comment, really") == V{});
    CHECK(comma("   ") == V{});
    CHECK(split("a;b c;d", true, Delimiter::Semicolon) == V{"a", "b c", "d"});
    CHECK(split("a b\t1 \t 2", true, Delimiter::Tab) == V{"a b", "1", "2"});
    CHECK(split("a\t\tb", true, Delimiter::Tab) == V{"a", "", "b"});
    std::vector<Field> fields;
    std::string scratch;
    const auto r = tokenize("1,\"open", fields, scratch, true, Delimiter::Comma);
    CHECK_FALSE(r.ok);
    CHECK(r.field == 2);
  }

  TEST_CASE("space: commas and semicolons are text") {
    CHECK(split("x,y 1;2 [3]", true, Delimiter::Space) == V{"x,y", "1;2", "3"});
  }

  TEST_CASE("a newline in an argument separates") {
    CHECK(split("[[1, 0],\n [0, 1]]", false) == V{"1", "0", "0", "1"});
  }

  TEST_CASE("text that Python prints: call names and dtype are ignored like brackets") {
    CHECK(split("array([1., 0., 0., 0.])") == V{"1.", "0.", "0.", "0."});
    CHECK(split("array([1., 0.], dtype=float32)") == V{"1.", "0."});
    CHECK(split("tensor([[1., 0.], [0., 1.]], dtype=torch.float64)") == V{"1.", "0.", "0.", "1."});
    CHECK(split("[np.float64(0.5), np.float64(-0.5)]") == V{"0.5", "-0.5"});
    CHECK(split("np.float64(nan)") == V{"nan"});
    CHECK(split("geometry_msgs.msg.Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)") ==
          V{"x=0.0", "y=0.0", "z=0.0", "w=1.0"});
    CHECK(split("Pose(orientation=Quaternion(x=0.0))") == V{"orientation=Quaternion", "x=0.0"});
    CHECK(split("array([1., 0.]) array([0., 1.])", false) == V{"1.", "0.", "0.", "1."});
    CHECK(split("1, array([])") == V{"1", ""});  // as "1, []"
    // Not calls: a name that is a number, a name before other text, a space before '('.
    CHECK(split("nan(1) 0") == V{"nan", "1", "0"});
    CHECK(split("inf(2)") == V{"inf", "2"});
    CHECK(split("quat(w) quat(x)") == V{"quat", "w", "quat", "x"});
    CHECK(split("Rotation (1)") == V{"Rotation", "1"});
    CHECK(split("2x(1)") == V{"2x", "1"});
    CHECK(split("f(\"a\")") == V{"f", "a"});
    CHECK(split("# array([1.])") == V{});
    CHECK(split("\"array([1.])\" 2") == V{"array([1.])", "2"});
    // One separator: a CSV's words are kept.
    CHECK(split("link(2),1,0", true, Delimiter::Comma) == V{"link(2)", "1", "0"});
    CHECK(split("quat(w),x=1", true, Delimiter::Comma) == V{"quat(w)", "x=1"});
  }

  TEST_CASE("python_call, named_field, gives_number") {
    CHECK(python_call("array([1.])") == 5);
    CHECK(python_call("geometry_msgs.msg.Quaternion(x=0.0)") == 28);
    CHECK(python_call("np.float64(0.5)") == 10);
    CHECK(python_call("np.float64(0.5)", false) == 0);
    CHECK(python_call("Pose(position=Point(x=1))", false) == 4);
    CHECK(python_call("f( [1])") == 1);
    CHECK(python_call("nan(1)") == 0);
    CHECK(python_call("quat(w)") == 0);
    CHECK(python_call("f(a.b=1)") == 0);
    CHECK(python_call("f(") == 0);
    CHECK(python_call("f") == 0);
    CHECK(python_call("(1)") == 0);
    CHECK(python_call(".f(1)") == 0);
    REQUIRE(named_field("x=0.5"));
    CHECK(named_field("x=0.5")->name == "x");
    CHECK(named_field("x=0.5")->value == "0.5");
    CHECK(named_field("roll=")->value.empty());
    CHECK_FALSE(named_field("=1"));
    CHECK_FALSE(named_field("1=1"));
    CHECK_FALSE(named_field("a.b=1"));
    CHECK_FALSE(named_field("x"));
    CHECK(gives_number("1e3"));
    CHECK(gives_number("w=1"));
    CHECK(gives_number("w=nan"));
    CHECK_FALSE(gives_number("w=a"));
    CHECK_FALSE(gives_number("qw"));
  }

  TEST_CASE("the first line chooses the separator") {
    CHECK(detect_delimiter("joint name,qw,qx,qy,qz") == Delimiter::Comma);
    CHECK(detect_delimiter("1,0,0,0") == Delimiter::Comma);
    CHECK(detect_delimiter("1, 0, 0, 0") == Delimiter::Comma);
    CHECK(detect_delimiter("name;qw;qx") == Delimiter::Semicolon);
    CHECK(detect_delimiter("1 0 0 0") == Delimiter::Any);
    CHECK(detect_delimiter("\"a, b\" 1 0 0 0") == Delimiter::Any);  // inside quotes
    CHECK(detect_delimiter("1 0 0 0 # x, y") == Delimiter::Any);    // inside a comment
    CHECK(detect_delimiter("1,0;0,0") == Delimiter::Any);           // both: the mixture
    CHECK(detect_delimiter("[1, 0, 0, 0]") == Delimiter::Any);      // a pasted array
    CHECK(detect_delimiter("  (20; 0; 0)") == Delimiter::Any);
    CHECK(detect_delimiter("1 0 0; 0 1 0; 0 0 1") == Delimiter::Any);  // rows of numbers
    CHECK(detect_delimiter("left arm;1;0") == Delimiter::Semicolon);
    // Python's prints of arrays and messages are the mixture; a label before numbers is not.
    CHECK(detect_delimiter("array([1., 0., 0., 0.])") == Delimiter::Any);
    CHECK(detect_delimiter("geometry_msgs.msg.Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)") == Delimiter::Any);
    CHECK(detect_delimiter("link(2),1,0,0,0") == Delimiter::Comma);
    CHECK(detect_delimiter("quat(w),quat(x),quat(y),quat(z)") == Delimiter::Comma);
  }

  TEST_CASE("the fast path follows the separator") {
    double v[4];
    CHECK(simple_numbers("1,0,0,0", 4, v, Delimiter::Comma));
    CHECK(simple_numbers(" 1 , 0,0 ,0 ", 4, v, Delimiter::Comma));
    CHECK_FALSE(simple_numbers("1 0 0 0", 4, v, Delimiter::Comma));
    CHECK_FALSE(simple_numbers("1;0;0;0", 4, v, Delimiter::Comma));
    CHECK_FALSE(simple_numbers("1,0,0,0,", 4, v, Delimiter::Comma));
    CHECK(simple_numbers("1;0;0;0", 4, v, Delimiter::Semicolon));
    CHECK(simple_numbers("1\t0 \t0\t0", 4, v, Delimiter::Tab));
    CHECK_FALSE(simple_numbers("1 0\t0\t0", 4, v, Delimiter::Tab));
    CHECK(simple_numbers("1 0 0 0", 4, v, Delimiter::Space));
    CHECK_FALSE(simple_numbers("1,0,0,0", 4, v, Delimiter::Space));
    CHECK(simple_numbers("1, 0;0 0", 4, v, Delimiter::Any));
    CHECK(v[0] == 1);
    std::string_view first;  // the first number's text, as written
    CHECK(simple_numbers(" \t0.70000000000000007 , 0,0 ,0 ", 4, v, Delimiter::Comma, &first));
    CHECK(first == "0.70000000000000007");
    CHECK(simple_numbers("+1e-3\t0 0 0", 4, v, Delimiter::Any, &first));
    CHECK(first == "+1e-3");
  }

  TEST_CASE("the fast path with a first field read as a common decimal, or left unparsed") {
    double v[5] = {7, 7, 7, 7, 7};
    std::string_view first;
    rotconv::core::Decimal d;
    bool read = false;
    CHECK(simple_numbers_after_first(" 0.029999999999999999  1 0 0 0", 5, v, Delimiter::Any, first, &d, &read));
    CHECK(read);
    CHECK(first == "0.029999999999999999");
    CHECK((d.mantissa == 29999999999999999 && d.decimals == 18));
    CHECK((v[0] == 7 && v[1] == 1 && v[4] == 0));  // the first is the caller's
    CHECK(simple_numbers_after_first("-.5,1,0,0,0", 5, v, Delimiter::Comma, first, &d, &read));
    CHECK((read && first == "-.5" && d.mantissa == -5 && d.decimals == 1));
    // Not a common decimal, or not the whole field: the field's text, unread.
    for (const char* line : {"1e3 1 0 0 0", "1.5x 1 0 0 0", "12345678901234567890 1 0 0 0", "nan 1 0 0 0", "+ 1 0 0 0"}) {
      CAPTURE(line);
      CHECK(simple_numbers_after_first(line, 5, v, Delimiter::Any, first, &d, &read));
      CHECK(!read);
      CHECK(first == std::string_view(line).substr(0, std::string_view(line).find(' ')));
    }
    // The field still ends where it must.
    CHECK_FALSE(simple_numbers_after_first("1.5[ 1 0 0 0", 5, v, Delimiter::Any, first, &d, &read));
    CHECK_FALSE(simple_numbers_after_first("1.5 1 0 0 0", 5, v, Delimiter::Comma, first, &d, &read));
    CHECK_FALSE(simple_numbers_after_first("1.5 1 0 0", 5, v, Delimiter::Any, first, &d, &read));
  }
}
