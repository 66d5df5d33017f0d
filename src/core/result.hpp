// A value or a description of why there is none. Data errors are values, not exceptions.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace rotconv::core {

struct Error {
  std::string message;
  // Which of the numbers the error is about (0-based among the form's numbers), or -1 when it
  // is about the record as a whole. The reader maps it to a field of the input line.
  int number = -1;
};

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
