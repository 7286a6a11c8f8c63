#include "tsm/robust/statistics.h"

#include <algorithm>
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

namespace {

// Type 7 at p of n values: the order statistics lo and hi = min(lo + 1, n − 1)
// and the weight of hi.
struct Type7Position {
  size_t lo, hi;
  double frac;
};
Type7Position Type7At(size_t n, double p) {
  if (n == 0) throw InvalidArgument("values", "expected at least one value");
  if (!(p >= 0.0 && p <= 1.0)) throw InvalidArgument("p", "expected 0 <= p <= 1");
  const double h = (static_cast<double>(n) - 1.0) * p;
  const auto lo = static_cast<size_t>(std::floor(h));
  return {lo, std::min(lo + 1, n - 1), h - static_cast<double>(lo)};
}

double Interpolate(double lo, double hi, double frac) {
  if (std::isinf(hi) && frac > 0.0) return std::numeric_limits<double>::infinity();
  if (frac == 0.0) return lo;
  return lo + frac * (hi - lo);
}

}  // namespace

double Quantile(const std::vector<double>& sorted, double p) {
  const Type7Position at = Type7At(sorted.size(), p);
  return Interpolate(sorted[at.lo], sorted[at.hi], at.frac);
}

std::vector<double> Quantiles(std::vector<double>& values, const std::vector<double>& ps) {
  std::vector<double> out;
  size_t first = 0;  // values[first] and up hold the order statistics first, first + 1, ...
  for (size_t k = 0; k < ps.size(); ++k) {
    if (k > 0 && !(ps[k] >= ps[k - 1])) throw InvalidArgument("p", "expected ascending levels");
    const Type7Position at = Type7At(values.size(), ps[k]);
    const auto begin = values.begin();
    std::nth_element(begin + static_cast<std::ptrdiff_t>(first),
                     begin + static_cast<std::ptrdiff_t>(at.lo), values.end());
    first = at.lo;
    const double hi = at.hi == at.lo ? values[at.lo]
                                     : *std::min_element(begin + static_cast<std::ptrdiff_t>(at.hi),
                                                         values.end());
    out.push_back(Interpolate(values[at.lo], hi, at.frac));
  }
  return out;
}

}  // namespace tsm
