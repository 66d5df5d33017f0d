// Text input as a RecordSource (io/record_source.hpp): lines of fields, as the man page's
// INPUT says. Before a line is split: a UTF-16 input, NUL bytes, a carriage return inside it
// are bad (line_trouble); Excel's "sep=X" first line declares the delimiter. The first line
// with fields decides how every line is split (--delimiter, else the "sep=" line, else
// detect_delimiter), and is the header if no field of it is a number.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/reader.hpp"
#include "io/record_source.hpp"

namespace rotconv::io {

class TextSource final : public RecordSource {
 public:
  // `configured`: --delimiter (Auto: the first line with fields decides). `at_start`: the
  // bytes start the input (a UTF-8 byte order mark may start them).
  TextSource(InputBuffer in, long lines_before, Delimiter configured, bool at_start = true)
      : lines_(std::move(in), lines_before, at_start), configured_(configured) {}

  // --decimal-comma: numbers are written 0,5 (a field "0,5" is read as 0.5), and the fields of
  // a line are split at semicolons, tabs or white space (with Auto: the first line's semicolon,
  // else its tab, else white space). Without it, a first line with a semicolon or a tab and a
  // field such as 0,5 is a problem of its own kind (InputErrorKind::DecimalComma).
  void set_decimal_comma(bool on) { decimal_comma_ = on; }

  // Lines after the first record (a worker thread's chunk): split by `delimiter`, no header.
  void set_started(Delimiter delimiter) {
    first_ = false;
    hint_pending_ = false;
    delimiter_ = delimiter;
  }

  Status next(SourceRecord& record, SourceProblem& problem) override;
  void set_fast(FastLine fast, void* context) override {
    fast_ = fast;
    fast_context_ = context;
  }
  void set_refill_hook(InputBuffer::RefillHook hook, void* context) override { lines_.set_refill_hook(hook, context); }
  Delimiter delimiter() const override { return delimiter_; }
  bool started() const override { return !first_; }
  long line_at() const override { return at_; }
  int error() const override { return lines_.error(); }
  bool too_long() const override { return lines_.line_too_long(); }

  // Bytes of the input taken by the lines so far (where the lines after them start).
  std::uint64_t consumed() const { return lines_.consumed(); }
  long line_number() const { return lines_.line_number(); }

 private:
  LineReader lines_;
  Delimiter configured_;
  Delimiter delimiter_ = Delimiter::Any;
  std::optional<Delimiter> declared_;  // by a "sep=" first line
  bool first_ = true;
  long at_ = 1;
  std::vector<Field> fields_;
  std::string scratch_;
  bool decimal_comma_ = false;
  bool hint_pending_ = true;     // no record line yet: a decimal comma is said (without the option)
  std::string decimal_scratch_;  // the fields "0,5" as "0.5" (string_views into it)
  FastLine fast_ = nullptr;
  void* fast_context_ = nullptr;
};

// What is wrong with a line as text, before it is split: a UTF-16 input (a byte order mark FF FE
// or FE FF at its start, or NUL bytes between its characters: PowerShell's > writes UTF-16), NUL
// bytes (binary data: never a header), a carriage return inside the line (line ends of CR
// alone, as classic Mac OS wrote them). `what` is empty for a good line; `stop` says the whole
// input is unreadable (UTF-16), so that --keep-going does not report every line of it.
struct LineTrouble {
  std::string what;
  bool stop = false;
};
LineTrouble line_trouble(std::string_view line, bool first_of_input);

// Excel's first line "sep=X" (X one character; the line may be quoted, "sep=;"): the delimiter it
// declares (Comma, Semicolon, Tab, Space), or a message for any other X. Nothing for a line that
// is not such a declaration.
std::optional<Delimiter> excel_separator(std::string_view line, std::string& error);

// A field written as a number with a decimal comma: an optional sign, digits with one comma
// among or after them (at least one digit), an optional exponent ("0,5", "-12,25e3").
bool decimal_comma_number(std::string_view field);

}  // namespace rotconv::io
