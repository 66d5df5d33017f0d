// Records in from JSON (shared/CLI.md, "JSON input"): a stream of JSON values, each an object
// (a record) or an array of objects, as JSON lines, objects one after another, or one large
// array, read in constant memory.
//
// The stream is cut into records here: a scan of the bytes that knows strings and nesting
// finds each record object's end (and, at its top level, where each member's text is), so that
// a record is held alone whatever the size of the array around it. Each record is then parsed
// by simdjson's On-Demand API, which validates it (every member, also those rotconv only
// carries) and gives the text of every number as written, which rotconv parses itself.
//
// What a record gives (JsonQuery): for each slot of the record schema, the numbers of its form
// in the form's order, from the object at the slot's path (the root by default), by the first
// rule that applies:
//   - the form's own member (rotconv's output schema): "quat": {"w","x","y","z"} or an array in
//     the form's order; "euler": {"SEQ": [a, b, c]}; "axisangle": {"axis": [..], "angle": a};
//     "rotvec", "mrp", "gibbs": [..]; "matrix", "matrix4": rows, or one flat array in the
//     form's storage order;
//   - bare members: w x y z (any order) for either quat form; roll pitch yaw for rpy and ypr;
//     "SEQ": [a, b, c] for Euler forms; axis and angle for axisangle; x y z for a vector (at a
//     path given), or an array of the form's numbers where the path leads to one;
// a vector slot's member is "vector". The time (resample) or weight is a number at its own
// path ("t" by default for the time). "units" ("deg" or "rad") at the root says the unit of
// that record's angles.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/angles.hpp"
#include "core/form.hpp"

namespace rotconv::io {

// A byte's place in the input: lines and columns from 1 (a column counts bytes).
struct TextPosition {
  long line = 1;
  long column = 1;
};

struct JsonSlot {
  enum class Kind { Rotation, Vector, Numbers } kind = Kind::Rotation;
  core::Form form;                // Rotation
  int count = 0;                  // how many numbers (Vector: 3)
  std::vector<std::string> path;  // member names from the record's root; empty: the root
  std::string spelled;            // the path as --cols gave it; empty: the default
};

struct JsonQuery {
  std::vector<JsonSlot> slots;
  std::vector<std::string> extra;  // the time's or the weight's path; empty: none
  std::string extra_option;        // the option that names it (--time-col, --weight-col)
  bool extra_default = false;      // the path is the default ("t"), not the option's
  bool carry = false;              // keep each top-level member's text (JSON output)
};

// Throws std::invalid_argument (with a message for the user) if the query cannot work: paths
// that overlap, or two slots that would read the same member.
void check_query(const JsonQuery& query);

// A top-level member of a record as written: `"key": value` (its key decoded in `key`).
struct JsonMember {
  std::string_view key;
  std::string_view text;
};

struct JsonRecord {
  // The numbers' text: the extra's first (if any), then each slot's in its form's order.
  std::vector<std::string_view> numbers;
  std::vector<std::size_t> offsets;  // of each number, in bytes from the record's start
  std::optional<core::AngleUnit> unit;  // "units", if present
  std::vector<JsonMember> members;      // with JsonQuery::carry
  std::string_view text;                // the record object as written
  TextPosition at;                      // of its '{'

  // Where the byte at `offset` of the record is.
  TextPosition position(std::size_t offset) const;
};

struct JsonProblem {
  TextPosition at;
  std::string what;
};

class JsonRecordStream {
 public:
  // Reads `fd` after the bytes already read from it (`prefix`).
  JsonRecordStream(int fd, std::string prefix, JsonQuery query);
  ~JsonRecordStream();
  JsonRecordStream(const JsonRecordStream&) = delete;
  JsonRecordStream& operator=(const JsonRecordStream&) = delete;

  using RefillHook = void (*)(void* context);
  // Called before each read(2) that may block (to flush the output first).
  void set_refill_hook(RefillHook hook, void* context) {
    hook_ = hook;
    hook_context_ = context;
  }

  enum class Status {
    Record,  // `record` holds the next record (valid until the next call)
    Bad,     // a bad record (or bytes between records), skipped: `problem` says what; read on
    Stop,    // the input cannot be read further: `problem` says why
    End,     // the end of the input
  };
  Status next(JsonRecord& record, JsonProblem& problem);

  // The errno of a failed read (then next() returned End), or 0.
  int error() const { return error_; }

  static constexpr std::size_t kMaxRecord = std::size_t{1} << 30;
  static constexpr std::size_t kMaxDepth = 1024;  // nesting, as simdjson's parser reads

 private:
  struct Parser;  // simdjson's, and what the walk of one record needs

  bool fill();                         // false at the end of the input
  bool skip_blanks();                  // false at the end of the input
  void advance(std::size_t n);         // consumes n bytes, counting lines
  void skip_line();                    // the rest of the current line
  std::string found() const;           // the byte at begin_, for messages
  Status frame(std::size_t& length, JsonProblem& problem);  // a record's extent

  int fd_;
  std::unique_ptr<char[]> buffer_;
  std::size_t capacity_ = 0;  // bytes of room, besides the padding simdjson reads past the end
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
  int error_ = 0;
  TextPosition position_;  // of buffer_[begin_]
  bool started_ = false;   // past a byte order mark, if any
  bool in_array_ = false;
  bool after_element_ = false;  // in an array, after a record (a ',' or ']' is due)
  TextPosition array_at_;
  std::vector<std::size_t> separators_;  // the record's top-level ':' and ',' (offsets)
  std::string closers_;                  // the scan's open brackets: the byte that closes each
  JsonQuery query_;
  std::unique_ptr<Parser> parser_;
  RefillHook hook_ = nullptr;
  void* hook_context_ = nullptr;
};

// Whether `text` is a number by JSON's grammar (RFC 8259, section 6).
bool is_json_number(std::string_view text);

}  // namespace rotconv::io
