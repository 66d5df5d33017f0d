// The JSON record stream (io/json_input): how it cuts a stream into records across the refills
// of its buffer (JSON lines and one array, through a file and through a pipe written in odd
// pieces; records that straddle its 256 KiB block, a record bigger than the block), where it
// says each record and number is, the carried members' text, what it does after a bad record,
// and is_json_number.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "cli/temp_file.hpp"
#include "io/json_input.hpp"
#include "io/number.hpp"
#include "io/ros_stamp.hpp"

using namespace rotconv;
using namespace rotconv::io;

using rotconv::test::TempFile;

namespace {

JsonQuery quat_query(bool carry = false) {
  JsonQuery q;
  JsonSlot s;
  s.kind = JsonSlot::Kind::Rotation;
  s.form = *core::parse_form("quat");
  s.count = 4;
  q.slots.push_back(s);
  q.carry = carry;
  return q;
}

struct Read {
  std::vector<JsonRecord> records;  // text and numbers copied into `kept`
  std::vector<std::string> kept;
  std::vector<std::vector<std::string>> numbers;
  std::vector<std::vector<TextPosition>> number_at;
  std::vector<std::vector<std::pair<std::string, std::string>>> members;
  std::vector<std::string> problems;  // "L:C what" (Bad), "stop L:C what" (Stop)
  std::vector<InputErrorKind> kinds;  // each problem's
  int error = 0;
};

std::string place(const TextPosition& p) { return std::to_string(p.line) + ":" + std::to_string(p.column); }

// Problems one a line (doctest shows a string when a check fails).
std::string all(const std::vector<std::string>& problems) {
  std::string out;
  for (const auto& p : problems) out += p + "\n";
  return out;
}

// Every record of the stream on `fd` (after `prefix`).
Read read_all(int fd, std::string prefix = {}, JsonQuery query = quat_query()) {
  JsonRecordStream stream(fd, std::move(prefix), std::move(query));
  Read out;
  JsonRecord r;
  JsonProblem problem;
  for (;;) {
    const auto status = stream.next(r, problem);
    if (status == JsonRecordStream::Status::End) break;
    if (status == JsonRecordStream::Status::Bad) {
      out.problems.push_back(place(problem.at) + " " + problem.what);
      out.kinds.push_back(problem.kind);
      continue;
    }
    if (status == JsonRecordStream::Status::Stop) {
      out.problems.push_back("stop " + place(problem.at) + " " + problem.what);
      out.kinds.push_back(problem.kind);
      break;
    }
    out.kept.emplace_back(r.text);
    out.records.push_back(r);
    std::vector<std::string> n;
    std::vector<TextPosition> at;
    for (std::size_t k = 0; k < r.numbers.size(); ++k) {
      n.emplace_back(r.numbers[k]);
      at.push_back(r.position(r.offsets[k]));
      // Each number's text is where its offset says, in the record's text (a stamp's offset is
      // its object's).
      if (k == 0 && r.stamp) CHECK(r.text[r.offsets[k]] == '{');
      else CHECK(r.text.substr(r.offsets[k], r.numbers[k].size()) == r.numbers[k]);
      // Its value is what io::parse_number makes of its text, to the bit (NaN where it makes
      // none), whichever parser the walk used.
      REQUIRE(r.values.size() == r.numbers.size());
      double v = 0;
      if (parse_number(r.numbers[k], v) == NumberError::None) CHECK(std::bit_cast<std::uint64_t>(r.values[k]) == std::bit_cast<std::uint64_t>(v));
      else CHECK(std::isnan(r.values[k]));
    }
    out.numbers.push_back(n);
    out.number_at.push_back(at);
    std::vector<std::pair<std::string, std::string>> m;
    for (const auto& member : r.members) m.emplace_back(member.key, member.text);
    out.members.push_back(m);
  }
  out.error = stream.error();
  return out;
}

Read read_text(const std::string& text, JsonQuery query = quat_query()) {
  TempFile f(text);
  const int fd = ::open(f.path.c_str(), O_RDONLY);
  REQUIRE(fd >= 0);
  Read r = read_all(fd, {}, std::move(query));
  ::close(fd);
  return r;
}

// The same bytes through a pipe, written `piece` bytes at a time by another thread.
Read read_piped(const std::string& text, std::size_t piece, JsonQuery query = quat_query()) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  std::thread writer([&] {
    for (std::size_t at = 0; at < text.size();) {
      const ssize_t n = ::write(fds[1], text.data() + at, std::min(piece, text.size() - at));
      if (n <= 0) break;
      at += static_cast<std::size_t>(n);
    }
    ::close(fds[1]);
  });
  Read r = read_all(fds[0], {}, std::move(query));
  writer.join();
  ::close(fds[0]);
  return r;
}

// N records of varying length (a padding member of 0 to 997 bytes), one a line or as one array
// (one record a line after the '[').
std::string many(int n, bool array) {
  std::string s = array ? "[\n" : "";
  for (int k = 0; k < n; ++k) {
    const std::string pad(static_cast<std::size_t>(k * 37 % 998), 'p');
    s += "{\"quat\":[" + std::to_string(k) + ",0,0,0],\"pad\":\"" + pad + "\"}";
    if (array && k + 1 < n) s += ",";
    s += "\n";
  }
  if (array) s += "]\n";
  return s;
}

void check_many(const Read& r, int n, bool array) {
  REQUIRE(r.problems.empty());
  REQUIRE(r.records.size() == static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    CHECK(r.numbers[i][0] == std::to_string(k));
    CHECK(r.numbers[i][1] == "0");
    const long line = k + 1 + (array ? 1 : 0);
    CHECK(r.records[i].at.line == line);
    CHECK(r.records[i].at.column == 1);
    CHECK(place(r.number_at[i][0]) == std::to_string(line) + ":10");
  }
}

}  // namespace

TEST_SUITE("json_input") {
  TEST_CASE("JSON lines and one array across refills: records straddling the block, from a file and a pipe") {
    // 3000 records of about 500 bytes: 1.5 MB, six blocks of 256 KiB and more.
    for (bool array : {false, true}) {
      CAPTURE(array);
      const std::string text = many(3000, array);
      REQUIRE(text.size() > 5 * (std::size_t{1} << 18));
      check_many(read_text(text), 3000, array);
      for (std::size_t piece : {std::size_t{1} << 16, std::size_t{4093}, std::size_t{1} << 20}) {
        CAPTURE(piece);
        check_many(read_piped(text, piece), 3000, array);
      }
    }
  }

  TEST_CASE("a record bigger than the block, between small ones") {
    const std::string big(3 * (std::size_t{1} << 18) + 12345, 'b');
    const std::string text =
        "{\"quat\":[1,0,0,0]}\n{\"pad\":\"" + big + "\",\n \"quat\":[2,0,0,0]}\n{\"quat\":[3,0,0,0]}\n";
    for (int piped = 0; piped < 2; ++piped) {
      const Read r = piped ? read_piped(text, 65536, quat_query(true)) : read_text(text, quat_query(true));
      REQUIRE(r.problems.empty());
      REQUIRE(r.records.size() == 3);
      CHECK(r.numbers[1][0] == "2");
      CHECK(place(r.records[1].at) == "2:1");
      CHECK(place(r.number_at[1][0]) == "3:10");
      CHECK(place(r.records[2].at) == "4:1");
      REQUIRE(r.members[1].size() == 2);
      CHECK(r.members[1][0].first == "pad");
      CHECK(r.members[1][0].second == "\"pad\":\"" + big + "\"");
      CHECK(r.members[1][1].second == "\"quat\":[2,0,0,0]");
    }
  }

  TEST_CASE("the bytes read before (the detection's) come first") {
    TempFile f("0,0,0]}\n{\"quat\":[2,0,0,0]}\n");
    const int fd = ::open(f.path.c_str(), O_RDONLY);
    const Read r = read_all(fd, "\n{\"quat\":[1,");
    ::close(fd);
    REQUIRE(r.records.size() == 2);
    CHECK(r.numbers[0][0] == "1");
    CHECK(place(r.records[0].at) == "2:1");
    CHECK(place(r.records[1].at) == "3:1");
  }

  TEST_CASE("positions: lines and columns in bytes, over CRLF, tabs, blanks, a byte order mark") {
    const Read r =
        read_text("\xEF\xBB\xBF{\"quat\":[1,0,0,0]}\r\n\r\n\t  {\"quat\":\r\n  [2, 0,\t0,0]} {\"quat\":[3,0,0,0]}");
    REQUIRE(r.records.size() == 3);
    CHECK(place(r.records[0].at) == "1:1");  // the mark is no column
    CHECK(place(r.records[1].at) == "3:4");
    CHECK(place(r.number_at[1][0]) == "4:4");
    CHECK(place(r.number_at[1][2]) == "4:10");
    CHECK(place(r.records[2].at) == "4:16");
    CHECK(place(r.number_at[2][3]) == "4:31");
  }

  TEST_CASE("the carried members: each `\"key\": value` as written, keys decoded") {
    const Read r = read_text(
        "{ \"a\" : 1 , \"quat\":[1,0,0,0],\"b\":{\"c\":[1,{\"d\":2}]},\"s\":\"x,y:z}\\\"\",\"k\\u00e9y\":[],\n"
        "  \"e\":-0.0e+0 }\n",
        quat_query(true));
    REQUIRE(r.records.size() == 1);
    const std::vector<std::pair<std::string, std::string>> want = {
        {"a", "\"a\" : 1"},
        {"quat", "\"quat\":[1,0,0,0]"},
        {"b", "\"b\":{\"c\":[1,{\"d\":2}]}"},
        {"s", "\"s\":\"x,y:z}\\\"\""},
        {"k\xC3\xA9y", "\"k\\u00e9y\":[]"},
        {"e", "\"e\":-0.0e+0"},
    };
    CHECK(r.members[0] == want);
    // Without carry, no members.
    CHECK(read_text("{\"quat\":[1,0,0,0],\"a\":1}").members[0].empty());
  }

  TEST_CASE("after a bad record: JSON lines read on at the next line, an array stops") {
    const Read lines = read_text(
        "{\"quat\":[1,0,0,0]}\n{\"quat\":[1,0,0,0]]\n{\"quat\":\"x\n{\"quat\":[2,0,0,0]}\n5\n{\"quat\":[3,0,0,0]}\n");
    CHECK(all(lines.problems) == all({
                                "2:18 expected '}' to close the object, found ']'",
                                "3:9 a string has no closing quote before the line ends",
                                "5:1 expected a JSON object (a record) or an array of them, found '5'",
                            }));
    REQUIRE(lines.records.size() == 3);
    CHECK(lines.numbers[2][0] == "3");
    const Read array = read_text("[{\"quat\":[1,0,0,0]},\n {\"quat\":[1,0,0,0]]},\n {\"quat\":[2,0,0,0]}]\n");
    CHECK(all(array.problems) == all({"stop 2:19 expected '}' to close the object, found ']'"}));
    CHECK(array.records.size() == 1);
    const Read open = read_text("[{\"quat\":[1,0,0,0]}");
    CHECK(all(open.problems) == all({"stop 1:1 this array is not closed: the input ends inside it"}));
  }

  TEST_CASE("each problem says its kind (what cli adds to the message is decided by it, not by the words)") {
    using K = InputErrorKind;
    const std::pair<const char*, K> cases[] = {
        {"{1, 0, 0, 0}\n", K::Syntax},                     // simdjson: a misplaced ',' or ':'
        {"{\"quat\": +1}\n", K::Syntax},                   // a word that is no JSON value
        {"{\"quat\":[1,0,0,0],\"k\":tru}\n", K::Syntax},    // true misspelt
        {"{\"quat\":[1,0,0,0],\"k\":\"\\q\"}\n", K::Syntax},  // a bad escape
        {"{\"quat\":[1,0,0,0]]\n", K::Syntax},              // a bracket that does not match
        {"{\"quat\":\"x\n", K::Syntax},                     // a string cut by the line end
        {"{\"quat\":[1,0,0,0]\n", K::Framing},              // the input ends inside the object
        {"[{\"quat\":[1,0,0,0]} 5]\n", K::Framing},         // no ',' between the array's records
        {"{\"quat\":[01,0,0,0]}\n", K::Number},             // not JSON's grammar of numbers
        {"{\"quat\":[1,0,0,0],\"k\":\"\xff\"}\n", K::Encoding},  // not UTF-8
        {"{\"quat\":[1,0,0,0],\"k\":\"\x01\"}\n", K::Encoding},  // a raw control character
        {"{\"quat\":[1,0,0]}\n", K::Record},                // well-formed, not the record asked for
        {"{\"q\":[1,0,0,0]}\n", K::Record},
        {"{\"quat\":\"x\"}\n", K::Record},
    };
    for (const auto& c : cases) {
      // Not a structured binding: CAPTURE's lambda cannot name one under clang 14.
      const std::string text = c.first;
      CAPTURE(text);
      const Read r = read_text(text);
      REQUIRE(r.kinds.size() == 1);
      CHECK(r.kinds[0] == c.second);
    }
  }

  TEST_CASE("JSON lines: a record cut short at the end of its line is bad there, the next line is read next") {
    // The next line starts a record ('{', or '[' then '{'): the record before it was cut short.
    const std::string text =
        "{\"quat\":[1,0,0,0]}\n{\"t\":1,\"quat\":[1,0,\n{\"quat\":[2,0,0,0]}\n  [{\"quat\":[3,0,0,0]}]\n"
        "{\"quat\":[4,0,0,0],\n[ {\"quat\":[5,0,0,0]}]\n{\"quat\":[6,\n";
    const std::vector<std::string> problems = {
        "2:1 this object is not closed at the end of its line, and the next line starts a new record",
        "5:1 this object is not closed at the end of its line, and the next line starts a new record",
        "stop 7:1 this object is not closed: the input ends inside it",
    };
    const Read file = read_text(text);
    CHECK(file.problems == problems);
    REQUIRE(file.numbers.size() == 4);
    CHECK(file.numbers[3][0] == "5");
    CHECK(place(file.records[1].at) == "3:1");
    // The same a byte at a time through a pipe: the look at the next line reads across refills.
    for (std::size_t piece : {std::size_t{1}, std::size_t{7}}) {
      CAPTURE(piece);
      const Read piped = read_piped(text, piece);
      CHECK(piped.problems == problems);
      CHECK(piped.numbers.size() == 4);
    }
  }

  TEST_CASE("JSON lines: a record may go on over lines that do not start a record") {
    const Read r = read_text("{\"quat\":[1,0,0,0]}\n{\"quat\":\n  [2,0,0,0],\n \"a\":{\"b\":\n\n  1}}\n");
    CHECK(r.problems.empty());
    REQUIRE(r.records.size() == 2);
    CHECK(r.numbers[1][0] == "2");
    // But a line that starts a record ends the one before, even one that would close later.
    const Read cut = read_text("{\"quat\":[1,0,0,0]}\n{\"quat\":[2,0,0,0],\"a\":[\n{\"c\":1}]}\n{\"quat\":[3,0,0,0]}\n");
    CHECK(all(cut.problems) == all({
                              "2:1 this object is not closed at the end of its line, and the next line starts a new record",
                              "3:1 the record has none of: a member \"quat\"; members w x y z (it has c)",
                              "3:8 expected a JSON object (a record) or an array of them, found ']'"}));
    CHECK(cut.records.size() == 2);
  }

  TEST_CASE("the first record cut short: the input is JSON lines from there") {
    const Read r = read_text("{\"quat\":[1,0,\n{\"quat\":[2,0,0,0]}\nx\n{\"quat\":[3,0,0,0]}\n");
    CHECK(all(r.problems) == all({
                            "1:1 this object is not closed at the end of its line, and the next line starts a new record",
                            "3:1 expected a JSON object (a record) or an array of them, found 'x'"}));
    CHECK(r.records.size() == 2);
  }

  TEST_CASE("the layout: JSON lines when the first value is one line and the next starts on a later one") {
    auto layout = [](const std::string& text) {
      TempFile f(text);
      const int fd = ::open(f.path.c_str(), O_RDONLY);
      JsonRecordStream stream(fd, {}, quat_query());
      JsonRecord r;
      JsonProblem problem;
      while (stream.next(r, problem) != JsonRecordStream::Status::End) {
      }
      ::close(fd);
      return stream.layout();
    };
    using L = JsonRecordStream::Layout;
    CHECK(layout("{\"quat\":[1,0,0,0]}\n{\"quat\":[1,0,0,0]}\n") == L::Lines);
    CHECK(layout("{\"quat\":[1,0,0,0]}\n\n\n  {\"quat\":[1,0,0,0]}") == L::Lines);
    CHECK(layout("[{\"quat\":[1,0,0,0]}, {\"quat\":[1,0,0,0]}]\n[{\"quat\":[1,0,0,0]}]\n") == L::Lines);
    CHECK(layout("{\"quat\":[1,0,0,0]}{\"quat\":[1,0,0,0]}\n{\"quat\":[1,0,0,0]}\n") == L::Free);
    CHECK(layout("{\n  \"quat\": [1, 0, 0, 0]\n}\n{\"quat\":[1,0,0,0]}\n") == L::Free);
    CHECK(layout("[\n{\"quat\":[1,0,0,0]},\n{\"quat\":[1,0,0,0]}\n]\n") == L::Free);
    CHECK(layout("[{\"quat\":[1,0,0,0]},\n{\"quat\":[1,0,0,0]}]\n") == L::Free);
    CHECK(layout("{\"quat\":[1,0,0,0]}\n") == L::Unknown);  // one value: nothing to decide
  }

  TEST_CASE("pretty-printed records keep their lines, nested arrays of objects too") {
    const Read r = read_text(
        "{\n  \"quat\": [1, 0, 0, 0],\n  \"list\": [\n    {\n      \"b\": 1\n    },\n    {\"b\": 2}\n  ]\n}\n"
        "{\n  \"quat\": [2, 0, 0, 0]\n}\n");
    CHECK(r.problems.empty());
    REQUIRE(r.records.size() == 2);
    CHECK(place(r.records[1].at) == "10:1");
    // A byte where a record should start stops such an input (there is no line to start at).
    const Read bad = read_text("{\n  \"quat\": [1, 0, 0, 0]\n}\nx\n{\n  \"quat\": [2, 0, 0, 0]\n}\n");
    CHECK(all(bad.problems) == all({"stop 4:1 expected a JSON object (a record) or an array of them, found 'x'; reading "
                                                   "stops here, as the input is not JSON lines"}));
    CHECK(bad.records.size() == 1);
  }

  TEST_CASE("JSON lines: an error in an array ends at the end of its line") {
    const Read r = read_text(
        "[{\"quat\":[1,0,0,0]}]\n[{\"quat\":[2,0,0,0]} {\"quat\":[9,0,0,0]}]\n[{\"quat\":[3,0,0,0]},]\n"
        "[{\"quat\":[4,0,0,0]]}]\n[{\"quat\":[5,0,0,0]}]\n");
    CHECK(all(r.problems) == all({
                            "2:21 expected ',' or ']' after a record of the array, found '{'",
                            "3:21 expected an object (a record) after ',', found ']'",
                            "4:19 expected '}' to close the object, found ']'",
                        }));
    REQUIRE(r.records.size() == 4);
    CHECK(r.numbers[3][0] == "5");
  }

  TEST_CASE("control characters: said at their byte at once, in a string or out (a file of NUL bytes ends)") {
    using namespace std::string_literals;
    const Read r = read_text("{\"quat\":[1,0,0,0]}\n{\"quat\":[1,\0,0,0]}\n{\"s\":\"a\x1b[0m\",\"quat\":[2,0,0,0]}\n"
                             "\0\0\0\n{\"quat\":[3,0,0,0]}\n\x7f\n{\"quat\":[4,0,0,0]}\n"s);
    CHECK(all(r.problems) == all({
                            "2:12 the control character 0x00 is not JSON",
                            "3:8 a string holds the control character 0x1B unescaped (JSON writes it \\u001b)",
                            "4:1 expected a JSON object (a record) or an array of them, found the byte 0x00",
                            "6:1 expected a JSON object (a record) or an array of them, found the byte 0x7F",
                        }));
    REQUIRE(r.records.size() == 3);
    CHECK(r.numbers[2][0] == "4");
    // Where the layout is not JSON lines, a byte where a record should start stops the input.
    const Read zeros = read_text(std::string(100000, '\0'));
    CHECK(zeros.problems ==
          std::vector<std::string>{"stop 1:1 expected a JSON object (a record) or an array of them, found the byte 0x00"});
  }

  TEST_CASE("a bad line is said before the rest of it is read (it may never end)") {
    int fds[2];
    REQUIRE(::pipe(fds) == 0);
    const std::string first = "{\"quat\":[1,0,0,0]}\n{\"quat\":]";
    REQUIRE(::write(fds[1], first.data(), first.size()) == static_cast<ssize_t>(first.size()));
    JsonRecordStream stream(fds[0], {}, quat_query());
    JsonRecord r;
    JsonProblem problem;
    CHECK(stream.next(r, problem) == JsonRecordStream::Status::Record);
    // Nothing more is written yet (the writer is still there): the problem comes all the same.
    CHECK(stream.next(r, problem) == JsonRecordStream::Status::Bad);
    CHECK(place(problem.at) == "2:9");  // at the ']'
    const std::string rest = "...]\n{\"quat\":[2,0,0,0]}\n";
    REQUIRE(::write(fds[1], rest.data(), rest.size()) == static_cast<ssize_t>(rest.size()));
    ::close(fds[1]);
    REQUIRE(stream.next(r, problem) == JsonRecordStream::Status::Record);
    CHECK(r.numbers[0] == "2");
    CHECK(stream.next(r, problem) == JsonRecordStream::Status::End);
    ::close(fds[0]);
  }

  TEST_CASE("\"units\" is read for every form: deg or rad, else the record is bad") {
    const Read r = read_text(
        "{\"quat\":[1,0,0,0],\"units\":\"rad\"}\n{\"quat\":[1,0,0,0],\"units\":\"m\"}\n{\"units\":1,\"quat\":[1,0,0,0]}\n"
        "{\"quat\":[1,0,0,0],\"units\":\"deg\",\"units\":\"deg\"}\n{\"quat\":[1,0,0,0],\"units\":\"\\u001b[2J\"}\n");
    CHECK(all(r.problems) == all({
                            "2:27 \"units\" must be \"deg\" or \"rad\", found \"m\"",
                            "3:10 \"units\" must be \"deg\" or \"rad\", found a number",
                            "4:33 member \"units\" appears twice",
                            "5:27 \"units\" must be \"deg\" or \"rad\", found \"\\x1b[2J\"",
                        }));
    REQUIRE(r.records.size() == 1);
    REQUIRE(r.records[0].unit.has_value());
    CHECK(*r.records[0].unit == core::AngleUnit::Radians);
  }

  TEST_CASE("names in messages: control characters and broken UTF-8 escaped") {
    const Read r = read_text("{\"a\\u001b[31m\":1,\"b\x7f\":2}\n");
    CHECK(all(r.problems) == all({
                            "1:1 the record has none of: a member \"quat\"; members w x y z (it has a\\x1b[31m, b\\x7f)"}));
  }

  TEST_CASE("a ROS stamp as the time: exact seconds S.NNNNNNNNN, the stamp object's place") {
    JsonQuery q = quat_query();
    q.extra = {"header", "stamp"};
    q.extra_option = "--time-col";
    q.stamps = true;
    const Read r = read_text(
        "{\"header\":{\"stamp\":{\"sec\":1700000000,\"nanosec\":5}},\"quat\":[1,0,0,0]}\n"
        "{\"header\":{\"stamp\":{\"nsecs\":500000000,\"secs\":-1}},\"quat\":[1,0,0,0]}\n"
        "{\"header\":{\"stamp\":12.5},\"quat\":[1,0,0,0]}\n"
        "{\"header\":{\"stamp\":{\"sec\":1,\"nanosec\":1000000000}},\"quat\":[1,0,0,0]}\n"
        "{\"header\":{\"stamp\":{\"sec\":1,\"nsecs\":0}},\"quat\":[1,0,0,0]}\n"
        "{\"header\":{\"stamp\":{\"sec\":1,\"nanosec\":0,\"frame_id\":\"map\"}},\"quat\":[1,0,0,0]}\n"
        "{\"header\":{\"stamp\":{\"sec\":1.5,\"nanosec\":0}},\"quat\":[1,0,0,0]}\n"
        "{\"header\":{\"stamp\":{\"sec\":1}},\"quat\":[1,0,0,0]}\n"
        "{\"header\":{\"stamp\":{}},\"quat\":[1,0,0,0]}\n"
        "{\"header\":{\"stamp\":{\"sec\":1,\"nanosec\":\"0\"}},\"quat\":[1,0,0,0]}\n"
        "{\"header\":{\"stamp\":{\"sec\":1,\"sec\":2,\"nanosec\":0}},\"quat\":[1,0,0,0]}\n"
        "{\"header\":{\"stamp\":\"now\"},\"quat\":[1,0,0,0]}\n",
        q);
    CHECK(all(r.problems) == all({
                            "4:39 \"nanosec\" must be a whole number of nanoseconds from 0 to 999999999, found '1000000000'",
                            "5:29 \"nsecs\" is a ROS 1 name, and this stamp's first member a ROS 2 one: a ROS stamp has "
                            "the members \"sec\" and \"nanosec\" (ROS 2) or \"secs\" and \"nsecs\" (ROS 1)",
                            "6:41 a ROS stamp has the members \"sec\" and \"nanosec\" (ROS 2) or \"secs\" and \"nsecs\" "
                            "(ROS 1), found \"frame_id\"",
                            "7:27 \"sec\" must be a whole number of seconds (digits, no fraction or exponent), found '1.5'",
                            "8:20 this ROS stamp has \"sec\" and no \"nanosec\" (it needs both)",
                            "9:20 a ROS stamp has the members \"sec\" and \"nanosec\" (ROS 2) or \"secs\" and \"nsecs\" "
                            "(ROS 1); this object has none",
                            "10:39 \"nanosec\" must be a number, found a string",
                            "11:29 member \"sec\" appears twice",
                            "12:20 \"stamp\" must be a number or a ROS stamp ({\"sec\": S, \"nanosec\": N}), found a string",
                        }));
    REQUIRE(r.records.size() == 3);
    CHECK(r.numbers[0][0] == "1700000000.000000005");
    CHECK(r.records[0].stamp);
    CHECK(place(r.number_at[0][0]) == "1:20");  // the stamp object's '{'
    CHECK(r.numbers[1][0] == "-0.500000000");
    CHECK(r.numbers[2][0] == "12.5");
    CHECK(!r.records[2].stamp);
  }

  TEST_CASE("stamp_seconds: exact, nine decimals, the sign of the sum") {
    CHECK(stamp_seconds("0", "0") == "0.000000000");
    CHECK(stamp_seconds("1700000000", "123456789") == "1700000000.123456789");
    CHECK(stamp_seconds("1", "5") == "1.000000005");
    CHECK(stamp_seconds("-1", "500000000") == "-0.500000000");
    CHECK(stamp_seconds("-1", "0") == "-1.000000000");
    CHECK(stamp_seconds("-10", "1") == "-9.999999999");
    CHECK(stamp_seconds("-100", "999999999") == "-99.000000001");
    CHECK(stamp_seconds("-0", "250000000") == "0.250000000");
    CHECK(stamp_seconds("-0", "0") == "0.000000000");
    CHECK(stamp_seconds("007", "000000042") == "7.000000042");  // leading zeros (YAML may write them)
    CHECK(stamp_seconds("123456789012345678901234567890", "1") == "123456789012345678901234567890.000000001");
    CHECK(stamp_seconds("-123456789012345678901234567890", "1") == "-123456789012345678901234567889.999999999");
  }

  TEST_CASE("a string's backslash escapes the next byte alone") {
    const Read r = read_text("{\"s\":\"\\\\\",\"quat\":[1,0,0,0]}\n{\"s\":\"\\u00e9 \\\" \\\\\",\"quat\":[2,0,0,0]}\n",
                             quat_query(true));
    REQUIRE(r.problems.empty());
    REQUIRE(r.records.size() == 2);
    CHECK(r.members[1][0].second == "\"s\":\"\\u00e9 \\\" \\\\\"");
  }

  TEST_CASE("a read error ends the stream with its errno") {
    const int fd = ::open("/", O_RDONLY | O_DIRECTORY);
    REQUIRE(fd >= 0);
    const Read r = read_all(fd);
    ::close(fd);
    CHECK(r.records.empty());
    CHECK(r.error != 0);
  }

  TEST_CASE("is_json_number: RFC 8259's grammar") {
    for (const char* good : {"0", "-0", "1", "-1", "10", "1.5", "-0.25", "1e5", "1E5", "1e+5", "1e-5", "0.0e0",
                             "123456789012345678901234567890", "1e999", "-1e-99999999999999999999"})
      CHECK_MESSAGE(is_json_number(good), good);
    for (const char* bad : {"", "-", "01", "-01", "00", "1.", ".5", "+1", "1e", "1e+", "1E-", "0x10", "NaN",
                            "Infinity", "-Infinity", " 1", "1 ", "--1", "1.5.5", "1e5e5", "1,5", "٣"})
      CHECK_MESSAGE(!is_json_number(bad), bad);
  }
}

TEST_CASE("json input: numbers parsed once, as io::parse_number parses their text") {
  // Beside the digits the benchmark writes: the edges of a double (subnormals, the largest,
  // beyond it), -0, long mantissas that round either way, exponents with signs and zeros.
  const char* numbers[] = {"0", "-0", "0.0", "-0.0", "1", "-1", "0.5", "1e0", "1E+2", "1e-2", "0.021976403299257409",
                           "-0.29909971492532339", "123456789012345678901234567890", "2.2250738585072014e-308",
                           "2.2250738585072011e-308", "4.9406564584124654e-324", "2e-324", "1e-400", "-1e-400",
                           "1.7976931348623157e308", "1.7976931348623158e308", "1.7976931348623159e308", "1e309",
                           "-1e400", "9007199254740993", "0.1000000000000000055511151231257827021181583404541015625",
                           "0.10000000000000000555111512312578270211815834045410156250000001", "1e00000000000000002",
                           "0.000000000000000000000000000000000000000000001",
                           // More than 19 significant digits after leading zeros: simdjson 3.0.1
                           // misreads these (-0.00061171119673962581 for the first).
                           "-0.0098350832335944016156", "0.01118712618909101112299e24",
                           "-0.081131350914172830084770349"};
  std::string text;
  for (const char* n : numbers) text += std::string("{\"quat\": [") + n + ", 0, 0, 1]}\n";
  const Read r = read_text(text);  // read_all compares each value with parse_number's
  CHECK(all(r.problems) == "");
  REQUIRE(r.numbers.size() == std::size(numbers));
  for (std::size_t k = 0; k < std::size(numbers); ++k) CHECK(r.numbers[k][0] == numbers[k]);
  CHECK(std::isnan(r.records[22].values[0]));  // 1e309: no double holds it
  CHECK(!std::signbit(r.records[1].values[0]));  // -0 is 0, as parse_number gives it
}
