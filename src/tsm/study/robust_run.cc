#include "tsm/study/robust_run.h"

#include <algorithm>
#include <filesystem>

#include "tsm/common/thread_pool.h"
#include "tsm/json/json_text.h"

namespace tsm {

std::string CheckpointPath(const std::string& dir) {
  return (std::filesystem::path(dir) / "samples.jsonl").string();
}

SampleRecord ComputeSampleRecord(const RobustStudy& study, std::uint64_t index) {
  return MakeSampleRecord(RunSample(study.variants, study.setup.sampling, study.declared_bound,
                                    study.setup.seed, index, study.setup.trace_bins));
}

StudyRunResult RunRobustStudy(const RobustStudy& study, const std::string& dir,
                              const StudyRunOptions& options) {
  const nlohmann::json header = CheckpointHeader(ToJson(study.config), options.shard);
  const auto owns = [&](std::uint64_t i) {
    return i < study.setup.samples && options.shard.Owns(i);
  };
  CheckpointWriter writer(CheckpointPath(dir), header, owns);
  std::vector<std::uint64_t> todo;
  StudyRunResult result;
  result.rejected = writer.rejected();
  for (std::uint64_t i = 0; i < study.setup.samples; ++i) {
    if (!options.shard.Owns(i)) continue;
    if (writer.done().count(i)) {
      ++result.resumed;
    } else {
      todo.push_back(i);
    }
  }
  const bool limited = options.max_new_samples > 0 && options.max_new_samples < todo.size();
  if (limited) todo.resize(options.max_new_samples);
  // Each record holds what its checkpoint line reads back as, so the report
  // of this run equals that of a resumed one.
  const std::function<SampleRecord(std::uint64_t)> work = [&](std::uint64_t index) {
    return ComputeSampleRecord(study, index);
  };
  CheckpointContent& content = result.content;
  content.records = std::move(writer.resumed());
  const std::function<void(std::uint64_t, SampleRecord &&)> sink = [&](std::uint64_t,
                                                                       SampleRecord&& record) {
    writer.Append(record.line);
    content.records.push_back(std::move(record));
    ++result.ran;
    if (options.progress) options.progress(result.ran, todo.size());
  };
  ThreadPool pool(options.threads);
  ForEachIndex(pool, todo, work, sink, options.stop);
  result.complete = !limited && result.ran == todo.size();
  if (result.complete) {
    std::sort(content.records.begin(), content.records.end(),
              [](const SampleRecord& a, const SampleRecord& b) { return a.index < b.index; });
    content.header = nlohmann::json::parse(JsonText(header));  // as the file holds it
  } else {
    content.records.clear();
  }
  return result;
}

}  // namespace tsm
