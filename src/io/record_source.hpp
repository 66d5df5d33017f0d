// Records in: one interface, io::RecordSource, over every input format, made by one factory
// (make_record_source) from the one io::InputBuffer that the look at the first bytes
// (sniff_input) peeked at. Each format is a file of its own: text_source.cpp (text and CSV
// lines: comments, the "sep=" line, the delimiter rule, the header line, the split into
// fields) and json_source.cpp (over io::JsonRecordStream). A new format is one such file and
// one line in make_record_source.
//
// A source gives each record's fields (a text line's, or a JSON record's numbers, the time or
// weight first) with its place, and says what is wrong with the bytes it cannot make a record
// of. What the fields mean (the columns of the numbers, of the time or weight, the field-count
// rule, numbers by name) is the record layout's, io::RecordLayout (io/record_layout.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <optional>
#include <string_view>
#include <vector>

#include "core/form.hpp"

#include "io/input_buffer.hpp"
#include "io/input_error.hpp"
#include "io/json_input.hpp"
#include "io/tokenizer.hpp"

namespace rotconv::io {

// Where a record or a problem is: "line N", "line N, field F" (text), "line N, column M"
// (JSON).
struct SourcePlace {
  long line = 0;
  long field = 0;   // from 1; 0: the whole line
  long column = 0;  // from 1; 0: none
  long argument = 0;  // positional: the argument (from 1), then "argument N"; 0: a line
  std::string text() const;
};

struct SourceRecord {
  const Field* fields = nullptr;  // text: the line's fields; JSON: the numbers' text (the extra's first)
  std::size_t count = 0;
  std::size_t split = 0;          // text: the fields the line has (more than count: more than kMaxFields)
  long line = 0;
  const JsonRecord* json = nullptr;  // JSON: the record (its members, its numbers' places)
  bool first = false;                // text: the first line with fields, and no header before it
  const std::vector<int>* args = nullptr;  // positional: the argument of each field of the input
  std::size_t first_field = 0;             // positional: the record's first field among them
  long index = 0;                          // positional: the record's number, from 1
};

struct SourceProblem {
  SourcePlace at;
  std::string what;
  InputErrorKind kind = InputErrorKind::Record;  // what cli may add to the message is decided by it
};

class RecordSource {
 public:
  enum class Status {
    Record,  // `record` holds the next record (valid until the next call)
    Header,  // text: the first line with fields holds no number: `record` holds its names
    Columns,  // positional: the records start, with no header (text says it by SourceRecord::first)
    Bad,     // bytes that make no record: `problem` says what; the input may be read on
    Stop,    // the input cannot be read further: `problem` says why
    Taken,   // the fast path took a line
    Halt,    // the fast path took a line and said stop
    End,     // the end of the input, or a read error (error(), too_long())
  };
  virtual ~RecordSource() = default;

  // A problem is reported as soon as it is seen: what a Bad skips is read by the next call.
  virtual Status next(SourceRecord& record, SourceProblem& problem) = 0;

  // Text: each line after the first record, before it is split, goes to `fast` first: 0 if not
  // taken (then the line is read the general way), 1 taken (next() says Taken), -1 taken and stop
  // (Halt).
  using FastLine = int (*)(void* context, std::string_view line, long number);
  virtual void set_fast(FastLine fast, void* context) {
    (void)fast;
    (void)context;
  }
  // Called before each read(2) that may block (to flush the output first).
  virtual void set_refill_hook(InputBuffer::RefillHook hook, void* context) = 0;

  // What the input itself says of the record schema, as far as the records read so far show it
  // (configuration may follow it after the first peek): for each slot, the form the input names,
  // or none. Nothing: the input names no form (text lines, positional arguments).
  struct FoundSchema {
    std::vector<std::optional<core::Form>> forms;
  };
  virtual std::optional<FoundSchema> found_schema() const { return std::nullopt; }

  virtual bool json() const { return false; }
  // The command line's arguments (make_argument_source).
  virtual bool positional() const { return false; }
  // How many records the input has, where that is known before they are read (positional), or -1.
  virtual long records() const { return -1; }
  // Text: how the lines are split (the first line with fields decides, unless --delimiter or a
  // "sep=" line did); Any until then.
  virtual Delimiter delimiter() const { return Delimiter::Any; }
  // Text: whether the first line with fields has come.
  virtual bool started() const { return true; }
  // The line being read, or the one last given (for "out of memory" there).
  virtual long line_at() const = 0;
  // The errno of a failed read (then next() said End), or 0.
  virtual int error() const = 0;
  // A line over the longest read ended the input (text; then next() said End).
  virtual bool too_long() const { return false; }
};

// What the input is: --input-format, or what sniff_input saw.
enum class InputFormat { Text, Json };

struct SourceOptions {
  Delimiter delimiter = Delimiter::Auto;  // text: --delimiter
  bool decimal_comma = false;             // text: numbers written 0,5
  JsonQuery json;                         // JSON: what a record gives (cli::json_query)
};

// The records of `in` from its unread bytes on, the first of its lines numbered
// lines_before + 1 (after the blank lines sniff_input consumed).
std::unique_ptr<RecordSource> make_record_source(InputFormat format, InputBuffer in, long lines_before,
                                                 const SourceOptions& options);

// The positional arguments' records: `size` fields each (the layout's); for the message of a
// count that is not a multiple of it, what the records are ("quat") and hold per record ("a
// time and 4 numbers").
struct ArgumentRecords {
  std::size_t size = 1;
  std::string describe;
  std::string per_record;
};
std::unique_ptr<RecordSource> make_argument_source(std::vector<std::string> args, ArgumentRecords records);

// Each format's maker (its own file).
std::unique_ptr<RecordSource> make_text_source(InputBuffer in, long lines_before, const SourceOptions& options);
std::unique_ptr<RecordSource> make_json_source(InputBuffer in, long lines_before, const SourceOptions& options);

}  // namespace rotconv::io
