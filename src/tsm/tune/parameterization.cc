#include "tsm/tune/parameterization.h"

#include <algorithm>
#include <cmath>

#include "tsm/common/error.h"
#include "tsm/control/sliding_surface.h"

namespace tsm {
namespace {

void CheckInterval(const LawParameter& p, const SearchBox& box) {
  const std::string field = "tuning.box." + p.name;
  const auto it = box.find(p.name);
  if (it == box.end()) throw InvalidArgument(field, "missing");
  const Interval& in = it->second;
  for (const auto& [end, value] : {std::pair{"[0]", in.lo}, std::pair{"[1]", in.hi}}) {
    if (!std::isfinite(value)) {
      throw InvalidArgument(field + end, FormatValue(value) + " must be finite");
    }
    p.Check(field + end, value);
  }
  if (!(in.lo <= in.hi)) {
    throw InvalidArgument(
        field, "empty interval [" + FormatValue(in.lo) + ", " + FormatValue(in.hi) + "]");
  }
}

double ToUnit(double v, const Interval& in, bool log) {
  if (in.hi == in.lo) return 0.5;
  const double u =
      log ? std::log(v / in.lo) / std::log(in.hi / in.lo) : (v - in.lo) / (in.hi - in.lo);
  return std::clamp(u, 0.0, 1.0);
}

double FromUnit(double u, const Interval& in, bool log) {
  u = std::clamp(u, 0.0, 1.0);
  return log ? in.lo * std::pow(in.hi / in.lo, u) : in.lo + u * (in.hi - in.lo);
}

std::optional<Interval> Intersect(const std::optional<Interval>& a,
                                  const std::optional<Interval>& b) {
  if (!a || !b) return std::nullopt;
  const Interval r{std::max(a->lo, b->lo), std::min(a->hi, b->hi)};
  if (!(r.lo <= r.hi)) return std::nullopt;
  return r;
}

// Where v sits in `range`, and back.
double FractionOf(double v, const Interval& range) {
  return range.hi == range.lo ? 0.5 : std::clamp((v - range.lo) / (range.hi - range.lo), 0.0, 1.0);
}
double AtFraction(double u, const Interval& range) {
  return range.lo + std::clamp(u, 0.0, 1.0) * (range.hi - range.lo);
}

}  // namespace

const Vec& Gains::Get(const std::string& name) const {
  if (name == "beta") return beta;
  if (name == "gamma") return gamma;
  const auto it = law_gains.find(name);
  if (it == law_gains.end()) throw InvalidArgument(name, "not a parameter of law " + law);
  return it->second;
}

void Gains::Set(const std::string& name, Vec value) {
  if (name == "beta") {
    beta = std::move(value);
  } else if (name == "gamma") {
    gamma = std::move(value);
  } else {
    law_gains[name] = std::move(value);
  }
}

Parameterization::Parameterization(const LawDescriptor& law, SearchBox box, int dof, bool shared)
    : law_(law.name), params_(law.parameters), box_(std::move(box)), dof_(dof), shared_(shared) {
  for (const LawParameter& p : SlidingSurface::Parameters()) params_.push_back(p);
  for (const LawParameter& p : params_) CheckInterval(p, box_);
}

Parameterization::Parameterization(const LawDescriptor& law, SearchBox box, int dof, bool shared,
                                   std::vector<JointBoundData> bounds)
    : Parameterization(law, std::move(box), dof, shared) {
  if (static_cast<int>(bounds.size()) != dof) {
    throw InvalidArgument(
        "bound coordinates",
        std::to_string(bounds.size()) + " joints given, the law has " + std::to_string(dof));
  }
  for (const char* name : {"k1", "k2", "rho"}) {
    if (Index(name) < 0) {
      throw InvalidArgument("bound coordinates",
                            "law " + law_ + " has no parameter " + std::string(name));
    }
  }
  bounds_ = std::move(bounds);
}

int Parameterization::Index(const std::string& name) const {
  for (int p = 0; p < per_joint(); ++p) {
    if (params_[p].name == name) return p;
  }
  return -1;
}

std::optional<Interval> Parameterization::RhoRange(const Gains& g, int j) const {
  const Vec &k1 = g.Get("k1"), &k2 = g.Get("k2");
  std::optional<Interval> r = box_.at("rho");
  for (int i = shared_ ? 0 : j; i < (shared_ ? dof_ : j + 1); ++i) {
    r = Intersect(r, RhoMeetingQBound(bounds_[i], k1(i), k2(i), g.beta(i), box_.at("rho")));
  }
  return r;
}

std::optional<Interval> Parameterization::GammaRange(const Gains& g, int j) const {
  const Vec &k1 = g.Get("k1"), &k2 = g.Get("k2"), &rho = g.Get("rho");
  std::optional<Interval> r = box_.at("gamma");
  for (int i = shared_ ? 0 : j; i < (shared_ ? dof_ : j + 1); ++i) {
    const double delta = PaperDelta(bounds_[i], k1(i), k2(i), rho(i));
    r = Intersect(r, GammaMeetingQdotBound(bounds_[i], delta, g.beta(i), box_.at("gamma")));
  }
  return r;
}

Gains Parameterization::ToGains(const std::vector<double>& x) const {
  Gains g;
  g.law = law_;
  const int m = per_joint();
  for (int p = 0; p < m; ++p) {
    const LawParameter& param = params_[p];
    Vec v(dof_);
    for (int j = 0; j < dof_; ++j) {
      v(j) = FromUnit(x[(shared_ ? 0 : m * j) + p], box_.at(param.name), param.log_scale);
    }
    g.Set(param.name, v);
  }
  if (bounds_.empty()) return g;
  // ρ first (its range depends on k1, k2, β), then γ (its range on Δ, hence ρ).
  for (const char* name : {"rho", "gamma"}) {
    const int p = Index(name);
    Vec v = g.Get(name);
    for (int j = 0; j < dof_; ++j) {
      const auto range = p == Index("rho") ? RhoRange(g, j) : GammaRange(g, j);
      if (range) v(j) = AtFraction(x[(shared_ ? 0 : m * j) + p], *range);
    }
    g.Set(name, v);
  }
  return g;
}

std::vector<double> Parameterization::FromGains(const Gains& g) const {
  std::vector<double> x(size());
  const int m = per_joint();
  for (int i = 0; i < size(); ++i) {
    const LawParameter& param = params_[i % m];
    x[i] = ToUnit(Value(g, i), box_.at(param.name), param.log_scale);
  }
  if (bounds_.empty()) return x;
  for (int i = 0; i < size(); ++i) {
    const int p = i % m, j = shared_ ? 0 : i / m;
    std::optional<Interval> range;
    if (p == Index("rho")) range = RhoRange(g, j);
    if (p == Index("gamma")) range = GammaRange(g, j);
    if (range) x[i] = FractionOf(Value(g, i), *range);
  }
  return x;
}

std::string Parameterization::Name(int i) const {
  const std::string& name = params_[i % per_joint()].name;
  return shared_ ? name : name + "[" + std::to_string(i / per_joint()) + "]";
}

double Parameterization::Value(const Gains& g, int i) const {
  const int j = shared_ ? 0 : i / per_joint();
  return g.Get(params_[i % per_joint()].name)(j);
}

}  // namespace tsm
