// Helpers shared by the unit tests: rotation distances and reference-data tables.
#pragma once

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/form.hpp"

namespace rotconv::test {

// The angle (radians) of the rotation taking b to a: 4 asin(|a -+ b| / 2) for unit
// quaternions, the nearer sign. Accurate for tiny angles (unlike acos of a dot product).
inline double rotation_distance(const core::Quaternion& a, const core::Quaternion& b) {
  auto diff = [](const core::Quaternion& p, const core::Quaternion& q) {
    const double w = p.w - q.w, x = p.x - q.x, y = p.y - q.y, z = p.z - q.z;
    return std::sqrt(w * w + x * x + y * y + z * z);
  };
  const double d = std::min(diff(a, b), diff(a, -b));
  return 4 * std::asin(std::min(1.0, d / 2));
}

inline double max_abs_diff(const core::Matrix3& a, const core::Matrix3& b) {
  double m = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m = std::max(m, std::fabs(a[i][j] - b[i][j]));
  return m;
}

// The rows of a whitespace-separated reference file, '#' lines skipped; each row as strings.
inline std::vector<std::vector<std::string>> read_table(const std::string& name) {
  std::ifstream in(std::string(ROTCONV_TEST_DATA) + "/" + name);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::vector<std::string> row;
    std::string tok;
    while (ss >> tok) row.push_back(tok);
    rows.push_back(row);
  }
  return rows;
}

inline double num(const std::string& s) { return std::stod(s); }

inline core::Quaternion random_quaternion(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  for (;;) {
    core::Quaternion q{n(rng), n(rng), n(rng), n(rng)};
    if (auto u = core::normalized(q)) return *u;
  }
}

inline core::Form form(const char* name) { return *core::parse_form(name); }

// The 24 intrinsic/extrinsic sequences in scipy's spelling.
inline std::vector<std::string> all_sequences() {
  std::vector<std::string> v;
  for (const char* s : {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"}) {
    std::string up(s);
    for (char& c : up) c = static_cast<char>(c - 'a' + 'A');
    v.push_back(up);
    v.push_back(s);
  }
  return v;
}

}  // namespace rotconv::test
