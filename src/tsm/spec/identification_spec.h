#pragma once
// Identification specs (`tsm-tune identify ID.json`): the URDF model to
// identify, the logs to identify from and validate on, what to estimate and
// how to filter. Same conventions as problem specs: unknown keys rejected,
// JSON-path messages, file names relative to the spec's folder (README,
// "Identification spec").
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tsm/identify/identification.h"
#include "tsm/identify/joint_log.h"
#include "tsm/model/manipulator.h"
#include "tsm/model/urdf_manipulator.h"

namespace tsm {

/// One log file and how to read it.
struct LogSpec {
  std::string file;  ///< resolved path
  LogFormat format;
};

/// The zero-phase low-pass applied to q, q̇ and τ before differentiation.
struct FilterSpec {
  double cutoff_hz = 20.0;  ///< [Hz]
  int order = 4;
};

/// Which statistic of the validation residual the disturbance bound takes, and its margin.
struct BoundRule {
  std::string statistic = "max";  ///< "max", "p999" or "p99" of |τ_measured − τ_model|
  double margin = 1.2;            ///< factor on it
};

struct IdentificationSpec {
  std::string file;  ///< the spec's own path
  std::string name;
  std::shared_ptr<const Manipulator> model;  ///< the URDF model as the spec gives it
  const UrdfManipulator* urdf = nullptr;     ///< its rigid part
  Friction friction;                         ///< the model's friction (zero if none)
  std::vector<LogSpec> identify, validate;
  IdentificationOptions options;
  FilterSpec filter;
  BoundRule bound;
  nlohmann::json resolved;  ///< the spec with defaults filled in
  std::vector<std::string> warnings;
};

IdentificationSpec LoadIdentificationSpec(const std::string& path);
IdentificationSpec ParseIdentificationSpec(const nlohmann::json& json, const std::string& file);

}  // namespace tsm
