#include "io/reader.hpp"

#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace rotconv::io {

LineReader::LineReader(int fd, std::size_t block) : fd_(fd), capacity_(block), buffer_(new char[block]) {}

bool LineReader::fill() {
  // Move the partial line to the front, growing the buffer if the line fills it.
  if (begin_ > 0) {
    std::memmove(buffer_.get(), buffer_.get() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == capacity_) {
    if (capacity_ >= kMaxLine) {
      too_long_ = true;
      eof_ = true;
      return false;
    }
    const std::size_t bigger = capacity_ * 2;
    std::unique_ptr<char[]> grown(new char[bigger]);
    std::memcpy(grown.get(), buffer_.get(), end_);
    buffer_ = std::move(grown);
    capacity_ = bigger;
  }
  if (hook_) hook_(hook_context_);
  for (;;) {
    const ssize_t n = ::read(fd_, buffer_.get() + end_, capacity_ - end_);
    if (n > 0) {
      end_ += static_cast<std::size_t>(n);
      return true;
    }
    if (n == 0) {
      eof_ = true;
      return false;
    }
    if (errno == EINTR) continue;
    error_ = errno;
    eof_ = true;
    return false;
  }
}

bool LineReader::next(std::string_view& line) {
  for (;;) {
    char* const base = buffer_.get();
    const void* nl = std::memchr(base + begin_ + scanned_, '\n', end_ - begin_ - scanned_);
    std::size_t stop;
    std::size_t skip;
    if (nl) {
      stop = static_cast<std::size_t>(static_cast<const char*>(nl) - base);
      skip = 1;
    } else if (!eof_) {
      scanned_ = end_ - begin_;
      fill();
      continue;
    } else if (error_ != 0 || too_long_ || begin_ == end_) {
      return false;
    } else {
      stop = end_;  // the last line has no newline
      skip = 0;
    }
    std::size_t first = begin_;
    if (line_number_ == 0 && stop - first >= 3 && std::memcmp(base + first, "\xEF\xBB\xBF", 3) == 0) first += 3;
    std::size_t last = stop;
    if (last > first && base[last - 1] == '\r') --last;
    line = std::string_view(base + first, last - first);
    consumed_ += stop + skip - begin_;
    begin_ = stop + skip;
    scanned_ = 0;
    ++line_number_;
    return true;
  }
}

}  // namespace rotconv::io
