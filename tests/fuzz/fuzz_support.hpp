// Shared by the fuzz targets: running the pipeline on bytes from the fuzzer.
#pragma once

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cli/config.hpp"
#include "cli/pipeline.hpp"

namespace rotconv::fuzz {

// /dev/null, opened once, for output and messages.
inline int null_fd() {
  static const int fd = ::open("/dev/null", O_WRONLY);
  return fd;
}

// The bytes as a file descriptor positioned at their start (an anonymous memory file).
inline int input_fd(const std::uint8_t* data, std::size_t size) {
  const int fd = ::memfd_create("input", 0);
  if (fd < 0) std::abort();
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n <= 0) std::abort();
    done += static_cast<std::size_t>(n);
  }
  ::lseek(fd, 0, SEEK_SET);
  return fd;
}

// Runs the configured command on the bytes; the exit status must be one the contract allows.
inline void run(const cli::Config& config, const std::uint8_t* data, std::size_t size) {
  const int fd = input_fd(data, size);
  const int status = cli::run(config, fd, null_fd(), null_fd());
  ::close(fd);
  if (status != 0 && status != 1 && status != 2) std::abort();
}

}  // namespace rotconv::fuzz
