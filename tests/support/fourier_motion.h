#pragma once
// A random multi-harmonic joint motion for identification tests and benchmarks.
#include <cmath>

#include "tsm/common/random.h"
#include "tsm/identify/identification.h"

namespace tsm::test {

// q_j(t) = Σ_l a_jl sin(l ω t) + b_jl cos(l ω t) (Swevers et al. 1997's finite
// Fourier series), coefficients uniform in ±amplitude/l [rad], base frequency
// 0.1 Hz; analytic q̇, q̈; τ left zero for the caller.
inline MotionSamples FourierMotion(Rng& rng, int n, double duration, double rate, int harmonics,
                                   double amplitude = 0.5) {
  const double omega = 2.0 * M_PI * 0.1;
  Eigen::MatrixXd a(n, harmonics), b(n, harmonics);
  for (int j = 0; j < n; ++j) {
    for (int l = 0; l < harmonics; ++l) {
      a(j, l) = rng.Uniform(-amplitude, amplitude) / (l + 1);
      b(j, l) = rng.Uniform(-amplitude, amplitude) / (l + 1);
    }
  }
  const long m = std::lround(duration * rate);
  MotionSamples s{Eigen::MatrixXd(m, n), Eigen::MatrixXd(m, n), Eigen::MatrixXd(m, n),
                  Eigen::MatrixXd::Zero(m, n)};
  for (long k = 0; k < m; ++k) {
    const double t = k / rate;
    for (int j = 0; j < n; ++j) {
      double q = 0.0, qd = 0.0, qdd = 0.0;
      for (int l = 0; l < harmonics; ++l) {
        const double w = (l + 1) * omega, sn = std::sin(w * t), cs = std::cos(w * t);
        q += a(j, l) * sn + b(j, l) * cs;
        qd += w * (a(j, l) * cs - b(j, l) * sn);
        qdd -= w * w * (a(j, l) * sn + b(j, l) * cs);
      }
      s.q(k, j) = q;
      s.qdot(k, j) = qd;
      s.qddot(k, j) = qdd;
    }
  }
  return s;
}

}  // namespace tsm::test
