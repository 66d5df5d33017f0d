// Splitting a line of text into fields.
//
// Two ways, chosen by a Delimiter:
//
// Any (the mixture; always used for command-line arguments): fields are separated by runs of
// white space, or by a comma or semicolon (with any white space around it). Between two commas (or at the start or end of a line with commas) is an empty
// field, as in CSV, so columns never shift. Brackets, braces and parentheses count as white
// space, and a comma right after a closing one separates nothing more ("[1,2],[3,4]" is four
// fields), so Python and JSON arrays paste as they are. A field that starts with a double quote
// runs to the closing quote ("" inside is one quote), separators included. A '#' at the start
// of a line or after white space starts a comment that runs to the end of the line.
// Space is the same with ',' and ';' as text.
//
// Text that Python prints, in Any and Space: a name directly followed by '(' whose arguments are
// numbers is ignored like a bracket (python_call below): numpy's "array([1., 0.], dtype=float32)",
// torch's "tensor([...])", "np.float64(0.5)", "geometry_msgs.msg.Quaternion(x=0.0, ...)"; so is a
// field "dtype=..." (numpy's), and "device=...", "requires_grad=..." and "grad_fn=<...>" (torch's). Other names before '(' stay fields ("Rotation(X)" in a header), and
// so does a name that is itself a number ("nan(1)" is not silently 1). NAME=NUMBER fields ("x=0.0")
// stay whole: what their names mean is the record decoder's (named_field below).
//
// Comma, Semicolon, Tab (one separator, as in CSV): only that character separates, and each
// field is trimmed of the white space around it, so "joint name,qw" is two fields and a header
// name may hold spaces. Every separator makes a field ("a,,b" and "a," have an empty one).
// Brackets around a number are dropped ("[1" and "0]" of "[1, 0, 0, 0]" are 1 and 0), other
// brackets are text ("Rotation (X)"), and so are Python's call names ("link(2)" passes through
// as written: a CSV's words are never dropped). Quoting and comments are as above.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotconv::core {
struct Decimal;
}

namespace rotconv::io {

enum class Delimiter { Auto, Comma, Semicolon, Tab, Space, Any };

// The separator of a file whose first line with fields is `line` (for Delimiter::Auto): Comma
// or Semicolon when the line has that one (outside quotes and comments) and not the other,
// else Any. A line whose pieces between separators are themselves numbers separated by white
// space ("1 0 0; 0 1 0; 0 0 1"), or that starts with a bracket (a pasted array, "[1, 0, 0]"),
// or with a Python call of an array or of named numbers ("array([1., 0.])", "Quaternion(x=0.0,
// ...)"; not "link(2),1,0,0,0", whose first field may be a label), is the mixture too: Any.
Delimiter detect_delimiter(std::string_view line);

struct Field {
  std::string_view text;
  bool quoted = false;
};

struct TokenizeResult {
  bool ok = true;
  int field = 0;          // 1-based field of an unterminated quote
  std::size_t count = 0;  // fields in the line, including any beyond max_fields
};

// The most fields tokenize keeps of a line (their count goes on): a line of fifty million empty
// fields must not take gigabytes to reject.
inline constexpr std::size_t kMaxFields = std::size_t{1} << 20;

// The length of the name of a Python call at the start of text ("array([1.])" -> 5), or 0: a
// name (letters, digits, '_' and '.', not starting with a digit or '.', and not itself a number
// such as "nan" or "inf") directly followed by '(' and then, after any blanks, by a bracket or by
// the first of its arguments: a number (with numbers_too), "NAME=" or another call "NAME(".
std::size_t python_call(std::string_view text, bool numbers_too = true);

// A field NAME=VALUE ("x=0.5", "w=1"): NAME is letters, digits and '_', not starting with a digit.
struct NamedField {
  std::string_view name;
  std::string_view value;
};
std::optional<NamedField> named_field(std::string_view text);

// Whether a field gives a number (a header has none): it looks like one (looks_like_number), or
// is NAME=VALUE whose value does.
bool gives_number(std::string_view text);

// text without the spaces and tabs around it ("qw, qx" items of an option's list).
std::string_view trim_blanks(std::string_view text);

// The fast path for the commonest line: exactly n numbers separated as the delimiter says
// (Any: white space or single commas or semicolons; Comma: one comma and any white space
// around it; ...), and nothing else. Writes them to out and returns true; returns false
// for anything else (then tokenize and the field-by-field checks decide, and say what is
// wrong). Numbers are parsed as parse_number does, and must be finite. *first (if given): the
// first number's text (a key's time, kept as written).
bool simple_numbers(std::string_view line, int n, double* out, Delimiter delimiter = Delimiter::Any,
                    std::string_view* first = nullptr);
// The same but for the first field, whose text (*first) is kept and not parsed: out[0] is not
// written, and the text (any field of text characters) is the caller's to read and check (a
// key's time, read exactly: parse_number's grammar, or not a number at all). With `decimal`:
// the field is read as it is scanned where it is a common decimal (core::read_common_decimal,
// the whole field), *decimal then set and *read true; else *read is false.
bool simple_numbers_after_first(std::string_view line, int n, double* out, Delimiter delimiter,
                                std::string_view& first, core::Decimal* decimal = nullptr, bool* read = nullptr);

// Appends the fields of `line` (no line end) to `fields`, after clearing it. Unquoted text of
// quoted fields with "" inside goes to `scratch`, which must outlive the fields' use.
// `csv_empty_fields` false (for command-line arguments) makes a comma at the start or end a mere
// separator; only two in a row ("1,,2") enclose an empty field (it applies to Any and Space).
// Auto is taken as Any.
TokenizeResult tokenize(std::string_view line, std::vector<Field>& fields, std::string& scratch,
                        bool csv_empty_fields = true, Delimiter delimiter = Delimiter::Any,
                        std::size_t max_fields = kMaxFields);

}  // namespace rotconv::io
