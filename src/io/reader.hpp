// Reading lines from a file descriptor in large blocks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace rotconv::io {

// One read(2) of at most `room` bytes, again if a signal interrupts it: the bytes read (0 at the
// end of the input), or minus the errno.
long read_some(int fd, char* at, std::size_t room);

class LineReader {
 public:
  // Called before each read(2) that may block, so the caller can flush its output first
  // (then a terminal or a slow pipe sees each result as soon as its line is complete).
  using RefillHook = void (*)(void* context);

  explicit LineReader(int fd, std::size_t block = 1 << 18);

  void set_refill_hook(RefillHook hook, void* context) {
    hook_ = hook;
    hook_context_ = context;
  }

  // Bytes already read from the descriptor (to decide what the input is), read first.
  void prefill(std::string_view bytes);

  // The next line without its line end ("\n" or "\r\n"), and without a UTF-8 byte order mark
  // at the start of the input. False at the end of the input or on a read error (then
  // error() is the errno). A last line without a final newline is still a line.
  bool next(std::string_view& line);

  long line_number() const { return line_number_; }
  // Bytes of the input taken by the lines returned so far (with their line ends).
  std::uint64_t consumed() const { return consumed_; }
  int error() const { return error_; }
  // A line longer than kMaxLine ended the input (error() is then 0).
  bool line_too_long() const { return too_long_; }

  static constexpr std::size_t kMaxLine = std::size_t{1} << 30;

 private:
  bool fill();

  int fd_;
  std::size_t capacity_;
  std::unique_ptr<char[]> buffer_;  // not zero-filled: its pages are touched only when used
  std::size_t begin_ = 0, end_ = 0;  // the unread bytes
  std::size_t scanned_ = 0;          // bytes after begin_ known to hold no newline
  long line_number_ = 0;
  std::uint64_t consumed_ = 0;
  bool eof_ = false;
  bool too_long_ = false;
  int error_ = 0;
  RefillHook hook_ = nullptr;
  void* hook_context_ = nullptr;
};

// Lines of a regular file cut into chunks that end at a line end, read at any offset (pread):
// the input of convert's worker threads, which take the lines after the first record.
struct Chunk {
  std::string text;     // whole lines, each with its newline (the file's last may lack it)
  long first_line = 0;  // the number of its first line
};

class ChunkReader {
 public:
  ChunkReader(int fd, std::uint64_t offset, long first_line) : fd_(fd), offset_(offset), line_(first_line) {}

  // The next chunk, or nothing at the end (or on an error: then error() or too_long()).
  std::optional<Chunk> next();

  int error() const { return error_; }
  // A line longer than LineReader::kMaxLine ended the input.
  bool too_long() const { return too_long_; }
  // The number of the line after the last chunk.
  long line() const { return line_; }

 private:
  int fd_;
  std::uint64_t offset_;
  long line_;
  bool eof_ = false;
  int error_ = 0;
  bool too_long_ = false;
};

}  // namespace rotconv::io
