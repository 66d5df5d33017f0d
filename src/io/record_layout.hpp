// The layout of records: which fields of a record hold its numbers (the record schema's slots,
// in order), which one holds its extra number (a time or a weight), which pass through; the
// header's names; the rule that every line has the header's (or the first record's) number of
// fields; numbers by name (NAME=NUMBER, in any order). A RecordSource (io/record_source.hpp)
// gives a record's fields, the layout makes of them the numbers in slot order and the fields
// that pass through.
//
// Made from plain values (LayoutSpec: the slots' sizes and names, the column lists as written,
// the delimiter as configured): it knows no command line. Where a message would name an option
// (the column lists, the delimiter), the problem says which and the caller adds the option's
// words (cli::layout_text): io's own words never name one.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/tokenizer.hpp"

namespace rotconv::io {

// The most numbers a record holds (four matrix4s).
inline constexpr int kMaxRecordNumbers = 64;

// Which of the two column lists a problem is about: the numbers' (--cols) or the extra
// number's (--time-col, --weight-col).
enum class ColumnList { Numbers, Extra };

struct LayoutSpec {
  std::vector<int> slot_sizes;          // how many numbers each slot of the schema holds
  std::vector<std::string> slot_names;  // each slot's name, for messages: "quat", "a vector"
  std::string describe;                 // the schema, for messages: "quat", "quat then a vector"
  std::string first_form;               // the first slot's form ("quat"): a timed record's message
  bool single = false;                  // one rotation: its numbers may be given by name
  // The names the numbers may be given by (NAME=NUMBER), in their order; empty: none.
  std::vector<std::string_view> names;
  enum class Extra { None, Time, Weight } extra = Extra::None;
  std::string numbers_columns;  // the numbers' fields as written (1-based, names, ranges); empty: in order
  std::string extra_column;     // the extra's field as written; empty: the first (a time)
  Delimiter configured = Delimiter::Auto;  // how lines split, as configured (Auto: the first line decides)
};

// What is wrong with a record, as the caller writes it: the option of `named_by` (if any), then
// `what`, then (pick) the words saying that the column lists pick a record's fields, then
// `separator` and after it the words of the delimiter option that splits at both, then (time)
// the words of the option that names the time's field.
struct LayoutProblem {
  std::string what;
  std::optional<ColumnList> named_by;  // "--cols names field 7, ..."
  bool pick = false;                   // a line of more fields than the record's
  std::string separator;               // "; only a comma separates fields in this input, so white space does not"
  bool time = false;                   // the first field, taken as the time, is not a number
  long field = -1;                     // the record's field (0-based) it is about; -1: the record
};

// What is wrong with a column list (a usage error), as the caller writes it: the list's option
// and its value, ": ", then `what` (or, overlap, that the extra's field is one of the
// numbers'), then (split_names) the words of the delimiter options that keep names with spaces.
struct ColumnError {
  ColumnList list = ColumnList::Numbers;
  std::string what;
  bool overlap = false;      // the extra's field (`field`, 0-based) is also one of the numbers'
  int field = 0;
  bool split_names = false;  // the header's names were split at white space
};

// A record's numbers in the schema's order, its extra number, and the fields that pass through.
struct LayoutRecord {
  double numbers[kMaxRecordNumbers];  // the schema's slots, in order
  double extra = 0;                   // the time or weight (LayoutSpec::extra)
  std::string_view extra_text;        // the extra's field as written (valid while the record is)
  bool named = false;                 // the numbers were given by name (x=0.5 ...)
  std::size_t named_field[4] = {};    // then the field of each, in the names' order
  std::vector<std::string_view> passthrough;
  std::vector<std::size_t> passthrough_index;  // the field number of each
};

class RecordLayout {
 public:
  explicit RecordLayout(LayoutSpec spec);

  // Resolves the column lists against the header (or its absence; `line` is the header's
  // line). A list that cannot be resolved is a ColumnError.
  std::optional<ColumnError> set_columns(const std::vector<std::string>* header, long line = 0);

  // How the lines are split (the source's delimiter: for the hints about separators).
  Delimiter delimiter() const { return delimiter_; }
  void set_delimiter(Delimiter d) { delimiter_ = d; }
  // The number of fields every line must have (the header's, or the first record's); 0 until
  // it is known.
  std::size_t expected_fields() const { return expected_; }

  // JSON input: the fields are the record's numbers, the extra's first (the column lists name
  // members, which the JSON source reads).
  void set_json();
  bool json() const { return json_; }

  // The numbers, the extra and the pass-through fields of one record of `count` fields (at
  // `line` of the input; positional: of the command line's arguments, where no field-count rule
  // across records applies). False if it is bad: `problem` says why.
  bool read(const Field* fields, std::size_t count, bool positional, long line, LayoutRecord& r,
            LayoutProblem& problem);
  // JSON: the record's numbers (the extra's first) as the JSON source gives them: their text,
  // and their values parsed once (NaN where no double holds one: its text says what is wrong).
  bool read_json(const Field* fields, std::size_t count, const double* values, LayoutRecord& r,
                 LayoutProblem& problem);

  // The fields of a record without a numbers' list (the numbers and the extra), and what they
  // are in words: "4 numbers", "a time and 4 numbers", "4 numbers and a weight".
  std::size_t record_fields() const { return static_cast<std::size_t>(need_) + (extra() ? 1 : 0); }
  std::string per_record() const;

  // A line of more fields than tokenize keeps.
  LayoutProblem too_many_fields(std::size_t count, long line);

  // The field of number n of the record schema (of record r: its numbers may have been given
  // by name, in any order).
  std::size_t field_of_number(int n) const;
  std::size_t field_of_number(const LayoutRecord& r, int n) const {
    return r.named && n < 4 ? r.named_field[n] : field_of_number(n);
  }

  // Names of the passed-through fields, for a CSV header.
  std::vector<std::string> field_names(const LayoutRecord& r) const;
  std::vector<std::string> header_passthrough_names() const;
  // Whether the input has a header line (set_columns was given one).
  bool has_header() const { return has_header_; }
  // With a header: the time's column name (timed records; else empty) and the names of the
  // fields that hold the numbers, in order. Without one: both empty.
  std::pair<std::string, std::vector<std::string>> header_names() const;

 private:
  bool extra() const { return spec_.extra != LayoutSpec::Extra::None; }
  int need() const { return need_; }
  // A record of the wrong number of fields (without a numbers' list).
  void report_count(std::size_t count, bool positional, long line, const Field* fields, LayoutProblem& p) const;
  // A line whose field count is not the header's (or the first record's).
  void report_mismatch(std::size_t count, const Field* fields, LayoutProblem& p) const;
  // The sentence that may explain a record of the wrong size: a one-separator file whose line
  // is separated by white space. Empty, or a sentence starting with "; ".
  std::string separator_hint(const Field* fields, std::size_t count) const;
  bool number(const Field* fields, std::size_t f, bool positional, double& v, LayoutProblem& p) const;
  // The extra's value checked (a weight: finite, at least 0).
  bool check_extra(const Field* fields, std::size_t f, LayoutRecord& r, LayoutProblem& p) const;
  bool read_numbers(const Field* fields, const std::size_t* at, bool positional, LayoutRecord& r,
                    LayoutProblem& p) const;
  // The numbers from NAME=NUMBER fields (the fields at[0..n), in any order) into r.numbers in
  // the names' order: 1 done, 0 if none of the fields is named (nothing done), -1 a bad record.
  int read_named(const Field* fields, const std::size_t* at, std::size_t n, LayoutRecord& r, LayoutProblem& p) const;

  LayoutSpec spec_;
  int need_ = 0;  // the numbers of a record
  std::vector<int> cols_;
  int extra_col_ = 0;
  std::vector<bool> selected_;
  std::vector<std::string> header_;
  bool has_header_ = false;
  Delimiter delimiter_ = Delimiter::Any;
  std::size_t expected_ = 0;
  long expected_line_ = 0;  // the line that set it
  long first_record_ = 0;   // the line of the first record
  bool json_ = false;
};

}  // namespace rotconv::io
