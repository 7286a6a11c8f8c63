#include "tsm/model/rigid_body_dynamics.h"

namespace tsm {

template void Rnea<double>(const RigidBodyChain&, const VecS<double>&, const VecS<double>&,
                           const VecS<double>&, RigidBodyWorkspace<double>&, VecS<double>&);
template void Crba<double>(const RigidBodyChain&, const VecS<double>&, RigidBodyWorkspace<double>&,
                           MatS<double>&);
template void Aba<double>(const RigidBodyChain&, const VecS<double>&, const VecS<double>&,
                          const VecS<double>&, RigidBodyWorkspace<double>&, VecS<double>&);
namespace rbd {
template void ForceToParent<double>(const Mat3<double>&, const Vec3<double>&, Vec3<double>&,
                                    Vec3<double>&);
}  // namespace rbd

}  // namespace tsm
