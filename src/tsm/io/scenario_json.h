#pragma once
// A scenario (robust/scenario.h) as JSON: the "scenario" object of a
// falsifier's worst.json, read back by `simulate --scenario`. Numbers are
// written in shortest round-trip form, so a scenario read back is bit for
// bit the one written. Fields: README, "Falsification".
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/robust/realisation.h"

namespace tsm {

/// Seeds are kept below 2^53, exact as JSON numbers anywhere.
inline constexpr std::uint64_t kMaxScenarioSeed = (std::uint64_t{1} << 53) - 1;

nlohmann::json ToJson(const Realisation& s);

/// The "scenario" object of the document in `path` for a spec of `dof`
/// joints. Throws SpecError naming the file, the JSON path and what was
/// expected.
Realisation ReadScenarioFile(const std::string& path, int dof);
/// The same for a parsed document; `source` names it in messages.
Realisation ScenarioFromJson(const nlohmann::json& doc, const std::string& source, int dof);

}  // namespace tsm
