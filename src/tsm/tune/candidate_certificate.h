#pragma once
// The certified bound of the sampled law (design/arm_certificate.h) for a
// candidate's gains on a tuning problem, at an implementation: what `rates`,
// the deployment constraint and the Pareto objective q_error_bound read.
#include <optional>

#include "tsm/design/arm_certificate.h"
#include "tsm/sim/simulation_options.h"
#include "tsm/tune/tuning_problem.h"

namespace tsm {

/// None for a continuous implementation; else the certificate (its reason
/// says why there is none, e.g. for a velocity estimate without a bound), on
/// grids of `cells` per axis (0: CertificateOptions's default); without
/// `refine_coupling`, from the first round of the coupling that holds
/// (CertificateOptions::refine_coupling).
std::optional<ArmCertificate> CertifyCandidate(const TuningProblem& problem, const Gains& gains,
                                               const SimulationOptions& implementation,
                                               int cells = 0, bool refine_coupling = true);

/// Whether the certificate holds and its |q̃| and |q̃̇| bounds meet the specs.
bool MeetsSpecs(const ArmCertificate& c, const AccuracySpecs& specs);
/// Empty when MeetsSpecs; else why not: the certificate's reason, or the
/// first joint and bound above its spec.
std::string Shortfall(const ArmCertificate& c, const AccuracySpecs& specs);

/// max_i of the certified |q̃_i| over its spec − 1 and the same for |q̃̇_i|:
/// <= 0 when met. Without a certificate: 1 + max_i clipped_i / d̄_i when the
/// command may clip (ArmCertificate::clipped), else +inf. Per joint, q first.
std::vector<double> CertifiedConstraints(const ArmCertificate& c, const AccuracySpecs& specs,
                                         int dof);

}  // namespace tsm
