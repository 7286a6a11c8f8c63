#pragma once
// The one list of plant models a spec's "model" field names (one row per
// model in model_registry.cc), like the law registry (control/law_registry.h):
// a new model is its Manipulator, its parse function and its row.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tsm/json/json_node.h"
#include "tsm/model/manipulator.h"

namespace tsm {

struct ModelEntry {
  std::string name;               ///< the value of "model"
  std::vector<std::string> keys;  ///< the model's own fields, besides "model" and "friction"
  /// A URDF arm MuJoCo can compile: the plant accepts "mujoco" options.
  bool mujoco = false;
  /// Builds the rigid model from its section (keys already checked) and
  /// echoes every field it read, defaults included.
  std::function<std::shared_ptr<const Manipulator>(const JsonNode&, nlohmann::json& echo)> parse;
};

/// Every registered model, in registry order.
const std::vector<ModelEntry>& Models();
/// The model called `name`, or null.
const ModelEntry* FindModel(const std::string& name);
/// Model names in registry order.
std::vector<std::string> ModelNames();

}  // namespace tsm
