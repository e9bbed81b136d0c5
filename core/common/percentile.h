// Percentiles of a sample (latencies, stage times): the one implementation
// the `floorwatch` commands (stream, loadtest, bench) and the evaluation
// share, so a "p99" means the same thing in every table.
//
//   std::vector<double> ms = ...;                  // any unit; the result has the same
//   double p50 = NearestRankPercentile(ms, 0.50);  // a value of the sample
//   double p99 = NearestRankPercentile(ms, 0.99);
//   double med = InterpolatedPercentile(ms, 0.5);  // between two values when n is even
//
// Both take the sample by value (it is partially reordered), q in [0, 1]
// (clamped; NaN counts as 0), and return 0 for an empty sample. NaN values
// in the sample are not allowed (the order is then unspecified).
#ifndef FLOORWATCH_CORE_COMMON_PERCENTILE_H_
#define FLOORWATCH_CORE_COMMON_PERCENTILE_H_

#include <vector>

namespace floorwatch {

// Nearest rank: the smallest sample value v with at least ceil(q * n) values
// <= v, i.e. the value of rank max(1, ceil(q * n)) in ascending order
// (q = 0: the minimum, q = 1: the maximum). With 100 values, p99 is the
// 99th smallest value.
double NearestRankPercentile(std::vector<double> values, double q);

// Linear interpolation between the two closest ranks at position q * (n - 1)
// (NumPy's default "linear" method): the median of {1, 2, 3, 4} is 2.5.
double InterpolatedPercentile(std::vector<double> values, double q);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_COMMON_PERCENTILE_H_
