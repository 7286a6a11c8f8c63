// tsm-tune pick DIR (--knee | --index I | --max NAME=VALUE...) -o GAINS.json
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "option_values.h"
#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/json_node.h"
#include "tsm/spec/json_text.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/spec_error.h"

namespace tsm::cli {
std::vector<std::pair<std::string, double>> ParseLimits(const std::vector<std::string>& args,
                                                        const nlohmann::json& names) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& a : args) {
    const size_t eq = a.find('=');
    const std::string name = a.substr(0, eq);
    char* end = nullptr;
    const double value = eq == std::string::npos ? 0.0 : std::strtod(a.c_str() + eq + 1, &end);
    if (eq == std::string::npos || end == a.c_str() + eq + 1 || *end != '\0' || std::isnan(value) ||
        std::find(names.begin(), names.end(), name) == names.end()) {
      throw InvalidArgument("--max", "\"" + a + "\": expected NAME=VALUE with NAME one of " +
                                         names.dump() + " and VALUE a number");
    }
    out.emplace_back(name, value);
  }
  return out;
}

namespace {

struct PickOptions {
  std::string dir, output;
  bool knee = false;
  std::optional<std::size_t> index;
  std::vector<std::string> max;
};

// The point the options choose: the knee, point I, or among the points
// within every --max limit the one best in the first objective.
std::size_t Choose(const PickOptions& o, const JsonNode& front) {
  const JsonNode points = front.At("points");
  const std::size_t n = points.ArraySize();
  if (n == 0) points.Expected("at least one point");
  if (o.knee) return static_cast<std::size_t>(front.At("knee").Integer(0, n - 1));
  if (o.index) {
    if (*o.index >= n) {
      throw InvalidArgument("--index", "expected a point in [0, " + std::to_string(n - 1) +
                                           "], found " + std::to_string(*o.index));
    }
    return *o.index;
  }
  const auto limits = ParseLimits(o.max, front.value().at("objectives"));
  const std::string first = front.value().at("objectives").at(0).get<std::string>();
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < n; ++i) {
    const nlohmann::json& obj = points.Element(i).value().at("objectives");
    bool within = true;
    for (const auto& [name, value] : limits) within = within && obj.at(name).get<double>() <= value;
    if (within &&
        (!best || obj.at(first).get<double>() <
                      points.Element(*best).value().at("objectives").at(first).get<double>())) {
      best = i;
    }
  }
  if (!best) {
    throw InvalidArgument("--max", "no point of the front is within every limit given");
  }
  return *best;
}

int Run(const PickOptions& o) {
  if (static_cast<int>(o.knee) + static_cast<int>(o.index.has_value()) +
          static_cast<int>(!o.max.empty()) !=
      1) {
    throw InvalidArgument("pick", "give exactly one of --knee, --index I, --max NAME=VALUE");
  }
  CheckWritable(o.output);
  const std::string path = o.dir + "/front.json";
  const nlohmann::json front = ReadJsonFile(path);
  const JsonNode root(front, path, "");
  nlohmann::json gains;
  std::size_t i = 0;
  try {
    i = Choose(o, root);
    const nlohmann::json& p = front.at("points").at(i);
    gains = {{"spec", front.at("spec")},
             {"law", front.at("law")},
             {"gains", p.at("gains")},
             {"verification", p.at("verification")},
             {"objectives", p.at("objectives")},
             {"picked", {{"front", path}, {"index", i}, {"knee", p.at("knee")}}},
             {"seed", front.at("seed")},
             {"version", front.at("version")}};
    if (p.contains("bounds")) gains["bounds"] = p.at("bounds");
  } catch (const nlohmann::json::exception& e) {
    throw SpecError(path, "", std::string("not a front.json of tsm-tune --pareto: ") + e.what());
  }
  // What is written must read back as a gains file (a point's law and gains
  // are checked here, not copied blindly).
  ReadGains(GainsDocument{gains, path + ", point " + std::to_string(i)});
  WriteFileAtomically(o.output, JsonText(gains, 2) + "\n");
  std::cout << "point " << i << " of " << path << " written to " << o.output << "\n";
  return kExitOk;
}

}  // namespace

Runner AddPickCommand(CLI::App& app) {
  auto opt = std::make_shared<PickOptions>();
  CLI::App* cmd =
      app.add_subcommand("pick", "Write one point of a Pareto front as an ordinary gains file");
  cmd->add_option("dir", opt->dir, "Folder of tsm-tune SPEC.json --pareto (holds front.json)")
      ->required();
  cmd->add_flag("--knee", opt->knee, "The knee of the front");
  cmd->add_option("--index", opt->index, "Point I of front.json");
  cmd->add_option("--max", opt->max,
                  "NAME=VALUE: among the points with objective NAME <= VALUE (repeatable), the "
                  "best in the first objective");
  cmd->add_option("-o,--output", opt->output, "Gains file to write")->required();
  return [cmd, opt]() {
    if (!*cmd) return -1;
    return Run(*opt);
  };
}

}  // namespace tsm::cli
