// A Monte-Carlo robustness study run into folders (tsm/study/robust_run.h
// and the checkpoint, summary, merge and replay around it): the report does
// not depend on the thread count, on interruptions and resumes, or on
// sharding and merging; a replayed sample equals its checkpoint record; a
// folder of another study (or of an edited problem) is refused; variants are
// laws × implementations; bad robustness sections fail at their JSON path;
// success counts match the records; on the paper's Fig. 4 gains the
// analytic guarantee |s| <= Δ of eq. (33) holds on every sample, and at
// 1 kHz the certified bound of the sampled law does (a continuous variant has
// none; an implementation the certificate does not cover says why).
#include "tsm/study/robust_study.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/temp_dir.h"
#include "tsm/common/error.h"
#include "tsm/io/robust_checkpoint.h"
#include "tsm/json/spec_error.h"
#include "tsm/report/gnuplot.h"
#include "tsm/report/replay_figures.h"
#include "tsm/report/replay_summary.h"
#include "tsm/report/robust_report.h"
#include "tsm/report/robust_summary_report.h"
#include "tsm/robust/statistics.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/robustness_spec.h"
#include "tsm/study/robust_merge.h"
#include "tsm/study/robust_replay.h"
#include "tsm/study/robust_run.h"

namespace tsm {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteFile(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

/// The newline-terminated lines of a file.
std::vector<std::string> Lines(const fs::path& path) {
  std::vector<std::string> lines;
  std::istringstream in(ReadFile(path));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

using tsm::test::TempDir;

/// problems/yu2005_fig4.json with the horizon `horizon` and `robustness`.
nlohmann::json Fig4(double horizon, const nlohmann::json& robustness) {
  std::ifstream in("problems/yu2005_fig4.json");
  EXPECT_TRUE(in.good()) << "cannot open problems/yu2005_fig4.json (run from the project root)";
  nlohmann::json j = nlohmann::json::parse(in);
  j["simulation"]["horizon"] = horizon;
  j["robustness"] = robustness;
  return j;
}

/// A small, fast study: 0.5 s, sampled at 1 kHz, every family, a box of
/// initial states and measurement noise, so that every part of a sample varies.
nlohmann::json SmallRobustness(int samples = 24, int seed = 11) {
  return {{"samples", samples},
          {"seed", seed},
          {"link_scale_percent", 15},
          {"implementations", {1000}},
          {"initial_state", {{"q", {0.05, 0.05}}, {"qdot", {0.1, 0.1}}}},
          {"measurement_noise", {{"q", {0.0, 1e-5}}}},
          {"trace_bins", 16},
          {"worst", 3}};
}

RobustStudy MakeStudy(const nlohmann::json& spec_json) {
  const ProblemSpec spec = ParseProblemSpec(spec_json, "robust_study_test.json");
  const RobustnessSetup setup = MakeRobustnessSetup(spec);
  return MakeRobustStudy({ControllerChoice{"spec", spec}}, setup);
}

/// A run and, when it completes, its report (as `tsm-tune robust` writes it).
struct RunOutcome {
  std::uint64_t resumed = 0, ran = 0;
  bool complete = false;
  nlohmann::json summary;
  std::vector<RejectedLine> rejected;
};

RunOutcome RunStudy(const RobustStudy& study, const std::string& dir, int threads = 1,
                    std::uint64_t max_new = 0, Shard shard = {}) {
  StudyRunOptions o;
  o.threads = threads;
  o.max_new_samples = max_new;
  o.shard = shard;
  const StudyRunResult r = RunRobustStudy(study, dir, o);
  RunOutcome out{r.resumed, r.ran, r.complete, nullptr, r.rejected};
  if (r.complete) out.summary = ToJson(WriteRobustReport(dir, r.content, shard));
  return out;
}

std::string SummaryOf(const std::string& dir) { return ReadFile(fs::path(dir) / "summary.json"); }

class RobustStudyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    study_ = new RobustStudy(MakeStudy(Fig4(0.5, SmallRobustness())));
    reference_ = new TempDir;
    reference_dir_ = new std::string(reference_->Sub("one_run"));
    const RunOutcome r = RunStudy(*study_, *reference_dir_, 1);
    ASSERT_TRUE(r.complete);
    ASSERT_EQ(r.ran, 24u);
  }
  static void TearDownTestSuite() {
    delete reference_dir_;
    delete reference_;
    delete study_;
  }
  static const RobustStudy& study() { return *study_; }
  /// The folder of one uninterrupted single-thread run of study().
  static const std::string& reference_dir() { return *reference_dir_; }

 private:
  static RobustStudy* study_;
  static TempDir* reference_;
  static std::string* reference_dir_;
};

RobustStudy* RobustStudyTest::study_ = nullptr;
TempDir* RobustStudyTest::reference_ = nullptr;
std::string* RobustStudyTest::reference_dir_ = nullptr;

TEST_F(RobustStudyTest, OneRunWritesCheckpointSummaryAndReport) {
  const fs::path dir = reference_dir();
  const std::vector<std::string> lines = Lines(dir / "samples.jsonl");
  ASSERT_EQ(lines.size(), 25u);  // header + one line per sample
  const nlohmann::json header = nlohmann::json::parse(lines[0]);
  EXPECT_EQ(header["checkpoint"], "tsm-robust/2");
  EXPECT_EQ(header["shard"], "1/1");
  EXPECT_EQ(header["config"], ToJson(study().config));
  const nlohmann::json summary = nlohmann::json::parse(SummaryOf(dir.string()));
  EXPECT_EQ(summary["samples"], 24);
  EXPECT_EQ(summary["seed"], 11);
  EXPECT_EQ(summary["spec"], "yu2005_fig4");
  EXPECT_FALSE(summary.contains("shard"));
  ASSERT_EQ(summary["variants"].size(), 1u);
  EXPECT_EQ(summary["variants"][0]["label"], "spec / 1000 Hz");
  EXPECT_EQ(summary["variants"][0]["worst"].size(), 3u);
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  if (GnuplotAvailable()) {
    EXPECT_TRUE(fs::exists(dir / "envelopes_1.svg"));
    EXPECT_TRUE(fs::exists(dir / "ecdf.svg"));
  }
}

TEST_F(RobustStudyTest, ThreadCountDoesNotChangeTheReport) {
  const TempDir tmp;
  const std::string summary = SummaryOf(reference_dir());
  const std::string html = ReadFile(fs::path(reference_dir()) / "report.html");
  for (int threads : {2, 4}) {
    const std::string dir = tmp.Sub("threads_" + std::to_string(threads));
    const RunOutcome r = RunStudy(study(), dir, threads);
    ASSERT_TRUE(r.complete);
    EXPECT_EQ(SummaryOf(dir), summary) << threads << " threads";
    EXPECT_EQ(ReadFile(fs::path(dir) / "report.html"), html) << threads << " threads";
    // The same lines, perhaps in another (completion) order.
    std::vector<std::string> a = Lines(fs::path(dir) / "samples.jsonl"),
                             b = Lines(fs::path(reference_dir()) / "samples.jsonl");
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << threads << " threads";
  }
}

TEST_F(RobustStudyTest, ResumedRunGivesTheUninterruptedSummary) {
  const TempDir tmp;
  const std::string dir = tmp.Sub("resumed");
  const RunOutcome first = RunStudy(study(), dir, 2, 7);
  EXPECT_FALSE(first.complete);
  EXPECT_EQ(first.ran, 7u);
  EXPECT_EQ(first.resumed, 0u);
  EXPECT_FALSE(fs::exists(fs::path(dir) / "summary.json")) << "an incomplete run writes no report";
  EXPECT_EQ(Lines(CheckpointPath(dir)).size(), 8u);
  const RunOutcome second = RunStudy(study(), dir, 2, 5);
  EXPECT_FALSE(second.complete);
  EXPECT_EQ(second.resumed, 7u);
  const RunOutcome last = RunStudy(study(), dir, 3);
  EXPECT_TRUE(last.complete);
  EXPECT_EQ(last.resumed, 12u);
  EXPECT_EQ(last.ran, 12u);
  EXPECT_EQ(SummaryOf(dir), SummaryOf(reference_dir()));
  EXPECT_EQ(last.summary, nlohmann::json::parse(SummaryOf(reference_dir())));
  // Nothing left to run: a rerun rebuilds the same report.
  const RunOutcome again = RunStudy(study(), dir, 1);
  EXPECT_TRUE(again.complete);
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.resumed, 24u);
  EXPECT_EQ(SummaryOf(dir), SummaryOf(reference_dir()));
}

TEST_F(RobustStudyTest, TornLastLineIsDroppedOnResume) {
  const TempDir tmp;
  const std::string dir = tmp.Sub("torn");
  ASSERT_FALSE(RunStudy(study(), dir, 1, 5).complete);
  // A kill -9 in the middle of an append: half of the next record, no newline.
  const std::vector<std::string> reference = Lines(CheckpointPath(reference_dir()));
  const std::string torn = reference[6].substr(0, reference[6].size() / 2);
  {
    std::ofstream out(CheckpointPath(dir), std::ios::binary | std::ios::app);
    out << torn;
  }
  const CheckpointContent read = ReadCheckpoint(CheckpointPath(dir));
  EXPECT_EQ(read.records.size(), 5u) << "the torn line is not a record";
  const RunOutcome r = RunStudy(study(), dir, 2);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.resumed, 5u);
  EXPECT_EQ(r.ran, 19u);
  EXPECT_EQ(SummaryOf(dir), SummaryOf(reference_dir()));
  const std::string text = ReadFile(CheckpointPath(dir));
  EXPECT_EQ(text.find(torn + "{"), std::string::npos) << "torn line left in the checkpoint";
  EXPECT_EQ(Lines(CheckpointPath(dir)).size(), 25u);
}

/// The reference run's checkpoint lines, edited by `edit`, in a new folder of `tmp`.
std::string EditedCopy(const TempDir& tmp, const std::string& name, const std::string& reference,
                       const std::function<void(std::vector<std::string>&)>& edit) {
  std::vector<std::string> lines = Lines(CheckpointPath(reference));
  edit(lines);
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  const std::string dir = tmp.Sub(name);
  WriteFile(CheckpointPath(dir), text);
  return dir;
}

TEST_F(RobustStudyTest, AnEditedRecordFailsItsChecksumAndIsRunAgain) {
  const TempDir tmp;
  const std::string dir = EditedCopy(tmp, "edited", reference_dir(), [](auto& lines) {
    const size_t at = lines[5].find("\"status\":\"ok\"");
    ASSERT_NE(at, std::string::npos) << lines[5];
    lines[5].replace(at, 13, "\"status\":\"diverged\"");
  });
  const RunOutcome r = RunStudy(study(), dir, 2);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.ran, 1u);
  EXPECT_EQ(r.resumed, 23u);
  ASSERT_EQ(r.rejected.size(), 1u);
  EXPECT_NE(r.rejected[0].message.find("line 6 (sample 4): checksum mismatch"), std::string::npos)
      << r.rejected[0].message;
  EXPECT_EQ(r.rejected[0].index, 4u);
  EXPECT_EQ(SummaryOf(dir), SummaryOf(reference_dir()));
  EXPECT_EQ(ReadFile(CheckpointPath(dir)).find("diverged"), std::string::npos);
  // Merge does not trust it either: it names the line and sample, and recomputes the sample.
  const std::string shard = EditedCopy(tmp, "edited_again", reference_dir(), [](auto& lines) {
    lines[3].replace(lines[3].find("\"status\":\"ok\""), 13, "\"status\":\"diverged\"");
  });
  const MergeResult merged = MergeCheckpoints(study(), {shard});
  ASSERT_EQ(merged.rejected.size(), 1u);
  EXPECT_NE(merged.rejected[0].message.find("line 4 (sample 2): checksum mismatch"),
            std::string::npos)
      << merged.rejected[0].message;
  EXPECT_EQ(merged.recomputed, std::vector<std::uint64_t>{2});
  EXPECT_EQ(CheckpointText(merged.content), ReadFile(CheckpointPath(reference_dir())));
}

TEST_F(RobustStudyTest, AGarbageLineIsDroppedAndItsSampleRunAgain) {
  const TempDir tmp;
  const std::string dir =
      EditedCopy(tmp, "garbage", reference_dir(), [](auto& lines) { lines[8] = "}{ not json"; });
  const RunOutcome r = RunStudy(study(), dir, 1);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.ran, 1u);
  ASSERT_EQ(r.rejected.size(), 1u);
  EXPECT_NE(r.rejected[0].message.find("line 9: malformed sample record"), std::string::npos)
      << r.rejected[0].message;
  EXPECT_FALSE(r.rejected[0].index);
  EXPECT_EQ(SummaryOf(dir), SummaryOf(reference_dir()));
  EXPECT_EQ(Lines(CheckpointPath(dir)).size(), 25u);
  // Merge recomputes the sample the line stood for (it names none: the one missing).
  const std::string shard =
      EditedCopy(tmp, "garbage_shard", reference_dir(), [](auto& lines) { lines[8] = "{"; });
  const MergeResult merged = MergeCheckpoints(study(), {shard});
  ASSERT_EQ(merged.rejected.size(), 1u);
  EXPECT_EQ(merged.recomputed, std::vector<std::uint64_t>{7});
  EXPECT_EQ(CheckpointText(merged.content), ReadFile(CheckpointPath(reference_dir())));
}

TEST_F(RobustStudyTest, MissingDuplicatedAndReorderedRecordsResumeToTheSameSummary) {
  const TempDir tmp;
  const std::string dir = EditedCopy(tmp, "shuffled", reference_dir(), [](auto& lines) {
    lines.erase(lines.begin() + 3);                // sample 2 missing
    lines.push_back(lines[4]);                     // a record twice
    std::reverse(lines.begin() + 1, lines.end());  // completion order is any order
  });
  const RunOutcome r = RunStudy(study(), dir, 2);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.ran, 1u);
  EXPECT_EQ(r.resumed, 23u);
  EXPECT_TRUE(r.rejected.empty());
  EXPECT_EQ(SummaryOf(dir), SummaryOf(reference_dir()));
  EXPECT_EQ(Lines(CheckpointPath(dir)).size(), 25u) << "the duplicate is dropped";
}

TEST_F(RobustStudyTest, AnEmptyCheckpointStartsAfreshAndAnOldFormatIsRefused) {
  const TempDir tmp;
  const std::string empty = tmp.Sub("empty");
  WriteFile(CheckpointPath(empty), "");
  const RunOutcome r = RunStudy(study(), empty, 2);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.ran, 24u);
  EXPECT_EQ(SummaryOf(empty), SummaryOf(reference_dir()));
  const std::string old = EditedCopy(tmp, "old", reference_dir(), [](auto& lines) {
    lines[0].replace(lines[0].find("tsm-robust/2"), 12, "tsm-robust/1");
  });
  try {
    RunStudy(study(), old, 1);
    FAIL() << "resumed a checkpoint of the earlier format";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("earlier tsm-tune"), std::string::npos) << e.what();
  }
}

TEST_F(RobustStudyTest, ShardsMergeToTheOneRunReport) {
  const TempDir tmp;
  std::vector<std::string> dirs;
  for (std::uint64_t k = 1; k <= 3; ++k) {
    dirs.push_back(tmp.Sub("shard_" + std::to_string(k)));
    const RunOutcome r = RunStudy(study(), dirs.back(), 2, 0, Shard{k, 3});
    ASSERT_TRUE(r.complete);
    EXPECT_EQ(r.ran, 8u);
    const nlohmann::json s = nlohmann::json::parse(SummaryOf(dirs.back()));
    EXPECT_EQ(s["shard"], std::to_string(k) + "/3");
    EXPECT_EQ(s["samples"], 8);
  }
  const MergeResult result = MergeCheckpoints(study(), dirs);
  const CheckpointContent& merged = result.content;
  EXPECT_TRUE(result.rejected.empty());
  EXPECT_TRUE(result.recomputed.empty());
  EXPECT_EQ(result.shards, (std::vector<std::string>{"1/3", "2/3", "3/3"}));
  ASSERT_EQ(merged.records.size(), 24u);
  for (size_t i = 0; i < merged.records.size(); ++i) EXPECT_EQ(merged.records[i].index, i);
  const std::string out = tmp.Sub("merged");
  WriteFile(CheckpointPath(out), CheckpointText(merged));
  WriteRobustReport(out, merged, Shard{});
  EXPECT_EQ(SummaryOf(out), SummaryOf(reference_dir()));
  EXPECT_EQ(ReadFile(fs::path(out) / "report.html"),
            ReadFile(fs::path(reference_dir()) / "report.html"));
  // A single-thread run appends in index order: the merged checkpoint is the one it wrote.
  EXPECT_EQ(CheckpointText(merged), ReadFile(CheckpointPath(reference_dir())));
  // Merging the merged folder with a shard is still the same study.
  EXPECT_EQ(MergeCheckpoints(study(), {out, dirs[1]}).content.records.size(), 24u);
  // The records recomputed at random: as many as asked, distinct, and the
  // same choice every time (seeded by the study's seed).
  EXPECT_EQ(result.verify_seed, 11u);
  ASSERT_EQ(result.verified.size(), kDefaultVerifiedRecords);
  EXPECT_TRUE(std::is_sorted(result.verified.begin(), result.verified.end()));
  EXPECT_EQ(std::adjacent_find(result.verified.begin(), result.verified.end()),
            result.verified.end());
  EXPECT_LT(result.verified.back(), 24u);
  EXPECT_EQ(MergeCheckpoints(study(), dirs).verified, result.verified);
  EXPECT_EQ(MergeCheckpoints(study(), dirs, {30, 1}).verified.size(), 24u) << "at most all";
  EXPECT_TRUE(MergeCheckpoints(study(), dirs, {0, 1}).verified.empty());
}

TEST_F(RobustStudyTest, MergeRefusesRecordsThatDifferFromTheirRecomputation) {
  // Records with valid checksums that this study does not give (another
  // build's, or edited with the checksum redone): those of another seed.
  const TempDir tmp;
  const RobustStudy other = MakeStudy(Fig4(0.5, SmallRobustness(24, 12)));
  const std::string other_dir = tmp.Sub("other");
  ASSERT_TRUE(RunStudy(other, other_dir, 2).complete);
  const std::string header = Lines(CheckpointPath(reference_dir())).front();
  const std::string forged =
      EditedCopy(tmp, "forged", other_dir, [&](auto& lines) { lines.front() = header; });
  try {
    MergeCheckpoints(study(), {forged}, {3, 1});
    FAIL() << "merged records that differ from their recomputation";
  } catch (const SpecError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("differs from its recomputation"), std::string::npos) << what;
    EXPECT_NE(what.find("(sample "), std::string::npos) << what;
    EXPECT_NE(what.find("forged"), std::string::npos) << what;
  }
  // Without verification nothing notices: that is what it is for.
  EXPECT_EQ(MergeCheckpoints(study(), {forged}, {0, 1}).content.records.size(), 24u);
}

TEST_F(RobustStudyTest, ARecordOfAnotherShardIsDroppedOnResumeAndMerge) {
  const TempDir tmp;
  const std::string a = tmp.Sub("a"), b = tmp.Sub("b");
  ASSERT_TRUE(RunStudy(study(), a, 1, 0, Shard{1, 2}).complete);
  ASSERT_TRUE(RunStudy(study(), b, 1, 0, Shard{2, 2}).complete);
  // Sample 1 belongs to shard 2/2: its (valid) record appended to shard 1/2's folder.
  const std::string one = Lines(CheckpointPath(reference_dir()))[2];
  ASSERT_EQ(nlohmann::json::parse(one)["index"], 1);
  const std::string text = ReadFile(CheckpointPath(a)) + one + "\n";
  const std::string merged_copy = tmp.Sub("a_for_merge");
  WriteFile(CheckpointPath(merged_copy), text);
  const MergeResult merged = MergeCheckpoints(study(), {merged_copy, b});
  ASSERT_EQ(merged.rejected.size(), 1u);
  EXPECT_NE(merged.rejected[0].message.find("(sample 1): not a sample of shard 1/2"),
            std::string::npos)
      << merged.rejected[0].message;
  EXPECT_TRUE(merged.recomputed.empty()) << "shard 2/2 holds sample 1";
  EXPECT_EQ(CheckpointText(merged.content), ReadFile(CheckpointPath(reference_dir())));

  WriteFile(CheckpointPath(a), text);
  const RunOutcome r = RunStudy(study(), a, 1, 0, Shard{1, 2});
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.ran, 0u);
  ASSERT_EQ(r.rejected.size(), 1u);
  EXPECT_NE(r.rejected[0].message.find("(sample 1): not a sample of this study's shard"),
            std::string::npos)
      << r.rejected[0].message;
  EXPECT_EQ(Lines(CheckpointPath(a)).size(), 13u) << "dropped from the file";
}

TEST_F(RobustStudyTest, MergeWithAMissingShardNamesTheMissingSamples) {
  const TempDir tmp;
  const std::string a = tmp.Sub("a"), c = tmp.Sub("c");
  ASSERT_TRUE(RunStudy(study(), a, 1, 0, Shard{1, 3}).complete);
  ASSERT_TRUE(RunStudy(study(), c, 1, 0, Shard{3, 3}).complete);
  try {
    MergeCheckpoints(study(), {a, c});
    FAIL() << "merged without shard 2/3";
  } catch (const SpecError& e) {
    const std::string what = e.what();
    // Shard 2/3 holds the samples i with i mod 3 = 1: 1, 4, 7, ...
    EXPECT_NE(what.find("8 of 24 samples"), std::string::npos) << what;
    EXPECT_NE(what.find("1, 4, 7"), std::string::npos) << what;
    EXPECT_NE(what.find("1/3, 3/3"), std::string::npos) << what;
  }
  // A folder without a checkpoint.
  EXPECT_THROW(MergeCheckpoints(study(), {a, tmp.Sub("empty")}), SpecError);
  EXPECT_THROW(MergeCheckpoints(study(), {}), SpecError);
}

TEST_F(RobustStudyTest, MergeRefusesShardsOfAnotherStudy) {
  const TempDir tmp;
  const std::string a = tmp.Sub("a"), b = tmp.Sub("b");
  ASSERT_TRUE(RunStudy(study(), a, 1, 0, Shard{1, 2}).complete);
  const RobustStudy other = MakeStudy(Fig4(0.5, SmallRobustness(24, 12)));
  ASSERT_TRUE(RunStudy(other, b, 1, 0, Shard{2, 2}).complete);
  try {
    MergeCheckpoints(study(), {a, b});
    FAIL() << "merged shards of two studies";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("another study"), std::string::npos) << e.what();
  }
}

TEST_F(RobustStudyTest, ReplayedSampleEqualsItsCheckpointRecord) {
  const TempDir tmp;
  const std::string dir = tmp.Sub("replay");
  std::map<std::uint64_t, std::string> by_index;
  const std::vector<std::string> lines = Lines(CheckpointPath(reference_dir()));
  for (size_t i = 1; i < lines.size(); ++i) {
    by_index[nlohmann::json::parse(lines[i]).at("index").get<std::uint64_t>()] = lines[i];
  }
  for (std::uint64_t index : {0u, 17u}) {
    const ReplayOutput out = ReplaySample(study(), index, dir, 0.01);
    RenderReplayFigures(study(), index, out);
    EXPECT_EQ(out.result.line, out.record);
    // What `--replay` prints: the sample and its metrics in words, no JSON.
    const std::string text = FormatReplay(study(), index, out);
    EXPECT_EQ(text.rfind("sample " + std::to_string(index) + " (seed 11): disturbance ", 0), 0u)
        << text;
    EXPECT_NE(text.find("spec / 1000 Hz: status ok"), std::string::npos) << text;
    EXPECT_EQ(text.find('{'), std::string::npos) << text;
    ASSERT_EQ(by_index.count(index), 1u);
    EXPECT_EQ(out.record, by_index[index]) << "sample " << index;
    EXPECT_EQ(fs::path(out.folder), fs::path(dir) / ("replay_" + std::to_string(index)));
    const nlohmann::json sample =
        nlohmann::json::parse(ReadFile(fs::path(out.folder) / "sample.json"));
    EXPECT_EQ(sample["index"], index);
    EXPECT_EQ(sample["variants"][0]["label"], "spec / 1000 Hz");
    EXPECT_FALSE(sample["variants"][0].contains("envelope"));
    EXPECT_EQ(sample["variants"][0]["joints"],
              nlohmann::json::parse(out.record)["variants"][0]["joints"]);
    // The trajectory at 10 ms over 0.5 s: a header and ~51 rows.
    const std::vector<std::string> csv = Lines(fs::path(out.folder) / "variant_1.csv");
    EXPECT_GE(csv.size(), 50u);
    EXPECT_LE(csv.size(), 53u);
    if (GnuplotAvailable()) {
      const std::string svg = ReadFile(fs::path(out.folder) / "variant_1.svg");
      EXPECT_NE(svg.find("<svg"), std::string::npos);
    }
  }
}

TEST_F(RobustStudyTest, FolderOfAnotherStudyIsRefusedNamingTheDifference) {
  const TempDir tmp;
  const std::string dir = tmp.Sub("other");
  ASSERT_FALSE(RunStudy(study(), dir, 1, 3).complete);
  const std::string before = ReadFile(CheckpointPath(dir));
  const RobustStudy other = MakeStudy(Fig4(0.5, SmallRobustness(24, 12)));
  try {
    RunStudy(other, dir, 1);
    FAIL() << "resumed another study's folder";
  } catch (const SpecError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("another study"), std::string::npos) << what;
    EXPECT_NE(what.find("/robustness/seed"), std::string::npos) << what;
    EXPECT_NE(what.find("11"), std::string::npos) << what;
    EXPECT_NE(what.find("12"), std::string::npos) << what;
  }
  // Another shard of the same study is another run too.
  try {
    RunStudy(study(), dir, 1, 0, Shard{2, 3});
    FAIL() << "resumed a 1/1 folder as shard 2/3";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("/shard"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadFile(CheckpointPath(dir)), before) << "the refused run changed the checkpoint";
  EXPECT_FALSE(fs::exists(fs::path(dir) / "summary.json"));
}

TEST(RobustStudyVariantsTest, LawsTimesImplementationsOnCommonSamples) {
  nlohmann::json robustness = SmallRobustness(2);
  robustness["implementations"] = {
      "continuous", {{"implementation", "sampled"}, {"sample_rate_hz", 500}}, 1000};
  robustness["laws"] = {"continuous_tsm", "boundary_layer_tsm"};  // the spec's own is not repeated
  nlohmann::json j = Fig4(0.2, robustness);
  j["controller"]["k"] = {20, 20};  // gains of law (44)
  j["controller"]["epsilon"] = {0.05, 0.05};
  const RobustStudy study = MakeStudy(j);
  nlohmann::json twice = j;
  twice["robustness"]["laws"] = {"boundary_layer_tsm", "boundary_layer_tsm"};
  EXPECT_THROW(MakeStudy(twice), SpecError) << "a law listed twice";
  std::vector<std::string> labels;
  for (const Variant& v : study.variants) labels.push_back(v.label());
  EXPECT_EQ(labels, (std::vector<std::string>{
                        "spec / continuous", "spec / 500 Hz", "spec / 1000 Hz",
                        "spec boundary_layer_tsm / continuous", "spec boundary_layer_tsm / 500 Hz",
                        "spec boundary_layer_tsm / 1000 Hz"}));
  ASSERT_EQ(study.config.variants.size(), 6u);
  EXPECT_TRUE(study.config.variants[0].analytic.has_value());   // continuous law: eqs. 33-42
  EXPECT_FALSE(study.config.variants[3].analytic.has_value());  // boundary layer: none
  EXPECT_EQ(study.config.variants[4].law, "boundary_layer_tsm");
  EXPECT_EQ(study.config.robustness["implementations"][1]["sample_rate_hz"], 500.0);
  // One sample runs on every variant: one record with one entry per variant.
  const TempDir tmp;
  const std::string dir = tmp.Sub("variants");
  const RunOutcome r = RunStudy(study, dir, 2);
  ASSERT_TRUE(r.complete);
  for (const SampleRecord& rec : ReadCheckpoint(CheckpointPath(dir)).records) {
    ASSERT_EQ(rec.variants.size(), 6u);
    for (const VariantRecord& v : rec.variants) EXPECT_EQ(v.status, "ok");
  }
  EXPECT_EQ(r.summary["variants"].size(), 6u);
  EXPECT_TRUE(r.summary["variants"][3]["analytic_check"].is_null());
}

TEST(RobustStudySetupTest, BadSectionIsASpecErrorAtItsPath) {
  struct Case {
    const char* key;
    nlohmann::json value;
    const char* path;
  };
  const Case cases[] = {
      {"link_scale_percent", 100, "/robustness/link_scale_percent"},
      {"laws", {"discontinuous_tsm"}, "/robustness/laws/0"},  // Fig. 4 has no gain k
      {"implementations", nlohmann::json::array(), "/robustness/implementations"},
      {"implementations", {0}, "/robustness/implementations/0"},
      {"measurement_noise", {{"q", {2e-3, 1e-3}}}, "/robustness/measurement_noise/q"},
      {"initial_state", {{"q", {0.1, -0.1}}}, "/robustness/initial_state"},
      {"disturbance", {{"families", {"gaussian"}}}, "/robustness/disturbance/families/0"},
      {"disturbance", {{"max_sinusoids", 0}}, "/robustness/disturbance/max_sinusoids"},
      // Each once (a repeated "mujoco" compiled the model again each time: fuzzing).
      {"engines", {"tsm", "tsm"}, "/robustness/engines/1"},
  };
  for (const Case& c : cases) {
    nlohmann::json robustness = SmallRobustness();
    robustness[c.key] = c.value;
    try {
      MakeStudy(Fig4(0.5, robustness));
      ADD_FAILURE() << c.key << " = " << c.value.dump() << " accepted";
    } catch (const SpecError& e) {
      EXPECT_EQ(e.json_path().rfind(c.path, 0), 0u)
          << c.key << " = " << c.value.dump() << ": " << e.what();
    }
  }
}

TEST(RobustStudySetupTest, DisturbanceRangeErrorsNameTheirPath) {
  // Ranges that parse as [min, max] but that SamplingConfig::Validate rejects:
  // the SpecError should point at the member, as it does for
  // /robustness/measurement_noise/q and /robustness/initial_state/q.
  struct Case {
    const char* key;
    nlohmann::json value;
  };
  const Case cases[] = {
      {"band_hz", {0.0, 2.0}},
      {"frequency_hz", {0.0, 2.0}},
      {"amplitude_fraction", {0.0, 1.5}},
  };
  for (const Case& c : cases) {
    nlohmann::json robustness = SmallRobustness();
    robustness["disturbance"] = {{c.key, c.value}};
    const std::string path = std::string("/robustness/disturbance/") + c.key;
    try {
      MakeStudy(Fig4(0.5, robustness));
      ADD_FAILURE() << c.key << " = " << c.value.dump() << " accepted";
    } catch (const SpecError& e) {
      EXPECT_NE(std::string(e.what()).find(c.key), std::string::npos) << e.what();
      EXPECT_EQ(e.json_path(), path)
          << "BUG (src/tsm/robust/sampling.cc SamplingConfig::Validate names the field \"" << c.key
          << "\" without its \"disturbance.\" prefix, so AtNode in "
          << "src/tsm/spec/robustness_spec.cc reports it at /robustness): " << e.what();
    }
  }
}

TEST(RobustStudyEditTest, FolderOfAnEditedProblemIsRefused) {
  // README, "Running": "A folder that holds another study (different spec,
  // gains, seed, samples, shard or version) is refused". Editing the problem
  // itself (plant, reference) changes every sample, so resuming must not mix
  // old and new samples in one report.
  struct Case {
    const char* what;
    const char* pointer;
    nlohmann::json value;
  };
  const Case cases[] = {
      {"plant mass m1", "/plant/m1", 20.0},
      {"reference amplitude", "/reference/amplitude", {0.7, 1.0}},
      {"plant torque limit", "/plant/torque_limit", {500.0, 500.0}},
      {"divergence limit", "/simulation/divergence_limit", 50.0},
      {"high-frequency cutoff of the chattering metrics", "/simulation/hf_cutoff_hz", 20.0},
  };
  for (const Case& c : cases) {
    const TempDir tmp;
    const std::string dir = tmp.Sub("edited");
    ASSERT_FALSE(RunStudy(MakeStudy(Fig4(0.5, SmallRobustness(6))), dir, 1, 2).complete);
    nlohmann::json edited = Fig4(0.5, SmallRobustness(6));
    edited[nlohmann::json::json_pointer(c.pointer)] = c.value;
    const RobustStudy other = MakeStudy(edited);
    EXPECT_THROW(RunStudy(other, dir, 1), SpecError)
        << "BUG (src/tsm/study/robust_study.cc MakeRobustStudy: the study configuration, "
        << "which the checkpoint header compares, omits the " << c.what << " (" << c.pointer
        << "), so a folder of the unedited problem is silently resumed and its report mixes "
        << "samples of two problems)";
  }
}

TEST(RobustStudyCountsTest, SuccessRatesMatchACountOfTheRecords) {
  // 1 s from the reference's own initial state (q_d(0) = 0, q̇_d(0) = A ω =
  // [0.9, 2.0]) with a box around it, and specs between the typical final
  // errors, so that some samples meet them and some do not.
  nlohmann::json robustness = SmallRobustness(30, 3);
  robustness["initial_state"] = {{"q", {0.02, 0.02}}, {"qdot", {0.2, 0.2}}};
  nlohmann::json j = Fig4(1.0, robustness);
  j["initial_state"] = {{"q", {0.0, 0.0}}, {"qdot", {0.9, 2.0}}};
  j["specs"] = {{"q_error", {2e-4, 2e-4}}, {"qdot_error", {0.02, 0.02}}};
  const RobustStudy study = MakeStudy(j);
  const TempDir tmp;
  const std::string dir = tmp.Sub("counts");
  const RunOutcome r = RunStudy(study, dir, 2);
  ASSERT_TRUE(r.complete);
  const nlohmann::json summary = nlohmann::json::parse(SummaryOf(dir));
  EXPECT_EQ(r.summary, summary);
  // Count from the checkpoint lines: a sample meets the specs when its run is
  // "ok" and, without settle_deadline, torque limit or chattering budget, each
  // joint's final-window |q̃| <= q_error and |q̃̇| <= qdot_error.
  std::int64_t n = 0, all = 0;
  std::vector<std::int64_t> joint(2, 0);
  const std::vector<std::string> lines = Lines(CheckpointPath(dir));
  for (size_t i = 1; i < lines.size(); ++i) {
    const nlohmann::json v = nlohmann::json::parse(lines[i])["variants"][0];
    ++n;
    bool every = v["status"] == "ok";
    for (int k = 0; k < 2; ++k) {
      const nlohmann::json& m = v["joints"][k];
      const bool ok = v["status"] == "ok" && m["final_abs_q_error"].get<double>() <= 2e-4 &&
                      m["final_abs_qdot_error"].get<double>() <= 0.02;
      joint[k] += ok;
      every = every && ok;
    }
    all += every;
  }
  ASSERT_EQ(n, 30);
  const nlohmann::json& success = summary["variants"][0]["success"];
  EXPECT_EQ(success["overall"]["successes"], all);
  EXPECT_EQ(success["overall"]["samples"], n);
  EXPECT_DOUBLE_EQ(success["overall"]["rate"].get<double>(),
                   static_cast<double>(all) / static_cast<double>(n));
  const ProportionInterval wilson = WilsonInterval(all, n);
  EXPECT_DOUBLE_EQ(success["overall"]["wilson95"][0].get<double>(), wilson.low);
  EXPECT_DOUBLE_EQ(success["overall"]["wilson95"][1].get<double>(), wilson.high);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(success["joints"][k]["successes"], joint[k]) << "joint " << k;
    EXPECT_EQ(success["joints"][k]["samples"], n);
  }
  // The counts are informative: neither all nor none.
  EXPECT_GT(all, 0) << summary["variants"][0]["percentiles"].dump();
  EXPECT_LT(all, n) << summary["variants"][0]["percentiles"].dump();
  // The status counts add up to the samples.
  std::int64_t statuses = 0;
  for (const auto& [status, count] : summary["variants"][0]["statuses"].items())
    statuses += count.get<std::int64_t>();
  EXPECT_EQ(statuses, n);
}

TEST(RobustStudyAnalyticTest, PaperGainsKeepEverySampleWithinDelta) {
  // Yu et al. (2005), Section 5, Fig. 4: with the plant equal to the nominal
  // model (link_scale 0) the lumped disturbance is the drawn d(t), at most the
  // declared 3 rad/s² = d̄, and the continuous law guarantees |s| <= Δ =
  // 0.2^5 = 0.00032 (eqs. 33, 35) once sliding: no sample may violate it.
  const nlohmann::json robustness = {
      {"samples", 6},
      {"seed", 2005},
      {"link_scale_percent", 0},
      {"disturbance",
       {{"families", {"constant", "sinusoids"}}, {"amplitude_fraction", {0.5, 1.0}}}},
      {"implementations", {"continuous"}}};
  const RobustStudy study = MakeStudy(Fig4(6.0, robustness));
  ASSERT_EQ(study.variants.size(), 1u);
  const std::optional<VariantBounds>& analytic = study.config.variants[0].analytic;
  ASSERT_TRUE(analytic.has_value());
  EXPECT_NEAR(analytic->delta[0], 0.00032, 1e-12);
  EXPECT_NEAR(analytic->delta[1], 0.00032, 1e-12);
  const TempDir tmp;
  const std::string dir = tmp.Sub("analytic");
  const RunOutcome r = RunStudy(study, dir, 2);
  ASSERT_TRUE(r.complete);
  const nlohmann::json& v = r.summary["variants"][0];
  EXPECT_EQ(v["statuses"], (nlohmann::json{{"ok", 6}}));
  const nlohmann::json& check = v["analytic_check"];
  ASSERT_FALSE(check.is_null());
  EXPECT_EQ(check["within_bound"], 6) << check.dump(2);
  EXPECT_EQ(check["violation_count"], 0) << check["violations"].dump(2);
  for (int j = 0; j < 2; ++j) {
    EXPECT_LE(check["tightness"][j]["final_abs_s_over_delta"]["max"].get<double>(), 1.0)
        << check.dump(2);
    // The realized lumped disturbance is the drawn one: within [0.5, 1] × 3.
    EXPECT_LE(v["percentiles"]["max_lumped_disturbance"][j]["max"].get<double>(),
              3.0 * (1.0 + 1e-6));
  }
}

}  // namespace
}  // namespace tsm

namespace tsm {
namespace {

TEST(RobustStudyDivergenceTest, DivergedSamplesAreCountedNotFatal) {
  // A divergence limit of 3.1 rad/s ends some 1 kHz runs of the Fig. 4 task
  // early (|q̃̇| peaks near 3.2 rad/s from q0 = 3 ± 0.2): those samples count
  // as failures and as +∞ in every percentile (summary.json null); the study
  // and its report still complete.
  nlohmann::json j = Fig4(1.0, SmallRobustness(6, 2));
  j["simulation"]["divergence_limit"] = 3.1;
  j["robustness"]["initial_state"] = {{"q", 0.2}};
  const test::TempDir tmp;
  const RunOutcome r = RunStudy(MakeStudy(j), tmp.Sub("diverging"), 2);
  ASSERT_TRUE(r.complete);
  const nlohmann::json& v = r.summary["variants"][0];
  ASSERT_TRUE(v["statuses"].contains("diverged")) << v["statuses"].dump();
  const int diverged = v["statuses"]["diverged"].get<int>();
  EXPECT_LE(v["success"]["overall"]["successes"].get<int>(), 6 - diverged);
  EXPECT_TRUE(v["percentiles"]["peak_torque"][0]["max"].is_null());
  EXPECT_TRUE(std::filesystem::exists(tmp.File("diverging/report.html")));
}

/// The printed summary of the checkpoint in `dir`.
std::string PrintedSummary(const std::string& dir) {
  return FormatRobustSummary(SummarizeCheckpoint(ReadCheckpoint(CheckpointPath(dir)), Shard{}));
}

TEST(RobustStudyCertifiedTest, NoSampleWithinDBarLeavesTheCertifiedBoundOfTheSampledLaw) {
  // The paper's Fig. 4 gains at 1 kHz with the measurement noise of
  // yu2005_fig4_robust and the plant equal to the nominal model (the lumped
  // disturbance is the drawn one, within d̄): on the samples the analytic check
  // takes, the final window stays within the certified bound of the sampled law.
  const nlohmann::json robustness = {
      {"samples", 6},
      {"seed", 2005},
      {"link_scale_percent", 0},
      {"disturbance",
       {{"families", {"constant", "sinusoids", "step"}}, {"amplitude_fraction", {0.5, 1.0}}}},
      {"measurement_noise", {{"q", {0.0, 1e-5}}, {"qdot", {0.0, 1e-4}}}},
      {"implementations", {1000}}};
  const RobustStudy study = MakeStudy(Fig4(4.0, robustness));  // settled by 2.9 s, window from 3 s
  const std::optional<VariantCertificate>& certificate = study.config.variants[0].certificate;
  ASSERT_TRUE(certificate.has_value());
  ASSERT_TRUE(certificate->certified()) << certificate->reason;
  const TempDir tmp;
  const std::string dir = tmp.Sub("certified");
  const RunOutcome r = RunStudy(study, dir, 2);
  ASSERT_TRUE(r.complete);
  const nlohmann::json& v = r.summary["variants"][0];
  const nlohmann::json& check = v["certified_check"];
  ASSERT_FALSE(check.is_null());
  EXPECT_TRUE(check["certified"].get<bool>()) << check["reason"];
  EXPECT_EQ(check["sample_rate_hz"], 1000.0);
  EXPECT_EQ(check["within_bound"], 6) << check.dump(2);
  EXPECT_EQ(check["within_bound"], v["analytic_check"]["within_bound"]);
  EXPECT_EQ(check["bound_checked"], v["analytic_check"]["q_bound_checked"]);
  EXPECT_EQ(check["bound_checked"], (nlohmann::json{true, true}));
  EXPECT_EQ(check["violation_count"], 0) << check["violations"].dump(2);
  for (int j = 0; j < 2; ++j) {
    EXPECT_LE(check["tightness"][j]["final_abs_q_error_over_bound"]["max"].get<double>(), 1.0);
    EXPECT_LE(check["tightness"][j]["final_abs_qdot_error_over_bound"]["max"].get<double>(), 1.0);
  }
  const std::string sentence =
      "certified bound (sampled law at 1000 Hz): 0 of 6 samples within "
      "d_bar violate it; worst final |q~|/bound ";
  EXPECT_NE(PrintedSummary(dir).find(sentence), std::string::npos) << PrintedSummary(dir);
  EXPECT_NE(ReadFile(fs::path(dir) / "report.html").find(sentence), std::string::npos);
}

TEST(RobustStudyCertifiedTest, AContinuousVariantHasNoCertifiedCheck) {
  nlohmann::json robustness = SmallRobustness(2);
  robustness["implementations"] = {"continuous"};
  const RobustStudy study = MakeStudy(Fig4(0.2, robustness));
  EXPECT_FALSE(study.config.variants[0].certificate.has_value());
  const TempDir tmp;
  const std::string dir = tmp.Sub("continuous");
  const RunOutcome r = RunStudy(study, dir, 1);
  ASSERT_TRUE(r.complete);
  EXPECT_FALSE(r.summary["variants"][0]["analytic_check"].is_null());
  EXPECT_TRUE(r.summary["variants"][0]["certified_check"].is_null());
  EXPECT_EQ(PrintedSummary(dir).find("certified bound"), std::string::npos);
}

TEST(RobustStudyCertifiedTest, AnImplementationWithoutACertificateSaysWhy) {
  // A torque-rate limit below what the law's command asks of it in a sample
  // (about 2e5 N·m/s): the check says so and counts nothing.
  nlohmann::json j = Fig4(0.2, SmallRobustness(2));
  j["robustness"].erase("implementations");  // the spec's own
  j["simulation"].update(
      {{"implementation", "sampled"}, {"sample_rate_hz", 1000}, {"torque_rate_limit", {1e3, 1e3}}});
  const TempDir tmp;
  const std::string dir = tmp.Sub("uncertified");
  const RunOutcome r = RunStudy(MakeStudy(j), dir, 1);
  ASSERT_TRUE(r.complete);
  const nlohmann::json& check = r.summary["variants"][0]["certified_check"];
  ASSERT_FALSE(check.is_null());
  EXPECT_FALSE(check["certified"].get<bool>());
  EXPECT_NE(check["reason"].get<std::string>().find("torque-rate limit"), std::string::npos);
  EXPECT_EQ(check["within_bound"], 0);
  EXPECT_NE(PrintedSummary(dir).find("certified bound (sampled law at 1000 Hz): none: joint 1: "
                                     "the command may move at"),
            std::string::npos)
      << PrintedSummary(dir);
}

}  // namespace
}  // namespace tsm
