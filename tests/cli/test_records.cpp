// The record layer of the command line: how lines become records (the separator chosen by the
// first line, the header, --cols and --time-col, the field-count rule) and what it says about
// bad ones, the lines read by the text record source (io::TextSource) through a SourceLoop as
// read_input does.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "cli/records.hpp"
#include "io/text_source.hpp"

using namespace rotconv;
using namespace rotconv::cli;

namespace {

// Reads lines as a command would, keeping each good record's numbers and pass-through fields
// and every message.
struct Run {
  Config c;
  std::string written;
  io::Output out{&written};
  std::vector<Diagnostics::Message> messages;
  Diagnostics diag{out, false, &messages, &written};
  std::vector<std::vector<double>> numbers;
  std::vector<std::vector<std::string>> passthrough;
  std::vector<double> times;

  explicit Run(const char* form, bool timed = false) : timed_(timed) {
    c.from = *core::parse_form(form);
    c.keep_going = true;
    if (timed) c.command = Command::Resample;
  }

  struct Job {
    Run& run;
    RecordReader& reader;
    Record record;
    bool fields(const io::Field* f, std::size_t n, const Location& where, std::string_view) {
      if (!reader.parse(f, n, where, record)) return run.c.keep_going;
      run.numbers.emplace_back(record.numbers, record.numbers + run.c.from.size());
      run.passthrough.emplace_back(record.passthrough.begin(), record.passthrough.end());
      run.times.push_back(record.time);
      return true;
    }
    int fast(std::string_view, long) { return 0; }
  };

  // Feeds the lines; returns the messages, one string each (without "rotconv: ").
  std::vector<std::string> lines(const std::vector<std::string>& text) {
    RecordReader reader(c, diag, timed_);
    Job job{*this, reader, {}};
    RecordSinkOf<Job> sink(job);
    std::string bytes;
    for (const auto& line : text) bytes += line + "\n";
    io::InputBuffer in(-1);
    in.prefill(bytes);
    io::TextSource source(std::move(in), 0, c.delimiter);
    SourceLoop loop(c, diag, reader, sink, source);
    while (loop.step() == SourceLoop::Step::More) {
    }
    loop.finish();
    std::vector<std::string> said;
    for (const auto& m : messages) said.push_back(m.line.substr(9, m.line.size() - 10));
    return said;
  }

 private:
  bool timed_;
};

using S = std::vector<std::string>;
using D = std::vector<double>;

}  // namespace

TEST_SUITE("records") {
  TEST_CASE("a comma-separated header keeps names with spaces; --cols names them") {
    Run run("rpy");
    run.c.cols = "Rotation X, Rotation Y ,Rotation Z";
    CHECK(run.lines({"Frame,Rotation X,Rotation Y,Rotation Z", "1, 90, 0, 0", "  2  ,0,90,0"}) == S{});
    CHECK(run.numbers == std::vector<D>{{90, 0, 0}, {0, 90, 0}});
    CHECK(run.passthrough == std::vector<S>{{"1"}, {"2"}});
  }

  TEST_CASE("every line has the header's field count") {
    Run run("quat");
    run.c.cols = "qw-qz";
    const S said = run.lines({"name,qw,qx,qy,qz", "foo,1,0,0,0,", "bar,1,0,0,0,9", "baz,0,1,0,0", "qux,0,1,0"});
    CHECK(said == S{"error: line 2: 6 fields, but the header (line 1) has 5 (the last one is empty: the line ends "
                    "with a separator)",
                    "error: line 3: 6 fields, but the header (line 1) has 5",
                    "error: line 5: 4 fields, but the header (line 1) has 5"});
    CHECK(run.passthrough == std::vector<S>{{"baz"}});
  }

  TEST_CASE("without a header, the first record's count is the rule (with --cols)") {
    Run run("quat");
    run.c.cols = "2-5";
    const S said = run.lines({"a 1 0 0 0", "b 1 0 0 0 x", "c 0 1 0 0"});
    CHECK(said == S{"error: line 2: 6 fields, but the first record (line 1) has 5"});
    CHECK(run.numbers.size() == 2);
  }

  TEST_CASE("without a header or --cols the form's count is the rule, with a hint at the first record") {
    Run run("quat");
    const S said = run.lines({"1 0 0 0 5 6 7 8", "1 0 0 0", "0 1 0 0 9"});
    CHECK(said == S{"error: line 1: quat needs 4 numbers, found 8 (--cols picks the 4 fields that hold them)",
                    "error: line 3: quat needs 4 numbers, found 5"});
    CHECK(run.numbers == std::vector<D>{{1, 0, 0, 0}});
  }

  TEST_CASE("a comma-separated file does not split at white space, and says so") {
    Run run("quat");
    const S said = run.lines({"1,0,0,0", "0 1 0 0", "[0, 0, 1, 0]"});
    CHECK(said.size() == 1);
    CHECK(said[0].starts_with("error: line 2: quat needs 4 numbers, found 1; only a comma separates fields"));
    CHECK(run.numbers == std::vector<D>{{1, 0, 0, 0}, {0, 0, 1, 0}});
  }

  TEST_CASE("--delimiter overrides the first line") {
    Run run("quat");
    run.c.delimiter = io::Delimiter::Any;
    CHECK(run.lines({"1,0,0,0", "0 1 0 0"}) == S{});
    CHECK(run.numbers.size() == 2);
    Run tabs("quat");
    tabs.c.delimiter = io::Delimiter::Tab;
    tabs.c.cols = "2-5";
    CHECK(tabs.lines({"left arm\t1\t0\t0\t0"}) == S{});
    CHECK(tabs.passthrough == std::vector<S>{{"left arm"}});
  }

  TEST_CASE("rows of numbers separated by semicolons are the mixture") {
    Run run("matrix");
    CHECK(run.lines({"1 0 0; 0 1 0; 0 0 1"}) == S{});
    CHECK(run.numbers == std::vector<D>{{1, 0, 0, 0, 1, 0, 0, 0, 1}});
  }

  TEST_CASE("a header alone is said") {
    Run run("quat");
    CHECK(run.lines({"# an export", "", "w x y z", ""}) ==
          S{"warning: line 3: read as a header (no field is a number), and no record follows it"});
    Run data("quat");
    CHECK(data.lines({"w x y z", "1 0 0 0"}) == S{});
  }

  TEST_CASE("resample's time: the first field unless --time-col, and a hint when it is text") {
    Run run("quat", true);
    CHECK(run.lines({"x 1 0 0 0"}) ==
          S{"error: line 1, field 1: 'x' is not a number; field 1 is taken as the time (--time-col names another)"});
    Run named("quat", true);
    named.c.cols = "w-z";
    named.c.time_col = "t";
    CHECK(named.lines({"name;t;w;x;y;z", "a b;0.5;1;0;0;0"}) == S{});
    CHECK(named.times == D{0.5});
    CHECK(named.passthrough == std::vector<S>{{"a b"}});
  }

  TEST_CASE("column lists: spaces around items, and what a bad one says") {
    Run run("quat");
    run.c.cols = "qw, qx, qy, qq";
    std::string message;
    try {
      run.lines({"qw,qx,qy,qz", "1,0,0,0"});
    } catch (const UsageError& e) {
      message = e.message;
    }
    CHECK(message == "--cols 'qw, qx, qy, qq': no column named 'qq' in the header (qw, qx, qy, qz)");
    Run split("rpy");
    split.c.cols = "Rotation X-Rotation Z";
    message.clear();
    try {
      split.lines({"Rotation X\tRotation Y\tRotation Z", "1\t2\t3"});
    } catch (const UsageError& e) {
      message = e.message;
    }
    CHECK(message.ends_with("its names were split at white space: --delimiter comma, semicolon or tab keeps names "
                            "with spaces"));
  }
}
