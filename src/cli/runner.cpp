// The generic runner of per-record commands (cli/runner.hpp).

#include <sys/stat.h>
#include <unistd.h>

#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <new>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli/config.hpp"
#include "cli/diagnostics.hpp"
#include "cli/records.hpp"
#include "cli/runner.hpp"
#include "io/output.hpp"
#include "io/reader.hpp"
#include "io/text_source.hpp"

namespace rotconv::cli {

namespace {

// What a worker made of one chunk.
struct ChunkResult {
  std::string output;
  std::vector<Diagnostics::Message> messages;
  bool stop = false;  // a bad record under fail-fast: nothing after this chunk is written
  std::string failure;  // the worker could not do it (out of memory): the run ends with this,
                        // none of the chunk written, at its first line
  long first_line = 0;  // the chunk's first line, and the line after its last
  long next_line = 0;
};

// The message of a worker's failure ("out of memory" fits std::string's own room: setting it
// allocates nothing).
void set_failure(std::string& failure, const std::exception& e) {
  failure = "out of memory";
  if (dynamic_cast<const std::bad_alloc*>(&e)) return;
  try {
    failure = std::string("cannot convert: ") + e.what();
  } catch (const std::exception&) {
  }
}

// A worker thread's own Job, writing to memory.
class ChunkWorker {
 public:
  ChunkWorker(const Config& c, const EachRecordJob& main, const RecordReader& reader)
      : c_(c), out_(&bytes_), diag_(out_, c.quiet, &messages_, &bytes_),
        job_(main.worker(c, out_, diag_, reader.with(diag_))) {
    job_->continue_after_records();
  }

  ChunkResult run(const io::Chunk& chunk) {
    ChunkResult r;
    r.first_line = chunk.first_line;
    bytes_.reserve(chunk.text.size() * 2);  // about what the output takes: grow once at most
    // The chunk's lines as any text source's after its first record.
    io::InputBuffer bytes(-1, chunk.text.size());
    bytes.prefill(chunk.text);
    io::TextSource source(std::move(bytes), chunk.first_line - 1, c_.delimiter, false);
    source.set_decimal_comma(c_.decimal_comma);
    source.set_started(job_->reader().delimiter());
    SourceLoop loop(c_, diag_, job_->reader(), *job_, source);
    SourceLoop::Step step = SourceLoop::Step::More;
    while (step == SourceLoop::Step::More) step = loop.step();
    r.stop = step == SourceLoop::Step::Stopped;
    out_.flush();
    r.next_line = source.line_number() + 1;
    r.output = std::move(bytes_);
    r.messages = std::move(messages_);
    bytes_.clear();
    messages_.clear();
    return r;
  }
  // After a failure in run(): nothing of the chunk is kept.
  void discard() {
    bytes_.clear();
    bytes_.shrink_to_fit();
    messages_.clear();
  }

 private:
  const Config& c_;
  std::string bytes_;
  std::vector<Diagnostics::Message> messages_;
  io::Output out_;
  Diagnostics diag_;
  std::unique_ptr<EachRecordJob> job_;
};

int threads_wanted(const Config& c) {
  if (c.threads > 0) return c.threads;
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? static_cast<int>(n) : 1;
}

// The parallel run: the first record (and the header before it) the ordinary way, then the
// rest in chunks.
int run_parallel(const Config& c, InputStart input, int fd, std::uint64_t start, io::Output& out, Diagnostics& diag,
                 EachRecordJob& job, int threads) {
  io::TextSource lines(std::move(input.bytes), input.blank_lines, c.delimiter);
  lines.set_decimal_comma(c.decimal_comma);
  SourceLoop loop(c, diag, job.reader(), job, lines);
  SourceLoop::Step step = SourceLoop::Step::More;
  try {
    while (step == SourceLoop::Step::More && job.emitted() == 0) step = loop.step();
  } catch (const std::bad_alloc&) {
    throw OutOfMemory{fmt::format("line {}", lines.line_at())};
  }
  if (step != SourceLoop::Step::More) {
    report_input_end(c, diag, lines.error(), lines.too_long(), lines.line_at());
    if (!loop.started()) job.reader().set_columns(nullptr);
    if (step != SourceLoop::Step::Stopped) loop.finish();
    job.finish();
    return conclude(out, diag, 0);
  }

  io::ChunkReader reader(fd, start + lines.consumed(), lines.line_number() + 1);
  std::mutex mutex;
  std::condition_variable task_ready, result_ready;
  std::deque<std::pair<std::size_t, io::Chunk>> tasks;
  std::map<std::size_t, ChunkResult> results;
  bool done = false;
  bool broken = false;  // a worker could not hand in its result (out of memory)
  int alive = threads;  // workers that could start
  std::vector<std::thread> pool;
  auto work = [&] {
    std::optional<ChunkWorker> made;
    try {
      made.emplace(c, job, job.reader());
    } catch (const std::exception&) {
      std::lock_guard lock(mutex);
      --alive;  // the others carry on; with none left, the main thread gives up
      result_ready.notify_all();
      return;
    }
    ChunkWorker& worker = *made;
    for (;;) {
      std::pair<std::size_t, io::Chunk> task;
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
      } catch (const std::exception& e) {  // out of memory, above all: the run ends here
        worker.discard();
        r = ChunkResult{};
        r.stop = true;
        r.first_line = task.second.first_line;
        set_failure(r.failure, e);
      }
      // No exception may leave a thread (std::terminate): a result that cannot be handed in
      // breaks the run, which the main thread reports.
      try {
        std::lock_guard lock(mutex);
        results.emplace(task.first, std::move(r));
      } catch (const std::exception&) {
        std::lock_guard lock(mutex);
        broken = true;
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
  long unwritten = lines.line_number() + 1;  // the first line not yet written
  bool out_of_memory = false;                // here, or a worker's result lost to it
  long reading_failed = 0;                   // the line that memory ran out reading
  // Nothing may leave this loop by an exception while the workers run (their std::thread
  // would terminate the program): out of memory ends the run, reported after they are joined.
  try {
    while (!stop) {
      while (!input_done && queued - written < window) {
        std::optional<io::Chunk> chunk;
        try {
          chunk = reader.next();
        } catch (const std::bad_alloc&) {  // a line too long for the memory: the chunks before it are written
          reading_failed = reader.line();
        }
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
        result_ready.wait(lock, [&] { return results.count(written) > 0 || alive == 0 || broken; });
        if (results.count(written) > 0) {
          r = std::move(results[written]);
          results.erase(written);
        } else if (broken) {
          out_of_memory = true;
          break;
        } else {
          r.stop = true;
          r.first_line = unwritten;
          r.failure = "cannot convert: no worker thread could start";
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
      if (!r.failure.empty()) diag.error(fmt::format("line {}", r.first_line), r.failure);
      if (r.next_line > 0) unwritten = r.next_line;
      stop = r.stop || out.failed();
    }
  } catch (const std::bad_alloc&) {
    out_of_memory = true;
  }
  {
    std::lock_guard lock(mutex);
    done = true;
    tasks.clear();
  }
  task_ready.notify_all();
  for (auto& t : pool) t.join();
  if (out_of_memory) {
    results.clear();
    throw OutOfMemory{fmt::format("line {}", unwritten)};
  }
  if (reading_failed > 0 && !stop) throw OutOfMemory{fmt::format("line {}", reading_failed)};
  if (!stop) report_input_end(c, diag, reader.error(), reader.too_long(), reader.line());
  job.finish();
  return conclude(out, diag, 0);
}

}  // namespace

// Every record of the run through `job`, then job.finish(). Returns the exit status.
int run_each_record(const Config& c, int in_fd, io::Output& out, Diagnostics& diag, EachRecordJob& job) {
  int status = 0;
  if (!c.positional.empty()) {
    status = read_positional(c, diag, job.reader(), job);
  } else {
    const auto input = open_input(c, in_fd, diag);  // opened once: a FIFO cannot be read twice
    if (!input) return 1;
    // Chunks need a file that can be read at any offset, and records that do not depend on
    // the ones before.
    // JSON input is read on one thread. The chunks start where the lines read first end: at
    // the offset the file had (before the first bytes were read) and the bytes they consumed.
    const off_t start = ::lseek(input->fd(), 0, SEEK_CUR);
    InputStart first = start_input(c, input->fd());
    const int threads = threads_wanted(c);
    struct stat st {};
    if (first.format == io::InputFormat::Text && threads > 1 && job.independent() && ::fstat(input->fd(), &st) == 0 && S_ISREG(st.st_mode) &&
        start >= 0)
      return run_parallel(c, std::move(first), input->fd(), static_cast<std::uint64_t>(start), out,
                                         diag, job, threads);
    status = read_input(c, std::move(first), out, diag, job.reader(), job);
  }
  if (status != 0) return status;
  job.finish();
  return conclude(out, diag, 0);
}

}  // namespace rotconv::cli
