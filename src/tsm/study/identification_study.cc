#include "tsm/study/identification_study.h"

#include <algorithm>

#include "tsm/common/error.h"
#include "tsm/identify/zero_phase_filter.h"
#include "tsm/io/log_csv.h"

namespace tsm {
namespace {

// Samples dropped at each end of a log: a central difference is one-sided
// there, and q̈ is a difference of a difference.
constexpr long kEndSamples = 2;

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

}  // namespace

PreparedLog PrepareLog(const LogSpec& log, int joints, const FilterSpec& filter) {
  const JointLog raw = ReadJointLog(log.file, log.format, joints);
  if (raw.t.size() < 2 * kEndSamples + 3) {
    throw InvalidArgument(log.file, std::to_string(raw.t.size()) + " rows; a log needs at least " +
                                        std::to_string(2 * kEndSamples + 3));
  }
  PreparedLog out;
  out.file = log.file;
  out.sample_rate_hz = 1.0 / MedianInterval(raw.t);
  const Eigen::MatrixXd q = FilterColumns(raw.q, out.sample_rate_hz, filter);
  const Eigen::MatrixXd tau = FilterColumns(raw.tau, out.sample_rate_hz, filter);
  const Eigen::MatrixXd qdot = raw.qdot.size() ? FilterColumns(raw.qdot, out.sample_rate_hz, filter)
                                               : Differentiate(raw.t, q);
  const Eigen::MatrixXd qddot = raw.qddot.size()
                                    ? FilterColumns(raw.qddot, out.sample_rate_hz, filter)
                                    : Differentiate(raw.t, qdot);
  const long keep = raw.t.size() - 2 * kEndSamples;
  out.t = raw.t.segment(kEndSamples, keep);
  out.samples = {q.middleRows(kEndSamples, keep), qdot.middleRows(kEndSamples, keep),
                 qddot.middleRows(kEndSamples, keep), tau.middleRows(kEndSamples, keep)};
  return out;
}

IdentificationStudy RunIdentification(const IdentificationSpec& spec,
                                      const std::function<void(const std::string&)>& progress) {
  const auto say = [&](const std::string& what) {
    if (progress) progress(what);
  };
  const int n = spec.model->dof();
  IdentificationStudy out;
  for (const LogSpec& log : spec.identify) {
    say("reading " + log.file);
    out.identify.push_back(PrepareLog(log, n, spec.filter));
  }
  for (const LogSpec& log : spec.validate) {
    say("reading " + log.file);
    out.validate.push_back(PrepareLog(log, n, spec.filter));
  }
  const MotionSamples identify = Concatenate(out.identify, n);
  say("identifying from " + std::to_string(identify.size()) + " samples");
  out.result = Identify(spec.urdf->rigid_body_chain(), spec.friction, identify, spec.options);
  say("measuring the residuals");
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
  if (!out.validate.empty()) add("validate", Concatenate(out.validate, n));
  return out;
}

}  // namespace tsm
