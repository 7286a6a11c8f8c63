// report/gains_export.h: names (ROS / YAML identifiers, C++ namespaces),
// numbers that read back exactly in every format, and the errors of the
// formatters. The CLI and the compiled header: tests/cli/export*_test.cc.
#include "tsm/report/gains_export.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>

#include "support/expect_invalid.h"
#include "tsm/common/bit_equal.h"

namespace tsm {
namespace {

// Awkward values: tiny, huge, 1/3, the largest below 1, an integer.
GainsExport Awkward() {
  GainsExport e;
  e.gains.law = "continuous_tsm";
  Vec k1(3), k2(3), rho(3), beta(3), gamma(3);
  k1 << 1e-5, 1.0 / 3.0, 1.2345678901234567e+20;
  k2 << 16.0, std::nextafter(1.0, 0.0), 5e-324;
  rho << 0.2, 0.5, 0.9999999999999999;
  beta << 0.1, 1e-300, 2.0;
  gamma << 1.48, 1.0000000000000002, 1.9999999999999998;
  e.gains.Set("k1", k1);
  e.gains.Set("k2", k2);
  e.gains.Set("rho", rho);
  e.gains.beta = beta;
  e.gains.gamma = gamma;
  e.joints = {"shoulder", "yes", "elbow joint"};
  e.spec = "awkward";
  e.source = "awkward.gains.json";
  return e;
}

TEST(GainsExport, Identifiers) {
  EXPECT_TRUE(IsIdentifier("tsm_controller"));
  EXPECT_TRUE(IsIdentifier("_x1"));
  EXPECT_FALSE(IsIdentifier(""));
  EXPECT_FALSE(IsIdentifier("1x"));
  EXPECT_FALSE(IsIdentifier("a-b"));
  EXPECT_FALSE(IsIdentifier("a b"));
  EXPECT_TRUE(IsCppKeyword("class"));
  EXPECT_TRUE(IsCppKeyword("and"));
  EXPECT_TRUE(IsCppKeyword("std"));
  EXPECT_FALSE(IsCppKeyword("classy"));
  EXPECT_FALSE(IsCppKeyword("int long"));
  EXPECT_EQ(CppIdentifier("yu2005_fig4_tune"), "yu2005_fig4_tune");
  EXPECT_EQ(CppIdentifier("yu2005-fig4 tune"), "yu2005_fig4_tune");
  EXPECT_EQ(CppIdentifier("a__b"), "a_b");  // "__" is reserved
  EXPECT_EQ(CppIdentifier("2dof"), "tsm_2dof");
  EXPECT_EQ(CppIdentifier("_Arm"), "tsm_Arm");  // _Upper is reserved
  EXPECT_EQ(CppIdentifier(""), "tsm_");
  EXPECT_EQ(CppIdentifier("class"), "class_gains");
  EXPECT_EQ(CppIdentifier("bras\xc3\xa9"), "bras_");
  EXPECT_EQ(DefaultJointNames(3), (std::vector<std::string>{"joint1", "joint2", "joint3"}));
}

TEST(GainsExport, NumbersReadBackExactly) {
  const GainsExport e = Awkward();
  const YAML::Node p = YAML::Load(GainsYaml(e, "c"))["c"]["ros__parameters"];
  const nlohmann::json j = nlohmann::json::parse(GainsFlatJson(e));
  for (const char* name : {"k1", "k2", "rho", "beta", "gamma"}) {
    const Vec& v = e.gains.Get(name);
    const std::vector<double> yaml = p[name].as<std::vector<double>>();
    const std::vector<double> json = j[name].get<std::vector<double>>();
    ASSERT_EQ(yaml.size(), 3u);
    ASSERT_EQ(json.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(BitEqual(yaml[i], v(i))) << name << "[" << i << "] " << yaml[i];
      EXPECT_TRUE(BitEqual(json[i], v(i))) << name << "[" << i << "] " << json[i];
    }
  }
  // The joint name "yes" stays a string under YAML 1.1 (quoted); a name with
  // a space too.
  EXPECT_EQ(p["joints"].as<std::vector<std::string>>(), e.joints);
  const std::string yaml = GainsYaml(e, "c");
  EXPECT_NE(yaml.find("\"yes\""), std::string::npos) << yaml;
  // Every number has a '.', so YAML 1.1 readers (PyYAML) see floats too.
  EXPECT_NE(yaml.find("1.0e-05"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("16.0"), std::string::npos) << yaml;
  // The C++ literals are the same.
  const std::string header = GainsCppHeader(e, "awkward");
  EXPECT_NE(header.find("constexpr double k1[kDof] = {1.0e-05, 0.3333333333333333, "
                        "1.2345678901234567e+20};"),
            std::string::npos)
      << header;
  EXPECT_NE(header.find("5.0e-324"), std::string::npos) << header;
}

TEST(GainsExport, CppHeaderUsesTheLawsExpression) {
  GainsExport e = Awkward();
  const std::string h = GainsCppHeader(e, "awkward");
  EXPECT_NE(h.find("return k1[i] * s + k2[i] * sig(s, rho[i]);"), std::string::npos) << h;
  EXPECT_NE(h.find("// Joints, in this order: shoulder, yes, elbow joint."), std::string::npos);
  e.joints[0] = "evil\\\nname";  // no line splice or new line out of the comment
  const std::string evil = GainsCppHeader(e, "awkward");
  EXPECT_NE(evil.find("// Joints, in this order: evil??name, yes"), std::string::npos) << evil;
}

TEST(GainsExport, FormattersRejectBadInput) {
  GainsExport e = Awkward();
  test::ExpectInvalid([&] { GainsYaml(e, "1c"); }, "controller", "[A-Za-z_][A-Za-z0-9_]*",
                      test::Message::kContains);
  test::ExpectInvalid([&] { GainsCppHeader(e, "class"); }, "namespace", "\"class\"",
                      test::Message::kContains);
  test::ExpectInvalid([&] { GainsCppHeader(e, "a__b"); }, "namespace", "\"a__b\"",
                      test::Message::kContains);
  e.joints.pop_back();
  test::ExpectInvalid([&] { GainsFlatJson(e); }, "joints", "expected 3 names",
                      test::Message::kContains);
  e = Awkward();
  e.gains.law = "no_such_law";
  test::ExpectInvalid([&] { GainsCppHeader(e, "x"); }, "law", "no_such_law",
                      test::Message::kContains);
}

}  // namespace
}  // namespace tsm
