// A file of a test's, removed at the end (the CLI tests run the pipeline on such files).
#pragma once

#include <doctest/doctest.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <string>

namespace rotconv::test {

struct TempFile {
  std::string path;
  explicit TempFile(const std::string& text) {
    char name[] = "/tmp/rotconv_test_XXXXXX";
    const int fd = ::mkstemp(name);
    REQUIRE(fd >= 0);
    path = name;
    std::size_t at = 0;
    while (at < text.size()) {
      const ssize_t n = ::write(fd, text.data() + at, text.size() - at);
      REQUIRE(n > 0);
      at += static_cast<std::size_t>(n);
    }
    ::close(fd);
  }
  std::string read() const {
    std::string s;
    const int fd = ::open(path.c_str(), O_RDONLY);
    char buf[1 << 16];
    for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) s.append(buf, static_cast<std::size_t>(n));
    ::close(fd);
    return s;
  }
  ~TempFile() { ::unlink(path.c_str()); }
};

}  // namespace rotconv::test
