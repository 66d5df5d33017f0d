// Numbers in and out, independent of the locale.
//
// Accepted spellings (the same on the command line and in files): an optional sign (+ or -),
// decimal digits with an optional point (5, 5., .5, -0.25), an optional exponent (1e-3, 2E+5).
// Rejected: hexadecimal (0x10), inf, nan, digit grouping, non-ASCII digits, and values beyond
// the range of a double (1e400). Values below the smallest subnormal round to 0 (1e-400), as
// any decimal is rounded to the nearest double.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rotconv::io {

enum class NumberError { None, Empty, NotANumber, NotFinite, OutOfRange };

NumberError parse_number(std::string_view text, double& value);

// Whether a field is written as a number, even one that is not finite, out of range, or not a
// number at all but starts like one (0x10, 1_000, 2deg): a line with such a field is data (with
// errors), not a header, and brackets around it are not part of it.
bool looks_like_number(std::string_view text);

// "'abc' is not a number", "empty field, expected a number", ... (the token quoted by quote()).
std::string describe(NumberError error, std::string_view text);

// Whether text is valid UTF-8 (JSON strings must be; messages show such characters as they are):
// RFC 3629, no overlong forms, no surrogates, nothing above U+10FFFF.
bool is_valid_utf8(std::string_view text);
// The offset of the first byte of text that starts no well-formed UTF-8 character (by the same
// rules), or text.size(): is_valid_utf8 is utf8_error_at(text) == text.size().
std::size_t utf8_error_at(std::string_view text);

// A token fit to show inside a one-line message, in single quotes: printable ASCII kept, other
// bytes as \xNN, and long tokens cut (with the full length said).
std::string quote(std::string_view text);
// Text from the input or the command line (a JSON member's name, a header's, a --cols path)
// as a message may show it: whole, with quote()'s \xNN for control characters, DEL, broken
// UTF-8 and the backslash, so that no byte of it can act on a terminal.
std::string escaped(std::string_view text);
// Whether text holds a byte that escaped() writes as \xNN, other than the backslash.
bool needs_escape(std::string_view text);

struct NumberFormat {
  int precision = 15;     // significant digits, 1..17
  bool lossless = false;  // shortest text that reads back to the same double
};

// Room format_number needs at p: the text is at most 24 characters, and the fast route stores
// digits in 16-byte blocks that may reach past the text's end.
inline constexpr std::size_t kNumberBuffer = 48;

// Writes v at p (kNumberBuffer bytes of room) and returns the end. Never writes -0. Byte for byte
// what std::to_chars writes (general format at the precision, or shortest when lossless), by a
// faster route for the common cases.
char* format_number(char* p, double v, const NumberFormat& format);

// format_number into a string (for messages and the pretty format, not the hot path).
std::string number_string(double v, const NumberFormat& format);

// The same through std::to_chars alone: the reference the fast route is tested against.
char* format_number_reference(char* p, double v, const NumberFormat& format);

// Whether the reference routes are forced: the formatting through std::to_chars alone, and
// convert's line by line route for every line (not its fast route for lines of plain numbers),
// so that tests can compare whole outputs of both. Off in the rotconv program; only the test
// build rotconv-reference (tests/cli/reference_main.cpp) turns it on, once, before the run
// starts (no thread reads it before that). Nothing the user sets, no environment variable,
// changes which route the installed program takes.
bool reference_paths();
void force_reference_paths();

}  // namespace rotconv::io
