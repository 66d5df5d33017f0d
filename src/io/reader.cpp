#include "io/reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace rotconv::io {

bool LineReader::next(std::string_view& line) {
  if (too_long_) return false;
  for (;;) {
    char* const base = in_.data();
    const std::size_t size = in_.size();
    const void* nl = std::memchr(base + scanned_, '\n', size - scanned_);
    std::size_t stop;
    std::size_t skip;
    if (nl) {
      stop = static_cast<std::size_t>(static_cast<const char*>(nl) - base);
      skip = 1;
    } else if (!in_.eof()) {
      scanned_ = size;
      if (size >= kMaxLine) {
        too_long_ = true;
        return false;
      }
      in_.fill();
      continue;
    } else if (in_.error() != 0 || size == 0) {
      return false;
    } else {
      stop = size;  // the last line has no newline
      skip = 0;
    }
    std::size_t first = 0;
    if (at_start_ && in_.consumed() == 0 && stop >= 3 && std::memcmp(base, "\xEF\xBB\xBF", 3) == 0) first = 3;
    std::size_t last = stop;
    if (last > first && base[last - 1] == '\r') --last;
    line = std::string_view(base + first, last - first);
    in_.consume(stop + skip);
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
