#include "tsm/robust/statistics.h"

#include <cmath>
#include <limits>

#include "tsm/common/error.h"

namespace tsm {

ProportionInterval WilsonInterval(std::int64_t k, std::int64_t n, double z) {
  if (n < 1 || k < 0 || k > n) {
    throw InvalidArgument("n", "expected 0 <= k <= n and n >= 1, found k = " + std::to_string(k) +
                                   ", n = " + std::to_string(n));
  }
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double denominator = 1.0 + z2 / nn;
  const double center = (p + z2 / (2.0 * nn)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denominator;
  // At k = 0 and k = n the end is exactly 0 or 1 (center ∓ half cancel in
  // exact arithmetic); set it so that roundoff cannot exclude the estimate.
  const double low = k == 0 ? 0.0 : std::max(0.0, center - half);
  const double high = k == n ? 1.0 : std::min(1.0, center + half);
  return {p, low, high};
}

double Quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) throw InvalidArgument("values", "expected at least one value");
  if (!(p >= 0.0 && p <= 1.0)) throw InvalidArgument("p", "expected 0 <= p <= 1");
  const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
  const auto lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double frac = h - static_cast<double>(lo);
  if (std::isinf(sorted[hi]) && frac > 0.0) return std::numeric_limits<double>::infinity();
  if (frac == 0.0) return sorted[lo];
  return sorted[lo] + frac * (sorted[hi] - sorted[lo]);
}

}  // namespace tsm
