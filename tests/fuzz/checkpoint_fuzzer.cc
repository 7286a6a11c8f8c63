// The robustness checkpoint reader (DIR/samples.jsonl): its text read as the
// report and `merge` read it, and resumed as `robust` resumes it (the
// CheckpointWriter on a copy in a temporary folder). Each input runs twice:
// as given (torn, reordered, duplicated or edited lines fail or keep their
// checksums) and with every complete record line's checksum recomputed, so
// that mutations reach the record parser instead of stopping at the CRC.
// Property: a checkpoint read has its records sorted by unique index, each
// with the header's variant count, and its summary and report build; after
// a resume the file reads back with exactly the records the writer kept.

#include <filesystem>
#include <fstream>

#include "fuzz_support.h"
#include "tsm/io/robust_checkpoint.h"
#include "tsm/report/robust_report.h"
#include "tsm/report/robust_summary_report.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/robustness_spec.h"
#include "tsm/study/robust_merge.h"
#include "tsm/study/robust_run.h"
#include "tsm/study/robust_study.h"
#include "tsm/study/robust_summary.h"

namespace {

using namespace tsm;
namespace fs = std::filesystem;

// `text` with the checksum of every complete line after the first that is a
// JSON object recomputed (a torn last line stays as it is).
std::string Rechecksummed(const std::string& text) {
  const std::vector<std::string> lines = fuzz::Lines(text);
  const bool torn = !text.empty() && text.back() != '\n';
  std::string out;
  for (size_t i = 0; i < lines.size(); ++i) {
    nlohmann::json j = nlohmann::json::parse(lines[i], nullptr, /*allow_exceptions=*/false);
    const bool last = i + 1 == lines.size();
    const bool record = i > 0 && !(last && torn) && j.is_object();
    if (record) j.erase("checksum");
    out += record ? ChecksummedLine(j) : lines[i];
    if (!(last && torn)) out += '\n';
  }
  return out;
}

void RequireRecords(const CheckpointContent& c) {
  const size_t variants = c.header.at("config").at("variants").size();
  for (size_t i = 0; i < c.records.size(); ++i) {
    fuzz::Require(i == 0 || c.records[i - 1].index < c.records[i].index,
                  "records not sorted by unique index");
    fuzz::Require(c.records[i].variants.size() == variants, "a record with another variant count");
  }
}

void Write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) fuzz::Violated("cannot write " + path);
}

// The report of a checkpoint read, as robust and merge write it, but for the
// figures (gnuplot).
void Report(const CheckpointContent& c, const std::string& dir) {
  RequireRecords(c);
  const RobustSummary summary = SummarizeCheckpoint(c, Shard{});
  ToJson(summary).dump();
  FormatRobustSummary(summary);
  RobustReportHtml(summary, dir, {});
}

// `merge` needs the study the shards ran: a small one of the paper's Fig. 4
// task (a 0.05 s horizon: recomputing a rejected record stays cheap).
const RobustStudy& MergeStudy() {
  static const RobustStudy study = [] {
    nlohmann::json j = ReadJsonFile("problems/yu2005_fig4.json");
    j["simulation"]["horizon"] = 0.05;
    j["robustness"] = {{"samples", 4}, {"implementations", {1000}}, {"trace_bins", 4}};
    const ProblemSpec spec = ParseProblemSpec(j, "fuzz_merge_study.json");
    return MakeRobustStudy({ControllerChoice{"spec", spec}}, MakeRobustnessSetup(spec));
  }();
  return study;
}

void Check(const std::string& text, int threads) {
  const std::string dir = fuzz::ScratchDir().string();
  const std::string path = CheckpointPath(dir);
  fuzz::ReadOrReject([&] { Report(ParseCheckpoint(text, path, threads), dir); });
  Write(path, text);
  fuzz::ReadOrReject([&] {  // tsm-tune merge DIR --spec ... --verify 1
    Report(MergeCheckpoints(MergeStudy(), {dir}, {1, threads}).content, dir);
  });
  // Resume with the header the file holds (another header is refused before
  // any line is read).
  const std::vector<std::string> lines = fuzz::Lines(text);
  const nlohmann::json header = nlohmann::json::parse(lines.empty() ? "" : lines.front(), nullptr,
                                                      /*allow_exceptions=*/false);
  if (header.is_discarded()) return;
  std::set<std::uint64_t> done;
  const auto any = [](std::uint64_t) { return true; };
  const bool resumed =
      fuzz::ReadOrReject([&] { done = CheckpointWriter(path, header, any).done(); });
  if (!resumed) return;
  std::set<std::uint64_t> read;
  fuzz::Require(fuzz::ReadOrReject([&] {
                  for (const SampleRecord& r : ReadCheckpoint(path).records) read.insert(r.index);
                }),
                "a resumed checkpoint does not read back");
  fuzz::Require(read == done, "a resumed checkpoint reads back other records than were kept");
}

}  // namespace

// The study is built once before the inputs run: its certificate takes
// longer under the sanitizers than libFuzzer's per-input timeout allows.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  MergeStudy();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::Text(data, size);
  Check(text, 1);
  Check(Rechecksummed(text), 2);
  return 0;
}
