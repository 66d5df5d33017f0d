// convert: records in, their forms out.
//
// One record at a time, in constant memory, with the output flushed whenever the input would
// wait. With --threads N on a regular file, the lines after the first record are cut into
// chunks at line ends, converted by N worker threads into memory, and written in their order
// with their messages where they belong: the output is the same to the byte.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "cli/command.hpp"
#include "cli/emitter.hpp"
#include "cli/records.hpp"
#include "io/number.hpp"
#include "io/reader.hpp"
#include "io/tokenizer.hpp"

namespace rotconv::cli {

namespace {

// The work of one record, for LineLoop and read_positional.
class ConvertJob {
 public:
  ConvertJob(const Config& c, io::Output& out, Diagnostics& diag, const RecordReader& reader)
      : c_(c), out_(out), diag_(diag), reader_(reader), emitter_(c, out, diag, c.to, io::IndexKind::None),
        policy_(c.policy), json_(c.format == io::Format::Json || c.format == io::Format::Jsonl) {
    // Only the trigonometry the outputs need.
    const core::Needs needs = core::needs(emitter_.forms());
    policy_.need_quaternion = needs.quaternion;
    policy_.need_matrix = needs.matrix;
    fast_ok_ = c.cols.empty() && c.format != io::Format::Pretty && !io::reference_paths();
  }

  RecordReader& reader() { return reader_; }
  Emitter& emitter() { return emitter_; }
  long emitted() const { return emitted_; }

  bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view label) {
    bool ok = reader_.parse(fields, count, where, record_);
    std::optional<core::Rotation> rotation;
    if (ok) rotation = rotation_of(c_, policy_, record_, reader_, where, diag_);
    ok = ok && rotation.has_value();
    if (ok && json_)
      for (std::size_t p = 0; p < record_.passthrough.size(); ++p)
        if (!io::is_valid_utf8(record_.passthrough[p])) {
          diag_.error(where.field(record_.passthrough_index[p]), "not valid UTF-8, which JSON output cannot hold");
          ok = false;
          break;
        }
    if (!ok) return c_.keep_going;
    if (!emitter_.names_sent()) emitter_.set_field_names(reader_.field_names(record_));
    ++emitted_;
    if (emitter_.emit(*rotation, record_.passthrough, 0, label)) emitter_.warn(where.record());
    return !out_.failed();
  }

  // The common case without the field bookkeeping: a line of exactly the form's numbers.
  // Anything unusual, or any error, goes the general way, which says what is wrong.
  int fast(std::string_view line, long number) {
    // Only where the line's field count is sure to be right (a header of another count makes
    // it an error, said the general way).
    const std::size_t expected = reader_.expected_fields();
    if (!fast_ok_ || (expected != 0 && expected != static_cast<std::size_t>(c_.from.size())) ||
        !io::simple_numbers(line, c_.from.size(), record_.numbers, reader_.delimiter()))
      return 0;
    auto rotation = core::rotation_from_numbers(c_.from, record_.numbers, policy_);
    if (!rotation) return 0;
    if (!emitter_.names_sent()) emitter_.set_field_names({});
    ++emitted_;
    if (emitter_.emit(*rotation, {}, 0, {})) emitter_.warn(fmt::format("line {}", number));
    return out_.failed() ? -1 : 1;
  }

  void finish() {
    if (!emitter_.names_sent()) emitter_.set_field_names(reader_.header_passthrough_names());
    emitter_.finish();
  }

 private:
  const Config& c_;
  io::Output& out_;
  Diagnostics& diag_;
  RecordReader reader_;
  Emitter emitter_;
  core::InputPolicy policy_;
  Record record_;
  bool json_;
  bool fast_ok_ = false;
  long emitted_ = 0;
};

// One chunk of lines for a worker, and what the worker made of it.
struct Chunk {
  std::string text;
  long first_line = 0;
};
struct ChunkResult {
  std::string output;
  std::vector<Diagnostics::Message> messages;
  bool stop = false;  // a bad record under fail-fast: nothing after this chunk is written
  std::string failure;  // the worker could not do it (out of memory): the run ends with this
};

// A worker thread's own converter, writing to memory.
class ChunkWorker {
 public:
  ChunkWorker(const Config& c, const RecordReader& reader)
      : out_(&bytes_), diag_(out_, c.quiet, &messages_, &bytes_), job_(c, out_, diag_, reader.with(diag_)),
        loop_(c, diag_, job_.reader(), job_) {
    job_.emitter().continue_after_records();
    loop_.set_started();
  }

  ChunkResult run(const Chunk& chunk) {
    ChunkResult r;
    bytes_.reserve(chunk.text.size() * 2);  // about what the output takes: grow once at most
    std::string_view text = chunk.text;
    long number = chunk.first_line;
    while (!text.empty()) {
      const std::size_t nl = text.find('\n');
      std::string_view line = text.substr(0, nl);
      text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (!loop_.line(line, number++)) {
        r.stop = true;
        break;
      }
    }
    out_.flush();
    r.output = std::move(bytes_);
    r.messages = std::move(messages_);
    bytes_.clear();
    messages_.clear();
    return r;
  }

 private:
  std::string bytes_;
  std::vector<Diagnostics::Message> messages_;
  io::Output out_;
  Diagnostics diag_;
  ConvertJob job_;
  LineLoop<ConvertJob> loop_;
};

// Reads the file from `offset` in chunks that end at a line end.
class ChunkReader {
 public:
  ChunkReader(int fd, std::uint64_t offset, long first_line) : fd_(fd), offset_(offset), line_(first_line) {}

  // The next chunk, or nothing at the end (or on an error: then error() or too_long()).
  std::optional<Chunk> next() {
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
      if (want >= io::LineReader::kMaxLine) {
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

  int error() const { return error_; }
  bool too_long() const { return too_long_; }
  long line() const { return line_; }

 private:
  int fd_;
  std::uint64_t offset_;
  long line_;
  bool eof_ = false;
  int error_ = 0;
  bool too_long_ = false;
};

int threads_wanted(const Config& c) {
  if (c.threads > 0) return c.threads;
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? static_cast<int>(n) : 1;
}

// The parallel run: the first record (and the header before it) the ordinary way, then the
// rest in chunks.
int run_parallel(const Config& c, int fd, std::uint64_t start, io::Output& out, Diagnostics& diag, ConvertJob& job,
                 int threads) {
  io::LineReader lines(fd, 1 << 16);
  LineLoop<ConvertJob> loop(c, diag, job.reader(), job);
  std::string_view line;
  bool more = true, stopped = false;
  while (job.emitted() == 0) {
    if (!lines.next(line)) {
      more = false;
      break;
    }
    if (!loop.line(line, lines.line_number())) {
      stopped = true;
      break;
    }
  }
  if (!more || stopped || lines.error() != 0 || lines.line_too_long()) {
    report_input_end(c, diag, lines.error(), lines.line_too_long(), lines.line_number() + 1);
    if (!loop.started()) job.reader().set_columns(nullptr);
    if (!stopped) loop.finish();
    job.finish();
    return conclude(out, diag, 0);
  }

  ChunkReader reader(fd, start + lines.consumed(), lines.line_number() + 1);
  std::mutex mutex;
  std::condition_variable task_ready, result_ready;
  std::deque<std::pair<std::size_t, Chunk>> tasks;
  std::map<std::size_t, ChunkResult> results;
  bool done = false;
  int alive = threads;  // workers that could start
  std::vector<std::thread> pool;
  auto work = [&] {
    std::optional<ChunkWorker> made;
    try {
      made.emplace(c, job.reader());
    } catch (const std::exception&) {
      std::lock_guard lock(mutex);
      --alive;  // the others carry on; with none left, the main thread gives up
      result_ready.notify_all();
      return;
    }
    ChunkWorker& worker = *made;
    for (;;) {
      std::pair<std::size_t, Chunk> task;
      {
        std::unique_lock lock(mutex);
        task_ready.wait(lock, [&] { return done || !tasks.empty(); });
        if (tasks.empty()) return;
        task = std::move(tasks.front());
        tasks.pop_front();
      }
      ChunkResult r;
      try {
        r = worker.run(task.second);
      } catch (const std::exception& e) {
        r = ChunkResult{};
        r.stop = true;
        r.failure = e.what();
      }
      {
        std::lock_guard lock(mutex);
        results.emplace(task.first, std::move(r));
      }
      result_ready.notify_all();
    }
  };
  for (int t = 0; t < threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::exception&) {  // no more threads: go on with those there are
      std::lock_guard lock(mutex);
      alive -= threads - t;
      break;
    }
  }

  // Chunks in flight: enough to keep every worker busy while the main thread writes one out.
  const std::size_t window = static_cast<std::size_t>(threads) + 2;
  std::size_t queued = 0, written = 0;
  bool input_done = false, stop = false;
  while (!stop) {
    while (!input_done && queued - written < window) {
      auto chunk = reader.next();
      if (!chunk) {
        input_done = true;
        break;
      }
      {
        std::lock_guard lock(mutex);
        tasks.emplace_back(queued++, std::move(*chunk));
      }
      task_ready.notify_one();
    }
    if (written == queued) break;
    ChunkResult r;
    {
      std::unique_lock lock(mutex);
      result_ready.wait(lock, [&] { return results.count(written) > 0 || alive == 0; });
      if (results.count(written) > 0) {
        r = std::move(results[written]);
        results.erase(written);
      } else {
        r.stop = true;
        r.failure = "no worker thread could start";
      }
    }
    ++written;
    // The chunk's output, with its messages where they were made.
    std::size_t at = 0;
    for (const auto& m : r.messages) {
      out.put(std::string_view(r.output).substr(at, m.output_offset - at));
      at = m.output_offset;
      diag.replay(m);
    }
    out.put(std::string_view(r.output).substr(at));
    out.maybe_flush();
    if (!r.failure.empty()) diag.error(fmt::format("line {}", reader.line()), "cannot convert: " + r.failure);
    stop = r.stop || out.failed();
  }
  {
    std::lock_guard lock(mutex);
    done = true;
    tasks.clear();
  }
  task_ready.notify_all();
  for (auto& t : pool) t.join();
  if (!stop) report_input_end(c, diag, reader.error(), reader.too_long(), reader.line());
  job.finish();
  return conclude(out, diag, 0);
}

}  // namespace

namespace {

// convert: each record in, its forms out, streaming (or in parallel chunks with --threads).
int run_convert(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  ConvertJob job(c, out, diag, RecordReader(c, diag, false));
  int status = 0;
  if (!c.positional.empty()) {
    status = read_positional(c, diag, job.reader(), job);
  } else {
    const auto input = open_input(c, in_fd, diag);  // opened once: a FIFO cannot be read twice
    if (!input) return 1;
    // Chunks need a file that can be read at any offset, and records that do not depend on
    // the ones before (no --unwrap).
    const int threads = threads_wanted(c);
    struct stat st {};
    const off_t start = ::lseek(input->fd(), 0, SEEK_CUR);
    if (threads > 1 && !c.unwrap && ::fstat(input->fd(), &st) == 0 && S_ISREG(st.st_mode) && start >= 0)
      return run_parallel(c, input->fd(), static_cast<std::uint64_t>(start), out, diag, job, threads);
    status = read_lines(c, input->fd(), out, diag, job.reader(), job);
  }
  if (status != 0) return status;
  job.finish();
  return conclude(out, diag, 0);
}

void add_convert_options(CLI::App* app, Options& raw) {
  add_common(app, raw, false);
  option(app, "-j,--threads", raw.threads,
         "Convert a regular file's records on N threads, 1 to 64 (0: one per core); the output is the same", "N");
}

std::optional<std::string> configure_convert(const Options& raw, Config& c) {
  if (!raw.threads.empty()) {
    long n = 1;
    if (auto err = whole("--threads", raw.threads, 0, 64, n)) return err;
    c.threads = static_cast<int>(n);
  }
  return std::nullopt;
}

}  // namespace

const CommandSpec kConvertCommand = {
    "convert",
    Command::Convert,
    "convert each record (the default command)",
    "Convert each record from one form to others",
    "[convert] -f FORM [-t FORM[,FORM...]] [options] [NUMBER...]",
    "Usage: rotconv [convert] -f FORM [-t FORM[,FORM...]] [options] [NUMBER...]",
    add_convert_options,
    configure_convert,
    run_convert,
};

}  // namespace rotconv::cli
