#include "cli/diagnostics.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fmt/format.h>

namespace rotconv::cli {

void Diagnostics::error(std::string_view where, std::string_view what) {
  ++errors_;
  emit("error", true, where, what);
}

void Diagnostics::warning(std::string_view where, std::string_view what) {
  if (!quiet_) emit("warning", false, where, what);
}

void Diagnostics::emit(std::string_view kind, bool error, std::string_view where, std::string_view what) {
  out_.flush();
  std::string line = fmt::format("rotconv: {}: ", kind);
  if (!where.empty()) line += fmt::format("{}: ", where);
  line += what;
  line += '\n';
  if (captured_) {
    captured_->push_back({written_->size(), error, std::move(line)});
    return;
  }
  write_line(line);
}

void Diagnostics::replay(const Message& m) {
  if (m.error) ++errors_;
  out_.flush();
  write_line(m.line);
}

void Diagnostics::write_line(const std::string& line) {
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
}

int conclude(io::Output& out, Diagnostics& diag, int status) {
  if (out.failed() && out.error() != EPIPE) {
    diag.error("writing output", std::strerror(out.error()));
    return 1;
  }
  if (status != 0) return status;
  return diag.errors() > 0 ? 1 : 0;
}

}  // namespace rotconv::cli
