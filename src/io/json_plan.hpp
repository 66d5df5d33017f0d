// The plan of a JSON record's walk (io/json_input.hpp, "What a record gives"), made once from
// the JsonQuery: each slot's members by the form table (plan_slot), and the tree of the members
// of interest, from the record's root (make_plan), which the walk (io/json_walk) follows. Private
// to io: the three parts of JSON input (json_framing.cpp, json_plan.cpp, json_walk.cpp) share it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "io/json_input.hpp"
#include "io/number.hpp"

namespace rotconv::io::json_detail {

// JSON's white space.
inline bool blank(char ch) { return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r'; }

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

// A name in a message, in double quotes: as a JSON key (or a --cols path) is written, with
// control characters and broken UTF-8 as \xNN (io::escaped), never raw.
inline std::string dq(std::string_view s) { return fmt::format("\"{}\"", escaped(s)); }

// "w x y z", "pose.orientation"
template <class Names>
std::string joined(const Names& names, const char* between) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += between;
    out += n;
  }
  return out;
}

// Names from the input or the command line, listed in a message (escaped as dq does).
template <class Names>
std::string listed(const Names& names, const char* between) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += between;
    out += escaped(n);
  }
  return out;
}


// A bare member of a slot's object: a number, or an array of `count` numbers, going to the
// form's numbers from `first` on.
struct BareMember {
  std::string name;
  int count = 1;
  bool array = false;
  int first = 0;
  std::string shown = {};  // the name in quotes, for messages
};

// One way of writing a slot with bare members (w x y z; roll pitch yaw; "SEQ": [..]; ...).
struct Alternative {
  std::vector<BareMember> members;
  bool at_root = true;  // also at the record's root (not only at a path given)
  std::string names() const {
    std::vector<std::string> n;
    for (const auto& m : members) n.push_back(m.name);
    return joined(n, " ");
  }
};

struct SlotPlan {
  JsonSlot slot;
  std::string key;  // the form's own member ("quat", "euler", ...; "vector"); empty: none
  std::string shown_key;  // in quotes
  std::vector<Alternative> alternatives;
  int size = 0;
  bool matrix = false;  // rows of n (n * n numbers)
  int rows = 0;
  bool flatten = false;  // Numbers: nested arrays read in order
  std::size_t base = 0;  // its first number's index in the record's numbers (JsonRecord::numbers)
};

struct Capture {
  enum class Kind { None, Target, FormValue, Bare, Extra, Units } kind = Kind::None;
  int slot = 0;
  int alternative = 0;
  int member = 0;
};

struct Node {
  std::string key;
  std::vector<Node> children;
  Capture capture;
  Node* child(std::string_view k) {
    for (auto& c : children)
      if (c.key == k) return &c;
    return nullptr;
  }
};

SlotPlan plan_slot(const JsonSlot& s);

// The whole plan: the slots' plans, the tree of the members the walk reads, and the extra (the
// time or the weight).
struct JsonPlan {
  std::vector<SlotPlan> slots;
  Node root;
  // The members a slot's object is read by: its bare members, and (at a path given) its form's
  // own member (one node each, by slot).
  std::vector<std::vector<Node>> targets_with_key, targets_bare;
  std::size_t total = 0;  // the numbers of a record (the extra's first, then each slot's)
  bool carry = false;
  std::string extra_option;
  std::string extra_spelled;
  bool extra_default = false;
  bool stamps = false;  // the extra (the time) may be a ROS stamp
};

JsonPlan make_plan(const JsonQuery& query);

}  // namespace rotconv::io::json_detail
