#include "io/ros_stamp.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "io/number.hpp"

namespace rotconv::io {

namespace {

constexpr const char* kStampMembers = "\"sec\" and \"nanosec\" (ROS 2) or \"secs\" and \"nsecs\" (ROS 1)";

bool digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
}

// Without leading zeros ("0" for zero).
std::string_view significant(std::string_view s) {
  while (s.size() > 1 && s.front() == '0') s.remove_prefix(1);
  return s;
}

}  // namespace

bool RosStampReader::is_stamp_member(std::string_view name) {
  return name == "sec" || name == "nanosec" || name == "secs" || name == "nsecs";
}

RosStampReader::Fault RosStampReader::member(std::string_view name, std::string_view text, std::string& what) {
  const bool ros2 = name == "sec" || name == "nanosec";
  const bool ros1 = name == "secs" || name == "nsecs";
  if (!ros2 && !ros1) {
    what = fmt::format("a ROS stamp has the members {}, found \"{}\"", kStampMembers, escaped(name));
    return Fault::Name;
  }
  const int version = ros2 ? 2 : 1;
  if (version_ != 0 && version_ != version) {
    what = fmt::format("\"{}\" is a ROS {} name, and this stamp's first member a ROS {} one: a ROS stamp has the "
                       "members {}",
                       name, version, version_, kStampMembers);
    return Fault::Name;
  }
  version_ = version;
  const bool is_seconds = name == "sec" || name == "secs";
  std::string_view& slot = is_seconds ? seconds_ : nanoseconds_;
  if (!slot.empty()) {
    what = fmt::format("member \"{}\" appears twice", name);
    return Fault::Name;
  }
  if (is_seconds) {
    const std::string_view body = !text.empty() && text.front() == '-' ? text.substr(1) : text;
    if (!digits(body)) {
      what = fmt::format("\"{}\" must be a whole number of seconds (digits, no fraction or exponent), found {}", name,
                         quote(text));
      return Fault::Value;
    }
  } else if (!digits(text) || significant(text).size() > 9) {
    what = fmt::format("\"{}\" must be a whole number of nanoseconds from 0 to 999999999, found {}", name,
                       quote(text));
    return Fault::Value;
  }
  slot = text;
  return Fault::None;
}

bool RosStampReader::finish(std::string& seconds, std::string& what) const {
  if (seconds_.empty() || nanoseconds_.empty()) {
    const char* s = version_ == 1 ? "secs" : "sec";
    const char* ns = version_ == 1 ? "nsecs" : "nanosec";
    what = version_ == 0 ? fmt::format("a ROS stamp has the members {}; this object has none", kStampMembers)
                         : fmt::format("this ROS stamp has \"{}\" and no \"{}\" (it needs both)",
                                       seconds_.empty() ? ns : s, seconds_.empty() ? s : ns);
    return false;
  }
  seconds = stamp_seconds(seconds_, nanoseconds_);
  return true;
}

std::string stamp_seconds(std::string_view sec, std::string_view nanosec) {
  const bool negative = !sec.empty() && sec.front() == '-';
  std::string whole(significant(negative ? sec.substr(1) : sec));
  const std::string_view ns = significant(nanosec);
  long fraction = 0;  // nanoseconds, 0..999999999
  for (char ch : ns) fraction = fraction * 10 + (ch - '0');
  if (!negative || whole == "0") return fmt::format("{}.{:09d}", whole, fraction);
  // -S s + N ns = -(S - N ns) = -((S - 1) s + (1e9 - N) ns) when N > 0.
  if (fraction > 0) {
    std::size_t k = whole.size();
    while (whole[--k] == '0') whole[k] = '9';  // S >= 1: some digit is not 0
    --whole[k];
    if (whole.size() > 1 && whole.front() == '0') whole.erase(0, 1);
    fraction = 1'000'000'000 - fraction;
  }
  return fmt::format("-{}.{:09d}", whole, fraction);
}

}  // namespace rotconv::io
