#include "fuzz_support.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "support/temp_dir.h"

namespace tsm::fuzz {
namespace {

// The JSON pointer of the first non-finite number in `j`, or nothing.
std::optional<std::string> FirstNonFinite(const nlohmann::json& j, const std::string& at) {
  if (j.is_number_float()) {
    if (std::isfinite(j.get<double>())) return std::nullopt;
    return at.empty() ? "/" : at;
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (auto found = FirstNonFinite(it.value(), at + "/" + it.key())) return found;
    }
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) {
      if (auto found = FirstNonFinite(j[i], at + "/" + std::to_string(i))) return found;
    }
  }
  return std::nullopt;
}

// The paper's Fig. 4 task (problems/yu2005_fig4.json), so that the harness
// does not depend on the working directory.
constexpr const char* kFig4 = R"({
  "name": "yu2005_fig4",
  "plant": {"model": "hong2002_two_link", "m1": 18.8, "m2": 13.2, "g": 9.8},
  "reference": {"type": "sinusoid", "amplitude": [0.6, 1.0], "omega": [1.5, 2.0]},
  "initial_state": {"q": [3.0, 3.0], "qdot": [0.0, 0.0]},
  "disturbance": {"level": "acceleration", "bound": [3.0, 3.0],
                  "signals": [{"type": "sinusoid", "amplitude": [3.0, 3.0], "omega": [1.0, 1.0]}]},
  "controller": {"law": "continuous_tsm", "k1": [16, 16], "k2": [16, 16],
                 "rho": [0.2, 0.2], "beta": [0.5, 0.5], "gamma": [1.48, 1.48]},
  "specs": {"q_error": [0.001, 0.001], "qdot_error": [0.01, 0.01]},
  "simulation": {"horizon": 6.0}
})";

}  // namespace

void Violated(const std::string& what) {
  std::fprintf(stderr, "tsm fuzz: property violated: %s\n", what.c_str());
  std::abort();
}

bool AllFinite(const nlohmann::json& j) { return !FirstNonFinite(j, ""); }

void RequireFinite(const nlohmann::json& j, const std::string& what) {
  if (const auto at = FirstNonFinite(j, "")) Violated(what + ": a non-finite number at " + *at);
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

const ProblemSpec& Fig4Spec() {
  static const ProblemSpec spec = ParseProblemSpec(nlohmann::json::parse(kFig4), "fig4.json");
  return spec;
}

const std::filesystem::path& ScratchDir() {
  static const test::TempDir dir;
  return dir.path();
}

}  // namespace tsm::fuzz
