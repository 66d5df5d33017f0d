// What kind of problem an input's bytes have (io's own kinds, beside core::ErrorKind for the
// numbers' meaning). A source says it with each problem; cli decides by it what to add to the
// message (the hint that the input was read as JSON), never by the message's words.
#pragma once

namespace rotconv::io {

enum class InputErrorKind {
  Record,    // well-formed, but not a record as asked for (a member missing, of another type)
  Syntax,    // not valid JSON: a ',' or ':' or a word out of place, a bracket that does not
             // match, a bad escape, a string cut by the line end
  Framing,   // where records are: an object or array not closed where its line or the input
             // ends, bytes between records that are no record
  Number,    // a number that is not well-formed
  Encoding,  // not valid UTF-8, or a control character where none may be
  Limit,     // beyond what rotconv reads: a line or a record over 1 GiB, too deep a nesting
  Read,      // the input could not be read (an errno)
  Count,     // positional arguments whose numbers make no whole records (a usage error)
  DecimalComma,  // a first line whose numbers look written with a decimal comma (0,5;0,5)
};

}  // namespace rotconv::io
