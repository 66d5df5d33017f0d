// A ROS time stamp read as a record's time (shared/CLI.md, "Times": `--time-col header.stamp`):
// an object of two whole numbers, builtin_interfaces/msg/Time {"sec", "nanosec"} (ROS 2) or
// ros::Time {"secs", "nsecs"} (ROS 1), meaning exactly sec + nanosec * 1e-9 seconds. It is
// given as the exact decimal text of those seconds, S.NNNNNNNNN with nine decimals, so that the
// time arithmetic of resample (core/decimal) and "a key's time written as read" work on it as
// on any time written in seconds. JSON input reads it (io/json_input); YAML input will too:
// the reader knows nothing of either syntax, only the members' names and their numbers' text.
#pragma once

#include <string>
#include <string_view>

namespace rotconv::io {

class RosStampReader {
 public:
  // Whether an object's members may be a stamp's: its first member's name is one of them.
  static bool is_stamp_member(std::string_view name);

  // One member of the stamp's object: its name and its value as written (a number's text).
  // A fault, with `what` said: of the Name (none of a stamp's, given twice, or ROS 1's mixed
  // with ROS 2's: said at the member's key) or of the Value (not a whole number written in
  // digits; the nanoseconds from 0 to 999999999: said at the value).
  enum class Fault { None, Name, Value };
  Fault member(std::string_view name, std::string_view text, std::string& what);

  // After the object's last member: the time as S.NNNNNNNNN seconds (nine decimals, the sign
  // of the sum: -1 s and 500000000 ns make -0.500000000) into `seconds`; false, with `what`
  // said (for the object's place), if a member is missing.
  bool finish(std::string& seconds, std::string& what) const;

  void reset() { *this = RosStampReader(); }

 private:
  std::string_view seconds_, nanoseconds_;  // their text, once given
  int version_ = 0;                         // 2: sec, nanosec; 1: secs, nsecs; 0: none yet
};

// The stamp of sec and nanosec, both whole numbers in digits (sec with an optional '-',
// nanosec from 0 to 999999999), as exact decimal seconds S.NNNNNNNNN.
std::string stamp_seconds(std::string_view sec, std::string_view nanosec);

}  // namespace rotconv::io
