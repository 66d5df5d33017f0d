// Records out: one Writer interface, and text, pretty, csv, json and jsonl behind one factory.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/form.hpp"
#include "io/number.hpp"
#include "io/output.hpp"

namespace rotconv::io {

enum class Format { Text, Pretty, Csv, Json, Jsonl };
// The leading number of a sequence record: none (convert), u (interp) or t (resample).
enum class IndexKind { None, U, T };

struct OutputSpec {
  std::vector<core::Form> forms;
  core::AngleUnit unit = core::AngleUnit::Degrees;
  NumberFormat number;
  IndexKind index = IndexKind::None;
  bool csv_header = true;
};

struct OutRecord {
  std::span<const std::string_view> fields;  // passed through unchanged
  double index = 0;                           // u or t
  std::string_view index_text;                // if not empty, written instead of index (resample's t)
  const core::FormNumbers* numbers = nullptr; // one per form of the spec
  std::string_view label;                     // heading of a pretty block ("line 3"); may be empty
};

class Writer {
 public:
  virtual ~Writer() = default;
  // Names of the passed-through fields, for the CSV header; set before the first record.
  virtual void set_field_names(std::vector<std::string> names) { (void)names; }
  virtual void write(const OutRecord& record) = 0;
  // Ends the output (closes a JSON array, writes a CSV header if no record came).
  virtual void finish() {}
  // From now on, write as if records had been written before: no CSV header, a JSON array's
  // comma and a pretty block's blank line before the first record. (The chunks of a parallel
  // run are concatenated after the output's first record.)
  virtual void continue_after_records() {}
};

std::unique_ptr<Writer> make_writer(Format format, const OutputSpec& spec, Output& out);

// The CSV column names of a form's numbers, in the order written: qw qx qy qz, m00 m01 ...,
// ZYX_1 ZYX_2 ZYX_3, roll pitch yaw, ax ay az angle, rx ry rz.
std::vector<std::string> column_names(const core::Form& form);


}  // namespace rotconv::io
