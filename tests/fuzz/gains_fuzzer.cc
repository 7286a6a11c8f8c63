// The gains-file reader: a gains file's JSON as `--gains` and `export` read
// it, with its own joint count (export) and applied to a 2-joint spec
// (analyze, simulate, robust, rates), then exported in every format.
// Property: the gains read are finite, one per joint, and the spec they are
// applied to resolves to finite numbers.
#include "fuzz_support.h"
#include "tsm/common/types.h"
#include "tsm/report/gains_export.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/tuning_spec.h"

namespace {

constexpr const char* kFile = "fuzz.gains.json";

void RequireGains(const tsm::Gains& g, int dof) {
  using tsm::fuzz::Require;
  Require(dof >= 1 && dof <= tsm::kMaxDof, "a joint count outside 1 to kMaxDof");
  for (const std::string& name : tsm::GainNames(g.law)) {
    const tsm::Vec& v = g.Get(name);
    Require(v.size() == dof, "gain " + name + " has another joint count");
    Require(v.allFinite(), "gain " + name + " is not finite");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tsm;
  using fuzz::ReadOrReject;
  std::optional<GainsDocument> doc;
  ReadOrReject([&] { doc = GainsDocument{ParseJsonText(fuzz::Text(data, size), kFile), kFile}; });
  if (!doc) return 0;
  ReadOrReject([&] {
    const StoredGains stored = ReadGains(*doc);
    RequireGains(stored.gains, static_cast<int>(stored.gains.beta.size()));
  });
  ReadOrReject([&] {
    ProblemSpec spec = fuzz::Fig4Spec();
    ApplyGains(*doc, spec);
    const std::optional<Gains> applied = SpecGains(spec);
    fuzz::Require(applied.has_value(), "the spec lacks a gain of its law after ApplyGains");
    RequireGains(*applied, spec.dof);
    fuzz::RequireFinite(spec.resolved, "the spec with the gains applied");
  });
  for (const char* format : {"yaml", "json", "cpp"}) {
    ReadOrReject([&] { ExportGains(*doc, format, nullptr, ""); });
  }
  return 0;
}
