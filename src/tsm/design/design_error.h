#pragma once
// Errors of the analytic design name the quantity by its paper symbol and
// joint, not by where a file declares it: the spec layer maps the field id
// to its JSON path (spec/design_spec.h).
#include <string>

#include "tsm/common/error.h"

namespace tsm {

/// The quantities of a joint's design (eqs. 28–42).
enum class DesignField {
  kDBar,       ///< d̄, bound on |M0⁻¹(τ_d − F)| (eq. 28)
  kK1,         ///< k1 of law (45)
  kK2,         ///< k2 of law (45)
  kRho,        ///< ρ of law (45)
  kBeta,       ///< β of the surface (13)
  kGamma,      ///< γ of the surface (13)
  kEta1,       ///< η1, eq. (29)
  kEta2,       ///< η2, eq. (30)
  kEta3,       ///< η3, eq. (40)
  kQError,     ///< accuracy spec on |q̃| [rad]
  kQdotError,  ///< accuracy spec on |q̃̇| [rad/s]
};

/// The code name of a field: "d_bar", "k1", ..., "eta3", "q_error", "qdot_error".
const char* FieldName(DesignField field);

/// "<name>[joint]", e.g. "eta1[0]": the field() of a DesignError.
std::string FieldId(DesignField field, int joint);

/// An invalid design value, with the field() and message of the
/// common/error.h check that failed.
class DesignError : public InvalidArgument {
 public:
  DesignError(DesignField id, int joint, const InvalidArgument& cause)
      : InvalidArgument(cause), id_(id), joint_(joint) {}
  DesignField id() const { return id_; }
  int joint() const { return joint_; }

 private:
  DesignField id_;
  int joint_;
};

/// common/error.h's checks, throwing DesignError.
void RequireOpenInterval(DesignField id, int joint, double value, double lo, double hi);
void RequireGreater(DesignField id, int joint, double value, double lo);
void RequireAtLeast(DesignField id, int joint, double value, double lo);

}  // namespace tsm
