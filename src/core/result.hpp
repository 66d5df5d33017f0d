// A value or a description of why there is none. Data errors are values, not exceptions.
//
// An error says what kind of wrong it is, what is wrong, and which item of the input it is
// about; never where that item came from (a line, an argument) nor which option would change
// the rule: the caller knows those and adds them (cli::error_text). No caller reads the
// message's text to decide anything: it decides by the kind and the indexes.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace rotconv::core {

enum class ErrorKind {
  Invalid,         // a value outside what is allowed (a negative weight, frames that change hand)
  Syntax,          // text that spells no form, axis sequence or frame
  Count,           // nothing to work on, or counts that do not match
  NotFinite,       // a number that is not finite, or a result beyond the doubles
  ZeroVector,      // a zero vector or quaternion where a direction is needed
  NotRotation,     // numbers that make no rotation (a reflection, a singular matrix, ...)
  NotUnit,         // a quaternion's norm or an axis' length off 1 by more than `limit` (strict)
  NotOrthonormal,  // a matrix off orthonormal by more than `limit`
  Undefined,       // the rotation has no value in the form asked for (a half turn's Gibbs vector)
};

struct Error {
  ErrorKind kind = ErrorKind::Invalid;
  std::string message;  // what is wrong, in words for the user
  // Which of the numbers the error is about (0-based among the form's numbers), or -1 when it
  // is about the record as a whole. The reader maps it to a field of the input line.
  int number = -1;
  // Which item of a list the error is about (0-based: align's pair), when the message does not
  // name it, or -1. The caller maps it to where the item came from.
  long item = -1;
  double limit = 0;  // NotUnit, NotOrthonormal: the tolerance the value was held to
};

// A plain number (a tolerance) as messages show it: six significant digits, the C locale.
std::string message_number(double v);

template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}  // NOLINT: implicit on purpose
  Result(Error error) : v_(std::move(error)) {}  // NOLINT

  explicit operator bool() const { return v_.index() == 0; }
  T& operator*() { return std::get<0>(v_); }
  const T& operator*() const { return std::get<0>(v_); }
  T* operator->() { return &std::get<0>(v_); }
  const T* operator->() const { return &std::get<0>(v_); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

}  // namespace rotconv::core
