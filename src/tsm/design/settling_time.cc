#include "tsm/design/settling_time.h"

#include <cmath>

namespace tsm {

double TsmSettlingTime(double x0, double beta, double gamma) {
  return std::pow(std::fabs(x0), 1.0 - gamma) / (beta * (1.0 - gamma));  // eq. (8)
}

double FastTsmSettlingTime(double x0, double alpha, double beta, double gamma) {
  return std::log((alpha * std::pow(std::fabs(x0), 1.0 - gamma) + beta) / beta) /
         (alpha * (1.0 - gamma));  // eqs. (8), (10)
}

double ReachingTime(double s0, double k1, double k2, double rho) {
  return FastTsmSettlingTime(s0, k1, k2, rho);
}

double SlidingTime(double e0, double beta, double gamma) {
  return TsmSettlingTime(e0, std::pow(beta, -1.0 / gamma), 1.0 / gamma);
}

}  // namespace tsm
