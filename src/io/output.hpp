// A large output buffer written to a file descriptor in big blocks.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace rotconv::io {

class Output {
 public:
  explicit Output(int fd, std::size_t capacity = 1 << 18);
  // An output to memory: flushing appends to *sink instead of writing to a file.
  explicit Output(std::string* sink, std::size_t capacity = 1 << 16);

  // Room for at least n more bytes (n must be below the capacity); flushes when short of it.
  char* reserve(std::size_t n) {
    if (capacity_ - size_ < n) flush();
    return buffer_.get() + size_;
  }
  void commit(char* end) { size_ = static_cast<std::size_t>(end - buffer_.get()); }
  void put(std::string_view s);
  void put(char c) {
    if (size_ == capacity_) flush();
    buffer_[size_++] = c;
  }
  // Flushes when more than half full: callers write a record, then call this.
  void maybe_flush() {
    if (size_ > capacity_ / 2) flush();
  }

  // Writes everything buffered. After a failure the buffer is dropped and nothing more is
  // written; failed() and error() say why (EPIPE: the reader went away).
  void flush();
  bool failed() const { return error_ != 0; }
  int error() const { return error_; }

 private:
  int fd_;
  std::string* sink_ = nullptr;
  std::size_t capacity_;
  std::unique_ptr<char[]> buffer_;
  std::size_t size_ = 0;
  int error_ = 0;
};

}  // namespace rotconv::io
