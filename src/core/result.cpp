#include "core/result.hpp"

#include <cstdio>

namespace rotconv::core {

std::string message_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace rotconv::core
