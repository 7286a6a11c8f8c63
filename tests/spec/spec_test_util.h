#pragma once
// Shared helpers of the spec-parsing tests: the paper's Fig. 4 spec, a
// minimal spec, and a check that parsing fails at a given JSON path.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/common/types.h"
#include "tsm/json/spec_error.h"
#include "tsm/spec/problem_spec.h"

namespace tsm::spec_test {

inline constexpr const char* kFig4Path = "problems/yu2005_fig4.json";

/// problems/yu2005_fig4.json (tests run from the project root).
inline nlohmann::json Fig4() {
  std::ifstream in(kFig4Path);
  EXPECT_TRUE(in.good()) << "cannot open " << kFig4Path << " (run from the project root)";
  return nlohmann::json::parse(in);
}

/// Only the required fields: defaults fill in everything else.
inline nlohmann::json Minimal() {
  return nlohmann::json::parse(R"({
    "name": "minimal",
    "plant": {"model": "hong2002_two_link"},
    "reference": {"type": "setpoint", "q": [0.5, -0.5]},
    "initial_state": {"q": [0.0, 0.0]},
    "controller": {"law": "continuous_tsm", "k1": 16, "k2": 16, "rho": 0.2,
                   "beta": 0.5, "gamma": 1.5},
    "specs": {"q_error": 0.001, "qdot_error": 0.01}
  })");
}

inline Vec V2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

inline std::vector<double> Values(const nlohmann::json& j) { return j.get<std::vector<double>>(); }

/// Parsing `json` throws SpecError at `path` whose message contains every
/// one of `fragments` and names the file.
inline ::testing::AssertionResult RejectsAt(const nlohmann::json& json, const std::string& path,
                                            std::initializer_list<const char*> fragments) {
  const std::string file = "spec_under_test.json";
  try {
    ParseProblemSpec(json, file);
  } catch (const SpecError& e) {
    const std::string what = e.what();
    if (e.file() != file)
      return ::testing::AssertionFailure() << "file " << e.file() << ": " << what;
    if (e.json_path() != path) {
      return ::testing::AssertionFailure()
             << "path " << e.json_path() << ", expected " << path << ": " << what;
    }
    if (what.find(file + ": " + (path.empty() ? "/" : path) + ": ") != 0) {
      return ::testing::AssertionFailure() << "message does not start with file and path: " << what;
    }
    for (const char* f : fragments) {
      if (what.find(f) == std::string::npos) {
        return ::testing::AssertionFailure() << "message lacks \"" << f << "\": " << what;
      }
    }
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw something other than SpecError: " << e.what();
  }
  return ::testing::AssertionFailure() << "accepted";
}

}  // namespace tsm::spec_test
