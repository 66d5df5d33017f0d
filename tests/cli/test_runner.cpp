// The generic runner (cli/runner.hpp) with a Job of the test's own: records from the NUMBERs or
// the lines of a file, in order, on one thread or several (the output the same to the byte, the
// messages where they belong), fail-fast and --keep-going; and a --lossless run of the whole
// pipeline whose text reads back bit for bit.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <unistd.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "cli/pipeline.hpp"
#include "cli/runner.hpp"
#include "cli/temp_file.hpp"
#include "core/quaternion.hpp"

using namespace rotconv;
using namespace rotconv::cli;

using rotconv::test::TempFile;

namespace {

// Writes each record's first number times two, and says "odd" of an odd one (an error).
class DoubleJob {
 public:
  DoubleJob(const Config& c, io::Output& out, Diagnostics& diag, RecordReader reader)
      : c_(c), out_(out), diag_(diag), reader_(std::move(reader)) {}

  RecordReader& reader() { return reader_; }
  long emitted() const { return emitted_; }
  bool independent() const { return independent_; }
  void set_independent(bool v) { independent_ = v; }
  void continue_after_records() {}
  void finish() { out_.flush(); }
  int fast(std::string_view, long) { return 0; }

  bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view) {
    if (!reader_.parse(fields, count, where, record_)) return c_.keep_going;
    const double v = record_.numbers[0];
    if (v == 999) throw std::bad_alloc();  // memory that runs out at this record
    if (static_cast<long>(v) % 2 != 0) {
      diag_.error(where.record(), "odd");
      return c_.keep_going;
    }
    out_.put(std::to_string(static_cast<long>(2 * v)) + "\n");
    ++emitted_;
    return true;
  }

 private:
  const Config& c_;
  io::Output& out_;
  Diagnostics& diag_;
  RecordReader reader_;
  Record record_;
  long emitted_ = 0;
  bool independent_ = true;
};

struct Result {
  int status;
  std::string out, err;
};

// Runs DoubleJob over `lines` (a file) or `positional`, with `threads`.
Result run_job(const std::string& lines, std::vector<std::string> positional, int threads, bool keep_going,
               bool independent = true) {
  TempFile in(lines), out(""), err("");
  Config c;
  c.from = *core::parse_form("rotvec");
  c.threads = threads;
  c.keep_going = keep_going;
  c.positional = std::move(positional);
  c.input = in.path;
  if (!c.positional.empty()) c.input.clear();
  const int out_fd = ::open(out.path.c_str(), O_WRONLY | O_TRUNC);
  const int err_fd = ::open(err.path.c_str(), O_WRONLY | O_TRUNC);
  int status;
  {
    io::Output output(out_fd);
    Diagnostics diag(err_fd, output, false);
    DoubleJob job(c, output, diag, RecordReader(c, diag, false));
    job.set_independent(independent);
    try {
      status = run_each_record(c, 0, output, diag, job);
    } catch (const OutOfMemory& e) {  // as cli::run reports it
      diag.error(e.where, "out of memory");
      status = 1;
    }
    output.flush();
  }
  ::close(out_fd);
  ::close(err_fd);
  return {status, out.read(), err.read()};
}

}  // namespace

TEST_SUITE("runner") {
  TEST_CASE("NUMBERs and lines go through the Job in order, the parallel output the same to the byte") {
    const Result positional = run_job("", {"2 0 0", "4,0,0"}, 1, false);
    CHECK(positional.status == 0);
    CHECK(positional.out == "4\n8\n");
    CHECK(positional.err.empty());

    // Enough lines for many chunks (a chunk is 512 KiB), an odd one in the middle.
    std::string lines = "# a comment\n";
    std::string expected;
    for (long i = 0; i < 200'000; ++i) {
      const long v = i == 123'457 ? 7 : 2 * i;
      lines += std::to_string(v) + " 0 0\n";
      if (v % 2 == 0) expected += std::to_string(2 * v) + "\n";
    }
    for (const int threads : {1, 2, 3}) {
      CAPTURE(threads);
      const Result kept = run_job(lines, {}, threads, true);
      CHECK(kept.status == 1);
      CHECK(kept.out == expected);
      CHECK(kept.err == "rotconv: error: line 123459: odd\n");
      // Fail-fast: nothing after the bad record.
      const Result stopped = run_job(lines, {}, threads, false);
      CHECK(stopped.status == 1);
      CHECK(stopped.out == expected.substr(0, expected.find(std::to_string(2 * 2 * 123'458) + "\n")));
      CHECK(stopped.err == "rotconv: error: line 123459: odd\n");
    }
    // A Job whose records depend on each other is not cut into chunks: still the same.
    CHECK(run_job(lines, {}, 3, true, false).out == expected);
  }

  TEST_CASE("memory that runs out is an error at its line, on the main thread and in the workers") {
    // No std::bad_alloc may leave a worker thread (std::terminate); the output ends before the
    // line named, every line before it written (one thread) or every chunk before its own.
    std::string lines, expected;
    for (long i = 0; i < 200'000; ++i) {
      const long v = i == 150'000 ? 999 : 2 * i;
      lines += std::to_string(v) + " 0 0\n";
      if (i < 150'000) expected += std::to_string(2 * v) + "\n";
    }
    for (const int threads : {1, 2, 3}) {
      for (const bool keep_going : {false, true}) {
        CAPTURE(threads);
        CAPTURE(keep_going);
        const Result r = run_job(lines, {}, threads, keep_going);
        CHECK(r.status == 1);
        const std::string prefix = "rotconv: error: line ";
        REQUIRE(r.err.starts_with(prefix));
        REQUIRE(r.err.ends_with(": out of memory\n"));
        const long line = std::stol(r.err.substr(prefix.size()));
        if (threads == 1) CHECK(line == 150'001);
        CHECK(line <= 150'001);
        CHECK(line > 100'000);  // the chunk that ran out, not the run's start
        // Every line before the one named is written, and nothing after.
        CHECK(r.out == expected.substr(0, r.out.size()));
        long written = 0;
        for (char ch : r.out) written += ch == '\n';
        CHECK(written == line - 1);
      }
    }
  }

  TEST_CASE("--lossless: the whole pipeline's text reads back bit for bit") {
    // Rotation matrices (read as they are: no rounding on the way in) of random quaternions.
    std::mt19937_64 gen(20261217);
    std::normal_distribution<double> normal;
    std::string lines;
    std::vector<std::uint64_t> bits;
    char buf[32];
    for (int k = 0; k < 2000; ++k) {
      const core::Quaternion q = *core::normalized({normal(gen), normal(gen), normal(gen), normal(gen)});
      const core::Matrix3 m = core::to_matrix(q);
      for (const auto& row : m)
        for (double v : row) {
          lines += std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr) + " ";
          bits.push_back(std::bit_cast<std::uint64_t>(v == 0 ? 0.0 : v));  // rotconv never writes -0
        }
      lines += "\n";
    }
    TempFile in(lines), out(""), err("");
    Config c;
    c.from = *core::parse_form("matrix");
    c.to = {{OutputItem::Kind::Form, c.from}};
    c.number.lossless = true;
    c.input = in.path;
    const int out_fd = ::open(out.path.c_str(), O_WRONLY | O_TRUNC);
    const int err_fd = ::open(err.path.c_str(), O_WRONLY | O_TRUNC);
    REQUIRE(cli::run(c, 0, out_fd, err_fd) == 0);
    ::close(out_fd);
    ::close(err_fd);
    CHECK(err.read().empty());
    const std::string text = out.read();
    std::vector<std::uint64_t> got;
    const char* p = text.data();
    const char* end = p + text.size();
    while (p < end) {
      if (*p == ' ' || *p == '\n') {
        ++p;
        continue;
      }
      double v;
      const auto r = std::from_chars(p, end, v);
      REQUIRE(r.ec == std::errc());
      got.push_back(std::bit_cast<std::uint64_t>(v));
      p = r.ptr;
    }
    REQUIRE(got.size() == bits.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < bits.size(); ++i) differ += got[i] != bits[i];
    CHECK(differ == 0);
  }
}
