#include "tsm/study/pareto_pick.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "tsm/common/error.h"
#include "tsm/json/json_node.h"
#include "tsm/json/spec_error.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/problem_spec.h"

namespace tsm {
namespace {

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::size_t Within(const FrontFileRecord& front, const PickRule& rule) {
  std::vector<std::pair<std::size_t, double>> limits;  // objective index, limit
  for (const auto& [name, value] : rule.max) {
    const auto it = std::find(front.objectives.begin(), front.objectives.end(), name);
    if (it == front.objectives.end()) {
      throw InvalidArgument("--max", "\"" + name + "\" is not an objective of " + front.path +
                                         " (" + Join(front.objectives) + ")");
    }
    limits.emplace_back(static_cast<std::size_t>(it - front.objectives.begin()), value);
  }
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < front.points.size(); ++i) {
    const std::vector<double>& v = front.points[i].objectives;
    const bool within = std::all_of(limits.begin(), limits.end(),
                                    [&v](const auto& l) { return v[l.first] <= l.second; });
    if (within && (!best || v[0] < front.points[*best].objectives[0])) best = i;
  }
  if (!best) throw InvalidArgument("--max", "no point of the front is within every limit given");
  return *best;
}

}  // namespace

FrontFileRecord ReadFrontFile(const std::string& dir) {
  FrontFileRecord f;
  f.path = dir + "/front.json";
  const nlohmann::json doc = ReadJsonFile(f.path);
  const JsonNode root(doc, f.path, "");
  if (!doc.is_object()) root.Expected("a front.json of tsm-tune --pareto (an object)");
  const JsonNode names = root.At("objectives");
  for (std::size_t k = 0; k < names.ArraySize(); ++k)
    f.objectives.push_back(names.Element(k).String());
  if (f.objectives.empty()) names.Expected("at least one objective");
  const JsonNode points = root.At("points");
  const std::size_t n = points.ArraySize();
  if (n == 0) points.Expected("at least one point");
  for (std::size_t i = 0; i < n; ++i) {
    const JsonNode p = points.Element(i);
    FrontFilePoint point{{}, p.value()};
    const JsonNode objectives = p.At("objectives");
    for (const std::string& name : f.objectives)
      point.objectives.push_back(objectives.At(name).Number());
    p.At("gains");
    p.At("verification");
    f.points.push_back(std::move(point));
  }
  f.knee = static_cast<std::size_t>(root.At("knee").Integer(0, static_cast<long long>(n) - 1));
  f.spec = root.At("spec").value();
  f.law = root.At("law").value();
  f.seed = root.At("seed").value();
  f.version = root.At("version").value();
  return f;
}

std::vector<std::pair<std::string, double>> ParseLimits(const std::vector<std::string>& args,
                                                        const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& a : args) {
    const size_t eq = a.find('=');
    const std::string name = a.substr(0, eq);
    char* end = nullptr;
    const double value = eq == std::string::npos ? 0.0 : std::strtod(a.c_str() + eq + 1, &end);
    if (eq == std::string::npos || end == a.c_str() + eq + 1 || *end != '\0' || std::isnan(value) ||
        std::find(names.begin(), names.end(), name) == names.end()) {
      throw InvalidArgument("--max", "\"" + a + "\": expected NAME=VALUE with NAME one of " +
                                         Join(names) + " and VALUE a number");
    }
    out.emplace_back(name, value);
  }
  return out;
}

void RequireOneChoice(bool knee, bool index, bool max) {
  if (static_cast<int>(knee) + static_cast<int>(index) + static_cast<int>(max) != 1)
    throw InvalidArgument("pick", "give exactly one of --knee, --index I, --max NAME=VALUE");
}

PickedGains Pick(const FrontFileRecord& front, const PickRule& rule) {
  RequireOneChoice(rule.knee, rule.index.has_value(), !rule.max.empty());
  PickedGains out;
  const std::size_t n = front.points.size();
  if (rule.knee) {
    out.index = front.knee;
  } else if (rule.index) {
    if (*rule.index >= n) {
      throw InvalidArgument("--index", "expected a point in [0, " + std::to_string(n - 1) +
                                           "], found " + std::to_string(*rule.index));
    }
    out.index = *rule.index;
  } else {
    out.index = Within(front, rule);
  }
  const nlohmann::json& p = front.points[out.index].json;
  try {
    out.gains_file = {
        {"spec", front.spec},
        {"law", front.law},
        {"gains", p.at("gains")},
        {"verification", p.at("verification")},
        {"objectives", p.at("objectives")},
        {"picked", {{"front", front.path}, {"index", out.index}, {"knee", p.at("knee")}}},
        {"seed", front.seed},
        {"version", front.version}};
    if (p.contains("bounds")) out.gains_file["bounds"] = p.at("bounds");
  } catch (const nlohmann::json::exception& e) {
    throw SpecError(front.path, "/points/" + std::to_string(out.index),
                    std::string("not a point of tsm-tune --pareto: ") + e.what());
  }
  // What is written must read back as a gains file (a point's law and gains
  // are checked here, not copied blindly).
  ReadGains(GainsDocument{out.gains_file, front.path + ", point " + std::to_string(out.index)});
  return out;
}

}  // namespace tsm
