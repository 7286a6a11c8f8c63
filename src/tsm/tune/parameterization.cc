#include "tsm/tune/parameterization.h"

#include <algorithm>
#include <cmath>

#include "tsm/common/error.h"

namespace tsm {
namespace {

constexpr const char* kNames[] = {"k1", "k2", "rho", "beta", "gamma"};

void CheckInterval(const char* name, const Interval& in, double lo, double hi) {
  const std::string field = std::string("tuning.box.") + name;
  RequireOpenInterval(field + "[0]", in.lo, lo, hi);
  RequireOpenInterval(field + "[1]", in.hi, lo, hi);
  if (!(in.lo <= in.hi)) {
    throw InvalidArgument(
        field, "empty interval [" + FormatValue(in.lo) + ", " + FormatValue(in.hi) + "]");
  }
}

const Interval& Get(const SearchBox& b, int p) {
  const Interval* all[] = {&b.k1, &b.k2, &b.rho, &b.beta, &b.gamma};
  return *all[p];
}

bool LogScale(int p) { return p < 2; }  // k1, k2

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

Vec* Field(Gains& g, int p) {
  Vec* all[] = {&g.k1, &g.k2, &g.rho, &g.beta, &g.gamma};
  return all[p];
}

}  // namespace

Parameterization::Parameterization(SearchBox box, int dof, bool shared)
    : box_(box), dof_(dof), shared_(shared) {
  CheckInterval("k1", box.k1, 0.0, 1e9);
  CheckInterval("k2", box.k2, 0.0, 1e9);
  CheckInterval("rho", box.rho, 0.0, 1.0);
  CheckInterval("beta", box.beta, 0.0, 1e6);
  CheckInterval("gamma", box.gamma, 1.0, 2.0);
}

Gains Parameterization::ToGains(const std::vector<double>& x) const {
  Gains g{Vec(dof_), Vec(dof_), Vec(dof_), Vec(dof_), Vec(dof_)};
  for (int j = 0; j < dof_; ++j) {
    const int base = shared_ ? 0 : 5 * j;
    for (int p = 0; p < 5; ++p)
      (*Field(g, p))(j) = FromUnit(x[base + p], Get(box_, p), LogScale(p));
  }
  return g;
}

std::vector<double> Parameterization::FromGains(const Gains& g) const {
  std::vector<double> x(size());
  Gains copy = g;
  for (int j = 0; j < (shared_ ? 1 : dof_); ++j) {
    for (int p = 0; p < 5; ++p)
      x[5 * j + p] = ToUnit((*Field(copy, p))(j), Get(box_, p), LogScale(p));
  }
  return x;
}

std::string Parameterization::Name(int i) const {
  const std::string name = kNames[i % 5];
  return shared_ ? name : name + "[" + std::to_string(i / 5) + "]";
}

}  // namespace tsm
