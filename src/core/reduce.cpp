#include "core/reduce.hpp"

#include <algorithm>
#include <limits>

#include "core/algebra.hpp"

namespace rotconv::core {

SpanCurve::SpanCurve(const SpanMethod& m, const ReducePoint& a, const ReducePoint& b) : m_(m), a_(a), b_(b) {
  if (m.method != Method::ChannelsLinear) segment_ = Segment(m.method, nullptr, a.q, b.q, nullptr, 0, b.t - a.t, 0);
}

Quaternion SpanCurve::at(double t) const {
  const double u = (t - a_.t) / (b_.t - a_.t);
  if (m_.method != Method::ChannelsLinear) return u <= 0 ? a_.q : u >= 1 ? b_.q : segment_.at(u);
  Angles3 angles;
  for (std::size_t k = 0; k < 3; ++k) angles[k] = (1 - u) * a_.channels[k] + u * b_.channels[k];
  return quaternion_from_euler(m_.sequence, angles, m_.unit);
}

double span_error(const SpanMethod& m, std::span<const ReducePoint> points, std::size_t i, std::size_t j) {
  if (j <= i + 1) return 0;
  const SpanCurve curve(m, points[i], points[j]);
  double worst = 0;
  for (std::size_t k = i + 1; k < j; ++k)
    worst = std::max(worst, rotation_angle(conjugate_product(curve.at(points[k].t), points[k].q)));
  return worst;
}

std::vector<std::size_t> reduce_greedy(const SpanMethod& m, std::span<const ReducePoint> points, double tolerance) {
  std::vector<std::size_t> kept{0};
  const std::size_t last = points.size() - 1;
  std::size_t from = 0;
  // The last key after `from` that the span may end at (a probe is never an end).
  std::size_t end = from;
  for (std::size_t j = 1; j <= last; ++j) {
    if (!points[j].key) continue;
    if (span_error(m, points, from, j) <= tolerance) {
      end = j;
      continue;
    }
    // j breaks the span: the key before it is kept, and the span starts again there (end is
    // after from: a span of adjacent keys holds only probes of the original curve).
    if (end == from) end = j;  // nothing fits: keep j itself (its own span is the original curve)
    kept.push_back(end);
    from = end;
    if (end != j) --j;  // check j again from the new start
    end = from;
  }
  if (kept.back() != last) kept.push_back(last);
  return kept;
}

std::vector<std::size_t> reduce_fewest(const SpanMethod& m, std::span<const ReducePoint> points, double tolerance) {
  const std::size_t n = points.size();
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> count(n, kNone), before(n, kNone);
  count[0] = 1;
  for (std::size_t j = 1; j < n; ++j) {
    if (!points[j].key) continue;
    for (std::size_t i = 0; i < j; ++i) {
      if (!points[i].key || count[i] == kNone || count[i] + 1 >= count[j]) continue;
      if (span_error(m, points, i, j) <= tolerance) {
        count[j] = count[i] + 1;
        before[j] = i;
      }
    }
  }
  std::vector<std::size_t> kept;
  for (std::size_t k = n - 1; k != kNone; k = before[k]) kept.push_back(k);
  std::reverse(kept.begin(), kept.end());
  return kept;
}

}  // namespace rotconv::core
