#include "tsm/spec/design_spec.h"

#include "tsm/design/lumped_disturbance.h"
#include "tsm/json/spec_error.h"

namespace tsm {

std::string SpecPath(DesignField field) {
  switch (field) {
    case DesignField::kDBar:
      return "/disturbance/bound";
    case DesignField::kEta1:
    case DesignField::kEta2:
    case DesignField::kEta3:
      return std::string("/margins/") + FieldName(field);
    case DesignField::kQError:
    case DesignField::kQdotError:
      return std::string("/specs/") + FieldName(field);
    default:
      return std::string("/controller/") + FieldName(field);
  }
}

Vec LumpedDisturbanceBound(const ProblemSpec& spec) {
  const DisturbanceSpec& d = spec.disturbance;
  const DeclaredDisturbance declared{d.disturbance.level == DisturbanceLevel::kTorque, d.bound,
                                     d.model_error_bound, d.region_radius};
  return LumpedDisturbanceBound(declared, *spec.nominal, *spec.reference, spec.simulation.horizon);
}

Vec ModelErrorOnReference(const ProblemSpec& spec) {
  Vec worst = Vec::Zero(spec.dof);
  if (spec.nominal == spec.plant) return worst;
  const auto plant = spec.plant->CreateData(), nominal = spec.nominal->CreateData();
  for (int k = 0; k <= kBoundInstants; ++k) {
    const ReferenceSample r =
        spec.reference->Evaluate(spec.simulation.horizon * k / kBoundInstants);
    const Vec f = spec.plant->InverseDynamics(r.q, r.qdot, r.qddot, *plant) -
                  spec.nominal->InverseDynamics(r.q, r.qdot, r.qddot, *nominal);
    worst = worst.cwiseMax(f.cwiseAbs());
  }
  return worst;
}

DesignInput MakeDesignInput(const ProblemSpec& spec) {
  const ControllerSpec& c = spec.controller;
  const Vec *k1 = c.Find("k1"), *k2 = c.Find("k2"), *rho = c.Find("rho");
  if (!k1 || !k2 || !rho) {
    throw SpecError(spec.file, "/controller",
                    "the analytic bounds (eqs. 33-42) are for the continuous law (45): "
                    "k1, k2 and rho are required");
  }
  const bool acceleration = spec.disturbance.disturbance.level == DisturbanceLevel::kAcceleration;
  const ReferenceSample ref0 = spec.reference->Evaluate(0.0);
  DesignInput in;
  in.d_bar = LumpedDisturbanceBound(spec);
  in.k1 = *k1;
  in.k2 = *k2;
  in.rho = *rho;
  in.beta = c.beta;
  in.gamma = c.gamma;
  in.eta1 = spec.eta1;
  in.eta2 = spec.eta2;
  in.eta3 = spec.eta3;
  in.q_error = spec.q_error;
  in.qdot_error = spec.qdot_error;
  in.e0 = spec.q0 - ref0.q;
  in.edot0 = spec.qdot0 - ref0.qdot;
  in.signal_bound = spec.disturbance.disturbance.SignalBound(spec.dof);
  if (acceleration) in.declared_acceleration_bound = spec.disturbance.bound;
  in.unmodelled_model_error = acceleration && spec.nominal != spec.plant;
  return in;
}

Analysis Analyze(const ProblemSpec& spec) {
  const DesignInput in = MakeDesignInput(spec);
  try {
    return Analyze(in);
  } catch (const DesignError& e) {
    throw SpecError(spec.file, SpecPath(e.id()), e.what());
  }
}

ProblemSpec WithGains(const ProblemSpec& spec, const Gains& gains) {
  ProblemSpec s = spec;
  ControllerSpec& c = s.controller;
  c.law = gains.law;
  for (const auto& [name, v] : gains.law_gains) c.gains[name] = v;
  c.beta = gains.beta;
  c.gamma = gains.gamma;
  return s;
}

Analysis Analyze(const ProblemSpec& spec, const Gains& gains) {
  return Analyze(WithGains(spec, gains));
}

}  // namespace tsm
