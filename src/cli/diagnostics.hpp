// Messages on standard error, and the exit status they add up to.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/result.hpp"
#include "io/output.hpp"

namespace rotconv::cli {

// One-line messages, "rotconv: error: WHERE: WHAT", each in a single write so that lines never
// interleave. The output is flushed first, so every record before a bad one is out before its
// message. A Diagnostics may instead capture its messages, each with the amount of output
// written before it (for a worker thread; the main thread replays them in order).
class Diagnostics {
 public:
  struct Message {
    std::size_t output_offset;  // bytes of output written before it
    bool error;
    std::string line;           // with its newline
    std::string kind;           // of a warning that may repeat (see warning())
    long limit = 5;              // how many of its kind are shown (kShownPerKind, or 1: once)
  };

  // The warnings of one kind written one by one; the rest are counted, and summarize() says how
  // many (100k gimbal-locked lines must not give 100k lines of warnings).
  static constexpr long kShownPerKind = 5;

  Diagnostics(int fd, io::Output& out, bool quiet) : fd_(fd), out_(out), quiet_(quiet) {}
  // Capturing: the messages go to `captured`; `written` says how much output there is so far.
  Diagnostics(io::Output& out, bool quiet, std::vector<Message>* captured, const std::string* written)
      : fd_(-1), out_(out), quiet_(quiet), captured_(captured), written_(written) {}

  void error(std::string_view where, std::string_view what);
  // `kind` names a warning that may come once per record ("gimbal-lock"): after kShownPerKind
  // of a kind the rest are only counted.
  void warning(std::string_view where, std::string_view what, std::string_view kind = {});
  // A warning of `kind` given the first time only in the run (threads' messages included), with
  // no count of the others at the end.
  void warning_once(std::string_view where, std::string_view what, std::string_view kind);
  // A line that reports on the result, not a problem ("rotconv: align: 3 pairs, ..."); not
  // written under -q.
  void note(std::string_view label, std::string_view what) {
    if (!quiet_) emit(label, false, "", what);
  }
  // After the run: one line per kind of warning that was not all shown.
  void summarize();
  // A message captured elsewhere, written now (and counted, if an error).
  void replay(const Message& m);
  long errors() const { return errors_; }

 private:
  void emit(std::string_view kind, bool error, std::string_view where, std::string_view what,
            std::string_view repeat = {}, long limit = kShownPerKind);
  void write_line(const std::string& line);
  // Counts a warning of a repeating kind; false if it is past the ones shown.
  bool count_repeat(std::string_view kind, long limit);

  int fd_;
  io::Output& out_;
  bool quiet_;
  std::vector<Message>* captured_ = nullptr;
  const std::string* written_ = nullptr;
  long errors_ = 0;
  struct Repeat {
    std::string kind;
    long count;  // warnings of it so far
    long limit;  // shown
  };
  std::vector<Repeat> repeats_;
};

// An option's value as a message shows it: whole, as written, and in single quotes when it has
// white space in it or is empty ("--at '0.1, x'"), so that where it starts and ends is plain;
// control characters and broken UTF-8 in it as \xNN (io::escaped), in quotes.
std::string quote_value(std::string_view value);
// A core error as the user reads it: core's words, and the option that changes its rule (core
// names no option): "quaternion norm is 1.1, not 1 (--strict, tolerance 1e-06)".
std::string error_text(const core::Error& error);
// A message of core's about a value from the command line (an unknown form, a frame name), which
// holds the value's text as it was given: with io::escaped's \xNN for the bytes that could act
// on a terminal, when it has any.
std::string shown(const core::Error& error);
// The same for any message text (the net under every usage message).
std::string shown(std::string_view message);

// A usage error found only once the input is seen (exit status 2).
struct UsageError {
  std::string message;
};

// Memory ran out where a place is known (a line being read): "rotconv: error: line N: out of
// memory", exit status 1 (cli/pipeline.cpp; a std::bad_alloc anywhere else says it without
// the place).
struct OutOfMemory {
  std::string where;
};

// The exit status once the output is finished: a write failure other than a closed pipe is an
// error of its own.
int conclude(io::Output& out, Diagnostics& diag, int status);

}  // namespace rotconv::cli
