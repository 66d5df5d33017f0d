#include "core/sampling.hpp"

#include <algorithm>
#include <cstdint>

#include "core/tolerances.hpp"

namespace rotconv::core {

std::optional<TimeGrid> TimeGrid::make(const Rational& t0, const Rational& step) {
  if (step.num <= 0) return std::nullopt;
  const Rational s = reduced(step), t = reduced(t0);
  // q = lcm of the denominators: a / q = t0, p / q = s.
  Int128 g = t.den, h = s.den;
  while (h != 0) {
    const Int128 r = g % h;
    g = h;
    h = r;
  }
  TimeGrid grid;
  grid.step_ = s;
  if (__builtin_mul_overflow(t.den / g, s.den, &grid.q_) || __builtin_mul_overflow(t.num, grid.q_ / t.den, &grid.a_) ||
      __builtin_mul_overflow(s.num, grid.q_ / s.den, &grid.p_))
    return std::nullopt;
  grid.small_ = grid.a_ >= INT64_MIN && grid.a_ <= INT64_MAX && grid.p_ <= INT64_MAX;
  if (const auto d = finite_decimals(s)) {
    const auto d0 = finite_decimals(t);
    if (d0) grid.decimals_ = std::max(*d, *d0);
  }
  return grid;
}

std::optional<Rational> TimeGrid::wide_at(long k) const {
  Int128 kp, n;
  if (__builtin_mul_overflow(static_cast<Int128>(k), p_, &kp) || __builtin_add_overflow(a_, kp, &n)) return std::nullopt;
  return Rational{n, q_};
}

double TimeGrid::wide_offset(long k) const {
  std::int64_t kp64;
  if (small_ && !__builtin_mul_overflow(static_cast<std::int64_t>(k), static_cast<std::int64_t>(p_), &kp64))
    return to_double(Rational{kp64, q_});
  Int128 kp;
  if (__builtin_mul_overflow(static_cast<Int128>(k), p_, &kp))
    return static_cast<double>(k) * to_double(step_);
  return to_double(Rational{kp, q_});
}

bool snaps(const Rational& a, const Rational& b, const Rational& step) {
  const auto d = subtract(a, b);
  if (!d) return false;
  const auto scaled = multiply(absolute(*d), kSampleSnapParts);
  return scaled && compare(*scaled, step) <= 0;
}

char* write_time(char* p, const Rational& t, int key_decimals, int precision) {
  int decimals = 0;
  if (const auto d = finite_decimals(t)) {
    decimals = *d;
  } else {
    decimals = std::max(key_decimals, precision - 1 - decimal_exponent(t));
  }
  decimals = std::clamp(decimals, 0, kMaxDigits);
  return write_fixed(p, t, decimals);
}

}  // namespace rotconv::core
