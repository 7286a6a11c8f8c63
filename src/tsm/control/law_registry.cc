#include "tsm/control/law_registry.h"

#include <algorithm>

#include "tsm/control/reaching_laws/boundary_layer.h"
#include "tsm/control/reaching_laws/continuous.h"
#include "tsm/control/reaching_laws/discontinuous.h"
#include "tsm/control/reaching_laws/double_power.h"

namespace tsm {

const std::vector<LawDescriptor>& Laws() {
  static const std::vector<LawDescriptor> laws = {
      DiscontinuousReaching::Descriptor(),
      BoundaryLayerReaching::Descriptor(),
      ContinuousReaching::Descriptor(),
      DoublePowerReaching::Descriptor(),
  };
  return laws;
}

const LawDescriptor* FindLaw(const std::string& name) {
  for (const LawDescriptor& law : Laws()) {
    if (law.name == name) return &law;
  }
  return nullptr;
}

std::vector<std::string> LawNames() {
  std::vector<std::string> names;
  for (const LawDescriptor& law : Laws()) names.push_back(law.name);
  return names;
}

std::vector<std::string> LawParameterNames() {
  std::vector<std::string> names;
  for (const LawDescriptor& law : Laws()) {
    for (const LawParameter& p : law.parameters) {
      if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
    }
  }
  return names;
}

const LawParameter* FindLawParameter(const std::string& name) {
  for (const LawDescriptor& law : Laws()) {
    if (const LawParameter* p = law.Find(name)) return p;
  }
  return nullptr;
}

}  // namespace tsm
