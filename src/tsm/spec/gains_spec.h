#pragma once
// Gains by law: their names and JSON form, and reading a gains file
// (`tsm-tune SPEC.json` writes one; `simulate/analyze/robust --gains` read
// it back into a problem spec).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tsm/spec/problem_spec.h"
#include "tsm/tune/parameterization.h"

namespace tsm {

/// The law's parameters in its descriptor's order, then β, γ (eq. 13).
std::vector<std::string> GainNames(const std::string& law);

/// {name: per-joint values} for GainNames(g.law).
nlohmann::json GainsJson(const Gains& g);

/// Replaces the spec's controller by the gains of a gains file (any
/// registered law; a file without "law" holds continuous_tsm). Throws
/// SpecError naming the gains file and the JSON path when it is malformed or
/// for another joint count.
void ApplyGainsFile(const std::string& path, ProblemSpec& spec);

}  // namespace tsm
