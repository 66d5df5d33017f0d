#include "io/reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace rotconv::io {

long read_some(int fd, char* at, std::size_t room) {
  for (;;) {
    const ssize_t n = ::read(fd, at, room);
    if (n >= 0) return static_cast<long>(n);
    if (errno != EINTR) return -static_cast<long>(errno);
  }
}

LineReader::LineReader(int fd, std::size_t block) : fd_(fd), capacity_(block), buffer_(new char[block]) {}

void LineReader::prefill(std::string_view bytes) {
  if (bytes.empty()) return;
  if (capacity_ < bytes.size()) {
    capacity_ = bytes.size();
    buffer_.reset(new char[capacity_]);
  }
  std::memcpy(buffer_.get(), bytes.data(), bytes.size());
  begin_ = 0;
  end_ = bytes.size();
}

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
  const long n = read_some(fd_, buffer_.get() + end_, capacity_ - end_);
  if (n > 0) {
    end_ += static_cast<std::size_t>(n);
    return true;
  }
  if (n < 0) error_ = static_cast<int>(-n);
  eof_ = true;
  return false;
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

std::optional<Chunk> ChunkReader::next() {
  if (eof_) return std::nullopt;
  constexpr std::size_t kChunk = 1 << 19;
  Chunk chunk;
  chunk.first_line = line_;
  std::string& t = chunk.text;
  std::size_t want = kChunk;
  for (;;) {
    const std::size_t had = t.size();
    t.resize(want);
    std::size_t got = had;
    while (got < want) {
      const ssize_t n = ::pread(fd_, t.data() + got, want - got, static_cast<off_t>(offset_ + got));
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        error_ = errno;
        eof_ = true;
        return std::nullopt;
      }
      if (n == 0) break;
      got += static_cast<std::size_t>(n);
    }
    t.resize(got);
    if (got < want) {  // the end of the file: the last line may lack its newline
      eof_ = true;
      break;
    }
    const std::size_t nl = t.rfind('\n');
    if (nl != std::string::npos) {
      t.resize(nl + 1);
      break;
    }
    if (want >= LineReader::kMaxLine) {
      too_long_ = true;
      eof_ = true;
      return std::nullopt;
    }
    want *= 2;  // a line longer than the chunk
  }
  if (t.empty()) return std::nullopt;
  offset_ += t.size();
  line_ += static_cast<long>(std::count(t.begin(), t.end(), '\n'));
  return chunk;
}

}  // namespace rotconv::io
