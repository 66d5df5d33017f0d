// Records in from JSON (shared/CLI.md, "JSON input"): a stream of JSON values, each an object
// (a record) or an array of objects, as JSON lines, objects one after another, or one large
// array, read in constant memory.
//
// Three parts, a file each. The framing (json_framing.cpp) cuts the stream into records: a scan
// of the bytes that knows strings and nesting finds each record object's end (and, at its top
// level, where each member's text is), so that a record is held alone whatever the size of the
// array around it. The plan (json_plan.hpp/.cpp), made once from the JsonQuery and the form
// table, says which members give which slot's numbers. The walk (json_walk.hpp/.cpp) reads each
// record by the plan, with simdjson's On-Demand API, which validates it (every member, also
// those rotconv only carries); it gives each number's value, parsed once, and its text as
// written (for messages and exact times).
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
// path ("t" by default for the time); the time may also be a ROS stamp object, {"sec",
// "nanosec"} or {"secs", "nsecs"} (io/ros_stamp). "units" at the root is rotconv's member in
// every record: "deg" or "rad" (anything else is a bad record, whatever the form), the unit of
// that record's angles.
//
// Where a bad record ends, the stream reads on (shared/CLI.md; the man page, JSON INPUT): the
// layout of the values decides. The input is JSON lines when its first value (an object, or an
// array of objects) starts and ends on one line and the next value starts on a later line, or
// when its first record is cut short (below). In JSON lines a record that is not closed at the
// end of a line goes on to the next line only if that line does not start a record (its first
// byte that is not blank is '{', or '[' followed by '{'); if it does, the record was cut short:
// it is bad, said at once, and the next line is read next. A framing error (brackets that do
// not match, a string not closed before the line ends, a control character, a byte where a
// value should start) ends at the end of its line, in an array too. Otherwise (pretty-printed
// objects, one array over many lines) records go on over any lines; a framing error outside an
// array skips the rest of its line, inside an array it stops the input, and so does a byte
// where a value should start. A problem is reported as soon as it is seen, before the rest of
// its line is read (a line of NUL bytes may not end).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/angles.hpp"
#include "core/form.hpp"
#include "io/input_buffer.hpp"
#include "io/input_error.hpp"

namespace rotconv::io {

class JsonWalk;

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
  bool stamps = false;             // the extra (a time) may be a ROS stamp object (io/ros_stamp)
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
  // The numbers' text: the extra's first (if any), then each slot's in its form's order. Each
  // is the record's text at its offset, but a ROS stamp's (`stamp`).
  std::vector<std::string_view> numbers;
  std::vector<std::size_t> offsets;  // of each number, in bytes from the record's start
  // The value of each number, parsed once (by the walk); NaN for a JSON number that no double
  // holds (1e400: io::parse_number of its text says what is wrong).
  std::vector<double> values;
  // The extra was a ROS stamp object (at offsets[0]): numbers[0] is its exact seconds,
  // S.NNNNNNNNN (io::stamp_seconds), not text of the record (valid until the next record).
  bool stamp = false;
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
  InputErrorKind kind = InputErrorKind::Record;
};

class JsonRecordStream {
 public:
  // The JSON values of `in` from its unread bytes on; the first of its lines is line
  // lines_before + 1 (after the blank lines sniff_input consumed).
  JsonRecordStream(InputBuffer in, long lines_before, JsonQuery query);
  // Reads `fd` after `prefix`, bytes already read from it (a test's).
  JsonRecordStream(int fd, std::string_view prefix, JsonQuery query);
  ~JsonRecordStream();
  JsonRecordStream(const JsonRecordStream&) = delete;
  JsonRecordStream& operator=(const JsonRecordStream&) = delete;

  using RefillHook = InputBuffer::RefillHook;
  // Called before each read(2) that may block (to flush the output first).
  void set_refill_hook(RefillHook hook, void* context) { in_.set_refill_hook(hook, context); }

  enum class Status {
    Record,  // `record` holds the next record (valid until the next call)
    Bad,     // a bad record (or bytes between records), skipped: `problem` says what; read on
    Stop,    // the input cannot be read further: `problem` says why
    End,     // the end of the input
  };
  // A problem is reported as soon as it is seen: what a Bad skips (the rest of its line) is
  // read by the next call.
  Status next(JsonRecord& record, JsonProblem& problem);

  // The errno of a failed read (then next() returned End), or 0.
  int error() const { return in_.error(); }

  // Whether the record last read gave slot `slot` by its form's own member ("quat": {...},
  // "euler": {"ZYX": [..]}): the record names the slot's form.
  bool own_member(std::size_t slot) const;

  // How the values are laid out, as the input shows it (see next()): JSON lines (each value,
  // an object or an array of objects, on a line of its own) or values on any lines. Unknown
  // until the first value has been read and the next one has started.
  enum class Layout { Unknown, Lines, Free };
  Layout layout() const { return layout_; }

  static constexpr std::size_t kMaxRecord = std::size_t{1} << 30;
  static constexpr std::size_t kMaxDepth = 1024;  // nesting, as simdjson's parser reads
  static constexpr std::size_t kPadding = 64;     // simdjson's SIMDJSON_PADDING

 private:

  bool skip_blanks();                  // false at the end of the input
  void advance(std::size_t n);         // consumes n bytes, counting lines
  bool skip_line(JsonProblem& problem);  // the rest of the current line; false if too long
  std::string found() const;           // the unread byte, for messages
  Status frame(std::size_t& length, JsonProblem& problem);  // a record's extent
  // Whether the line after the line end at unread byte i starts a record: its first byte that
  // is not blank is '{', or '[' followed by '{' (as JSON input starts; blank lines passed over).
  bool next_line_starts_record(std::size_t i);
  void value_ended(long first_line);   // a value at the top level ended (for the layout)
  Status array_error(JsonProblem& problem, std::string what);  // bytes in an array that do not belong

  InputBuffer in_;
  TextPosition position_;  // of the first unread byte
  bool started_ = false;   // past a byte order mark, if any
  bool in_array_ = false;
  bool after_element_ = false;  // in an array, after a record (a ',' or ']' is due)
  bool after_comma_ = false;    // in an array, after a ',' (a record is due)
  TextPosition array_at_;
  Layout layout_ = Layout::Unknown;
  long one_line_ = 0;  // Unknown: the line of the first value, if it was one line
  bool skip_pending_ = false;  // the rest of the line is to be skipped first
  std::vector<std::size_t> separators_;  // the record's top-level ':' and ',' (offsets)
  std::string closers_;                  // the scan's open brackets: the byte that closes each
  JsonQuery query_;
  std::unique_ptr<JsonWalk> walk_;  // reads each record (io/json_walk.hpp)
};

// Whether `text` is a number by JSON's grammar (RFC 8259, section 6).
bool is_json_number(std::string_view text);

}  // namespace rotconv::io
