#pragma once
// The input URDF with identified inertials: each chain body's <inertial>
// (its joint's child link) replaced by the identified one, written at the
// centre of mass with the link's axes (rpy 0); the <inertial> of every link
// lumped into a body (fixed links on the path, side branches) removed, as
// the identified body already holds it. Everything else is kept byte for
// byte: the elements are found in the text, not re-printed.
#include <string>

#include "tsm/model/rigid_body_chain.h"
#include "tsm/model/urdf_chain.h"

namespace tsm {

/// Throws InvalidArgument naming the link when its element is not found.
std::string IdentifiedUrdf(const std::string& xml, const UrdfChain& chain,
                           const RigidBodyChain& identified);

}  // namespace tsm
