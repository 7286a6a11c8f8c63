#pragma once
// How long a run of an arm's sampled law takes to enter a certified set
// (docs/sampled_certificate.md, "The entry time"): the states every
// admissible run from one initial error can reach are followed sample by
// sample, per joint, as a union of boxes re-gridded on their own hull (a
// tube around the transient), with each sample's w̄ taken from where the
// joints' tubes are at that sample. Near the ultimate set the tube moves onto
// a fixed grid; when every joint's next set lies inside its current one
// under the w̄ that set itself needs, that set E is invariant and the run is
// in it from then on: E and the sample it is reached at are the result. A set
// entered on a coarser grid than S's is followed onto finer grids while it
// shrinks (each such set is invariant too), and the tightest is kept.
#include <memory>
#include <string>
#include <vector>

#include "tsm/common/thread_pool.h"
#include "tsm/design/arm_certificate.h"

namespace tsm {

struct JointEntry {
  /// sup |q̃|, |q̃̇| and |s| over E, between samples too (as for S).
  double q_error = 0.0, qdot_error = 0.0, s = 0.0;
  double w_bar = 0.0;  ///< the w̄ E holds with [rad/s²]
  int cells = 0;       ///< cells of E
};

struct ArmEntry {
  /// Empty when the entry is certified; else why not.
  std::string reason;
  double time = 0.0;  ///< [s] from t = 0: every run is in E from this sample on
  int samples = 0;    ///< samples followed
  std::vector<JointEntry> joints;

  bool entered() const { return reason.empty(); }
};

struct EntryOptions {
  /// Boxes per axis of a tube while its hull is far from the set, and near it.
  int coarse_cells = 32, fine_cells = 96;
  double max_time = 0.0;       ///< [s]: not entered by then, no entry time (0: 10 s)
  ThreadPool* pool = nullptr;  ///< the joints' tubes in parallel; null: one after another
};

/// The entry of the runs from the initial error (e0, ė0) per joint into an
/// invariant set of `certificate` (the certificate of `in`, certified). An
/// estimated q̇'s error and a delayed input's age are followed along the
/// transient (the estimate starts from the measured q̇; the delay's first
/// samples apply no torque).
ArmEntry CertifyEntry(const ArmCertificateInput& in, const ArmCertificate& certificate,
                      const Vec& e0, const Vec& edot0, const EntryOptions& options = {});

}  // namespace tsm
