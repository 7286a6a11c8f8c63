// The problem-spec loader, every section: the JSON text as `tsm-tune` reads
// a spec file, the sections parsed at load time, then the tuning and the
// robustness sections resolved as `tsm-tune SPEC.json` and `robust` do.
// Property: every number of each resolved (echoed) section is finite.
#include "fuzz_support.h"
#include "tsm/spec/robustness_spec.h"
#include "tsm/spec/tuning_spec.h"

namespace {

// In problems/ as far as relative URDF paths go ("../robots/panda.urdf"):
// the harness runs from the project root (tools/fuzz.sh, CTest).
constexpr const char* kFile = "problems/fuzz.json";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tsm;
  using fuzz::ReadOrReject;
  using fuzz::RequireFinite;
  std::optional<ProblemSpec> spec;
  ReadOrReject(
      [&] { spec = ParseProblemSpec(ParseJsonText(fuzz::Text(data, size), kFile), kFile); });
  if (!spec) return 0;
  RequireFinite(spec->resolved, "the resolved spec");
  // The tuning setup computes the torque-level d̄ over the tube around q_d:
  // 2001 instants × (2n + 3) inversions of M0, about 1 s for 7 joints under
  // the sanitizers (design work, not reading). Along q_d alone it is 2n + 3
  // times cheaper and takes the same code path.
  ProblemSpec narrow = *spec;
  if (narrow.disturbance.region_radius.size() > 0) narrow.disturbance.region_radius.setZero();
  ReadOrReject([&] { RequireFinite(MakeTuningSetup(narrow, 1).resolved, "the resolved tuning"); });
  ReadOrReject(
      [&] { RequireFinite(MakeRobustnessSetup(*spec).resolved, "the resolved robustness"); });
  return 0;
}
