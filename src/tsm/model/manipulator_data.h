#pragma once
// Per-run workspace of a Manipulator (the Pinocchio/Crocoddyl model/data
// split): everything a dynamics call may overwrite. The model stays
// immutable and shared; each simulation, controller or thread owns its own
// data, created by Manipulator::CreateData(). A model with solver objects or
// caches of its own (a KDL solver, say) derives from this struct.
#include <Eigen/Cholesky>

#include "tsm/common/types.h"

namespace tsm {

struct ManipulatorData {
  explicit ManipulatorData(int dof) : m(dof, dof), llt(dof) {}
  virtual ~ManipulatorData() = default;

  Mat m;                ///< M(q) of the last generic forward-dynamics call
  Eigen::LLT<Mat> llt;  ///< its Cholesky factor (sized once: no allocation per call)
};

}  // namespace tsm
