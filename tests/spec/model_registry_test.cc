// The model registry (spec/model_registry.h): every row is what the parser
// reads — its name is accepted, its fields are the ones "allowed here", and
// a plant of each model parses with its defaults.
#include "tsm/spec/model_registry.h"

#include <gtest/gtest.h>

#include <set>

#include "spec_test_util.h"

namespace tsm {
namespace {

TEST(ModelRegistryTest, NamesAreUnique) {
  std::set<std::string> names;
  for (const ModelEntry& m : Models()) EXPECT_TRUE(names.insert(m.name).second) << m.name;
  EXPECT_EQ(FindModel("planar_2r")->name, "planar_2r");
  EXPECT_EQ(FindModel("scara"), nullptr);
}

// A typo in the plant section lists the allowed keys: the row's own fields.
TEST(ModelRegistryTest, EachRowsFieldsAreWhatTheParserAllows) {
  for (const ModelEntry& m : Models()) {
    nlohmann::json j = spec_test::Minimal();
    j["plant"] = {{"model", m.name}, {"typo_key", 1.0}};
    try {
      ParseProblemSpec(j, "registry.json");
      ADD_FAILURE() << m.name << ": the typo was accepted";
    } catch (const SpecError& e) {
      const std::string what = e.what();
      ASSERT_NE(what.find("allowed here"), std::string::npos) << what;
      for (const std::string& key : m.keys) EXPECT_NE(what.find(key), std::string::npos) << what;
      EXPECT_EQ(what.find("mujoco") != std::string::npos, m.mujoco) << what;
    }
  }
}

TEST(ModelRegistryTest, ClosedFormModelsParseWithTheirDefaults) {
  for (const char* name : {"hong2002_two_link", "planar_2r"}) {
    nlohmann::json j = spec_test::Minimal();
    j["plant"] = {{"model", name}};
    const ProblemSpec spec = ParseProblemSpec(j, "registry.json");
    EXPECT_EQ(spec.dof, 2);
    for (const std::string& key : FindModel(name)->keys)
      EXPECT_TRUE(spec.resolved["plant"].contains(key)) << name << " " << key;  // echoed
  }
}

}  // namespace
}  // namespace tsm
