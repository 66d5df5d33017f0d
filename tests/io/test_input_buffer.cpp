// The input buffer (io/input_buffer) and the look at an input's first bytes (sniff_input):
// what it decides, the blank lines it consumes (counted, in constant memory however many there
// are: issue 20, item 13), and the line numbers the record sources give after it.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <thread>

#include "cli/temp_file.hpp"
#include "io/input_buffer.hpp"
#include "io/json_input.hpp"
#include "io/reader.hpp"

using namespace rotconv;
using namespace rotconv::io;

using rotconv::test::TempFile;

namespace {

// A pipe that another thread fills with `text` (then closes), `piece` bytes a write.
struct Piped {
  int fds[2] = {-1, -1};
  std::thread writer;
  Piped(std::string text, std::size_t piece) {
    REQUIRE(::pipe(fds) == 0);
    writer = std::thread([this, text = std::move(text), piece] {
      for (std::size_t at = 0; at < text.size();) {
        const ssize_t n = ::write(fds[1], text.data() + at, std::min(piece, text.size() - at));
        if (n <= 0) break;
        at += static_cast<std::size_t>(n);
      }
      ::close(fds[1]);
    });
  }
  ~Piped() {
    writer.join();
    ::close(fds[0]);
  }
  int fd() const { return fds[0]; }
};

Sniffed sniff(const std::string& text) {
  TempFile f(text);
  const int fd = ::open(f.path.c_str(), O_RDONLY);
  REQUIRE(fd >= 0);
  InputBuffer in(fd);
  const Sniffed s = sniff_input(in);
  ::close(fd);
  return s;
}

}  // namespace

TEST_SUITE("input_buffer") {
  TEST_CASE("sniff_input: JSON when the first byte that is not blank is '{', or '[' then '{'") {
    CHECK(sniff("{\"quat\":[1,0,0,0]}\n").json);
    CHECK(sniff("\xEF\xBB\xBF  \r\n\t{}").json);
    CHECK(sniff("[\n\n  {\"quat\":[1,0,0,0]}]").json);
    CHECK(!sniff("[1, 0, 0, 0]\n").json);
    CHECK(!sniff("[[1, 0, 0, 0]]\n").json);
    CHECK(!sniff("1 0 0 0\n").json);
    CHECK(!sniff("").json);
    CHECK(!sniff(" \n\n").json);
    CHECK(!sniff(std::string("\0{", 2)).json);
  }

  TEST_CASE("sniff_input consumes the whole blank lines before the first byte, and counts them") {
    CHECK(sniff("{}").blank_lines == 0);
    CHECK(sniff("  {}").blank_lines == 0);  // the blanks of the first byte's line are left
    CHECK(sniff("\n\n \t\r\n  {}").blank_lines == 3);
    CHECK(sniff("\xEF\xBB\xBF\n1 0 0 0").blank_lines == 1);
    CHECK(sniff("\n[\n\n{}]").blank_lines == 1);  // not after the '['
    CHECK(sniff("\n\n").blank_lines == 2);
  }

  TEST_CASE("any number of blank lines from a pipe in constant memory, then the records' line numbers") {
    // 2M blank lines (empty, or spaces, tabs and a CR), 4 MiB, 16 times the block: the buffer
    // never grows.
    const std::size_t blank = 2 << 20;
    for (bool json : {false, true}) {
      CAPTURE(json);
      std::string text;
      for (std::size_t i = 0; i < blank; ++i) text += i % 1000 == 0 ? " \t\r\n" : i % 7 == 0 ? "  \n" : "\n";
      text += json ? "{\"quat\":[1,0,0,0]}\n{\"quat\":[0,1,0,0]}\n" : "1 0 0 0\n0 1 0 0\n";
      Piped pipe(text, 65536);
      InputBuffer in(pipe.fd(), std::size_t{1} << 18, JsonRecordStream::kPadding);
      const Sniffed s = sniff_input(in);
      CHECK(s.json == json);
      CHECK(s.blank_lines == static_cast<long>(blank));
      CHECK(in.capacity() == std::size_t{1} << 18);
      if (json) {
        JsonQuery q;
        JsonSlot slot;
        slot.form = *core::parse_form("quat");
        slot.count = 4;
        q.slots.push_back(slot);
        JsonRecordStream stream(std::move(in), s.blank_lines, q);
        JsonRecord r;
        JsonProblem problem;
        REQUIRE(stream.next(r, problem) == JsonRecordStream::Status::Record);
        CHECK(r.at.line == static_cast<long>(blank) + 1);
        CHECK(r.at.column == 1);
        REQUIRE(stream.next(r, problem) == JsonRecordStream::Status::Record);
        CHECK(r.at.line == static_cast<long>(blank) + 2);
        CHECK(r.numbers[1] == "1");
        CHECK(stream.next(r, problem) == JsonRecordStream::Status::End);
      } else {
        LineReader lines(std::move(in), s.blank_lines);
        std::string_view line;
        REQUIRE(lines.next(line));
        CHECK(line == "1 0 0 0");
        CHECK(lines.line_number() == static_cast<long>(blank) + 1);
        CHECK(lines.consumed() == text.size() - 8);  // the blank lines and this one
        REQUIRE(lines.next(line));
        CHECK(line == "0 1 0 0");
        CHECK(!lines.next(line));
      }
    }
  }

  TEST_CASE("a byte order mark is stripped at the start of the input alone") {
    TempFile f("\xEF\xBB\xBF\n\xEF\xBB\xBF" "1 0 0 0\n");
    const int fd = ::open(f.path.c_str(), O_RDONLY);
    InputBuffer in(fd);
    const Sniffed s = sniff_input(in);
    CHECK(s.blank_lines == 1);
    LineReader lines(std::move(in), s.blank_lines);
    std::string_view line;
    REQUIRE(lines.next(line));
    CHECK(line == "\xEF\xBB\xBF" "1 0 0 0");  // a mark after the start is text (and said so)
    CHECK(lines.line_number() == 2);
    ::close(fd);
  }

  TEST_CASE("fill: the unread bytes move to the front, the buffer doubles when they fill it") {
    const std::string text(10000, 'x');
    Piped pipe(text, 1000);
    InputBuffer in(pipe.fd(), 4096, 16);
    while (in.size() < text.size() && in.fill()) {
    }
    CHECK(in.size() == text.size());
    CHECK(in.capacity() == 16384);
    CHECK(in.room() >= in.size() + 16);
    in.consume(9000);
    CHECK(in.consumed() == 9000);
    CHECK(!in.fill());  // the end: the pipe is closed
    CHECK(in.size() == 1000);
    CHECK(in.error() == 0);
  }

  TEST_CASE("at_offset: a file's bytes from an offset, read where they are; chunks of whole lines") {
    std::string text = "skip\n";
    for (int i = 0; i < 100000; ++i) text += "1 0 0 0\n";  // 800 kB: two chunks
    text += "last";  // no final newline
    test::TempFile file(text);
    const int fd = ::open(file.path.c_str(), O_RDONLY | O_CLOEXEC);
    REQUIRE(fd >= 0);
    InputBuffer in = InputBuffer::at_offset(fd, 5, 8);
    while (in.size() < 12 && in.fill()) {
    }
    CHECK(std::string_view(in.data(), 12) == "1 0 0 0\n1 0 ");
    CHECK(::lseek(fd, 0, SEEK_CUR) == 0);  // the file's own offset is left alone
    ChunkReader chunks(fd, 5, 2);
    std::string all;
    long line = 2;
    int count = 0;
    while (auto chunk = chunks.next()) {
      ++count;
      CHECK(chunk->first_line == line);
      CHECK((chunk->text.back() == '\n' || chunk->text.ends_with("last")));
      line += static_cast<long>(std::count(chunk->text.begin(), chunk->text.end(), '\n'));
      all += chunk->text;
    }
    CHECK(count == 2);
    CHECK(all == text.substr(5));
    CHECK(chunks.error() == 0);
    CHECK(chunks.line() == 100002);
    ::close(fd);
  }
}
