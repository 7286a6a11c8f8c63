#pragma once
// `tsm-tune merge DIR... -o OUT`: the checkpoints of shard folders of one
// study combined into the checkpoint one run would have written. A sample is
// a pure function of (seed, index), so merge trusts no record it can check
// cheaply: a line that is no record is recomputed, and a seeded random
// choice of records is recomputed and must be equal.
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "tsm/io/robust_checkpoint.h"
#include "tsm/study/robust_study.h"

namespace tsm {

/// Records merge recomputes at random unless told otherwise (`--verify`).
constexpr std::uint64_t kDefaultVerifiedRecords = 8;

struct MergeOptions {
  std::uint64_t verify = kDefaultVerifiedRecords;  ///< records recomputed at random
  int threads = 1;                                 ///< for the recomputations
};

struct MergeResult {
  CheckpointContent content;              ///< header (shard 1/1) and every record, by index
  std::vector<std::string> shards;        ///< "K/N" of each folder, in order
  std::vector<RejectedLine> rejected;     ///< lines that were no record
  std::vector<std::uint64_t> recomputed;  ///< samples recomputed in their place
  std::vector<std::uint64_t> verified;    ///< samples recomputed at random, all equal
  std::uint64_t verify_seed = 0;          ///< the seed of that choice (the study's)
};

/// Reads DIR/samples.jsonl of every folder. Throws SpecError when a folder
/// holds no checkpoint or another study than `study`, when two hold
/// different results for one sample, when a record differs from its
/// recomputation, or when more samples are missing than lines were rejected
/// (naming how many and some indices: a shard is missing or unfinished).
MergeResult MergeCheckpoints(const RobustStudy& study, const std::vector<std::string>& dirs,
                             const MergeOptions& options = {});

}  // namespace tsm
