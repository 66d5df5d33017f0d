// The generic runner of per-record commands: a command supplies a Job (its per-record map) and
// gets from here every record source (the positional NUMBERs, the lines of a file or standard
// input), the fast path, --threads on a regular file, --keep-going and the diagnostics, with no
// code of its own.
//
// What a Job offers, besides RecordSink's fields() and fast() (cli/records.hpp), as EachRecordJob
// gives it to the runner (compiled once, in cli/runner.cpp, not for each Job):
//   Job(const Config&, io::Output&, Diagnostics&, RecordReader)  a worker thread's own copy
//   RecordReader& reader();
//   long emitted() const;               records written so far
//   bool independent() const;           whether a record's output depends on no other record
//                                       (then the lines may be cut into chunks for threads)
//   void continue_after_records();      a worker's output follows the first record's
//   void finish();                      after the last record
//
// With --threads N on a regular file, the lines after the first record are cut into chunks at
// line ends, mapped by N worker threads into memory, and written in their order with their
// messages where they belong: the output is the same to the byte.
#pragma once

#include <memory>
#include <utility>

#include "cli/config.hpp"
#include "cli/diagnostics.hpp"
#include "cli/records.hpp"
#include "io/output.hpp"

namespace rotconv::cli {

// A per-record command's Job as the runner sees it.
class EachRecordJob : public RecordSink {
 public:
  virtual ~EachRecordJob() = default;
  virtual RecordReader& reader() = 0;
  virtual long emitted() const = 0;
  virtual bool independent() const = 0;
  virtual void continue_after_records() = 0;
  virtual void finish() = 0;
  // A worker thread's own Job, writing to `out` and `diag`.
  virtual std::unique_ptr<EachRecordJob> worker(const Config& c, io::Output& out, Diagnostics& diag,
                                                RecordReader reader) const = 0;
};

// A Job as an EachRecordJob: the one given (by reference), or a worker's own.
template <class Job>
class EachRecordJobOf final : public EachRecordJob {
 public:
  explicit EachRecordJobOf(Job& job) : job_(job) {}
  EachRecordJobOf(const Config& c, io::Output& out, Diagnostics& diag, RecordReader reader)
      : owned_(std::make_unique<Job>(c, out, diag, std::move(reader))), job_(*owned_) {}

  bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view label) override {
    return job_.fields(fields, count, where, label);
  }
  int fast(std::string_view line, long number) override { return job_.fast(line, number); }
  RecordReader& reader() override { return job_.reader(); }
  long emitted() const override { return job_.emitted(); }
  bool independent() const override { return job_.independent(); }
  void continue_after_records() override { job_.continue_after_records(); }
  void finish() override { job_.finish(); }
  std::unique_ptr<EachRecordJob> worker(const Config& c, io::Output& out, Diagnostics& diag,
                                        RecordReader reader) const override {
    return std::make_unique<EachRecordJobOf>(c, out, diag, std::move(reader));
  }

 private:
  std::unique_ptr<Job> owned_;
  Job& job_;
};

// Every record of the run through `job`, then job.finish(). Returns the exit status.
int run_each_record(const Config& c, int in_fd, io::Output& out, Diagnostics& diag, EachRecordJob& job);
template <class Job>
int run_each_record(const Config& c, int in_fd, io::Output& out, Diagnostics& diag, Job& job) {
  EachRecordJobOf<Job> erased(job);
  return run_each_record(c, in_fd, out, diag, static_cast<EachRecordJob&>(erased));
}

}  // namespace rotconv::cli
