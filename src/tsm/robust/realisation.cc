#include "tsm/robust/realisation.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "tsm/common/error.h"

namespace tsm {
namespace {

bool AllFinite(const Vec& v) { return v.allFinite(); }

void RequireSize(const Vec& v, int dof, const std::string& field, bool optional) {
  if ((optional && v.size() == 0) || v.size() == dof) return;
  throw InvalidArgument(
      field, "expected " + std::to_string(dof) + " values, found " + std::to_string(v.size()));
}

void RequireStaircase(const Realisation& s, int dof) {
  if (s.step_times.empty() && s.step_values.empty()) return;
  if (static_cast<int>(s.step_times.size()) != dof ||
      static_cast<int>(s.step_values.size()) != dof) {
    throw InvalidArgument("disturbance.steps",
                          "expected one list of times and one of values per joint");
  }
  for (int i = 0; i < dof; ++i) {
    const std::string at = "disturbance.steps[" + std::to_string(i) + "]";
    const std::vector<double>& t = s.step_times[i];
    const std::vector<double>& v = s.step_values[i];
    if (v.size() != t.size() + 1)
      throw InvalidArgument(at + ".values", "expected one value more than times");
    if (!std::all_of(t.begin(), t.end(), [](double x) { return std::isfinite(x); }) ||
        !std::is_sorted(t.begin(), t.end()))
      throw InvalidArgument(at + ".times", "expected finite, non-decreasing times");
    if (!std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
      throw InvalidArgument(at + ".values", "expected finite values");
  }
}

}  // namespace

void Realisation::Validate(int n) const {
  RequireSize(link_factors, n, "link_factors", false);
  RequireSize(q0_offset, n, "q0_offset", false);
  RequireSize(qdot0_offset, n, "qdot0_offset", false);
  RequireSize(noise_sigma_q, n, "noise.sigma_q", true);
  RequireSize(noise_sigma_qdot, n, "noise.sigma_qdot", true);
  RequireSize(sine_amplitude, n, "disturbance.sine.amplitude", true);
  RequireSize(sine_omega, sine_amplitude.size(), "disturbance.sine.omega", false);
  RequireSize(sine_phase, sine_amplitude.size(), "disturbance.sine.phase", false);
  if (!((link_factors.array() > 0.0).all() && AllFinite(link_factors)))
    throw InvalidArgument("link_factors", "expected finite factors > 0");
  if (!AllFinite(q0_offset) || !AllFinite(qdot0_offset))
    throw InvalidArgument("q0_offset", "expected finite offsets");
  for (const Vec* sigma : {&noise_sigma_q, &noise_sigma_qdot}) {
    if (!((sigma->array() >= 0.0).all() && AllFinite(*sigma)))
      throw InvalidArgument("noise", "expected finite σ >= 0");
  }
  if (!AllFinite(sine_amplitude) || !AllFinite(sine_omega) || !AllFinite(sine_phase))
    throw InvalidArgument("disturbance.sine", "expected finite values");
  RequireStaircase(*this, n);
}

Sample ToSample(const Realisation& s) {
  const int n = s.dof();
  Sample out;
  out.link_factors = s.link_factors;
  out.q0_offset = s.q0_offset;
  out.qdot0_offset = s.qdot0_offset;
  out.noise_sigma_q = s.noise_sigma_q.size() ? s.noise_sigma_q : Vec::Zero(n);
  out.noise_sigma_qdot = s.noise_sigma_qdot.size() ? s.noise_sigma_qdot : Vec::Zero(n);
  out.noise_seed = s.noise_seed;
  out.amplitude_fraction = Vec::Ones(n);
  if (!s.step_times.empty())
    out.signals.push_back(
        std::make_shared<PiecewiseConstantDisturbance>(s.step_times, s.step_values));
  if (s.sine_amplitude.size())
    out.signals.push_back(
        std::make_shared<SinusoidDisturbance>(s.sine_amplitude, s.sine_omega, s.sine_phase));
  return out;
}

}  // namespace tsm
