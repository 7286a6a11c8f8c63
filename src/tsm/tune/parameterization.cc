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
  return g;
}

std::vector<double> Parameterization::FromGains(const Gains& g) const {
  std::vector<double> x(size());
  const int m = per_joint();
  for (int i = 0; i < size(); ++i) {
    const LawParameter& param = params_[i % m];
    x[i] = ToUnit(Value(g, i), box_.at(param.name), param.log_scale);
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
