#include "io/input_buffer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace rotconv::io {

long read_some(int fd, char* at, std::size_t room, long long offset) {
  for (;;) {
    const ssize_t n = offset < 0 ? ::read(fd, at, room) : ::pread(fd, at, room, static_cast<off_t>(offset));
    if (n >= 0) return static_cast<long>(n);
    if (errno != EINTR) return -static_cast<long>(errno);
  }
}

InputBuffer::InputBuffer(int fd, std::size_t block, std::size_t padding)
    : fd_(fd), capacity_(block), padding_(padding), buffer_(new char[block + padding]) {
  std::memset(buffer_.get() + capacity_, ' ', padding_);
}

void InputBuffer::reallocate(std::size_t capacity, std::size_t padding) {
  std::unique_ptr<char[]> grown(new char[capacity + padding]);
  std::memcpy(grown.get(), buffer_.get() + begin_, end_ - begin_);
  std::memset(grown.get() + capacity, ' ', padding);
  end_ -= begin_;
  begin_ = 0;
  buffer_ = std::move(grown);
  capacity_ = capacity;
  padding_ = padding;
}

void InputBuffer::reserve_padding(std::size_t padding) {
  if (padding > padding_) reallocate(capacity_, padding);
}

void InputBuffer::prefill(std::string_view bytes) {
  if (bytes.empty()) return;
  if (capacity_ - end_ < bytes.size()) reallocate(std::max(capacity_ * 2, size() + bytes.size()), padding_);
  std::memcpy(buffer_.get() + end_, bytes.data(), bytes.size());
  end_ += bytes.size();
}

bool InputBuffer::fill() {
  if (eof_) return false;
  // The unread bytes to the front, then room after them (twice the buffer if they fill it).
  if (begin_ > 0) {
    std::memmove(buffer_.get(), buffer_.get() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == capacity_) reallocate(capacity_ * 2, padding_);
  if (fd_ < 0) {  // only the bytes prefilled
    eof_ = true;
    return false;
  }
  if (hook_) hook_(hook_context_);
  // With an offset, the next byte's: after those consumed and those unread.
  const long long at = offset_ < 0 ? -1 : offset_ + static_cast<long long>(consumed_ + size());
  const long n = read_some(fd_, buffer_.get() + end_, capacity_ - end_, at);
  if (n > 0) {
    end_ += static_cast<std::size_t>(n);
    return true;
  }
  if (n < 0) error_ = static_cast<int>(-n);
  eof_ = true;
  return false;
}

Sniffed sniff_input(InputBuffer& in) {
  Sniffed s;
  while (in.size() < 3 && in.fill()) {
  }
  // The byte order mark is left for the record source (which knows it is at the start), unless
  // it is on a blank line.
  std::size_t at = in.size() >= 3 && std::memcmp(in.data(), "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
  std::size_t line_start = 0;  // of the line of `at`, while all before it is blank
  bool open_bracket = false;
  // The whole blank lines so far are done with (not the line of a '[': the record source
  // reads it).
  auto consume_blank_lines = [&] {
    s.blank_lines += static_cast<long>(std::count(in.data(), in.data() + line_start, '\n'));
    in.consume(line_start);
    at -= line_start;
    line_start = 0;
  };
  for (;;) {
    const char* p = in.data();
    for (; at < in.size(); ++at) {
      const char ch = p[at];
      if (ch == '\n' && !open_bracket) line_start = at + 1;
      if (ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r') continue;
      if (ch == '[' && !open_bracket) {
        open_bracket = true;
        continue;
      }
      s.json = ch == '{';
      consume_blank_lines();
      return s;
    }
    consume_blank_lines();
    if (!in.fill()) return s;
  }
}

}  // namespace rotconv::io
