#pragma once
// Running a robustness study into its output folder: resume from the
// checkpoint, run the shard's remaining samples on all threads and append
// each as it finishes. The records, as the checkpoint holds them, are what
// the report (report/robust_report.h) is built from.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tsm/io/robust_checkpoint.h"
#include "tsm/study/robust_study.h"

namespace tsm {

struct StudyRunOptions {
  int threads = 1;
  Shard shard;
  /// When it becomes true the run stops after the samples in flight
  /// (running again resumes).
  const std::atomic<bool>* stop = nullptr;
  /// Stop after this many new samples (0: no limit); for tests of resume.
  std::uint64_t max_new_samples = 0;
  /// Called under a lock after each finished sample: (finished, to run).
  std::function<void(std::uint64_t, std::uint64_t)> progress;
};

struct StudyRunResult {
  std::uint64_t resumed = 0;  ///< samples already in the checkpoint
  std::uint64_t ran = 0;      ///< samples run now
  /// Checkpoint lines dropped and run again (CheckpointWriter::rejected).
  std::vector<RejectedLine> rejected;
  bool complete = false;      ///< every sample of the shard is in the checkpoint
  CheckpointContent content;  ///< when complete: the header and every record, by index
};

/// The checkpoint file of an output folder.
std::string CheckpointPath(const std::string& dir);

/// Sample `index` of `study` run now, as its checkpoint line reads back (a
/// pure function of the study's seed and the index).
SampleRecord ComputeSampleRecord(const RobustStudy& study, std::uint64_t index);

/// Runs (or resumes) `study` in `dir` (which must exist). Throws SpecError
/// when the folder holds another study, OutputError when it cannot write.
StudyRunResult RunRobustStudy(const RobustStudy& study, const std::string& dir,
                              const StudyRunOptions& options);

}  // namespace tsm
