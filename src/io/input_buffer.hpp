// The bytes of an input, read from its descriptor in large blocks into one buffer: the buffer
// that the look at the first bytes (sniff_input) and then the record source (lines or JSON
// values) read from, so that no byte is read twice or copied aside.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

namespace rotconv::io {

// One read(2) of at most `room` bytes (pread(2) at `offset`, if it is not negative), again if a
// signal interrupts it: the bytes read (0 at the end of the input), or minus the errno. The one
// place every input is read.
long read_some(int fd, char* at, std::size_t room, long long offset = -1);

class InputBuffer {
 public:
  // `padding` bytes past the unread ones are always readable (they hold spaces): simdjson
  // reads up to SIMDJSON_PADDING bytes past the end of what it parses. A negative fd: no
  // descriptor, only the bytes given to prefill() (a worker thread's chunk).
  explicit InputBuffer(int fd, std::size_t block = std::size_t{1} << 18, std::size_t padding = 0);
  // The bytes of a regular file from `offset` on, read at their offsets (pread: the file's own
  // offset is left alone, so that several readers may share it).
  static InputBuffer at_offset(int fd, std::uint64_t offset, std::size_t block = std::size_t{1} << 18) {
    InputBuffer in(fd, block);
    in.offset_ = static_cast<long long>(offset);
    return in;
  }

  // Called before each read(2) that may block, so the caller can flush its output first
  // (then a terminal or a slow pipe sees each result as soon as its record is complete).
  using RefillHook = void (*)(void* context);
  void set_refill_hook(RefillHook hook, void* context) {
    hook_ = hook;
    hook_context_ = context;
  }

  // The unread bytes (valid until the next fill()), and the bytes readable from data() on
  // (size() and the padding, at least).
  char* data() { return buffer_.get() + begin_; }
  const char* data() const { return buffer_.get() + begin_; }
  std::size_t size() const { return end_ - begin_; }
  std::size_t room() const { return capacity_ + padding_ - begin_; }
  std::size_t capacity() const { return capacity_; }  // the buffer's size, without the padding

  // Reads more after the unread bytes (moved to the front of the buffer first; the buffer
  // doubles when they fill it). False at the end of the input or on a read error (then
  // error() is the errno), and after that.
  bool fill();
  bool eof() const { return eof_; }
  int error() const { return error_; }

  // The first n unread bytes are done with.
  void consume(std::size_t n) {
    begin_ += n;
    consumed_ += n;
  }
  // Bytes consumed since the start.
  std::uint64_t consumed() const { return consumed_; }

  // At least `padding` bytes of padding from now on.
  void reserve_padding(std::size_t padding);

  // Bytes read before from the same input (a test's), read first.
  void prefill(std::string_view bytes);

 private:
  // A new buffer holding the unread bytes at its front.
  void reallocate(std::size_t capacity, std::size_t padding);

  int fd_;
  std::size_t capacity_;
  std::size_t padding_;
  std::unique_ptr<char[]> buffer_;  // not zero-filled: its pages are touched only when used
  std::size_t begin_ = 0, end_ = 0;
  std::uint64_t consumed_ = 0;
  long long offset_ = -1;  // at_offset: where the bytes start in the file; else -1 (read(2))
  bool eof_ = false;
  int error_ = 0;
  RefillHook hook_ = nullptr;
  void* hook_context_ = nullptr;
};

// What the first bytes of an input say (shared/CLI.md, "JSON input": `--input-format auto`):
// JSON when its first byte that is not white space (after a UTF-8 byte order mark) is '{', or
// is '[' followed, after white space, by '{'. The blank lines before that byte are consumed on
// the way (in constant memory, however many there are: a pipe's bytes cannot be read again,
// and holding them all cost quadratic time); `blank_lines` says how many, so that the record
// source numbers its first line blank_lines + 1. A blank line is one of spaces, tabs and
// carriage returns: in text, too, it holds no record.
struct Sniffed {
  bool json = false;
  long blank_lines = 0;
};
Sniffed sniff_input(InputBuffer& in);

}  // namespace rotconv::io
