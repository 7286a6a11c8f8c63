#pragma once
// The one list of reaching laws (one line per law in law_registry.cc).
#include <string>
#include <vector>

#include "tsm/control/law_descriptor.h"

namespace tsm {

/// Every registered law, in registry order.
const std::vector<LawDescriptor>& Laws();
/// The law called `name`, or null.
const LawDescriptor* FindLaw(const std::string& name);
/// Law names in registry order.
std::vector<std::string> LawNames();
/// Every parameter name of any registered law, first occurrence first (laws
/// may share a parameter, e.g. k of (43) and (44), with the same range).
std::vector<std::string> LawParameterNames();
/// The first registered declaration of parameter `name`, or null.
const LawParameter* FindLawParameter(const std::string& name);

}  // namespace tsm
