#include "tsm/identify/excitation.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "tsm/common/error.h"
#include "tsm/common/nlopt_result.h"
#include "tsm/common/random.h"

namespace tsm {
namespace {

// Relative slack under every sampled bound, so that NLopt's constraint
// tolerance cannot carry a point past a limit.
constexpr double kExcitationSlack = 1e-3;
// The objective of a trajectory whose base columns are rank-deficient: ln(1e30).
const double kExcitationDegenerate = std::log(1e30);
// Fine grid of the reported peaks: this many instants per design point.
constexpr int kPeakRefinement = 10;

// A trigonometric polynomial T of degree L with |T| largest at x* has
// T(x* + s) ≥ cos(L s) ‖T‖ for |s| ≤ π/L (M. Riesz's lemma), and one of M
// equispaced nodes per period lies within π/M of x*, so
//   max_k |T(x_k)| ≥ cos(π L / M) ‖T‖
// (Ehlich & Zeller, "Schwankung von Polynomen zwischen Gitterpunkten",
// Math. Z. 86, 1964). A bound B enforced as cos(π L / M) B on the samples
// therefore holds on the whole period: q − centre, q̇ and q̈ are each such a T.
double SampledBoundFactor(int harmonics, int points) { return std::cos(M_PI * harmonics / points); }

// sin(ω l t_k) and cos(ω l t_k) of every sample instant (rows) and harmonic (columns).
struct HarmonicTable {
  Eigen::MatrixXd sin, cos;
};

HarmonicTable MakeHarmonicTable(double omega, int harmonics, const std::vector<double>& t) {
  const long m = static_cast<long>(t.size());
  HarmonicTable h{Eigen::MatrixXd(m, harmonics), Eigen::MatrixXd(m, harmonics)};
  for (long k = 0; k < m; ++k) {
    for (int l = 0; l < harmonics; ++l) {
      const double x = omega * (l + 1) * t[static_cast<size_t>(k)];
      h.sin(k, l) = std::sin(x);
      h.cos(k, l) = std::cos(x);
    }
  }
  return h;
}

// q, q̇, q̈ of every sample (rows) and joint (columns).
struct SampledMotion {
  Eigen::MatrixXd q, qdot, qddot;
};

SampledMotion SampleMotion(const FourierTrajectory& f, const HarmonicTable& h) {
  const int n = f.joints(), harmonics = f.harmonics();
  Eigen::RowVectorXd wl(harmonics);  // ω l
  for (int l = 0; l < harmonics; ++l) wl(l) = f.omega * (l + 1);
  const Eigen::MatrixXd a_over = f.a.array().rowwise() / wl.array();
  const Eigen::MatrixXd b_over = f.b.array().rowwise() / wl.array();
  const Eigen::MatrixXd a_times = f.a.array().rowwise() * wl.array();
  const Eigen::MatrixXd b_times = f.b.array().rowwise() * wl.array();
  SampledMotion s;
  s.q = h.sin * a_over.transpose() - h.cos * b_over.transpose();
  s.q.rowwise() += f.q0.head(n).transpose();
  s.qdot = h.cos * f.a.transpose() + h.sin * f.b.transpose();
  s.qddot = h.cos * b_times.transpose() - h.sin * a_times.transpose();
  return s;
}

// The regressor's `columns` stacked over the samples (n rows per sample).
Eigen::MatrixXd StackedColumns(const RigidBodyChain& chain, const RegressorLayout& layout,
                               const SampledMotion& s, const std::vector<int>& columns) {
  const int n = chain.n;
  const long m = s.q.rows();
  Eigen::MatrixXd rows(n, layout.Columns());
  Eigen::MatrixXd w(m * n, static_cast<long>(columns.size()));
  for (long k = 0; k < m; ++k) {
    const Vec q = s.q.row(k).transpose(), qd = s.qdot.row(k).transpose();
    const Vec qdd = s.qddot.row(k).transpose();
    InverseDynamicsRegressor(chain, layout, q, qd, qdd, rows);
    for (size_t c = 0; c < columns.size(); ++c) {
      w.block(k * n, static_cast<long>(c), n, 1) = rows.col(columns[c]);
    }
  }
  return w;
}

// σ_max / σ_min of `w` with its columns scaled to unit norm; +inf if rank-deficient.
double ScaledConditionNumber(Eigen::MatrixXd w) {
  const double inf = std::numeric_limits<double>::infinity();
  if (w.cols() == 0) return 1.0;
  if (w.rows() < w.cols()) return inf;
  for (long c = 0; c < w.cols(); ++c) {
    const double norm = w.col(c).norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) return inf;
    w.col(c) /= norm;
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(w);
  const Eigen::MatrixXd r =
      qr.matrixQR().topRows(w.cols()).triangularView<Eigen::Upper>().toDenseMatrix();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(r).singularValues();
  const double smallest = sv(sv.size() - 1);
  return smallest > 0.0 ? sv(0) / smallest : inf;
}

std::vector<int> AllColumns(const RegressorLayout& layout) {
  std::vector<int> all(static_cast<size_t>(layout.Columns()));
  for (int c = 0; c < layout.Columns(); ++c) all[static_cast<size_t>(c)] = c;
  return all;
}

void RequireExcitation(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw InvalidArgument(field, what);
}

std::string JointField(const std::string& name, int j) {
  return name + "[" + std::to_string(j) + "]";
}

// The search: variables u ∈ [−1, 1]^N, per joint 2L coefficients (a_j1 … a_jL,
// b_j1 … b_jL), then, when q0 is optimised, the n offsets. Coefficient (j, l)
// is u times the bound on harmonic l of joint j taken alone (its velocity
// amplitude |a|, |b| ≤ the velocity limit, ω l |a| ≤ the acceleration limit,
// |a|/(ω l) ≤ the half range of the position), so the box holds every
// trajectory whose harmonics each respect the limits.
class ExcitationSearch {
 public:
  ExcitationSearch(const RigidBodyChain& chain, const ExcitationLimits& limits,
                   const ExcitationOptions& options)
      : chain_(chain),
        options_(options),
        layout_{chain.n, options.rotor_inertia, options.friction, Vec()},
        n_(chain.n),
        harmonics_(options.harmonics),
        optimise_q0_(options.q0.size() == 0),
        omega_(2.0 * M_PI / options.period) {
    const double factor = SampledBoundFactor(harmonics_, options.design_points);
    const double keep = factor * (1.0 - kExcitationSlack);
    centre_ = Vec::Zero(n_);
    half_ = Vec::Constant(n_, std::numeric_limits<double>::infinity());
    velocity_ = limits.velocity * keep;
    acceleration_ = limits.acceleration * keep;
    for (int j = 0; j < n_; ++j) {
      if (std::isfinite(limits.lower(j))) {
        centre_(j) = 0.5 * (limits.lower(j) + limits.upper(j));
        half_(j) = (0.5 * (limits.upper(j) - limits.lower(j)) - limits.position_margin) * keep;
      }
    }
    q0_fixed_ = optimise_q0_ ? Vec(centre_) : Vec(options.q0);
    bound_ = Eigen::MatrixXd(n_, harmonics_);
    for (int j = 0; j < n_; ++j) {
      // A fixed offset off the centre leaves only the rest of the range to the harmonics.
      const double room = optimise_q0_ ? half_(j) : half_(j) - std::abs(q0_fixed_(j) - centre_(j));
      for (int l = 0; l < harmonics_; ++l) {
        const double wl = omega_ * (l + 1);
        bound_(j, l) = std::min({velocity_(j), acceleration_(j) / wl, room * wl});
      }
    }
    instants_ =
        ExcitationInstants(Decode(Eigen::VectorXd::Zero(Variables())), options.design_points);
    table_ = MakeHarmonicTable(omega_, harmonics_, instants_);
  }

  int Variables() const { return n_ * 2 * harmonics_ + (optimise_q0_ ? n_ : 0); }
  const RegressorLayout& layout() const { return layout_; }

  FourierTrajectory Decode(const Eigen::VectorXd& u) const {
    FourierTrajectory f;
    f.omega = omega_;
    f.q0 = q0_fixed_;
    f.a.resize(n_, harmonics_);
    f.b.resize(n_, harmonics_);
    for (int j = 0; j < n_; ++j) {
      for (int l = 0; l < harmonics_; ++l) {
        f.a(j, l) = u(j * 2 * harmonics_ + l) * bound_(j, l);
        f.b(j, l) = u(j * 2 * harmonics_ + harmonics_ + l) * bound_(j, l);
      }
      if (optimise_q0_) {
        const double x = u(n_ * 2 * harmonics_ + j);
        f.q0(j) = std::isfinite(half_(j)) ? centre_(j) + x * half_(j) : M_PI * x;
      }
    }
    return f;
  }

  // The random, well-spread start: uniform coefficients in the box, offsets
  // at the centre, then each joint's oscillation scaled up or down until its
  // first limit is reached (the motion spans what the limits allow).
  Eigen::VectorXd RandomStart(std::uint64_t seed) const {
    Rng rng(seed);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(Variables());
    for (int i = 0; i < n_ * 2 * harmonics_; ++i) u(i) = rng.Uniform(-1.0, 1.0);
    const FourierTrajectory f = Decode(u);
    const SampledMotion s = SampleMotion(f, table_);
    for (int j = 0; j < n_; ++j) {
      const auto coefficients = u.segment(j * 2 * harmonics_, 2 * harmonics_);
      double scale = 1.0 / std::max(coefficients.cwiseAbs().maxCoeff(), 1e-12);  // the box
      const double oscillation = (s.q.col(j).array() - f.q0(j)).abs().maxCoeff();
      if (std::isfinite(half_(j)) && oscillation > 0.0) {
        scale = std::min(scale, (half_(j) - std::abs(f.q0(j) - centre_(j))) / oscillation);
      }
      const double vmax = s.qdot.col(j).cwiseAbs().maxCoeff();
      const double amax = s.qddot.col(j).cwiseAbs().maxCoeff();
      if (vmax > 0.0) scale = std::min(scale, velocity_(j) / vmax);
      if (amax > 0.0) scale = std::min(scale, acceleration_(j) / amax);
      u.segment(j * 2 * harmonics_, 2 * harmonics_) *= scale * (1.0 - 1e-9);
    }
    return u;
  }

  // Per joint: position (limited joints), velocity and acceleration, each
  // max_k |x(t_k)| / bound − 1 ≤ 0 on the design points.
  int Constraints() const {
    int m = 2 * n_;
    for (int j = 0; j < n_; ++j) m += std::isfinite(half_(j)) ? 1 : 0;
    return m;
  }

  void EvaluateConstraints(const FourierTrajectory& f, double* g) const {
    const SampledMotion s = SampleMotion(f, table_);
    int i = 0;
    for (int j = 0; j < n_; ++j) {
      if (std::isfinite(half_(j))) {
        g[i++] = (s.q.col(j).array() - centre_(j)).abs().maxCoeff() / half_(j) - 1.0;
      }
      g[i++] = s.qdot.col(j).cwiseAbs().maxCoeff() / velocity_(j) - 1.0;
      g[i++] = s.qddot.col(j).cwiseAbs().maxCoeff() / acceleration_(j) - 1.0;
    }
  }

  // The base-parameter set is chosen once, on the start, and kept for the
  // whole search: picking it afresh at every point would make the objective
  // jump wherever the pivoting changes its choice among dependent columns,
  // while with a fixed set it is a smooth function of the coefficients
  // (away from crossings of the extreme singular values).
  void FixBaseColumns(const FourierTrajectory& start) {
    base_ = ExcitationBaseColumns(chain_, layout_, start, options_.design_points,
                                  options_.rank_tolerance);
  }
  const std::vector<int>& base() const { return base_; }

  double ConditionNumber(const FourierTrajectory& f) const {
    return ScaledConditionNumber(StackedColumns(chain_, layout_, SampleMotion(f, table_), base_));
  }

  // One counted evaluation: ln(condition number) (the same minimiser; the
  // local models fit a logarithm better than a ratio spanning decades). Keeps
  // the best point meeting every constraint.
  double Evaluate(const Eigen::VectorXd& u) {
    if (options_.Stopped()) {
      interrupted_ = true;
      throw nlopt::forced_stop();
    }
    if (evaluations_ >= options_.evaluations) throw nlopt::forced_stop();
    const FourierTrajectory f = Decode(u);
    const double cond = ConditionNumber(f);
    const double objective = std::isfinite(cond) ? std::log(cond) : kExcitationDegenerate;
    std::vector<double> g(static_cast<size_t>(Constraints()));
    EvaluateConstraints(f, g.data());
    const bool feasible = std::all_of(g.begin(), g.end(), [](double v) { return v <= 0.0; });
    ++evaluations_;
    if (feasible && (best_u_.size() == 0 || objective < best_objective_)) {
      best_u_ = u;
      best_objective_ = objective;
    }
    if (options_.progress) options_.progress(evaluations_, options_.evaluations);
    return objective;
  }

  int evaluations() const { return evaluations_; }
  bool interrupted() const { return interrupted_; }
  const Eigen::VectorXd& best() const { return best_u_; }

 private:
  const RigidBodyChain& chain_;
  const ExcitationOptions& options_;
  RegressorLayout layout_;
  int n_, harmonics_;
  bool optimise_q0_;
  double omega_;
  Vec centre_, half_;            ///< of |q − centre| ≤ half (after margin and sampling) [rad]
  Vec velocity_, acceleration_;  ///< the sampled bounds [rad/s], [rad/s²]
  Vec q0_fixed_;
  Eigen::MatrixXd bound_;  ///< n × L: the box of each coefficient [rad/s]
  std::vector<double> instants_;
  HarmonicTable table_;
  std::vector<int> base_;
  int evaluations_ = 0;
  bool interrupted_ = false;
  Eigen::VectorXd best_u_;
  double best_objective_ = 0.0;
};

double SearchObjective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  auto& search = *static_cast<ExcitationSearch*>(data);
  return search.Evaluate(Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<long>(x.size())));
}

void SearchConstraints(unsigned /*m*/, double* result, unsigned n, const double* x,
                       double* /*grad*/, void* data) {
  const auto& search = *static_cast<const ExcitationSearch*>(data);
  search.EvaluateConstraints(search.Decode(Eigen::Map<const Eigen::VectorXd>(x, n)), result);
}

std::string TerminationName(nlopt::result r) { return NloptResultName(static_cast<int>(r)); }

// One NLopt stage from `start` with at most `budget` evaluations; returns its outcome.
std::string RunStage(ExcitationSearch& search, nlopt::algorithm algorithm,
                     const Eigen::VectorXd& start, int budget, std::uint64_t seed) {
  if (budget <= 0) return "skipped (no evaluations left)";
  const unsigned dim = static_cast<unsigned>(search.Variables());
  try {
    nlopt::opt opt(algorithm, dim);
    opt.set_lower_bounds(std::vector<double>(dim, -1.0));
    opt.set_upper_bounds(std::vector<double>(dim, 1.0));
    opt.set_min_objective(SearchObjective, &search);
    opt.add_inequality_mconstraint(
        SearchConstraints, &search,
        std::vector<double>(static_cast<size_t>(search.Constraints()), 1e-9));
    opt.set_maxeval(budget);
    if (algorithm == nlopt::GN_ISRES) {
      nlopt::srand(seed);
      opt.set_population(std::max(16u, 2 * dim + 8));
    } else {
      opt.set_initial_step(std::vector<double>(dim, 0.2));
      opt.set_xtol_rel(1e-8);
      opt.set_ftol_rel(1e-10);
    }
    std::vector<double> x(start.data(), start.data() + start.size());
    double f = 0.0;
    return TerminationName(opt.optimize(x, f));
  } catch (const nlopt::forced_stop&) {
    return search.interrupted() ? "interrupted" : "evaluation budget reached";
  } catch (const nlopt::roundoff_limited&) {
    return "roundoff-limited (no further progress)";
  } catch (const std::exception& e) {
    return std::string("failure: ") + e.what();
  }
}

}  // namespace

double FourierTrajectory::period() const { return 2.0 * M_PI / omega; }

void FourierTrajectory::Evaluate(double t, Vec& q, Vec& qdot, Vec& qddot) const {
  const int n = joints();
  q = q0;
  qdot = Vec::Zero(n);
  qddot = Vec::Zero(n);
  for (int l = 0; l < harmonics(); ++l) {
    const double wl = omega * (l + 1), s = std::sin(wl * t), c = std::cos(wl * t);
    for (int j = 0; j < n; ++j) {
      q(j) += (a(j, l) * s - b(j, l) * c) / wl;
      qdot(j) += a(j, l) * c + b(j, l) * s;
      qddot(j) += wl * (b(j, l) * c - a(j, l) * s);
    }
  }
}

std::vector<SinusoidTerm> FourierTrajectory::SinusoidTerms() const {
  const int n = joints();
  std::vector<SinusoidTerm> terms;
  for (int l = 0; l < harmonics(); ++l) {
    const double wl = omega * (l + 1);
    SinusoidTerm term{Vec(n), Vec::Constant(n, wl), Vec(n)};
    for (int j = 0; j < n; ++j) {
      // a/(ωl) sin x − b/(ωl) cos x = A sin(x + φ) with A cos φ = a/(ωl), A sin φ = −b/(ωl).
      term.amplitude(j) = std::hypot(a(j, l), b(j, l)) / wl;
      term.phase(j) = std::atan2(-b(j, l), a(j, l));
    }
    terms.push_back(term);
  }
  return terms;
}

void CheckExcitationInputs(const RigidBodyChain& chain, const ExcitationLimits& limits,
                           const ExcitationOptions& o) {
  const int n = chain.n;
  RequireExcitation(n >= 1, "chain", "expected at least one joint");
  const auto sized = [&](const Vec& v, const char* name) {
    RequireExcitation(v.size() == n, name,
                      "expected " + std::to_string(n) + " values (one per joint), found " +
                          std::to_string(v.size()));
  };
  sized(limits.lower, "lower");
  sized(limits.upper, "upper");
  sized(limits.velocity, "velocity_limit");
  sized(limits.acceleration, "acceleration_limit");
  RequireExcitation(std::isfinite(o.period) && o.period > 0.0, "period",
                    "expected a period > 0 s, found " + FormatValue(o.period));
  RequireExcitation(o.harmonics >= 1 && o.harmonics <= 64, "harmonics",
                    "expected 1 to 64 harmonics, found " + std::to_string(o.harmonics));
  RequireExcitation(o.design_points >= 4 * o.harmonics && o.design_points <= 100000,
                    "design_points",
                    "expected 4 × harmonics (" + std::to_string(4 * o.harmonics) +
                        ") to 100000 points per period, found " + std::to_string(o.design_points));
  RequireExcitation(o.evaluations >= 1, "evaluations",
                    "expected at least 1, found " + std::to_string(o.evaluations));
  RequireExcitation(o.global_share >= 0.0 && o.global_share <= 1.0, "global_share",
                    "expected a share in [0, 1], found " + FormatValue(o.global_share));
  RequireExcitation(std::isfinite(limits.position_margin) && limits.position_margin >= 0.0,
                    "position_margin",
                    "expected a margin >= 0 rad, found " + FormatValue(limits.position_margin));
  if (o.q0.size()) sized(o.q0, "q0");
  const double keep = SampledBoundFactor(o.harmonics, o.design_points) * (1.0 - kExcitationSlack);
  for (int j = 0; j < n; ++j) {
    RequireExcitation(std::isfinite(limits.velocity(j)) && limits.velocity(j) > 0.0,
                      JointField("velocity_limit", j),
                      "expected a limit > 0 rad/s, found " + FormatValue(limits.velocity(j)));
    RequireExcitation(std::isfinite(limits.acceleration(j)) && limits.acceleration(j) > 0.0,
                      JointField("acceleration_limit", j),
                      "expected a limit > 0 rad/s², found " + FormatValue(limits.acceleration(j)));
    const bool lo = std::isfinite(limits.lower(j)), hi = std::isfinite(limits.upper(j));
    RequireExcitation(lo == hi, JointField("lower", j),
                      "a joint is limited on both sides or on neither");
    if (o.q0.size()) {
      RequireExcitation(std::isfinite(o.q0(j)), JointField("q0", j), "expected a finite offset");
    }
    if (!lo) continue;
    const double half = 0.5 * (limits.upper(j) - limits.lower(j)) - limits.position_margin;
    RequireExcitation(half > 0.0, "position_margin",
                      "joint " + std::to_string(j + 1) + "'s range [" +
                          FormatValue(limits.lower(j)) + ", " + FormatValue(limits.upper(j)) +
                          "] rad leaves nothing inside a margin of " +
                          FormatValue(limits.position_margin) + " rad");
    if (o.q0.size()) {
      const double centre = 0.5 * (limits.lower(j) + limits.upper(j));
      RequireExcitation(std::abs(o.q0(j) - centre) < half * keep, JointField("q0", j),
                        "expected joint " + std::to_string(j + 1) + "'s offset inside (" +
                            FormatValue(centre - half * keep) + ", " +
                            FormatValue(centre + half * keep) +
                            ") rad (its range less the margin and the sampling allowance), "
                            "found " +
                            FormatValue(o.q0(j)));
    }
  }
}

std::vector<double> ExcitationInstants(const FourierTrajectory& trajectory, int points) {
  std::vector<double> t(static_cast<size_t>(points));
  const double period = trajectory.period();
  for (int k = 0; k < points; ++k) t[static_cast<size_t>(k)] = period * k / points;
  return t;
}

ExcitationPeaks PeaksOf(const FourierTrajectory& trajectory, int points) {
  const SampledMotion s =
      SampleMotion(trajectory, MakeHarmonicTable(trajectory.omega, trajectory.harmonics(),
                                                 ExcitationInstants(trajectory, points)));
  return {s.q.colwise().minCoeff().transpose(), s.q.colwise().maxCoeff().transpose(),
          s.qdot.cwiseAbs().colwise().maxCoeff().transpose(),
          s.qddot.cwiseAbs().colwise().maxCoeff().transpose()};
}

std::vector<int> ExcitationBaseColumns(const RigidBodyChain& chain, const RegressorLayout& layout,
                                       const FourierTrajectory& trajectory, int points,
                                       double tolerance) {
  const SampledMotion s =
      SampleMotion(trajectory, MakeHarmonicTable(trajectory.omega, trajectory.harmonics(),
                                                 ExcitationInstants(trajectory, points)));
  Eigen::MatrixXd w = StackedColumns(chain, layout, s, AllColumns(layout));
  // Unit-norm columns, a column only rounding fills left unscaled (as Identify's).
  const Eigen::VectorXd norms = w.colwise().norm().transpose();
  const double largest = norms.maxCoeff();
  for (long c = 0; c < w.cols(); ++c) {
    if (norms(c) > 1e-9 * largest) w.col(c) /= norms(c);
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(w);
  qr.setThreshold(tolerance);
  std::vector<int> base;
  for (long k = 0; k < qr.rank(); ++k) base.push_back(qr.colsPermutation().indices()(k));
  std::sort(base.begin(), base.end());
  return base;
}

double ExcitationConditionNumber(const RigidBodyChain& chain, const RegressorLayout& layout,
                                 const FourierTrajectory& trajectory, int points,
                                 const std::vector<int>& base) {
  const SampledMotion s =
      SampleMotion(trajectory, MakeHarmonicTable(trajectory.omega, trajectory.harmonics(),
                                                 ExcitationInstants(trajectory, points)));
  return ScaledConditionNumber(StackedColumns(chain, layout, s, base));
}

ExcitationResult DesignExcitation(const RigidBodyChain& chain, const ExcitationLimits& limits,
                                  const ExcitationOptions& options) {
  CheckExcitationInputs(chain, limits, options);
  ExcitationSearch search(chain, limits, options);
  ExcitationResult out;
  out.seed = options.seed;
  const Eigen::VectorXd start = search.RandomStart(options.seed);
  out.start = search.Decode(start);
  search.FixBaseColumns(out.start);
  out.rank = static_cast<int>(search.base().size());
  for (int c : search.base()) out.base_parameters.push_back(search.layout().ColumnName(c));
  out.start_condition_number = search.ConditionNumber(out.start);

  // The start is feasible by construction and the first evaluation, so the
  // best feasible point exists whatever the stages do.
  try {
    search.Evaluate(start);
  } catch (const nlopt::forced_stop&) {
  }
  const int global = static_cast<int>(std::lround(options.global_share * options.evaluations));
  out.global_termination =
      RunStage(search, nlopt::GN_ISRES, start,
               std::min(global, options.evaluations - search.evaluations()), options.seed);
  if (search.interrupted()) {
    out.local_termination = "skipped (interrupted)";
  } else {
    const Eigen::VectorXd from = search.best().size() ? search.best() : start;
    out.local_termination = RunStage(search, nlopt::LN_COBYLA, from,
                                     options.evaluations - search.evaluations(), options.seed);
  }
  out.interrupted = search.interrupted();
  out.evaluations = search.evaluations();
  out.trajectory = search.Decode(search.best().size() ? search.best() : start);
  out.condition_number = search.ConditionNumber(out.trajectory);
  out.peaks = PeaksOf(out.trajectory, kPeakRefinement * options.design_points);
  return out;
}

}  // namespace tsm
