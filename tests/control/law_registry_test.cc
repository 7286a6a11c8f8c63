// The reaching-law registry (tsm/control/law_registry.h): every registered
// law declares itself consistently, constructs from its own default box and
// rejects values outside the ranges it declares.
#include "tsm/control/law_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "support/expect_invalid.h"
#include "support/test_vectors.h"
#include "tsm/common/error.h"

namespace tsm {
namespace {

using test::ExpectInvalid;
using test::Message;
using test::Vec2;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The middle of the default box on the parameter's own scale.
double Midpoint(const LawParameter& p) {
  return p.log_scale ? std::sqrt(p.box.lo * p.box.hi) : 0.5 * (p.box.lo + p.box.hi);
}

LawGains MidpointGains(const LawDescriptor& law) {
  LawGains g;
  for (const LawParameter& p : law.parameters) g[p.name] = Vec::Constant(2, Midpoint(p));
  return g;
}

TEST(LawRegistryTest, NamesAreUniqueAndFound) {
  std::set<std::string> names;
  for (const LawDescriptor& law : Laws()) {
    EXPECT_TRUE(names.insert(law.name).second) << law.name;
    EXPECT_EQ(FindLaw(law.name), &law);
    EXPECT_FALSE(law.formula.empty()) << law.name;
    EXPECT_FALSE(law.equations.empty()) << law.name;
    EXPECT_FALSE(law.parameters.empty()) << law.name;
    std::set<std::string> params;
    for (const LawParameter& p : law.parameters) {
      EXPECT_TRUE(params.insert(p.name).second) << law.name << " repeats " << p.name;
      EXPECT_NE(p.name, "beta") << "beta belongs to the surface, eq. (13)";
      EXPECT_NE(p.name, "gamma") << "gamma belongs to the surface, eq. (13)";
      EXPECT_FALSE(p.unit.empty()) << p.name;
    }
  }
  EXPECT_EQ(LawNames().size(), Laws().size());
  EXPECT_EQ(FindLaw("pid"), nullptr);
  // The paper's three laws, in the order the messages list them.
  ASSERT_GE(Laws().size(), 3u);
  EXPECT_EQ(Laws()[0].name, "discontinuous_tsm");
  EXPECT_EQ(Laws()[1].name, "boundary_layer_tsm");
  EXPECT_EQ(Laws()[2].name, "continuous_tsm");
  EXPECT_TRUE(Laws()[2].paper_bounds_apply);  // eqs. (33)-(42) are derived for (45)
  EXPECT_FALSE(Laws()[0].paper_bounds_apply);
  EXPECT_FALSE(Laws()[1].paper_bounds_apply);
}

TEST(LawRegistryTest, SharedParameterNamesMeanTheSameRange) {
  // A spec's controller section holds one value per name for every law.
  for (const LawDescriptor& law : Laws()) {
    for (const LawParameter& p : law.parameters) {
      const LawParameter* first = FindLawParameter(p.name);
      ASSERT_NE(first, nullptr);
      EXPECT_EQ(first->RangeText(), p.RangeText()) << law.name << " " << p.name;
    }
  }
}

TEST(LawRegistryTest, EveryLawConstructsFromItsDefaultBox) {
  for (const LawDescriptor& law : Laws()) {
    for (const LawParameter& p : law.parameters) {
      EXPECT_LT(p.box.lo, p.box.hi) << law.name << " " << p.name;
      EXPECT_TRUE(p.Allows(p.box.lo) && p.Allows(p.box.hi)) << law.name << " " << p.name;
      EXPECT_TRUE(!p.log_scale || p.box.lo > 0.0) << law.name << " " << p.name;
    }
    const auto made = law.factory(MidpointGains(law));
    ASSERT_NE(made, nullptr);
    EXPECT_EQ(made->name(), law.name);
    EXPECT_EQ(made->dof(), 2);
    // Reaching condition (15)/(17): s r(s) > 0 away from the surface.
    EXPECT_GT(made->r(0, 0.3) * 0.3, 0.0) << law.name;
    EXPECT_EQ(made->r(1, 0.0), 0.0) << law.name;
    // Other laws' parameters in the gains are ignored.
    LawGains extra = MidpointGains(law);
    extra["unrelated"] = Vec2(-1.0, -1.0);
    EXPECT_EQ(law.factory(extra)->r(0, 0.3), made->r(0, 0.3)) << law.name;
  }
}

TEST(LawRegistryTest, EveryLawRejectsValuesOutsideItsRanges) {
  for (const LawDescriptor& law : Laws()) {
    for (const LawParameter& p : law.parameters) {
      std::vector<double> bad = {kNaN, std::numeric_limits<double>::infinity()};
      if (!p.lo_closed) bad.push_back(p.lo);
      if (std::isfinite(p.hi) && !p.hi_closed) bad.push_back(p.hi);
      bad.push_back(p.lo - 1.0);
      for (double v : bad) {
        LawGains g = MidpointGains(law);
        g[p.name](1) = v;
        const std::string field = p.name + "[1]";
        ExpectInvalid([&] { law.factory(g); }, field, FormatValue(v), Message::kStartsWithFieldHas);
        ExpectInvalid([&] { p.Check(field, v); }, field, FormatValue(v),
                      Message::kStartsWithFieldHas);
      }
      LawGains missing = MidpointGains(law);
      missing.erase(p.name);
      ExpectInvalid([&] { law.factory(missing); }, p.name, p.name + ": missing");
    }
  }
}

TEST(LawParameterTest, RangeTextAndMessageShapes) {
  const LawParameter k = PositiveGain("k", "rad/s²", {1.0, 100.0});
  EXPECT_EQ(k.RangeText(), "(0, inf)");
  EXPECT_TRUE(k.log_scale);
  ExpectInvalid([&] { k.Check("k[0]", -3.0); }, "k[0]", "k[0]: -3 must be finite and > 0");
  const LawParameter rho = OpenRange("rho", "1", 0.0, 1.0, {0.02, 0.9});
  EXPECT_EQ(rho.RangeText(), "(0, 1)");
  EXPECT_FALSE(rho.log_scale);
  ExpectInvalid([&] { rho.Check("rho[1]", 1.0); }, "rho[1]",
                "rho[1]: 1 is outside the allowed range (0, 1)");
  LawParameter half_open = rho;
  half_open.lo_closed = true;
  EXPECT_EQ(half_open.RangeText(), "[0, 1)");
  EXPECT_TRUE(half_open.Allows(0.0));
  ExpectInvalid([&] { half_open.Check("x[0]", 1.0); }, "x[0]",
                "x[0]: 1 is outside the allowed range [0, 1)");
  LawParameter at_least = k;
  at_least.lo_closed = true;
  ExpectInvalid([&] { at_least.Check("k[0]", -1.0); }, "k[0]", "k[0]: -1 must be finite and >= 0");
  EXPECT_NO_THROW(at_least.Check("k[0]", 0.0));
}

}  // namespace
}  // namespace tsm
