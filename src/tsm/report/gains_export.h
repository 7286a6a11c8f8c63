#pragma once
// Gains in the forms controllers load (`tsm-tune export`): the parameters of
// a ros2_control controller (YAML), a flat JSON, and a dependency-free C++
// header holding the gains as constexpr arrays and the acceleration command
// of eq. (24) as a function.
#include <string>
#include <vector>

#include "tsm/spec/gains_spec.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/tune/parameterization.h"

namespace tsm {

/// What is exported: the gains, the joints they are for, where they come from.
struct GainsExport {
  Gains gains;
  std::vector<std::string> joints;  ///< one name per joint, in the gains' order
  std::string spec;                 ///< the name of the spec they were tuned for
  std::string source;               ///< the gains file's name, without folders
  std::string tuned_by;             ///< version of the tsm-tune that wrote it ("" unknown)
};

/// "joint1" … "jointN".
std::vector<std::string> DefaultJointNames(int dof);

/// Whether `name` matches [A-Za-z_][A-Za-z0-9_]*: a YAML key that needs no
/// quoting and a valid ROS 2 controller name.
bool IsIdentifier(const std::string& name);
/// Whether `name` is a C++ keyword (up to C++20), an alternative token such
/// as "and", or "std".
bool IsCppKeyword(const std::string& name);
/// `name` as a C++ identifier for a namespace: characters other than
/// letters, digits and '_' become '_', runs of '_' one, a name that would
/// start with a digit or '_' (or be empty) gets the prefix "tsm_", a keyword
/// the suffix "_gains". "yu2005-fig4 tune" → "yu2005_fig4_tune".
std::string CppIdentifier(const std::string& name);

/// The parameters of a ros2_control controller called `controller`:
///   <controller>:
///     ros__parameters:
///       joints: [...]
///       law: continuous_tsm
///       <GainNames(law)>: [...]   (k1, k2, rho, beta, gamma)
/// after a comment with the provenance. Every number has the shortest form
/// that reads back as the same double. Throws InvalidArgument("controller")
/// unless IsIdentifier(controller).
std::string GainsYaml(const GainsExport& e, const std::string& controller);

/// {"spec", "law", "joints", <GainNames(law)>...}, numbers exact.
std::string GainsFlatJson(const GainsExport& e);

/// A header that includes only <cmath>: in `namespace ns`, kDof, one
/// constexpr array per gain, and
///   inline void OuterLoop(const double* q_err, const double* qdot_err,
///                         const double* qddot_d, double* v);
/// v = q̈_d − r(s) − (1/(βγ)) sig(q̃̇)^(2−γ), s = q̃ + β sig(q̃̇)^γ (eqs. 13, 24),
/// the same operations as TsmController::Compute, with the law's
/// LawDescriptor::cpp_expression as r(s). Throws InvalidArgument("law")
/// naming the law and the laws that have one when the law has no
/// cpp_expression, InvalidArgument("namespace") unless CppIdentifier(ns) is
/// `ns` itself.
std::string GainsCppHeader(const GainsExport& e, const std::string& ns);

/// `tsm-tune export`: the gains of `doc` in `format` ("yaml", "json" or
/// "cpp"), for the joints of `spec` (its URDF's names) when given, else
/// joint1 … jointN. `name` is the controller (yaml) or namespace (cpp),
/// "" for the default; `name_field` names it in messages. Throws SpecError
/// for gains that do not fit, InvalidArgument for a bad format or name.
std::string ExportGains(const GainsDocument& doc, const std::string& format,
                        const ProblemSpec* spec, const std::string& name,
                        const std::string& name_field = "name");

}  // namespace tsm
