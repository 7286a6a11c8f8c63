#pragma once
// Gains by law: their names and JSON form, and reading a gains file
// (`tsm-tune SPEC.json` writes one; `simulate/analyze/robust --gains` read
// it back into a problem spec, `export` into a controller's format).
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

/// A gains file's content and where it came from (its path, or what stands
/// for one in messages).
struct GainsDocument {
  nlohmann::json json;
  std::string source;
};
/// Reads a gains file; throws SpecError for a missing, empty or malformed file.
GainsDocument LoadGainsDocument(const std::string& path);

/// A gains file's gains and where they come from.
struct StoredGains {
  std::string spec;     ///< "spec": the name of the spec they were tuned for ("" when absent)
  std::string version;  ///< "version": the tsm-tune that wrote the file ("" when absent)
  Gains gains;
};

/// Reads the gains file `path`: its law (any registered law; a file without
/// "law" holds continuous_tsm) and every gain of GainNames(law), each
/// range-checked, with `dof` values each; dof = 0 takes the joint count from
/// the file (the length of its first gain). `dof_origin` says in messages
/// where `dof` comes from ("the spec x.json has 2 joints"). Throws SpecError
/// naming the gains file and the JSON path when it is missing, malformed, out
/// of range or for another joint count.
StoredGains ReadGainsFile(const std::string& path, int dof = 0, const std::string& dof_origin = "");
/// The same for a gains file's content.
StoredGains ReadGains(const GainsDocument& doc, int dof = 0, const std::string& dof_origin = "");

/// Replaces the spec's controller by the gains of a gains file (any
/// registered law; a file without "law" holds continuous_tsm). Throws
/// SpecError naming the gains file and the JSON path when it is malformed or
/// for another joint count.
void ApplyGainsFile(const std::string& path, ProblemSpec& spec);
/// The same for a gains file's content.
void ApplyGains(const GainsDocument& doc, ProblemSpec& spec);

}  // namespace tsm
