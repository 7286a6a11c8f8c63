#include "tsm/design/design_error.h"

namespace tsm {

const char* FieldName(DesignField field) {
  switch (field) {
    case DesignField::kDBar:
      return "d_bar";
    case DesignField::kK1:
      return "k1";
    case DesignField::kK2:
      return "k2";
    case DesignField::kRho:
      return "rho";
    case DesignField::kBeta:
      return "beta";
    case DesignField::kGamma:
      return "gamma";
    case DesignField::kEta1:
      return "eta1";
    case DesignField::kEta2:
      return "eta2";
    case DesignField::kEta3:
      return "eta3";
    case DesignField::kQError:
      return "q_error";
    case DesignField::kQdotError:
      return "qdot_error";
  }
  return "?";
}

std::string FieldId(DesignField field, int joint) {
  return std::string(FieldName(field)) + "[" + std::to_string(joint) + "]";
}

namespace {

template <typename Check>
void AsDesignError(DesignField id, int joint, Check&& check) {
  try {
    check(FieldId(id, joint));
  } catch (const InvalidArgument& e) {
    throw DesignError(id, joint, e);
  }
}

}  // namespace

void RequireOpenInterval(DesignField id, int joint, double value, double lo, double hi) {
  AsDesignError(id, joint, [&](const std::string& f) { RequireOpenInterval(f, value, lo, hi); });
}

void RequireGreater(DesignField id, int joint, double value, double lo) {
  AsDesignError(id, joint, [&](const std::string& f) { RequireGreater(f, value, lo); });
}

void RequireAtLeast(DesignField id, int joint, double value, double lo) {
  AsDesignError(id, joint, [&](const std::string& f) { RequireAtLeast(f, value, lo); });
}

}  // namespace tsm
