#pragma once
// `tsm-tune merge DIR... -o OUT`: the checkpoints of shard folders of one
// study combined into the checkpoint one run would have written.
#include <string>
#include <vector>

#include "tsm/io/robust_checkpoint.h"

namespace tsm {

/// Reads DIR/samples.jsonl of every folder. Throws SpecError when a folder
/// holds no checkpoint, when two hold different studies, when two hold
/// different results for one sample, or when samples are missing (naming
/// how many and some indices).
CheckpointContent MergeCheckpoints(const std::vector<std::string>& dirs);

}  // namespace tsm
