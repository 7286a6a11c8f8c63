#include "tsm/robust/falsify_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tsm {
namespace {

constexpr double kFullTurn = 6.283185307179586;  // 2π

struct FamilyName {
  FalsifyFamily family;
  const char* name;
};
constexpr FamilyName kFamilies[] = {{FalsifyFamily::kPiecewiseConstant, "piecewise_constant"},
                                    {FalsifyFamily::kBangBang, "bang_bang"},
                                    {FalsifyFamily::kSinusoid, "sinusoid"}};

double Clamp01(double x) { return std::isfinite(x) ? std::clamp(x, 0.0, 1.0) : 0.5; }

std::string Joint(int i) { return "[" + std::to_string(i + 1) + "]"; }

}  // namespace

std::string ToString(FalsifyFamily family) {
  for (const FamilyName& f : kFamilies) {
    if (f.family == family) return f.name;
  }
  return "unknown";
}

std::optional<FalsifyFamily> ParseFalsifyFamily(const std::string& name) {
  for (const FamilyName& f : kFamilies) {
    if (name == f.name) return f.family;
  }
  return std::nullopt;
}

std::vector<std::string> FalsifyFamilyNames() {
  std::vector<std::string> out;
  for (const FamilyName& f : kFamilies) out.emplace_back(f.name);
  return out;
}

FalsifySpace::FalsifySpace(const SamplingConfig& config, const Vec& bound,
                           const SimulationOptions& options, FalsifyFamily family, int segments,
                           std::uint64_t noise_seed)
    : config_(config),
      bound_(bound.cwiseAbs()),
      horizon_(options.horizon),
      sampled_(options.implementation == Implementation::kSampled),
      family_(family),
      segments_(segments),
      noise_seed_(noise_seed) {
  if (segments < 1) throw std::invalid_argument("falsify: segments >= 1");
  const int n = static_cast<int>(bound.size());
  const Vec one = Vec::Ones(n);
  AddRange((1.0 - config.link_scale) * one, (1.0 + config.link_scale) * one, "link_factor");
  AddRange(-config.q0_offset, config.q0_offset, "q0_offset");
  AddRange(-config.qdot0_offset, config.qdot0_offset, "qdot0_offset");
  if (sampled_) {
    AddRange(config.noise_q_min, config.noise_q_max, "noise_sigma_q");
    AddRange(config.noise_qdot_min, config.noise_qdot_max, "noise_sigma_qdot");
  }
  for (int i = 0; i < n; ++i) {
    const std::string d = "d" + Joint(i);
    if (family == FalsifyFamily::kSinusoid) {
      for (const char* p : {".amplitude", ".frequency", ".phase"}) names_.push_back(d + p);
      continue;
    }
    if (family == FalsifyFamily::kBangBang) names_.push_back(d + ".first_sign");
    const int count = family == FalsifyFamily::kBangBang ? segments - 1 : segments;
    const char* what = family == FalsifyFamily::kBangBang ? ".switch" : ".segment";
    for (int k = 0; k < count; ++k) names_.push_back(d + what + Joint(k));
  }
}

void FalsifySpace::AddRange(const Vec& lo, const Vec& hi, const std::string& name) {
  Range r{lo, hi, {}};
  for (int i = 0; i < lo.size(); ++i) {
    if (lo(i) < hi(i)) {
      r.varying.push_back(i);
      names_.push_back(name + Joint(i));
    }
  }
  ranges_.push_back(std::move(r));
}

Vec FalsifySpace::DecodeRange(const Range& r, const std::vector<double>& x, int& k) const {
  Vec v = r.lo;
  for (int i : r.varying) v(i) = r.lo(i) + (r.hi(i) - r.lo(i)) * Clamp01(x[k++]);
  return v;
}

void FalsifySpace::DecodeDisturbance(const std::vector<double>& x, int k, Realisation& s) const {
  const int n = static_cast<int>(bound_.size());
  const double a = config_.amplitude_max;
  if (family_ == FalsifyFamily::kSinusoid) {
    s.sine_amplitude.resize(n);
    s.sine_omega.resize(n);
    s.sine_phase.resize(n);
    for (int i = 0; i < n; ++i) {
      const double fraction = config_.amplitude_min + (a - config_.amplitude_min) * Clamp01(x[k++]);
      s.sine_amplitude(i) = fraction * bound_(i);
      s.sine_omega(i) =
          kFullTurn * (config_.frequency_min_hz +
                       (config_.frequency_max_hz - config_.frequency_min_hz) * Clamp01(x[k++]));
      s.sine_phase(i) = kFullTurn * Clamp01(x[k++]);
    }
    return;
  }
  s.step_times.assign(n, {});
  s.step_values.assign(n, {});
  for (int i = 0; i < n; ++i) {
    std::vector<double>& t = s.step_times[i];
    std::vector<double>& v = s.step_values[i];
    if (family_ == FalsifyFamily::kPiecewiseConstant) {
      for (int j = 1; j < segments_; ++j) t.push_back(horizon_ * j / segments_);
      for (int j = 0; j < segments_; ++j)
        v.push_back(a * bound_(i) * (2.0 * Clamp01(x[k++]) - 1.0));
      continue;
    }
    double sign = Clamp01(x[k++]) < 0.5 ? -1.0 : 1.0;
    for (int j = 1; j < segments_; ++j) t.push_back(horizon_ * Clamp01(x[k++]));
    std::sort(t.begin(), t.end());
    for (int j = 0; j < segments_; ++j, sign = -sign) v.push_back(sign * a * bound_(i));
  }
}

Realisation FalsifySpace::Decode(const std::vector<double>& x) const {
  if (static_cast<int>(x.size()) != dimension())
    throw std::invalid_argument("falsify: a point of the wrong dimension");
  Realisation s;
  int k = 0;
  s.link_factors = DecodeRange(ranges_[0], x, k);
  s.q0_offset = DecodeRange(ranges_[1], x, k);
  s.qdot0_offset = DecodeRange(ranges_[2], x, k);
  if (sampled_) {
    s.noise_sigma_q = DecodeRange(ranges_[3], x, k);
    s.noise_sigma_qdot = DecodeRange(ranges_[4], x, k);
    s.noise_seed = noise_seed_;
  }
  DecodeDisturbance(x, k, s);
  return s;
}

}  // namespace tsm
