// The walk of one JSON record (io/json_input.hpp, "What a record gives"): simdjson's On-Demand
// parse of the record's text, which validates all of it (every member, also those rotconv only
// carries), following the plan (io/json_plan.hpp) to the numbers of each slot, the extra (the
// time or weight) and "units", each number's value parsed once here. Private to io: the
// framing (json_framing.cpp) hands it each record it has cut out of the input.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "io/json_input.hpp"

namespace rotconv::io {

class JsonWalk {
 public:
  explicit JsonWalk(const JsonQuery& query);
  ~JsonWalk();
  JsonWalk(const JsonWalk&) = delete;
  JsonWalk& operator=(const JsonWalk&) = delete;

  // Reads the record at `text` (`size` bytes, with `room` bytes readable from text on: the
  // padding simdjson reads past the end) into `r`'s numbers, values, unit and stamp. False:
  // what() says why, at where() (an offset into the record).
  bool read(const char* text, std::size_t size, std::size_t room, JsonRecord& r);
  const std::string& what() const;
  std::size_t where() const;
  InputErrorKind kind() const;  // what kind of problem (cli chooses its hint by it)
  // Whether the record read gave slot `slot` by its form's own member.
  bool own_member(std::size_t slot) const;
  // The record's top-level keys, in order (valid until the next record).
  const std::vector<std::string_view>& root_members() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace rotconv::io
