// The C++ headers of `tsm-tune export --format cpp`, generated at build time
// from committed gains files (tests/cli/CMakeLists.txt) and compiled here:
// their constexpr arrays are the gains file's values bit for bit, and
// OuterLoop is the acceleration command v of the library's own controller
// (TsmController::Compute with the sliding surface and reaching law of the
// gains, eqs. 13, 24) at 1,000 seeded random states, to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "boundary_layer_tsm.h"  // generated: tsm-tune export ... --format cpp
#include "discontinuous_tsm.h"
#include "double_power_tsm.h"
#include "panda_tune.h"
#include "tsm/common/bit_equal.h"
#include "tsm/control/law_registry.h"
#include "tsm/control/tsm_controller.h"
#include "tsm/spec/gains_spec.h"
#include "yu2005_fig4_tune.h"

namespace tsm {
namespace {

using OuterLoopFn = void (*)(const double*, const double*, const double*, double*);

// One generated header: its gains file, kDof, OuterLoop and arrays by name.
struct Exported {
  std::string gains_file;
  int dof;
  OuterLoopFn outer_loop;
  std::map<std::string, const double*> arrays;
};

// A nominal model with M0 = I and C0 q̇ + G0 = 0, so that the controller's
// τ = M0 v + C0 q̇ + G0 (eq. 24) is v itself, exactly.
class IdentityModel final : public Manipulator {
 public:
  explicit IdentityModel(int n) : n_(n) {}
  int dof() const override { return n_; }
  std::string name() const override { return "identity"; }
  std::unique_ptr<Manipulator> WithScaledLinks(const Vec&) const override {
    return std::make_unique<IdentityModel>(n_);
  }

 protected:
  Mat DoM(const Vec&, ManipulatorData&) const override { return Mat::Identity(n_, n_); }
  Vec DoG(const Vec&, ManipulatorData&) const override { return Vec::Zero(n_); }
  Vec DoCoriolisTorque(const Vec&, const Vec&, ManipulatorData&) const override {
    return Vec::Zero(n_);
  }
  Vec DoInverseDynamics(const Vec&, const Vec&, const Vec& qddot, ManipulatorData&) const override {
    return qddot;
  }

 private:
  int n_;
};

// A random error of either sign: zero, tiny (down to subnormal) or of the
// given scale, so that sig() is exercised at 0, near 0 and far from it.
double RandomError(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double pick = u(rng), sign = u(rng) < 0.5 ? -1.0 : 1.0;
  if (pick < 0.1) return 0.0;
  if (pick < 0.25) return sign * std::pow(10.0, -310.0 + 300.0 * u(rng));  // 1e-310 … 1e-10
  return sign * scale * std::pow(10.0, -6.0 * u(rng));                     // scale·(1e-6 … 1)
}

void ExpectMatchesLibrary(const Exported& h) {
  SCOPED_TRACE(h.gains_file);
  const Gains g = ReadGainsFile(h.gains_file).gains;
  ASSERT_EQ(h.dof, g.beta.size());
  for (const auto& [name, values] : h.arrays) {
    for (int i = 0; i < h.dof; ++i) {
      EXPECT_TRUE(BitEqual(values[i], g.Get(name)(i))) << name << "[" << i << "]";
    }
  }
  ASSERT_EQ(h.arrays.size(), FindLaw(g.law)->parameters.size() + 2) << "one array per gain";
  const TsmController controller(std::make_shared<const IdentityModel>(h.dof),
                                 SlidingSurface(g.beta, g.gamma),
                                 FindLaw(g.law)->factory(g.law_gains));
  std::mt19937_64 rng(20240613);
  const int n = h.dof;
  int bit_equal = 0, s_positive = 0, s_negative = 0, s_zero = 0;
  for (int k = 0; k < 1000; ++k) {
    // q̃ = q − q_d with q_d = 0, so the controller sees exactly q̃ and q̃̇.
    ReferenceSample ref{Vec::Zero(n), Vec::Zero(n), Vec(n)};
    Vec e(n), edot(n);
    for (int i = 0; i < n; ++i) {
      e(i) = RandomError(rng, 0.5);
      edot(i) = RandomError(rng, 3.0);
      ref.qddot(i) = RandomError(rng, 10.0);
    }
    if (k < 3) {  // the exact special cases first: all zero, q̃̇ = 0, q̃ = 0
      if (k != 2) edot.setZero();
      if (k != 1) e.setZero();
    }
    const ControlOutput lib = controller.Compute(e, edot, ref);
    std::vector<double> v(static_cast<size_t>(n));
    h.outer_loop(e.data(), edot.data(), ref.qddot.data(), v.data());
    for (int i = 0; i < n; ++i) {
      const double expected = lib.tau(i);
      const double got = v[static_cast<size_t>(i)];
      EXPECT_LE(std::fabs(got - expected), 1e-12 * std::max(1.0, std::fabs(expected)))
          << "state " << k << " joint " << i << ": q_err " << e(i) << ", qdot_err " << edot(i)
          << ", qddot_d " << ref.qddot(i) << ", s " << lib.s(i);
      bit_equal += BitEqual(got, expected);
      s_positive += lib.s(i) > 0.0;
      s_negative += lib.s(i) < 0.0;
      s_zero += lib.s(i) == 0.0;
    }
  }
  // The sample covers s of both signs and s = 0.
  EXPECT_GT(s_positive, 100 * n);
  EXPECT_GT(s_negative, 100 * n);
  EXPECT_GT(s_zero, 0);
  ::testing::Test::RecordProperty("bit_equal", bit_equal);
  std::cout << h.gains_file << ": " << bit_equal << " of " << 1000 * n
            << " values bit-equal to the library's\n";
}

// The arrays of a continuous_tsm header by name.
std::map<std::string, const double*> ContinuousArrays(const double* k1, const double* k2,
                                                      const double* rho, const double* beta,
                                                      const double* gamma) {
  return {{"k1", k1}, {"k2", k2}, {"rho", rho}, {"beta", beta}, {"gamma", gamma}};
}

TEST(ExportHeader, Fig4TuneGainsMatchTheLibrary) {
  namespace x = yu2005_fig4_tune;
  ExpectMatchesLibrary({"reports/yu2005_tune/yu2005_fig4_tune.gains.json", x::kDof, &x::OuterLoop,
                        ContinuousArrays(x::k1, x::k2, x::rho, x::beta, x::gamma)});
}

TEST(ExportHeader, PandaTuneGainsMatchTheLibrary) {
  namespace x = panda_tune;
  ASSERT_EQ(x::kDof, 7);
  ExpectMatchesLibrary({"reports/panda/panda_tune.gains.json", x::kDof, &x::OuterLoop,
                        ContinuousArrays(x::k1, x::k2, x::rho, x::beta, x::gamma)});
}

TEST(ExportHeader, DoublePowerLawMatchesTheLibrary) {
  namespace x = export_double_power;
  ExpectMatchesLibrary({"tests/cli/data/double_power_tsm.gains.json",
                        x::kDof,
                        &x::OuterLoop,
                        {{"k1", x::k1},
                         {"alpha", x::alpha},
                         {"k2", x::k2},
                         {"rho", x::rho},
                         {"beta", x::beta},
                         {"gamma", x::gamma}}});
}

TEST(ExportHeader, BoundaryLayerLawMatchesTheLibrary) {
  namespace x = export_boundary_layer;  // the spec "export boundary-layer", sanitised
  ExpectMatchesLibrary(
      {"tests/cli/data/boundary_layer_tsm.gains.json",
       x::kDof,
       &x::OuterLoop,
       {{"k", x::k}, {"epsilon", x::epsilon}, {"beta", x::beta}, {"gamma", x::gamma}}});
}

TEST(ExportHeader, DiscontinuousLawMatchesTheLibrary) {
  namespace x = export_discontinuous;
  ExpectMatchesLibrary({"tests/cli/data/discontinuous_tsm.gains.json",
                        x::kDof,
                        &x::OuterLoop,
                        {{"k", x::k}, {"beta", x::beta}, {"gamma", x::gamma}}});
}

}  // namespace
}  // namespace tsm
