#pragma once
// `tsm-tune pick`: one point of a Pareto front (front.json of `tsm-tune
// SPEC.json --pareto`) as an ordinary gains file. The front is read back
// typed where the choice needs it (objectives, knee) and validated: a point
// whose law and gains do not read as a gains file is refused.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tsm {

struct FrontFilePoint {
  std::vector<double> objectives;  ///< in the order of FrontFileRecord::objectives
  nlohmann::json json;             ///< the point as front.json holds it
};

/// front.json, read back.
struct FrontFileRecord {
  std::string path;
  std::vector<std::string> objectives;  ///< objective names, in order
  std::vector<FrontFilePoint> points;
  std::size_t knee = 0;
  nlohmann::json spec, law, seed, version;
};

/// Reads DIR/front.json. Throws SpecError naming the file and field when it
/// is missing, malformed or not a front of tsm-tune.
FrontFileRecord ReadFrontFile(const std::string& dir);

/// Which point: exactly one of the three.
struct PickRule {
  bool knee = false;
  std::optional<std::size_t> index;
  /// Among the points with objective NAME <= VALUE for every pair, the best
  /// in the first objective.
  std::vector<std::pair<std::string, double>> max;
};

/// A picked point as a gains file: the spec, law and gains, the point's
/// verification, objectives and bounds, and where it came from.
struct PickedGains {
  std::size_t index = 0;
  nlohmann::json gains_file;
};

/// Throws InvalidArgument("pick") unless exactly one choice is given.
void RequireOneChoice(bool knee, bool index, bool max);

/// Throws InvalidArgument (field "--knee", "--index" or "--max") when the
/// rule is not exactly one choice, names an unknown objective or no point
/// meets it; SpecError when the point does not read as a gains file.
PickedGains Pick(const FrontFileRecord& front, const PickRule& rule);

/// "NAME=VALUE" arguments as --max limits on `front`'s objectives; throws
/// InvalidArgument("--max") for a malformed one or an unknown name.
std::vector<std::pair<std::string, double>> ParseLimits(const std::vector<std::string>& args,
                                                        const std::vector<std::string>& names);

}  // namespace tsm
