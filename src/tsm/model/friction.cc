#include "tsm/model/friction.h"

#include <cmath>
#include <string>

#include "tsm/common/error.h"

namespace tsm {

Friction Friction::None(int n) { return {Vec::Zero(n), Vec::Zero(n), Vec::Zero(n), Vec::Zero(n)}; }

Vec Friction::Torque(const Vec& qdot) const {
  Vec tau(qdot.size());
  for (int i = 0; i < qdot.size(); ++i) {
    const double x = qdot(i), v = coulomb_velocity(i);
    const double sgn = v > 0.0 ? std::tanh(x / v) : (x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : 0.0);
    tau(i) = viscous(i) * x + coulomb(i) * sgn + offset(i);
  }
  return tau;
}

void Friction::Validate(int n) const {
  const struct {
    const char* name;
    const Vec& v;
    bool non_negative;
  } fields[] = {{"viscous", viscous, true},
                {"coulomb", coulomb, true},
                {"offset", offset, false},
                {"coulomb_velocity", coulomb_velocity, true}};
  for (const auto& f : fields) {
    const std::string name = std::string("friction.") + f.name;
    if (f.v.size() != n) {
      throw InvalidArgument(name, "expected " + std::to_string(n) +
                                      " values (one per joint), got " + std::to_string(f.v.size()));
    }
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(f.v(i)) || (f.non_negative && f.v(i) < 0.0)) {
        throw InvalidArgument(name + "[" + std::to_string(i) + "]",
                              std::string("expected a finite value") +
                                  (f.non_negative ? " >= 0" : "") + ", found " +
                                  FormatValue(f.v(i)));
      }
    }
  }
}

}  // namespace tsm
