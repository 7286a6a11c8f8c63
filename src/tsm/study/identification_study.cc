#include "tsm/study/identification_study.h"

#include <algorithm>

#include "tsm/common/error.h"
#include "tsm/identify/zero_phase_filter.h"
#include "tsm/io/log_csv.h"

namespace tsm {
namespace {

// Samples dropped at each end of a log: at least two (a central difference
// is one-sided there, and q̈ is a difference of a difference), and one period
// of the filter's cutoff, over which its edge transient (from whatever the
// log starts or stops with, e.g. a controller's first torque) dies out.
long EndSamples(double sample_rate_hz, const FilterSpec& filter) {
  return std::max<long>(2, std::lround(sample_rate_hz / filter.cutoff_hz));
}

double MedianInterval(const Eigen::VectorXd& t) {
  std::vector<double> dt(t.size() - 1);
  for (long k = 0; k + 1 < t.size(); ++k) dt[k] = t(k + 1) - t(k);
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  return dt[dt.size() / 2];
}

Eigen::MatrixXd FilterColumns(const Eigen::MatrixXd& x, double fs, const FilterSpec& f) {
  Eigen::MatrixXd out(x.rows(), x.cols());
  for (int j = 0; j < x.cols(); ++j)
    out.col(j) = ZeroPhaseLowPass(x.col(j), fs, f.cutoff_hz, f.order);
  return out;
}

Eigen::MatrixXd Differentiate(const Eigen::VectorXd& t, const Eigen::MatrixXd& x) {
  Eigen::MatrixXd out(x.rows(), x.cols());
  for (int j = 0; j < x.cols(); ++j) out.col(j) = CentralDifference(t, x.col(j));
  return out;
}

// The torque that q̈ at t_k, a central difference over [t_(k−1), t_(k+1)],
// sees when each row's τ is held until the next row: the rows before and at
// t_k, weighted by the intervals they act over (docs/identify.md).
Eigen::MatrixXd HeldTorqueAtSamples(const Eigen::VectorXd& t, const Eigen::MatrixXd& tau) {
  Eigen::MatrixXd out = tau;
  const long m = t.size();
  for (long k = 1; k + 1 < m; ++k) {
    const double before = t(k) - t(k - 1), after = t(k + 1) - t(k);
    out.row(k) = (before * tau.row(k - 1) + after * tau.row(k)) / (before + after);
  }
  if (m > 1) out.row(m - 1) = 0.5 * (tau.row(m - 2) + tau.row(m - 1));
  return out;
}

// The first sample of each log after the first, in the concatenation.
std::vector<long> LogStarts(const std::vector<PreparedLog>& logs) {
  std::vector<long> out;
  long row = 0;
  for (size_t i = 0; i + 1 < logs.size(); ++i) out.push_back(row += logs[i].samples.size());
  return out;
}

// The options with the residuals' correlation from the filter: the longest lag of the logs.
IdentificationOptions WithFilterCorrelation(IdentificationOptions o,
                                            const std::vector<PreparedLog>& logs,
                                            const FilterSpec& filter) {
  for (const PreparedLog& l : logs) {
    o.correlation_lag =
        std::max(o.correlation_lag, CorrelationLag(l.sample_rate_hz, filter.cutoff_hz));
  }
  o.log_starts = LogStarts(logs);
  return o;
}

MotionSamples Concatenate(const std::vector<PreparedLog>& logs, int n) {
  long m = 0;
  for (const PreparedLog& l : logs) m += l.samples.size();
  MotionSamples out{Eigen::MatrixXd(m, n), Eigen::MatrixXd(m, n), Eigen::MatrixXd(m, n),
                    Eigen::MatrixXd(m, n)};
  long row = 0;
  for (const PreparedLog& l : logs) {
    const long k = l.samples.size();
    out.q.middleRows(row, k) = l.samples.q;
    out.qdot.middleRows(row, k) = l.samples.qdot;
    out.qddot.middleRows(row, k) = l.samples.qddot;
    out.tau.middleRows(row, k) = l.samples.tau;
    row += k;
  }
  return out;
}

// At most this many points of a log in a figure.
constexpr long kTracePoints = 3000;

// τ_measured − τ_model per sample.
Eigen::MatrixXd Residuals(const RigidBodyChain& chain, const Friction& friction,
                          const MotionSamples& s) {
  return s.tau - PredictedTorque(chain, friction, s);
}

TorqueTrace Trace(const PreparedLog& log, const RigidBodyChain& urdf, const Friction& urdf_friction,
                  const IdentificationResult& r) {
  const long m = log.samples.size(), stride = std::max<long>(1, m / kTracePoints);
  const long k = (m + stride - 1) / stride;
  MotionSamples s{
      Eigen::MatrixXd(k, log.samples.q.cols()), Eigen::MatrixXd(k, log.samples.q.cols()),
      Eigen::MatrixXd(k, log.samples.q.cols()), Eigen::MatrixXd(k, log.samples.q.cols())};
  TorqueTrace out;
  out.file = log.file;
  out.t.resize(k);
  for (long i = 0; i < k; ++i) {
    out.t(i) = log.t(i * stride);
    s.q.row(i) = log.samples.q.row(i * stride);
    s.qdot.row(i) = log.samples.qdot.row(i * stride);
    s.qddot.row(i) = log.samples.qddot.row(i * stride);
    s.tau.row(i) = log.samples.tau.row(i * stride);
  }
  out.measured = s.tau;
  out.urdf = PredictedTorque(urdf, urdf_friction, s);
  out.identified = PredictedTorque(r.chain, r.friction, s);
  return out;
}

}  // namespace

PreparedLog PrepareLog(const LogSpec& log, int joints, const FilterSpec& filter) {
  const JointLog raw = ReadJointLog(log.file, log.format, joints);
  PreparedLog out;
  out.file = log.file;
  out.sample_rate_hz = 1.0 / MedianInterval(raw.t);
  const long end = EndSamples(out.sample_rate_hz, filter);
  if (raw.t.size() < 2 * end + 3) {
    throw InvalidArgument(
        log.file, std::to_string(raw.t.size()) + " rows; with the filter's edges dropped (" +
                      std::to_string(end) + " rows at each end) a log needs at least " +
                      std::to_string(2 * end + 3));
  }
  const Eigen::MatrixXd q = FilterColumns(raw.q, out.sample_rate_hz, filter);
  const Eigen::MatrixXd tau =
      FilterColumns(log.format.tau_held ? HeldTorqueAtSamples(raw.t, raw.tau) : raw.tau,
                    out.sample_rate_hz, filter);
  const Eigen::MatrixXd qdot = raw.qdot.size() ? FilterColumns(raw.qdot, out.sample_rate_hz, filter)
                                               : Differentiate(raw.t, q);
  const Eigen::MatrixXd qddot = raw.qddot.size()
                                    ? FilterColumns(raw.qddot, out.sample_rate_hz, filter)
                                    : Differentiate(raw.t, qdot);
  const long keep = raw.t.size() - 2 * end;
  out.t = raw.t.segment(end, keep);
  out.samples = MotionSamples{q.middleRows(end, keep), qdot.middleRows(end, keep),
                              qddot.middleRows(end, keep), tau.middleRows(end, keep)};
  return out;
}

IdentificationStudy RunIdentification(const IdentificationSpec& spec,
                                      const std::function<void(const std::string&)>& progress,
                                      const std::atomic<bool>* stop) {
  IdentificationStudy out;
  // Tells the step, or false (and `interrupted`) when the flag asks to stop.
  const auto step = [&](const std::string& what) {
    if (stop && stop->load()) {
      out.interrupted = true;
      return false;
    }
    if (progress) progress(what);
    return true;
  };
  const int n = spec.model->dof();
  for (const LogSpec& log : spec.identify) {
    if (!step("reading " + log.file)) return out;
    out.identify.push_back(PrepareLog(log, n, spec.filter));
  }
  for (const LogSpec& log : spec.validate) {
    if (!step("reading " + log.file)) return out;
    out.validate.push_back(PrepareLog(log, n, spec.filter));
  }
  const MotionSamples identify = Concatenate(out.identify, n);
  if (!step("identifying from " + std::to_string(identify.size()) + " samples")) return out;
  out.result = Identify(spec.urdf->rigid_body_chain(), spec.friction, identify,
                        WithFilterCorrelation(spec.options, out.identify, spec.filter));
  if (!step("measuring the residuals")) return out;
  const auto add = [&](const std::string& logs, const MotionSamples& s) {
    out.residuals.push_back(
        {"urdf", logs, TorqueResidual(spec.urdf->rigid_body_chain(), spec.friction, s)});
    if (spec.options.refine) {
      out.residuals.push_back({"linear", logs,
                               RegressorResidual(spec.urdf->rigid_body_chain(), out.result.layout,
                                                 out.result.linear_estimate, s)});
    }
    out.residuals.push_back(
        {"identified", logs, TorqueResidual(out.result.chain, out.result.friction, s)});
  };
  add("identify", identify);
  const MotionSamples validate = out.validate.empty() ? identify : Concatenate(out.validate, n);
  if (!out.validate.empty()) add("validate", validate);
  const RigidBodyChain& urdf = spec.urdf->rigid_body_chain();
  out.urdf_residual = Residuals(urdf, spec.friction, validate);
  out.identified_residual = Residuals(out.result.chain, out.result.friction, validate);
  out.trace = Trace(out.validate.empty() ? out.identify.front() : out.validate.front(), urdf,
                    spec.friction, out.result);
  return out;
}

}  // namespace tsm
