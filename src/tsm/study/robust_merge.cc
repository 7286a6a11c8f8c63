#include "tsm/study/robust_merge.h"

#include <algorithm>
#include <functional>
#include <map>

#include "tsm/common/error.h"
#include "tsm/common/random.h"
#include "tsm/common/thread_pool.h"
#include "tsm/json/json_text.h"
#include "tsm/json/spec_error.h"
#include "tsm/study/robust_run.h"

namespace tsm {
namespace {

// The random stream of the verification choice: no sample uses it.
constexpr std::uint64_t kVerifyStream = ~std::uint64_t{0};

struct Found {
  SampleRecord record;
  std::string path;
};

std::string WhereIs(const SampleRecord& r) {
  return "line " + std::to_string(r.source_line) + " (sample " + std::to_string(r.index) + ")";
}

/// The samples of `indices` recomputed on `threads` threads, by index.
std::map<std::uint64_t, SampleRecord> Recompute(const RobustStudy& study,
                                                const std::vector<std::uint64_t>& indices,
                                                int threads) {
  std::map<std::uint64_t, SampleRecord> out;
  const std::function<SampleRecord(std::uint64_t)> work = [&](std::uint64_t i) {
    return ComputeSampleRecord(study, i);
  };
  const std::function<void(std::uint64_t, SampleRecord &&)> sink =
      [&](std::uint64_t i, SampleRecord&& r) { out.emplace(i, std::move(r)); };
  ThreadPool pool(threads);
  ForEachIndex(pool, indices, work, sink);
  return out;
}

/// `count` of `candidates` chosen without replacement by (seed, kVerifyStream), sorted.
std::vector<std::uint64_t> Choose(std::vector<std::uint64_t> candidates, std::uint64_t count,
                                  std::uint64_t seed) {
  Rng rng(seed, kVerifyStream);
  count = std::min<std::uint64_t>(count, candidates.size());
  for (std::uint64_t j = 0; j < count; ++j) {
    std::swap(candidates[j], candidates[j + rng.NextU64() % (candidates.size() - j)]);
  }
  candidates.resize(count);
  std::sort(candidates.begin(), candidates.end());
  return candidates;
}

/// The record's JSON without its checksum, for saying where two differ.
nlohmann::json Content(const std::string& line) {
  nlohmann::json j = nlohmann::json::parse(line);
  j.erase("checksum");
  return j;
}

/// The header's "K/N".
Shard ShardOf(const nlohmann::json& header, const std::string& path) {
  const nlohmann::json shard = header.value("shard", nlohmann::json());
  try {
    if (shard.is_string()) return ParseShard(shard.get<std::string>());
  } catch (const InvalidArgument&) {
  }
  throw SpecError(path, "line 1: /shard",
                  "expected \"K/N\" with 1 <= K <= N, found " + shard.dump());
}

/// Reads every folder into `by_index`, checking the header against `config`.
void ReadShards(const RobustStudy& study, const std::vector<std::string>& dirs,
                const nlohmann::json& config, int threads, std::map<std::uint64_t, Found>& by_index,
                MergeResult& result) {
  for (const std::string& dir : dirs) {
    const std::string path = CheckpointPath(dir);
    CheckpointContent c = ReadCheckpoint(path, threads);
    const std::string diff = FirstDifference(c.header.at("config"), config);
    if (!diff.empty()) {
      throw SpecError(path, "line 1",
                      "a shard of another study than the one merge was given (" + diff +
                          "); give merge the spec and study options the robust runs had");
    }
    const Shard shard = ShardOf(c.header, path);
    result.shards.push_back(shard.ToString());
    for (RejectedLine& r : c.rejected) result.rejected.push_back(std::move(r));
    for (SampleRecord& r : c.records) {
      if (r.index >= study.setup.samples || !shard.Owns(r.index)) {
        result.rejected.push_back({path + ": " + WhereIs(r) + ": not a sample of shard " +
                                       shard.ToString() + " of this study",
                                   r.index});
        continue;
      }
      const auto found = by_index.find(r.index);
      if (found == by_index.end()) {
        by_index.emplace(r.index, Found{std::move(r), path});
      } else if (found->second.record.line != r.line) {
        throw SpecError(path, WhereIs(r),
                        "differs from the same sample in " + found->second.path + " (" +
                            FirstDifference(Content(r.line), Content(found->second.record.line)) +
                            ")");
      }
    }
  }
}

/// The samples of the study in no folder; throws when the rejected lines do
/// not explain them. Every record's index is below the study's samples, so
/// the missing ones are counted before they are searched for.
std::vector<std::uint64_t> Missing(const RobustStudy& study, const std::vector<std::string>& dirs,
                                   const std::map<std::uint64_t, Found>& by_index,
                                   const MergeResult& result) {
  const std::uint64_t samples = study.setup.samples, count = samples - by_index.size();
  const auto first_missing = [&](std::uint64_t limit) {
    std::vector<std::uint64_t> found;
    for (std::uint64_t i = 0; i < samples && found.size() < limit; ++i) {
      if (!by_index.count(i)) found.push_back(i);
    }
    return found;
  };
  if (count <= result.rejected.size()) return first_missing(count);
  std::string examples;
  for (std::uint64_t i : first_missing(5))
    examples += (examples.empty() ? "" : ", ") + std::to_string(i);
  std::string shards;
  for (const std::string& s : result.shards) shards += (shards.empty() ? "" : ", ") + s;
  throw SpecError(CheckpointPath(dirs.front()), "",
                  std::to_string(count) + " of " + std::to_string(samples) +
                      " samples are in none of the folders (e.g. " + examples +
                      "); shards found: " + shards + ". Is a shard missing or unfinished?");
}

/// Recomputes `verified` samples and throws at the first that differs from its record.
void Verify(const RobustStudy& study, const std::vector<std::uint64_t>& verified, int threads,
            const std::map<std::uint64_t, Found>& by_index) {
  for (const auto& [index, again] : Recompute(study, verified, threads)) {
    const Found& f = by_index.at(index);
    if (again.line == f.record.line) continue;
    throw SpecError(f.path, WhereIs(f.record),
                    "differs from its recomputation (" +
                        FirstDifference(Content(f.record.line), Content(again.line)) +
                        "): the record was altered or written by another build; run this "
                        "shard's robust command again into a new folder");
  }
}

}  // namespace

MergeResult MergeCheckpoints(const RobustStudy& study, const std::vector<std::string>& dirs,
                             const MergeOptions& options) {
  if (dirs.empty()) throw SpecError("merge", "", "expected at least one shard folder");
  // As a checkpoint file holds it (one run's report is built from that).
  const nlohmann::json config = nlohmann::json::parse(JsonText(ToJson(study.config)));
  MergeResult result;
  std::map<std::uint64_t, Found> by_index;
  ReadShards(study, dirs, config, options.threads, by_index, result);
  const std::vector<std::uint64_t> missing = Missing(study, dirs, by_index, result);
  std::vector<std::uint64_t> read;
  for (const auto& [index, f] : by_index) read.push_back(index);
  result.verify_seed = study.setup.seed;
  result.verified = Choose(read, options.verify, result.verify_seed);
  Verify(study, result.verified, options.threads, by_index);
  for (auto& [index, r] : Recompute(study, missing, options.threads)) {
    by_index.emplace(index, Found{std::move(r), ""});
  }
  result.recomputed = missing;
  result.content.header = CheckpointHeader(config, Shard{});
  for (auto& [index, f] : by_index) result.content.records.push_back(std::move(f.record));
  return result;
}

}  // namespace tsm
