// Records out: one Writer interface, and text, pretty, csv, json and jsonl behind one factory.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/form.hpp"
#include "io/json_input.hpp"
#include "io/number.hpp"
#include "io/output.hpp"

namespace rotconv::io {

enum class Format { Text, Pretty, Csv, Json, Jsonl };
// The leading number of a sequence record: none (convert), u (interp) or t (resample).
enum class IndexKind { None, U, T };

// One group of output numbers, typed: a form's numbers, a vector or a scalar. The writers lay
// out each by its layout, key, names and angle flag alone, so a new output (a form, or a
// pseudo-form such as an angle or a vector) needs no writer change.
struct Column {
  core::Layout layout = core::Layout::Array;
  std::string key;                 // JSON member, and the label of a pretty row
  std::vector<std::string> names;  // CSV names, one per number
  bool angles = false;             // its numbers are angles: units apply (pretty "(deg)", JSON "units")
  std::string per;                 // angles per some time: the pretty unit's rest ("/s": "(deg/s)")
  core::Form form;                 // the form behind Quaternion, Euler and Matrix layouts (storage order)

  // A form's numbers.
  static Column of(const core::Form& form);
  // A pseudo-form: numbers that are not a rotation (a vector: Array; one number: Scalar).
  static Column value(core::Layout layout, std::string key, std::vector<std::string> names, bool angles,
                      std::string per = {});
};

struct OutputSpec {
  std::vector<Column> columns;
  core::AngleUnit unit = core::AngleUnit::Degrees;
  NumberFormat number;
  IndexKind index = IndexKind::None;
  std::string index_name;  // the index's CSV name, if not u or t (resample keeps its input's)
  bool csv_header = true;
};

struct OutRecord {
  std::span<const std::string_view> fields;  // passed through unchanged
  double index = 0;                           // u or t
  std::string_view index_text;                // if not empty, written instead of index (resample's t)
  const core::FormNumbers* numbers = nullptr; // one per column of the spec
  std::string_view label;                     // heading of a pretty block ("line 3"); may be empty
  std::span<const JsonMember> members;        // JSON output: the input object's members, carried
};

class Writer {
 public:
  virtual ~Writer() = default;
  // Names of the passed-through fields, for the CSV header (and, when they are a header's,
  // `from_header`, JSON's member names); set before the first record.
  virtual void set_field_names(std::vector<std::string> names, bool from_header) {
    (void)names;
    (void)from_header;
  }
  virtual void write(const OutRecord& record) = 0;
  // Ends the output (closes a JSON array, writes a CSV header if no record came).
  virtual void finish() {}
  // From now on, write as if records had been written before: no CSV header, a JSON array's
  // comma and a pretty block's blank line before the first record. (The chunks of a parallel
  // run are concatenated after the output's first record.)
  virtual void continue_after_records() {}
};

std::unique_ptr<Writer> make_writer(Format format, const OutputSpec& spec, Output& out);

// A JSON string: quoted, with RFC 8259's escapes (\u00XX for the control characters without
// a short one). Every JSON rotconv writes spells its strings so.
std::string json_string(std::string_view s);
void put_json_string(Output& out, std::string_view s);

// Rows of named values that are not rotations (identify's readings), as one JSON array of
// objects, ", " and ": " between their parts and a row a line:
//   [{"key": "text", "key": 1.5, "key": ["a", "b"], "key": true},
//    {...}]
class JsonRows {
 public:
  explicit JsonRows(Output& out) : out_(out) {}
  // Starts a row (the one before ends).
  void row();
  void string(std::string_view key, std::string_view value);
  void number(std::string_view key, double value, const NumberFormat& format);
  void integer(std::string_view key, long long value);
  void strings(std::string_view key, std::span<const std::string> values);
  void boolean(std::string_view key, bool value);
  // Ends the last row and the array.
  void finish();

 private:
  void key(std::string_view k);
  Output& out_;
  long rows_ = 0;
  bool first_ = true;  // no member of the row yet
};


}  // namespace rotconv::io
