// The option values the commands parse themselves. The input's first line
// names the option, the other lines are its values:
//   shard   robust --shard K/N (each line)
//   tuning  tsm-tune SPEC.json --tuning KEY=VALUE... on the Fig. 4 spec,
//           whose tuning section is then resolved
//   max     pick --max NAME=VALUE... against the objectives of a front
//   robust  robust --samples N --seed S --engine E... (the first two lines
//           as unsigned integers) on the Fig. 4 spec's robustness section
// Property: a value read is in its documented range and finite.
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "commands/option_values.h"
#include "fuzz_support.h"
#include "tsm/io/robust_checkpoint.h"
#include "tsm/spec/robustness_spec.h"
#include "tsm/spec/tuning_spec.h"
#include "tsm/study/pareto_pick.h"

namespace {

using namespace tsm;

void Shards(const std::vector<std::string>& values) {
  for (const std::string& v : values) {
    fuzz::ReadOrReject([&] {
      const Shard s = ParseShard(v);
      fuzz::Require(s.k >= 1 && s.k <= s.n, "a shard outside 1 <= K <= N");
      const Shard again = ParseShard(s.ToString());
      fuzz::Require(again.k == s.k && again.n == s.n, "a shard that does not read back");
    });
  }
}

void Tuning(const std::vector<std::string>& values) {
  ProblemSpec spec = fuzz::Fig4Spec();
  for (const std::string& v : values) {
    if (!fuzz::ReadOrReject([&] { cli::OverrideTuning(spec, v); })) return;
  }
  fuzz::ReadOrReject(
      [&] { fuzz::RequireFinite(MakeTuningSetup(spec, 1).resolved, "the overridden tuning"); });
}

void Limits(const std::vector<std::string>& values) {
  const std::vector<std::string> names = {"peak_torque", "rms_torque", "min_sample_rate"};
  fuzz::ReadOrReject([&] {
    for (const auto& [name, value] : ParseLimits(values, names)) {
      fuzz::Require(!std::isnan(value), "a NaN limit for " + name);
    }
  });
}

// A decimal unsigned integer as CLI11 reads it into std::uint64_t, or nothing.
std::optional<std::uint64_t> Unsigned(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return {};
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno != 0) return {};
  return v;
}

void Robust(const std::vector<std::string>& values) {
  RobustnessOverrides o;
  if (values.size() > 0) o.samples = Unsigned(values[0]);
  if (values.size() > 1) o.seed = Unsigned(values[1]);
  for (size_t i = 2; i < values.size(); ++i) o.engines.push_back(values[i]);
  fuzz::ReadOrReject([&] {
    RobustnessSetup setup = MakeRobustnessSetup(fuzz::Fig4Spec());
    ApplyOverrides(o, setup);
    fuzz::Require(setup.samples >= 1 && setup.samples <= kMaxSamples, "samples out of range");
    fuzz::Require(setup.seed <= kMaxSeed, "a seed out of range");
    fuzz::RequireFinite(setup.resolved, "the overridden robustness section");
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> lines = fuzz::Lines(fuzz::Text(data, size));
  if (lines.empty()) return 0;
  const std::string option = lines.front();
  lines.erase(lines.begin());
  if (option == "shard") Shards(lines);
  if (option == "tuning") Tuning(lines);
  if (option == "max") Limits(lines);
  if (option == "robust") Robust(lines);
  return 0;
}
