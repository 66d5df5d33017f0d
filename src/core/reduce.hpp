// Keyframe reduction (shared/CLI.md, "reduce"): which keys of a timed sequence may be dropped so
// that the curve through the kept ones, by the same method, stays within a tolerance of every
// dropped key (and of probes: the original curve sampled between keys, --check-fps).
//
// For the methods whose segment depends on its two end keys alone (slerp, nlerp,
// channels:linear) a span of the reduced curve, kept key i to kept key j, is fixed by keys i and
// j: it is feasible when every point strictly between them (dropped keys and probes) is within
// the tolerance of it. Two passes over those spans:
//   greedy  from each kept key, extend one key at a time and stop at the first key that breaks
//           the tolerance; the key before it is kept (the contract's bound: no pass may keep more).
//           A span is re-checked whole as it grows: O(n W) checks for spans of W points.
//   fewest  the exact optimum, a shortest path over the feasible spans (O(n^2 W)): the tests'
//           measure of how close the greedy pass comes.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/euler.hpp"
#include "core/interpolation.hpp"
#include "core/quaternion.hpp"

namespace rotconv::core {

// A point of the sequence: its time, its rotation (the signs chosen along the sequence, as the
// sampler chooses them), for channels:linear its Euler numbers; a key may be kept, a probe only
// checked.
struct ReducePoint {
  double t = 0;
  Quaternion q;
  Angles3 channels{};
  bool key = true;
};

// The method of the span curves, and for channels:linear the Euler form the channels are in.
struct SpanMethod {
  Method method = Method::Slerp;  // Slerp, Nlerp or ChannelsLinear
  EulerSequence sequence{};
  AngleUnit unit = AngleUnit::Degrees;
};

// The curve of one span, point a to point b.
class SpanCurve {
 public:
  SpanCurve(const SpanMethod& m, const ReducePoint& a, const ReducePoint& b);
  Quaternion at(double t) const;

 private:
  SpanMethod m_;
  ReducePoint a_, b_;
  Segment segment_;
};

// The largest angle (radians) between the span curve from points[i] to points[j] and the points
// strictly between them.
double span_error(const SpanMethod& m, std::span<const ReducePoint> points, std::size_t i, std::size_t j);

// The indices of the kept keys (the first and the last key always), by each pass. The points'
// first and last must be keys; tolerance in radians.
std::vector<std::size_t> reduce_greedy(const SpanMethod& m, std::span<const ReducePoint> points, double tolerance);
std::vector<std::size_t> reduce_fewest(const SpanMethod& m, std::span<const ReducePoint> points, double tolerance);

}  // namespace rotconv::core
