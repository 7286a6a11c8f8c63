#include "tsm/study/robust_merge.h"

#include <map>

#include "tsm/spec/spec_error.h"
#include "tsm/study/robust_run.h"

namespace tsm {

CheckpointContent MergeCheckpoints(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw SpecError("merge", "", "expected at least one shard folder");
  CheckpointContent merged;
  std::map<std::uint64_t, SampleRecord> by_index;
  std::string shards;
  for (const std::string& dir : dirs) {
    const std::string path = CheckpointPath(dir);
    CheckpointContent c = ReadCheckpoint(path);
    if (merged.header.is_null()) {
      merged.header = CheckpointHeader(c.header.at("config"), Shard{});
    } else if (c.header.at("config") != merged.header.at("config")) {
      throw SpecError(path, "line 1",
                      "a shard of another study than " + CheckpointPath(dirs.front()) +
                          " (their configurations differ)");
    }
    shards += (shards.empty() ? "" : ", ") + c.header.value("shard", "?");
    for (SampleRecord& r : c.records) {
      const auto found = by_index.find(r.index);
      if (found == by_index.end()) {
        by_index.emplace(r.index, std::move(r));
      } else if (found->second.line != r.line) {
        throw SpecError(path, "",
                        "sample " + std::to_string(r.index) +
                            " differs from the same sample in another folder");
      }
    }
  }
  const std::uint64_t samples =
      merged.header.at("config").at("robustness").at("samples").get<std::uint64_t>();
  std::uint64_t missing = 0;
  std::string examples;
  for (std::uint64_t i = 0; i < samples; ++i) {
    if (by_index.count(i)) continue;
    if (++missing <= 5) examples += (examples.empty() ? "" : ", ") + std::to_string(i);
  }
  if (missing > 0) {
    throw SpecError(CheckpointPath(dirs.front()), "",
                    std::to_string(missing) + " of " + std::to_string(samples) +
                        " samples are in none of the folders (e.g. " + examples +
                        "); shards found: " + shards + ". Is a shard missing or unfinished?");
  }
  for (auto& [index, r] : by_index) merged.records.push_back(std::move(r));
  return merged;
}

}  // namespace tsm
