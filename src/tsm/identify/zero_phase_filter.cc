#include "tsm/identify/zero_phase_filter.h"

#include <liquid/liquid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "tsm/common/error.h"

namespace tsm {
namespace {

constexpr int kMaxOrder = 8;

/// One second-order section (b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²).
struct SosSection {
  double b0, b1, b2, a1, a2;
};

/// The Butterworth design by liquid-dsp, in second-order sections (the last
/// one first-order for an odd order).
std::vector<SosSection> ButterworthSections(double fs, double cutoff_hz, int order) {
  const int sections = (order + 1) / 2;
  std::array<float, 3 * ((kMaxOrder + 1) / 2)> b{}, a{};
  // liquid takes f_c / f_s in (0, 0.5); a ratio just below 0.5 may round up to
  // 0.5 in float. The ripples ap, as [dB] only matter to other designs.
  const float fc = std::min(static_cast<float>(cutoff_hz / fs), std::nextafter(0.5f, 0.0f));
  const int status = liquid_iirdes(LIQUID_IIRDES_BUTTER, LIQUID_IIRDES_LOWPASS, LIQUID_IIRDES_SOS,
                                   static_cast<unsigned>(order), fc, 0.0f, /*ap=*/1.0f,
                                   /*as=*/60.0f, b.data(), a.data());
  if (status != LIQUID_OK) {
    throw std::logic_error("liquid_iirdes failed for order " + std::to_string(order) +
                           " and f_c/f_s " + FormatValue(fc));
  }
  std::vector<SosSection> out;
  for (int i = 0; i < sections; ++i) {
    const double a0 = a[3 * i];
    SosSection s{b[3 * i] / a0, b[3 * i + 1] / a0, b[3 * i + 2] / a0, a[3 * i + 1] / a0,
                 a[3 * i + 2] / a0};
    // Each section has unit gain at DC by design; the float coefficients miss
    // it by up to 1e-6, which would scale a constant signal.
    const double dc = (1.0 + s.a1 + s.a2) / (s.b0 + s.b1 + s.b2);
    s.b0 *= dc;
    s.b1 *= dc;
    s.b2 *= dc;
    out.push_back(s);
  }
  return out;
}

/// Group delay at DC [samples]: the first moment of b over b(1), minus a's.
double SectionDcDelay(const SosSection& s) {
  return (s.b1 + 2.0 * s.b2) / (s.b0 + s.b1 + s.b2) - (s.a1 + 2.0 * s.a2) / (1.0 + s.a1 + s.a2);
}

/// Runs the sections over `v` in place (direct form II transposed), starting
/// in the steady state of an endless ramp c + slope k (k < 0) before v[0]:
/// for slope 0 these are lfilter_zi's initial conditions; with the slope a
/// ramp also passes without a start transient. A unit-gain section turns the
/// ramp into c - slope τ + slope k, τ its delay at DC.
void RunSections(const std::vector<SosSection>& sections, double c, double slope,
                 std::vector<double>& v) {
  struct State {
    double z1, z2;
  };
  std::vector<State> z;
  for (const SosSection& s : sections) {
    const double tau = SectionDcDelay(s);
    const auto x = [&](double k) { return c + slope * k; };
    const auto y = [&](double k) { return c + slope * (k - tau); };
    z.push_back(
        {s.b1 * x(-1) + s.b2 * x(-2) - s.a1 * y(-1) - s.a2 * y(-2), s.b2 * x(-1) - s.a2 * y(-1)});
    c -= slope * tau;
  }
  for (double& sample : v) {
    double u = sample;
    for (size_t i = 0; i < sections.size(); ++i) {
      const SosSection& s = sections[i];
      const double y = s.b0 * u + z[i].z1;
      z[i].z1 = s.b1 * u - s.a1 * y + z[i].z2;
      z[i].z2 = s.b2 * u - s.a2 * y;
      u = y;
    }
    sample = u;
  }
}

/// Filters `v` starting in the steady state of the secant through v[0] and
/// v[pad] (the padded stretch before the signal).
void RunSectionsFromEnd(const std::vector<SosSection>& sections, int pad, std::vector<double>& v) {
  RunSections(sections, v[0], (v[pad] - v[0]) / pad, v);
}

void RequireFiniteSignal(const char* field, const Eigen::VectorXd& x) {
  if (x.size() < 2) {
    throw InvalidArgument(field, "expected at least 2 samples, got " + std::to_string(x.size()));
  }
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x(i))) {
      throw InvalidArgument(std::string(field) + "[" + std::to_string(i) + "]",
                            FormatValue(x(i)) + " is not finite");
    }
  }
}

}  // namespace

Eigen::VectorXd ZeroPhaseLowPass(const Eigen::VectorXd& x, double fs, double cutoff_hz, int order) {
  if (order < 1 || order > kMaxOrder) {
    throw InvalidArgument("filter.order", "expected 1.." + std::to_string(kMaxOrder) + ", got " +
                                              std::to_string(order));
  }
  RequireGreater("filter.fs_hz", fs, 0.0);
  const double nyquist = fs / 2.0;
  if (!(cutoff_hz > 0.0 && cutoff_hz < nyquist)) {
    throw InvalidArgument("filter.cutoff_hz", FormatValue(cutoff_hz) +
                                                  " Hz must be > 0 and below the Nyquist "
                                                  "frequency fs/2 = " +
                                                  FormatValue(nyquist) + " Hz");
  }
  if (cutoff_hz < kMinCutoffRatio * fs) {
    throw InvalidArgument(
        "filter.cutoff_hz",
        FormatValue(cutoff_hz) + " Hz is below fs/1000 = " + FormatValue(kMinCutoffRatio * fs) +
            " Hz, where the single-precision design loses the ButterworthSections response "
            "(decimate the log first)");
  }
  RequireFiniteSignal("x", x);

  const std::vector<SosSection> sections = ButterworthSections(fs, cutoff_hz, order);
  const int n = static_cast<int>(x.size());
  const int pad = std::min(3 * (2 * static_cast<int>(sections.size()) + 1), n - 1);
  // Odd reflection: the padding continues the signal's slope through each end.
  std::vector<double> v(n + 2 * pad);
  for (int k = 1; k <= pad; ++k) {
    v[pad - k] = 2.0 * x(0) - x(k);
    v[pad + n - 1 + k] = 2.0 * x(n - 1) - x(n - 1 - k);
  }
  for (int i = 0; i < n; ++i) v[pad + i] = x(i);

  RunSectionsFromEnd(sections, pad, v);
  std::reverse(v.begin(), v.end());
  RunSectionsFromEnd(sections, pad, v);
  std::reverse(v.begin(), v.end());

  Eigen::VectorXd out(n);
  for (int i = 0; i < n; ++i) out(i) = v[pad + i];
  return out;
}

int CorrelationLag(double fs, double cutoff_hz) {
  return static_cast<int>(std::lround(2.0 * fs / cutoff_hz));
}

Eigen::VectorXd CentralDifference(const Eigen::VectorXd& t, const Eigen::VectorXd& x) {
  if (t.size() != x.size()) {
    throw InvalidArgument("x", "expected as many samples as t (" + std::to_string(t.size()) +
                                   "), got " + std::to_string(x.size()));
  }
  RequireFiniteSignal("t", t);
  RequireFiniteSignal("x", x);
  const Eigen::Index n = t.size();
  for (Eigen::Index i = 1; i < n; ++i) {
    if (!(t(i) > t(i - 1))) {
      throw InvalidArgument("t[" + std::to_string(i) + "]",
                            FormatValue(t(i)) + " s must be greater than t[" +
                                std::to_string(i - 1) + "] = " + FormatValue(t(i - 1)) + " s");
    }
  }
  Eigen::VectorXd d(n);
  d(0) = (x(1) - x(0)) / (t(1) - t(0));
  d(n - 1) = (x(n - 1) - x(n - 2)) / (t(n - 1) - t(n - 2));
  for (Eigen::Index i = 1; i + 1 < n; ++i) {
    // Derivative at t(i) of the parabola through the three samples.
    const double h1 = t(i) - t(i - 1), h2 = t(i + 1) - t(i);
    d(i) = (-h2 / (h1 * (h1 + h2))) * x(i - 1) + ((h2 - h1) / (h1 * h2)) * x(i) +
           (h1 / (h2 * (h1 + h2))) * x(i + 1);
  }
  return d;
}

}  // namespace tsm
