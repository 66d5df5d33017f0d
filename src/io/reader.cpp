#include "io/reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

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
  // A chunk of about kChunk bytes, cut after its last line end (more, for a longer line).
  std::size_t want = kChunk;
  std::size_t take = 0;
  for (;;) {
    while (in_.size() < want && in_.fill()) {
    }
    if (in_.error() != 0) {
      error_ = in_.error();
      eof_ = true;
      return std::nullopt;
    }
    const std::size_t size = in_.size();
    if (in_.eof()) {  // the end of the file: the last line may lack its newline
      eof_ = true;
      take = size;
      break;
    }
    const std::size_t nl = std::string_view(in_.data(), size).rfind('\n');
    if (nl != std::string_view::npos) {
      take = nl + 1;
      break;
    }
    if (want >= LineReader::kMaxLine) {
      too_long_ = true;
      eof_ = true;
      return std::nullopt;
    }
    want *= 2;  // a line longer than the chunk (the buffer doubles when it is full)
  }
  if (take == 0) return std::nullopt;
  Chunk chunk;
  chunk.first_line = line_;
  chunk.text.assign(in_.data(), take);
  in_.consume(take);
  line_ += static_cast<long>(std::count(chunk.text.begin(), chunk.text.end(), '\n'));
  return chunk;
}

}  // namespace rotconv::io
