#include "tsm/identify/identification.h"

#include <ceres/ceres.h>
#include <ceres/jet.h>
#include <glog/logging.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "tsm/common/error.h"
#include "tsm/identify/compressed_least_squares.h"
#include "tsm/identify/inertial_parameters.h"
#include "tsm/identify/newey_west.h"
#include "tsm/identify/parameter_map.h"
#include "tsm/model/rigid_body_dynamics.h"

namespace tsm {
namespace {

// Relative norm below which a regressor column counts as zero.
constexpr double kZeroColumn = 1e-9;

// Y of sample k (joints × columns) into `y`.
void SampleRegressor(const RigidBodyChain& chain, const RegressorLayout& layout,
                     const MotionSamples& s, long k, Eigen::MatrixXd& y) {
  InverseDynamicsRegressor(chain, layout, s.q.row(k).transpose(), s.qdot.row(k).transpose(),
                           s.qddot.row(k).transpose(), y);
}

// The per-joint factors of the column-scaled regressor in the estimated
// parameters ψ (φ = B ψ + c): A_j = R_j B S⁻¹, z_j − R_j c.
struct ScaledSystem {
  std::vector<Eigen::MatrixXd> a;  ///< per joint, p × q
  std::vector<Eigen::VectorXd> z;  ///< per joint
  std::vector<double> rss;         ///< per joint: the part no φ explains
  Eigen::VectorXd scale;           ///< S: column norms of R B (1 for a zero column)
  long samples = 0;
};

ScaledSystem Compress(const RigidBodyChain& chain, const RegressorLayout& layout,
                      const ParameterMap& map, const MotionSamples& s,
                      const Eigen::MatrixXd* sample_weights = nullptr,
                      const Eigen::VectorXd* scale = nullptr) {
  const int n = layout.n, p = layout.Columns(), q = map.size();
  std::vector<CompressedLeastSquares> joints(n, CompressedLeastSquares(p));
  Eigen::MatrixXd y(n, p);
  for (long k = 0; k < s.size(); ++k) {
    SampleRegressor(chain, layout, s, k, y);
    for (int j = 0; j < n; ++j) {
      const double root = sample_weights ? std::sqrt((*sample_weights)(k, j)) : 1.0;
      joints[j].AddRow(root * y.row(j), root * s.tau(k, j));
    }
  }
  ScaledSystem out;
  out.samples = s.size();
  std::vector<Eigen::MatrixXd> rb;
  out.scale = Eigen::VectorXd::Zero(q);
  for (int j = 0; j < n; ++j) {
    rb.push_back(joints[j].r() * map.b);
    out.scale += rb.back().colwise().squaredNorm().transpose();
  }
  out.scale = out.scale.cwiseSqrt();
  // A column that only rounding fills (e.g. the first body's mass) is a zero
  // column: unit scale, so that dividing by its norm does not amplify noise.
  const double largest = out.scale.maxCoeff();
  for (int c = 0; c < q; ++c) {
    if (!(out.scale(c) > kZeroColumn * largest)) out.scale(c) = 1.0;
  }
  if (scale) out.scale = *scale;  // a reweighted system keeps the first one's units
  for (int j = 0; j < n; ++j) {
    out.a.push_back(rb[j] * out.scale.cwiseInverse().asDiagonal());
    out.z.push_back(joints[j].z() - joints[j].r() * map.c);
    out.rss.push_back(joints[j].rss());
  }
  return out;
}

// min Σ_j w_j² ‖A_j x − z_j‖² + λ ‖x − x0‖², by the normal equations (p is small).
struct LinearSolution {
  Eigen::VectorXd x;
  Eigen::MatrixXd normal_inverse;  ///< (Σ w² AᵀA + λ)⁻¹
};
// The normal equations N x = g of min Σ_j w_j² ‖A_j x − z_j‖² + λ ‖x − x0‖²:
// N = Σ_j w_j² A_jᵀ A_j + λ 1, g = Σ_j w_j² A_jᵀ z_j + λ x0 (λ = 0: the data's alone).
struct NormalEquations {
  Eigen::MatrixXd n;
  Eigen::VectorXd g;
};
NormalEquations Normal(const ScaledSystem& s, const Eigen::VectorXd& w, double lambda,
                       const Eigen::VectorXd& x0) {
  const long p = x0.size();
  NormalEquations out{lambda * Eigen::MatrixXd::Identity(p, p), lambda * x0};
  for (size_t j = 0; j < s.a.size(); ++j) {
    out.n += w(j) * w(j) * s.a[j].transpose() * s.a[j];
    out.g += w(j) * w(j) * s.a[j].transpose() * s.z[j];
  }
  return out;
}

LinearSolution SolveRegularised(const ScaledSystem& s, const Eigen::VectorXd& w, double lambda,
                                const Eigen::VectorXd& x0) {
  const long p = x0.size();
  const NormalEquations normal = Normal(s, w, lambda, x0);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal.n);
  return {ldlt.solve(normal.g), ldlt.solve(Eigen::MatrixXd::Identity(p, p))};
}

double JointSquaredResidual(const ScaledSystem& s, int j, const Eigen::VectorXd& x) {
  return (s.a[j] * x - s.z[j]).squaredNorm() + s.rss[j];
}

// The refinement's residuals: [w_j (A_j x(θ) − z_j)]_j and √λ (x(θ) − x0),
// x = S ψ(θ). Parameter blocks: θ of each rigid body of ψ (10 entries from
// map.bodies[i]), then the other entries of ψ as one block.
class RefineCost : public ceres::CostFunction {
 public:
  RefineCost(const ScaledSystem& s, const Eigen::VectorXd& w, double lambda,
             const Eigen::VectorXd& x0, const std::vector<int>& bodies,
             const std::vector<int>& others)
      : s_(s),
        w_(w),
        sqrt_lambda_(std::sqrt(lambda)),
        x0_(x0),
        bodies_(bodies),
        others_(others),
        rows_(static_cast<int>(s.a.front().rows())) {
    const int q = static_cast<int>(x0.size());
    set_num_residuals(static_cast<int>(s.a.size()) * rows_ + q);
    for (size_t i = 0; i < bodies.size(); ++i) {
      mutable_parameter_block_sizes()->push_back(kBodyParameters);
    }
    if (!others.empty())
      mutable_parameter_block_sizes()->push_back(static_cast<int>(others.size()));
  }

  bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override {
    using Jet = ceres::Jet<double, kBodyParameters>;
    const int q = static_cast<int>(x0_.size()), nb = static_cast<int>(bodies_.size());
    Eigen::VectorXd x(q);
    // dx/dθ per body (10 x 10), scaled by S.
    std::vector<Eigen::Matrix<double, kBodyParameters, kBodyParameters>> dx(nb);
    for (int i = 0; i < nb; ++i) {
      Jet theta[kBodyParameters];
      for (int k = 0; k < kBodyParameters; ++k) theta[k] = Jet(params[i][k], k);
      const auto pi = BodyParametersFromLogCholesky(theta);
      for (int k = 0; k < kBodyParameters; ++k) {
        const int c = bodies_[i] + k;
        x(c) = s_.scale(c) * pi[k].a;
        dx[i].row(k) = s_.scale(c) * pi[k].v.transpose();
      }
    }
    for (size_t k = 0; k < others_.size(); ++k) {
      x(others_[k]) = s_.scale(others_[k]) * params[nb][k];
    }
    if (!x.allFinite()) return false;  // θ far out (e^θ overflows): Ceres rejects the step
    Eigen::Map<Eigen::VectorXd> r(residuals, num_residuals());
    const int joints = static_cast<int>(s_.a.size());
    for (int j = 0; j < joints; ++j) r.segment(j * rows_, rows_) = w_(j) * (s_.a[j] * x - s_.z[j]);
    r.tail(q) = sqrt_lambda_ * (x - x0_);
    if (!jacobians) return true;
    // d r / d x, then through dx/dθ (bodies) or S (the others).
    Eigen::MatrixXd drdx(num_residuals(), q);
    for (int j = 0; j < joints; ++j) drdx.middleRows(j * rows_, rows_) = w_(j) * s_.a[j];
    drdx.bottomRows(q) = sqrt_lambda_ * Eigen::MatrixXd::Identity(q, q);
    for (int i = 0; i < nb; ++i) {
      if (!jacobians[i]) continue;
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, kBodyParameters, Eigen::RowMajor>> jac(
          jacobians[i], num_residuals(), kBodyParameters);
      jac = drdx.middleCols(bodies_[i], kBodyParameters) * dx[i];
    }
    if (!others_.empty() && jacobians[nb]) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> jac(
          jacobians[nb], num_residuals(), static_cast<long>(others_.size()));
      for (size_t k = 0; k < others_.size(); ++k) {
        jac.col(static_cast<long>(k)) = drdx.col(others_[k]) * s_.scale(others_[k]);
      }
    }
    return true;
  }

 private:
  const ScaledSystem& s_;
  const Eigen::VectorXd w_;
  const double sqrt_lambda_;
  const Eigen::VectorXd x0_;
  const std::vector<int> bodies_, others_;
  const int rows_;  ///< rows of each joint's factor (the regressor's columns)
};

struct Refined {
  Eigen::VectorXd psi;
  bool converged = false;
  std::string summary;
};

// The refinement from the linear estimate ψ (each rigid body moved to the nearest one first).
Refined Refine(const ScaledSystem& s, const ParameterMap& map, const Eigen::VectorXd& w,
               double lambda, const Eigen::VectorXd& x0, const Eigen::VectorXd& psi_start,
               int iterations) {
  const int q = map.size();
  std::vector<bool> in_body(q, false);
  std::vector<BodyParameters> theta;
  for (int first : map.bodies) {
    for (int k = 0; k < kBodyParameters; ++k) in_body[first + k] = true;
    theta.push_back(LogCholeskyOf(NearestConsistent(psi_start.segment<kBodyParameters>(first))));
  }
  std::vector<int> others;
  for (int k = 0; k < q; ++k) {
    if (!in_body[k]) others.push_back(k);
  }
  Eigen::VectorXd rest(others.size());
  for (size_t k = 0; k < others.size(); ++k) {
    rest(k) = psi_start(others[k]);
    if (map.nonnegative[others[k]]) rest(k) = std::max(rest(k), 0.0);
  }
  ceres::Problem problem;
  std::vector<double*> blocks;
  for (BodyParameters& t : theta) blocks.push_back(t.data());
  if (!others.empty()) blocks.push_back(rest.data());
  problem.AddResidualBlock(new RefineCost(s, w, lambda, x0, map.bodies, others), nullptr, blocks);
  for (size_t k = 0; k < others.size(); ++k) {
    if (map.nonnegative[others[k]])
      problem.SetParameterLowerBound(rest.data(), static_cast<int>(k), 0.0);
  }
  // Ceres reports through glog; its outcome is in the summary, so keep glog quiet below FATAL.
  FLAGS_minloglevel = google::GLOG_FATAL;
  ceres::Solver::Options options;
  options.logging_type = ceres::SILENT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = iterations;
  options.num_threads = 1;  // deterministic whatever the machine
  options.function_tolerance = 1e-10;
  options.gradient_tolerance = 1e-10;
  options.parameter_tolerance = 1e-10;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  Refined out;
  out.psi = psi_start;
  for (size_t i = 0; i < map.bodies.size(); ++i) {
    const auto pi = BodyParametersFromLogCholesky(theta[i].data());
    for (int k = 0; k < kBodyParameters; ++k) out.psi(map.bodies[i] + k) = pi[k];
  }
  for (size_t k = 0; k < others.size(); ++k) out.psi(others[k]) = rest(k);
  out.converged = summary.IsSolutionUsable();
  out.summary = summary.BriefReport();
  return out;
}

// Reweighting passes of the Huber estimate.
constexpr int kHuberIterations = 3;

// τ − Y φ per sample (samples × joints) [N·m].
Eigen::MatrixXd SampleResiduals(const RigidBodyChain& chain, const RegressorLayout& layout,
                                const Eigen::VectorXd& phi, const MotionSamples& samples) {
  const int n = chain.n;
  Eigen::MatrixXd residual(samples.size(), n), y(n, layout.Columns());
  for (long k = 0; k < samples.size(); ++k) {
    SampleRegressor(chain, layout, samples, k, y);
    residual.row(k) = samples.tau.row(k) - (y * phi).transpose();
  }
  return residual;
}

// Ω, the Newey–West covariance of the scores of the weighted cost at φ (a second
// pass over the samples): u_k = Σ_j w_j² ω_kj a_kjᵀ r_kj, a_kj = Y_kj B S⁻¹ the
// scaled row, r_kj its residual, ω the Huber weights (held fixed; empty: 1).
Eigen::MatrixXd ScoreCovariance(const RigidBodyChain& chain, const RegressorLayout& layout,
                                const ParameterMap& map, const ScaledSystem& s,
                                const Eigen::VectorXd& w, const Eigen::MatrixXd& omega,
                                const Eigen::VectorXd& phi, const MotionSamples& samples,
                                const IdentificationOptions& options) {
  const int n = chain.n;
  const Eigen::MatrixXd to_x = s.scale.cwiseInverse().asDiagonal() * map.b.transpose();
  NeweyWestCovariance scores(map.size(), options.correlation_lag);
  Eigen::MatrixXd y(n, layout.Columns());
  size_t next_log = 0;
  for (long k = 0; k < samples.size(); ++k) {
    if (next_log < options.log_starts.size() && options.log_starts[next_log] == k) {
      scores.Restart();
      ++next_log;
    }
    SampleRegressor(chain, layout, samples, k, y);
    Eigen::VectorXd r = samples.tau.row(k).transpose() - y * phi;
    for (int j = 0; j < n; ++j) r(j) *= w(j) * w(j) * (omega.size() ? omega(k, j) : 1.0);
    scores.Add(to_x * (y.transpose() * r));
  }
  return scores.Covariance();
}

// H⁺ on its `rank` largest eigenvalues: the inverse on the subspace the data identify.
Eigen::MatrixXd PseudoInverse(const Eigen::MatrixXd& h, int rank) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(h);
  const Eigen::MatrixXd v = eigen.eigenvectors().rightCols(rank);
  return v * eigen.eigenvalues().tail(rank).cwiseInverse().asDiagonal() * v.transpose();
}

// The estimate from the data alone, x0 + H⁺ (g − H x0): the regularised estimate's
// limit λ → 0 on the identifiable subspace, the prior's value on the rest; and the
// diagonal of its sandwich covariance H⁺ Ω H⁺ × rows / (rows − rank), Ω from
// `score_covariance` at that estimate.
struct DataOnlyEstimate {
  Eigen::VectorXd x, variance;
};
DataOnlyEstimate EstimateFromDataAlone(
    const ScaledSystem& s, const Eigen::VectorXd& w, const Eigen::VectorXd& x0, int rank,
    double rows, const std::function<Eigen::MatrixXd(const Eigen::VectorXd&)>& score_covariance) {
  const NormalEquations data = Normal(s, w, 0.0, x0);
  const Eigen::MatrixXd h_plus = PseudoInverse(data.n, rank);
  DataOnlyEstimate out;
  out.x = x0 + h_plus * (data.g - data.n * x0);
  out.variance =
      (h_plus * score_covariance(out.x) * h_plus).diagonal() * (rows / std::max(1.0, rows - rank));
  return out;
}

// Huber's weights min(1, c σ̂_j / |r|) per sample and joint, σ̂_j = 1.4826 × the
// median |r| of joint j (a scale that outliers do not inflate).
Eigen::MatrixXd HuberWeights(const Eigen::MatrixXd& r, double c) {
  Eigen::MatrixXd omega(r.rows(), r.cols());
  for (int j = 0; j < r.cols(); ++j) {
    std::vector<double> a(r.rows());
    for (long k = 0; k < r.rows(); ++k) a[k] = std::fabs(r(k, j));
    std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
    const double limit = c * std::max(1.4826 * a[a.size() / 2], 1e-12);
    for (long k = 0; k < r.rows(); ++k) {
      omega(k, j) = std::fabs(r(k, j)) > limit ? limit / std::fabs(r(k, j)) : 1.0;
    }
  }
  return omega;
}

// λ of the cost Σ_j w_j² ‖A_j x − z_j‖² + λ ‖x − x₀‖², whose rows have unit noise:
// the prior takes each parameter's torque, RMS over the rows, as the URDF's to
// within τ = prior_torque, whatever the number of rows (docs/identification.md).
// Floored at kRidge of the mean column energy, so that the normal equations
// stay solvable in double when the data are nearly noise-free.
constexpr double kRidge = 1e-10;
double PriorPrecision(double prior_torque, double rows, double mean_column_energy) {
  return std::max(1.0 / (rows * prior_torque * prior_torque), kRidge * mean_column_energy);
}

void Require(bool ok, const std::string& what) {
  if (!ok) throw InvalidArgument("samples", what);
}

}  // namespace

IdentificationResult Identify(const RigidBodyChain& prior, const Friction& prior_friction,
                              const MotionSamples& samples, const IdentificationOptions& options) {
  const int n = prior.n;
  const RegressorLayout layout{n, options.rotor_inertia, options.friction,
                               options.coulomb_velocity};
  Require(samples.q.cols() == n && samples.qdot.cols() == n && samples.qddot.cols() == n &&
              samples.tau.cols() == n,
          "every signal needs " + std::to_string(n) + " joints");
  const Friction f0 = prior_friction.viscous.size() ? prior_friction : Friction::None(n);
  const Eigen::VectorXd phi0 = ParametersOf(prior, layout, f0.viscous, f0.coulomb, f0.offset);
  const ParameterMap map = MakeParameterMap(options.parameters, layout, phi0, options.tip_rotation,
                                            options.tip_translation);
  const int q = map.size();
  Require(samples.size() * n >= q, std::to_string(samples.size()) + " samples of " +
                                       std::to_string(n) + " joints cannot determine " +
                                       std::to_string(q) + " parameters");
  ScaledSystem s = Compress(prior, layout, map, samples);
  const Eigen::VectorXd x0 = s.scale.cwiseProduct(map.psi0);

  IdentificationResult out;
  out.layout = layout;
  // Base parameters: QR with column pivoting of the stacked, scaled factors.
  Eigen::MatrixXd stacked(n * s.a[0].rows(), q);
  for (int j = 0; j < n; ++j) stacked.middleRows(j * s.a[0].rows(), s.a[0].rows()) = s.a[j];
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(stacked);
  qr.setThreshold(options.rank_tolerance);
  out.rank = static_cast<int>(qr.rank());
  std::vector<bool> base(q, false);
  for (int k = 0; k < out.rank; ++k) base[qr.colsPermutation().indices()(k)] = true;
  for (int c = 0; c < q; ++c) {
    if (!base[c]) out.unidentifiable.push_back(map.names[c]);
  }
  const Eigen::MatrixXd r11 =
      qr.matrixQR().topLeftCorner(out.rank, out.rank).triangularView<Eigen::Upper>();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(r11).singularValues();
  out.condition_number = sv.size() ? sv(0) / sv(sv.size() - 1) : 0.0;

  // Ordinary, then joint-weighted least squares, regularised toward the prior.
  const double dof = std::max<double>(1.0, static_cast<double>(samples.size()) - double(q) / n);
  const double rows = double(samples.size()) * n;
  const double mean_energy = stacked.squaredNorm() / q;  // 1 per column, by the scaling
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  // The residual's σ_j are the data's: the prior only keeps the solve regular.
  const LinearSolution ols = SolveRegularised(s, ones, kRidge * mean_energy, x0);
  // Joint weights 1/σ_j; σ_j floored at 10⁻⁶ of the largest, so that a joint the
  // model fits exactly (noise-free data) does not take all the weight.
  Eigen::VectorXd sigma(n), w(n);
  for (int j = 0; j < n; ++j) sigma(j) = std::sqrt(JointSquaredResidual(s, j, ols.x) / dof);
  const double sigma_floor = std::max(1e-6 * sigma.maxCoeff(), 1e-12);
  for (int j = 0; j < n; ++j) w(j) = 1.0 / std::max(sigma(j), sigma_floor);
  double weighted_energy = 0.0;
  for (int j = 0; j < n; ++j) weighted_energy += w(j) * w(j) * s.a[j].squaredNorm();
  const double lambda = PriorPrecision(options.prior_torque, rows, weighted_energy / q);
  LinearSolution wls = SolveRegularised(s, w, lambda, x0);
  Eigen::MatrixXd omega;  // Huber's last sample weights; empty: plain least squares
  if (options.huber_threshold > 0.0) {
    // Iteratively reweighted least squares (Huber 1981): each sample weighted by
    // min(1, c σ̂_j / |r|), σ̂_j the residual's median absolute deviation × 1.4826.
    for (int it = 0; it < kHuberIterations; ++it) {
      const Eigen::MatrixXd r =
          SampleResiduals(prior, layout, map.Phi(wls.x.cwiseQuotient(s.scale)), samples);
      omega = HuberWeights(r, options.huber_threshold);
      s = Compress(prior, layout, map, samples, &omega, &s.scale);
      wls = SolveRegularised(s, w, lambda, x0);
    }
  }
  double weighted_ssr = 0.0;
  for (int j = 0; j < n; ++j) weighted_ssr += w(j) * w(j) * JointSquaredResidual(s, j, wls.x);
  out.sigma_linear = std::sqrt(weighted_ssr / rows) / w.mean();

  Eigen::VectorXd psi = wls.x.cwiseQuotient(s.scale);
  out.linear_estimate = map.Phi(psi);
  const DataOnlyEstimate data =
      EstimateFromDataAlone(s, w, x0, out.rank, rows, [&](const Eigen::VectorXd& x) {
        return ScoreCovariance(prior, layout, map, s, w, omega, map.Phi(x.cwiseQuotient(s.scale)),
                               samples, options);
      });
  if (options.refine) {
    const Refined refined = Refine(s, map, w, lambda, x0, psi, options.refine_iterations);
    psi = refined.psi;
    out.refined = refined.converged;
    out.refine_summary = refined.summary;
    // The optimum may lie on the boundary of the rigid bodies (a second moment 0,
    // the triangle inequality an equality); step inside by 10⁻⁶ of the
    // pseudo-inertia's scale so that the written model is a rigid body after rounding.
    for (int first : map.bodies) {
      psi.segment<kBodyParameters>(first) = NearestConsistent(psi.segment<kBodyParameters>(first));
    }
  }
  const Eigen::VectorXd phi = map.Phi(psi);

  out.chain = prior;
  for (int i = 0; i < n; ++i) {
    const BodyParameters pi = phi.segment<kBodyParameters>(i * kBodyParameters);
    if (SettableBodyParameters(pi)) SetBodyParameters(out.chain, i, pi);  // else the prior's
    if (options.rotor_inertia) out.chain.rotor_inertia[i] = phi(layout.RotorColumn(i));
  }
  out.friction = Friction::None(n);
  if (layout.FrictionPerJoint() > 0) {
    if (options.coulomb_velocity.size()) out.friction.coulomb_velocity = options.coulomb_velocity;
    for (int j = 0; j < n; ++j) {
      out.friction.viscous(j) = phi(layout.FrictionColumn(j, 0));
      out.friction.coulomb(j) = phi(layout.FrictionColumn(j, 1));
      if (layout.FrictionPerJoint() == 3) out.friction.offset(j) = phi(layout.FrictionColumn(j, 2));
    }
  }
  for (int c = 0; c < q; ++c) {
    // The data-only estimate's σ and the distance to it, which the prior and the
    // refinement moved the estimate: |estimate − truth| ≤ their sum.
    const double moved = s.scale(c) * psi(c) - data.x(c);
    const double std_dev = base[c] ? std::sqrt(data.variance(c) + moved * moved) / s.scale(c)
                                   : std::numeric_limits<double>::quiet_NaN();
    // x̂ − x = (H + λ)⁻¹ Σ u + λ (H + λ)⁻¹ (x0 − x): of the variance σ² (H + λ)⁻¹,
    // a prior of covariance σ²/λ contributes σ² λ (H + λ)⁻², at most all of it.
    const auto& m = wls.normal_inverse;
    const double prior_share = std::clamp(lambda * m.col(c).squaredNorm() / m(c, c), 0.0, 1.0);
    out.parameters.push_back(
        {map.names[c], map.units[c], map.psi0(c), psi(c), std_dev, prior_share, base[c]});
  }
  return out;
}

namespace {

// Per-joint statistics of the rows of `residual` (samples x joints).
ResidualStatistics Statistics(const Eigen::MatrixXd& residual) {
  const long m = residual.rows();
  const int n = static_cast<int>(residual.cols());
  ResidualStatistics out{Vec(n), Vec(n), Vec(n), Vec(n)};
  for (int j = 0; j < n; ++j) {
    std::vector<double> a(m);
    for (long k = 0; k < m; ++k) a[k] = std::fabs(residual(k, j));
    std::sort(a.begin(), a.end());
    const auto quantile = [&](double q) {
      return a[std::min<long>(m - 1, std::lround(q * (m - 1)))];
    };
    out.rms(j) = std::sqrt(residual.col(j).squaredNorm() / m);
    out.p99(j) = quantile(0.99);
    out.p999(j) = quantile(0.999);
    out.max(j) = a.back();
  }
  return out;
}

}  // namespace

Eigen::MatrixXd PredictedTorque(const RigidBodyChain& chain, const Friction& friction,
                                const MotionSamples& samples) {
  const int n = chain.n;
  Eigen::MatrixXd out(samples.size(), n);
  RigidBodyWorkspace<double> ws;
  Vec tau;
  const bool has_friction = friction.viscous.size() == n;
  for (long k = 0; k < samples.size(); ++k) {
    const Vec q = samples.q.row(k).transpose(), qd = samples.qdot.row(k).transpose();
    const Vec qdd = samples.qddot.row(k).transpose();
    Rnea(chain, q, qd, qdd, ws, tau);
    if (has_friction) tau += friction.Torque(qd);
    out.row(k) = tau.transpose();
  }
  return out;
}

ResidualStatistics TorqueResidual(const RigidBodyChain& chain, const Friction& friction,
                                  const MotionSamples& samples) {
  return Statistics(samples.tau - PredictedTorque(chain, friction, samples));
}

ResidualStatistics RegressorResidual(const RigidBodyChain& chain, const RegressorLayout& layout,
                                     const Eigen::VectorXd& phi, const MotionSamples& samples) {
  return Statistics(SampleResiduals(chain, layout, phi, samples));
}

}  // namespace tsm
