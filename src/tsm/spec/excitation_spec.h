#pragma once
// Excitation specs (`tsm-tune excite EXC.json`): the URDF model whose
// identification the trajectory is for, the Fourier series' period and
// harmonics, the velocity and acceleration limits, what the identification
// will estimate and the search budget. Same conventions as problem specs:
// unknown keys rejected, JSON-path messages, file names relative to the
// spec's folder.
//
//   {"name": "...", "description": "...",
//    "model": {"model": "urdf", "file": ..., "base_link": ..., "tip_link": ...},
//    "period": 10, "harmonics": 5, "rate_hz": 1000, "design_points": max(100, 8 L),
//    "velocity_limit": [...], "acceleration_limit": [...], "position_margin": 0.05,
//    "q0": [...] or "optimise",
//    "estimate": {"rotor_inertia": false, "friction": "viscous_coulomb"},
//    "evaluations": 3000, "seed": 1}
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tsm/identify/excitation.h"
#include "tsm/model/manipulator.h"
#include "tsm/model/urdf_manipulator.h"

namespace tsm {

/// A parsed excitation spec, ready for DesignExcitation.
struct ExcitationSpec {
  std::string file;  ///< the spec's own path
  std::string name;
  std::shared_ptr<const Manipulator> model;  ///< the URDF model as the spec gives it
  const UrdfManipulator* urdf = nullptr;     ///< its rigid part
  /// The URDF's position limits (±inf for unlimited joints), the spec's
  /// velocity and acceleration limits and position margin.
  ExcitationLimits limits;
  /// Period, harmonics, design points, q0 (empty: "optimise"), the regressor's
  /// columns, evaluations and seed; no stop flag or progress callback.
  ExcitationOptions options;
  double rate_hz = 1000.0;  ///< sample rate of excitation.csv [Hz]
  nlohmann::json resolved;  ///< the spec with defaults filled in
  std::vector<std::string> warnings;
};

/// Largest seed a spec or --seed may give (JSON integers are exact up to 2^53).
inline constexpr std::uint64_t kMaxExcitationSeed = std::uint64_t{1} << 53;

/// Reads and parses the spec at `path`; throws SpecError naming the JSON path.
ExcitationSpec LoadExcitationSpec(const std::string& path);
/// Parses `json` (`file` names it in messages and anchors relative paths).
ExcitationSpec ParseExcitationSpec(const nlohmann::json& json, const std::string& file);
/// Replaces the spec's seed (the command line's --seed); throws
/// InvalidArgument("seed", …) above kMaxExcitationSeed.
void SetExcitationSeed(ExcitationSpec& spec, std::uint64_t seed);

}  // namespace tsm
