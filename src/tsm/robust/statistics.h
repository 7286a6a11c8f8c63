#pragma once
// Summary statistics of a Monte-Carlo study.
#include <cstdint>
#include <vector>

namespace tsm {

struct ProportionInterval {
  double estimate = 0.0;  ///< k / n
  double low = 0.0, high = 1.0;
};

/// The Wilson score interval for k successes in n trials (Wilson 1927;
/// Newcombe 1998, method 3), at the normal quantile z (1.959964 = 95 %):
///   (p̂ + z²/2n ± z √(p̂(1 − p̂)/n + z²/4n²)) / (1 + z²/n).
/// Requires n >= 1 and 0 <= k <= n.
ProportionInterval WilsonInterval(std::int64_t k, std::int64_t n, double z = 1.959963984540054);

/// The p-quantile (0 <= p <= 1) of `sorted` (ascending, non-empty) by linear
/// interpolation between order statistics (Hyndman & Fan 1996, type 7, the
/// default of R and NumPy). +inf values are allowed; a quantile that touches
/// one is +inf.
double Quantile(const std::vector<double>& sorted, double p);

/// Quantile(sorted values, p) for each of the ascending levels `ps`, by
/// selection instead of a full sort (expected O(n) per level); `values`
/// (non-empty) is reordered.
std::vector<double> Quantiles(std::vector<double>& values, const std::vector<double>& ps);

}  // namespace tsm
