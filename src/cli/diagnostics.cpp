#include "cli/diagnostics.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>

#include "io/number.hpp"

namespace rotconv::cli {

void Diagnostics::error(std::string_view where, std::string_view what) {
  ++errors_;
  emit("error", true, where, what);
}

void Diagnostics::warning(std::string_view where, std::string_view what, std::string_view kind) {
  if (!quiet_) emit("warning", false, where, what, kind);
}

void Diagnostics::warning_once(std::string_view where, std::string_view what, std::string_view kind) {
  if (!quiet_) emit("warning", false, where, what, kind, 1);
}

bool Diagnostics::count_repeat(std::string_view kind, long limit) {
  auto it = std::find_if(repeats_.begin(), repeats_.end(), [&](const Repeat& r) { return r.kind == kind; });
  if (it == repeats_.end()) {
    repeats_.push_back({std::string(kind), 0, limit});
    it = repeats_.end() - 1;
  }
  return ++it->count <= it->limit;
}

void Diagnostics::summarize() {
  for (const Repeat& r : repeats_)
    if (r.limit > 1 && r.count > r.limit)
      emit("warning", false, "",
           fmt::format("{} more {} warnings not shown ({} in all)", r.count - r.limit, r.kind, r.count));
  repeats_.clear();
}

void Diagnostics::emit(std::string_view kind, bool error, std::string_view where, std::string_view what,
                       std::string_view repeat, long limit) {
  // A worker thread's messages are counted where they are replayed, in order.
  if (!repeat.empty() && !captured_ && !count_repeat(repeat, limit)) return;
  out_.flush();
  std::string line = fmt::format("rotconv: {}: ", kind);
  if (!where.empty()) line += fmt::format("{}: ", where);
  line += what;
  line += '\n';
  if (captured_) {
    captured_->push_back({written_->size(), error, std::move(line), std::string(repeat), limit});
    return;
  }
  write_line(line);
}

void Diagnostics::replay(const Message& m) {
  if (m.error) ++errors_;
  if (!m.kind.empty() && !count_repeat(m.kind, m.limit)) return;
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

std::string quote_value(std::string_view value) {
  if (io::needs_escape(value)) return fmt::format("'{}'", io::escaped(value));  // no raw control bytes
  if (!value.empty() && value.find_first_of(" \t\n") == std::string_view::npos) return std::string(value);
  return fmt::format("'{}'", value);
}

std::string shown(std::string_view message) {
  return io::needs_escape(message) ? io::escaped(message) : std::string(message);
}

std::string error_text(const core::Error& error) {
  switch (error.kind) {
    case core::ErrorKind::NotUnit:
      return fmt::format("{} (--strict, tolerance {})", error.message, core::message_number(error.limit));
    case core::ErrorKind::NotOrthonormal: return error.message + " (--orthonormalize uses the nearest rotation)";
    default: return error.message;
  }
}

std::string shown(const core::Error& error) { return shown(error_text(error)); }

int conclude(io::Output& out, Diagnostics& diag, int status) {
  if (out.failed() && out.error() != EPIPE) {
    diag.error("writing output", std::strerror(out.error()));
    return 1;
  }
  if (status != 0) return status;
  return diag.errors() > 0 ? 1 : 0;
}

}  // namespace rotconv::cli
