#include "tsm/identify/parameter_map.h"

namespace tsm {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// The rotor and friction entries (after the bodies' columns) as themselves.
void AppendRest(const RegressorLayout& layout, const Eigen::VectorXd& phi0, int first_psi,
                ParameterMap& m) {
  const int p = layout.Columns(), first_phi = layout.n * kBodyParameters;
  for (int c = first_phi; c < p; ++c) {
    const int k = first_psi + (c - first_phi);
    m.b(c, k) = 1.0;
    m.psi0(k) = phi0(c);
    m.names[k] = layout.ColumnName(c);
    m.units[k] = layout.ColumnUnit(c);
    m.nonnegative[k] = m.names[k].find("offset") == std::string::npos;
  }
}

ParameterMap Sized(const RegressorLayout& layout, int q) {
  ParameterMap m;
  m.b = Eigen::MatrixXd::Zero(layout.Columns(), q);
  m.c = Eigen::VectorXd::Zero(layout.Columns());
  m.psi0 = Eigen::VectorXd::Zero(q);
  m.names.resize(q);
  m.units.resize(q);
  m.nonnegative.assign(q, false);
  return m;
}

}  // namespace

BodyParameters TransformBodyParameters(const BodyParameters& pi, const Eigen::Matrix3d& r,
                                       const Eigen::Vector3d& t) {
  const double m = pi(0);
  const Eigen::Vector3d h = r * pi.segment<3>(1);
  Eigen::Matrix3d inertia;
  inertia << pi(4), pi(5), pi(6), pi(5), pi(7), pi(8), pi(6), pi(8), pi(9);
  // Σ m_k (|t + R r_k|² 1 − (t + R r_k)(t + R r_k)ᵀ) = R Ī Rᵀ − t× h× − h× t× − m t× t×.
  const Eigen::Matrix3d moved =
      r * inertia * r.transpose() - Skew(t) * Skew(h) - Skew(h) * Skew(t) - m * Skew(t) * Skew(t);
  BodyParameters out;
  const Eigen::Vector3d h_moved = h + m * t;
  out << m, h_moved.x(), h_moved.y(), h_moved.z(), moved(0, 0), moved(0, 1), moved(0, 2),
      moved(1, 1), moved(1, 2), moved(2, 2);
  return out;
}

ParameterMap MakeParameterMap(EstimatedParameters what, const RegressorLayout& layout,
                              const Eigen::VectorXd& phi0, const Eigen::Matrix3d& tip_rotation,
                              const Eigen::Vector3d& tip_translation) {
  const int n = layout.n, rest = layout.Columns() - n * kBodyParameters;
  switch (what) {
    case EstimatedParameters::kInertial: {
      ParameterMap m = Sized(layout, layout.Columns());
      for (int c = 0; c < n * kBodyParameters; ++c) {
        m.b(c, c) = 1.0;
        m.psi0(c) = phi0(c);
        m.names[c] = layout.ColumnName(c);
        m.units[c] = layout.ColumnUnit(c);
      }
      for (int i = 0; i < n; ++i) m.bodies.push_back(i * kBodyParameters);
      AppendRest(layout, phi0, n * kBodyParameters, m);
      return m;
    }
    case EstimatedParameters::kLinkScale: {
      ParameterMap m = Sized(layout, n + rest);
      for (int i = 0; i < n; ++i) {
        m.b.block(i * kBodyParameters, i, kBodyParameters, 1) =
            phi0.segment(i * kBodyParameters, kBodyParameters);
        m.psi0(i) = 1.0;
        m.names[i] = "body " + std::to_string(i + 1) + " scale";
        m.units[i] = "1";
        m.nonnegative[i] = true;
      }
      AppendRest(layout, phi0, n, m);
      return m;
    }
    case EstimatedParameters::kPayload: {
      ParameterMap m = Sized(layout, kBodyParameters + rest);
      m.c.head(n * kBodyParameters) = phi0.head(n * kBodyParameters);
      const int last = (n - 1) * kBodyParameters;
      for (int k = 0; k < kBodyParameters; ++k) {
        const BodyParameters unit = BodyParameters::Unit(k);
        m.b.block(last, k, kBodyParameters, 1) =
            TransformBodyParameters(unit, tip_rotation, tip_translation);
        m.names[k] = "payload " + BodyParameterName(k);
        m.units[k] = BodyParameterUnit(k);
      }
      m.bodies.push_back(0);
      AppendRest(layout, phi0, kBodyParameters, m);
      return m;
    }
  }
  return {};
}

std::string ToString(EstimatedParameters what) {
  switch (what) {
    case EstimatedParameters::kInertial:
      return "inertial";
    case EstimatedParameters::kLinkScale:
      return "link_scale";
    case EstimatedParameters::kPayload:
      return "payload";
  }
  return "unknown";
}

}  // namespace tsm
