// Reading lines from a file descriptor in large blocks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "io/input_buffer.hpp"

namespace rotconv::io {

class LineReader {
 public:
  explicit LineReader(int fd, std::size_t block = 1 << 18) : LineReader(InputBuffer(fd, block)) {}
  // The lines of `in` from its unread bytes on, the first numbered lines_before + 1 (the blank
  // lines that sniff_input consumed come before it). `at_start`: the bytes start the input (a
  // byte order mark there is not part of the first line).
  explicit LineReader(InputBuffer in, long lines_before = 0, bool at_start = true)
      : in_(std::move(in)), line_number_(lines_before), at_start_(at_start) {}

  // Called before each read(2) that may block, so the caller can flush its output first
  // (then a terminal or a slow pipe sees each result as soon as its line is complete).
  using RefillHook = InputBuffer::RefillHook;
  void set_refill_hook(RefillHook hook, void* context) { in_.set_refill_hook(hook, context); }

  // The next line without its line end ("\n" or "\r\n"), and without a UTF-8 byte order mark
  // at the start of the input. False at the end of the input or on a read error (then
  // error() is the errno). A last line without a final newline is still a line.
  bool next(std::string_view& line);

  long line_number() const { return line_number_; }
  // Bytes of the input taken by the lines returned so far (with their line ends, and the
  // blank lines before them that sniff_input consumed).
  std::uint64_t consumed() const { return in_.consumed(); }
  int error() const { return in_.error(); }
  // A line longer than kMaxLine ended the input (error() is then 0).
  bool line_too_long() const { return too_long_; }

  static constexpr std::size_t kMaxLine = std::size_t{1} << 30;

 private:
  InputBuffer in_;
  std::size_t scanned_ = 0;  // unread bytes known to hold no newline
  long line_number_ = 0;
  bool at_start_ = true;
  bool too_long_ = false;
};

// Lines of a regular file cut into chunks that end at a line end, read at their offsets (an
// InputBuffer::at_offset): the input of convert's worker threads, which take the lines after
// the first record.
struct Chunk {
  std::string text;     // whole lines, each with its newline (the file's last may lack it)
  long first_line = 0;  // the number of its first line
};

class ChunkReader {
 public:
  ChunkReader(int fd, std::uint64_t offset, long first_line)
      : in_(InputBuffer::at_offset(fd, offset, kChunk)), line_(first_line) {}

  // The next chunk, or nothing at the end (or on an error: then error() or too_long()).
  std::optional<Chunk> next();

  int error() const { return error_; }
  // A line longer than LineReader::kMaxLine ended the input.
  bool too_long() const { return too_long_; }
  // The number of the line after the last chunk.
  long line() const { return line_; }

 private:
  static constexpr std::size_t kChunk = std::size_t{1} << 19;
  InputBuffer in_;
  long line_;
  bool eof_ = false;
  int error_ = 0;
  bool too_long_ = false;
};

}  // namespace rotconv::io
