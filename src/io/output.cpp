#include "io/output.hpp"

#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace rotconv::io {

Output::Output(int fd, std::size_t capacity) : fd_(fd), capacity_(capacity), buffer_(new char[capacity]) {}

Output::Output(std::string* sink, std::size_t capacity)
    : fd_(-1), sink_(sink), capacity_(capacity), buffer_(new char[capacity]) {}

void Output::put(std::string_view s) {
  while (!s.empty()) {
    if (size_ == capacity_) flush();
    const std::size_t n = std::min(s.size(), capacity_ - size_);
    std::memcpy(buffer_.get() + size_, s.data(), n);
    size_ += n;
    s.remove_prefix(n);
  }
}

void Output::flush() {
  if (sink_) {
    sink_->append(buffer_.get(), size_);
    size_ = 0;
    return;
  }
  std::size_t done = 0;
  while (done < size_ && error_ == 0) {
    const ssize_t n = ::write(fd_, buffer_.get() + done, size_ - done);
    if (n >= 0) {
      done += static_cast<std::size_t>(n);
    } else if (errno != EINTR) {
      error_ = errno;
    }
  }
  size_ = 0;
}

}  // namespace rotconv::io
