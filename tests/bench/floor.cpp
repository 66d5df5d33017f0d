// The floor: the simplest C++ program that does rotconv's commonest job (the yardstick of the
// first release's speed goal). Reads "yaw pitch roll" lines (degrees, intrinsic ZYX) in big
// blocks, parses with std::from_chars, applies the half-angle formula, writes "w x y z" with
// std::to_chars at 15 significant digits into a big buffer, and writes that in big blocks. No error handling
// worth the name: it is a yardstick, not a tool.
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>

int main() {
  constexpr std::size_t kIn = 1 << 18, kOut = 1 << 18;
  std::unique_ptr<char[]> in(new char[kIn]), out(new char[kOut]);
  std::size_t have = 0, used = 0;
  constexpr double k = std::numbers::pi / 360;  // half-angle, degrees to radians
  for (;;) {
    const ssize_t n = ::read(0, in.get() + have, kIn - have);
    if (n <= 0) break;
    have += static_cast<std::size_t>(n);
    char* p = in.get();
    char* const end = in.get() + have;
    for (;;) {
      char* nl = static_cast<char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
      if (!nl) break;
      double a[3] = {0, 0, 0};
      const char* q = p;
      for (double& v : a) {
        while (q < nl && *q == ' ') ++q;
        q = std::from_chars(q, nl, v).ptr;
      }
      const double cy = std::cos(a[0] * k), sy = std::sin(a[0] * k);
      const double cp = std::cos(a[1] * k), sp = std::sin(a[1] * k);
      const double cr = std::cos(a[2] * k), sr = std::sin(a[2] * k);
      const double qv[4] = {cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr, cy * sp * cr + sy * cp * sr,
                            sy * cp * cr - cy * sp * sr};
      if (kOut - used < 128) {
        (void)!::write(1, out.get(), used);
        used = 0;
      }
      char* o = out.get() + used;
      for (int i = 0; i < 4; ++i) {
        o = std::to_chars(o, o + 32, qv[i], std::chars_format::general, 15).ptr;
        *o++ = i < 3 ? ' ' : '\n';
      }
      used = static_cast<std::size_t>(o - out.get());
      p = nl + 1;
    }
    have = static_cast<std::size_t>(end - p);
    std::memmove(in.get(), p, have);
  }
  (void)!::write(1, out.get(), used);
}
