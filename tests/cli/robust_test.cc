// tsm-tune robust and tsm-tune merge: the report folder of a normal run,
// --gains and --compare variants, bad input (exit 2, a message naming the
// problem, no report), replay, kill -9, SIGINT and SIGTERM then resume, a
// folder of another study, and merging shard folders.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "cli_test_util.h"

namespace tsm::cli_test {
namespace {

/// Fig. 4 shortened to `horizon`, sampled at 1 kHz: fast samples.
nlohmann::json RobustSpec(int samples = 16, double horizon = 0.5) {
  nlohmann::json j = Fig4Spec(horizon);
  j["robustness"] = {{"samples", samples},
                     {"seed", 4},
                     {"implementations", {1000}},
                     {"initial_state", {{"q", {0.05, 0.05}}}},
                     {"trace_bins", 12}};
  return j;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Every http(s) URL of `html` that is not an XML namespace name (xmlns="..."
/// or xmlns:xlink="...", which inline SVG carries and no browser fetches).
std::vector<std::string> ExternalReferences(const std::string& html) {
  std::vector<std::string> out;
  for (size_t at = html.find("http"); at != std::string::npos; at = html.find("http", at + 1)) {
    if (html.compare(at, 7, "http://") != 0 && html.compare(at, 8, "https://") != 0) continue;
    const size_t start = html.find_last_of(" \t\n<", at);
    const std::string context = html.substr(start + 1, at - start - 1 + 40);
    if (context.rfind("xmlns", 0) == 0) continue;
    out.push_back(context);
  }
  return out;
}

/// Checks the contract of a rejected robust run: exit 2, every fragment on
/// stderr, no summary.json in `out`.
void ExpectRejected(const std::vector<std::string>& args, const std::string& out,
                    const std::vector<std::string>& fragments) {
  const RunResult r = RunTsmTune(args);
  EXPECT_EQ(r.exit_code, 2) << r;
  for (const std::string& f : fragments) EXPECT_TRUE(Contains(r.err, f)) << r;
  EXPECT_FALSE(fs::exists(fs::path(out) / "summary.json")) << "a rejected run wrote a report";
}

TEST(Robust, WritesSelfContainedReportFolder) {
  const TempDir dir;
  const std::string spec = WriteSpec(dir, RobustSpec());
  const std::string out = dir.File("out");
  const RunResult r = RunTsmTune({"robust", spec, "-o", out, "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(Contains(r.out, "ran 16 samples"));
  EXPECT_TRUE(Contains(r.out, "meets the specs in"));
  EXPECT_TRUE(Contains(r.out, "report.html"));
  for (const char* name : {"samples.jsonl", "summary.json", "report.html"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / name)) << name;
  }
  EXPECT_EQ(Lines(ReadFile(fs::path(out) / "samples.jsonl")).size(), 17u);

  const nlohmann::json s = nlohmann::json::parse(ReadFile(fs::path(out) / "summary.json"));
  EXPECT_EQ(s["spec"], "yu2005_fig4");
  EXPECT_EQ(s["seed"], 4);
  EXPECT_EQ(s["samples"], 16);
  ASSERT_EQ(s["variants"].size(), 1u);
  const nlohmann::json& overall = s["variants"][0]["success"]["overall"];
  ASSERT_EQ(overall["wilson95"].size(), 2u);
  EXPECT_LE(overall["wilson95"][0].get<double>(), overall["rate"].get<double>());
  EXPECT_GE(overall["wilson95"][1].get<double>(), overall["rate"].get<double>());
  EXPECT_EQ(s.dump().find("NaN"), std::string::npos);

  const std::string html = ReadFile(fs::path(out) / "report.html");
  EXPECT_TRUE(Contains(html, "<svg"));
  EXPECT_TRUE(Contains(html, "</html>"));
  EXPECT_EQ(ExternalReferences(html), std::vector<std::string>{});
  for (const char* tag : {"<script src", "<link ", "<img src=\"http", "@import"}) {
    EXPECT_EQ(html.find(tag), std::string::npos) << tag;
  }
  EXPECT_TRUE(fs::exists(fs::path(out) / "envelopes_1.svg"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "ecdf.svg"));
  EXPECT_TRUE(LacksTemporaryFiles(dir));
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST(Robust, CompareAddsAVariantOnTheSameSamples) {
  const TempDir dir;
  const std::string spec = WriteSpec(dir, RobustSpec(8));
  const std::string out = dir.File("out");
  const RunResult r =
      RunTsmTune({"robust", spec, "-o", out, "--compare",
                  "reports/yu2005_tune/yu2005_fig4_tune_1khz.gains.json", "--samples", "8"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const nlohmann::json s = nlohmann::json::parse(ReadFile(fs::path(out) / "summary.json"));
  ASSERT_EQ(s["variants"].size(), 2u);
  EXPECT_EQ(s["variants"][0]["label"], "spec / 1000 Hz");
  EXPECT_EQ(s["variants"][1]["label"], "yu2005_fig4_tune_1khz / 1000 Hz");

  // --gains replaces the spec's controller; its file name labels the variant.
  const std::string tuned = dir.File("tuned");
  const RunResult g = RunTsmTune(
      {"robust", spec, "-o", tuned, "--gains", "reports/yu2005_tune/yu2005_fig4_tune.gains.json"});
  ASSERT_EQ(g.exit_code, 0) << g;
  const nlohmann::json t = nlohmann::json::parse(ReadFile(fs::path(tuned) / "summary.json"));
  ASSERT_EQ(t["variants"].size(), 1u);
  EXPECT_EQ(t["variants"][0]["label"], "yu2005_fig4_tune / 1000 Hz");
  const nlohmann::json gains_file =
      nlohmann::json::parse(ReadFile("reports/yu2005_tune/yu2005_fig4_tune.gains.json"));
  EXPECT_EQ(t["config"]["variants"][0]["gains"]["k1"], gains_file["gains"]["k1"]);
}

TEST(Robust, GainsFileForAnotherJointCountIsBadInput) {
  const TempDir dir;
  const std::string spec = WriteSpec(dir, RobustSpec());
  nlohmann::json g =
      nlohmann::json::parse(ReadFile("reports/yu2005_tune/yu2005_fig4_tune.gains.json"));
  for (auto& [key, value] : g["gains"].items()) value.push_back(value[0]);  // 3 joints
  const std::string gains = dir.Write("three.gains.json", g.dump(2));
  const std::string out = dir.File("out");
  ExpectRejected({"robust", spec, "--gains", gains, "-o", out}, out,
                 {gains, "/gains/", "2 values"});
  ExpectRejected({"robust", spec, "--compare", gains, "-o", out}, out, {gains, "2 values"});
}

TEST(Robust, BadOptionsAreBadInput) {
  const TempDir dir;
  const std::string spec = WriteSpec(dir, RobustSpec());
  const std::string out = dir.File("out");
  ExpectRejected({"robust", spec, "-o", out, "--samples", "0"}, out, {"--samples"});
  for (const char* shard : {"3/2", "x", "0/4", "1/0", "2", "1/2/3", "-1/2"}) {
    SCOPED_TRACE(shard);
    ExpectRejected({"robust", spec, "-o", out, "--shard", shard}, out, {"--shard", "expected K/N"});
  }
  EXPECT_FALSE(fs::exists(out));
  ExpectRejected({"robust", spec, "-o", out, "--samples", "10", "--replay", "10"}, out,
                 {"--replay", "[0, 9]", "found 10"});
  ExpectRejected({"robust", dir.File("missing.json"), "-o", out}, out, {"missing.json"});
}

TEST(Robust, UnwritableOutputFolderIsBadInput) {
  const TempDir dir;
  const std::string spec = WriteSpec(dir, RobustSpec());
  ExpectRejected({"robust", spec, "-o", "/proc/nonexistent/x"}, "/proc/nonexistent/x",
                 {"/proc/nonexistent/x"});
  const std::string file = dir.Write("regular_file", "x");
  ExpectRejected({"robust", spec, "-o", file + "/out"}, file + "/out", {file + "/out"});
  ExpectRejected({"robust", spec, "-o", file}, file, {"cannot create the output folder " + file});
}

TEST(Robust, BadRobustnessFieldNamesItsPath) {
  const TempDir dir;
  const std::string out = dir.File("out");
  struct Case {
    const char* key;
    nlohmann::json value;
    const char* path;
  };
  const Case cases[] = {
      {"link_scale_percent", 150, "/robustness/link_scale_percent"},
      {"samples", 0, "/robustness/samples"},
      {"implementations", {"discrete"}, "/robustness/implementations/0"},
      {"disturbance", {{"families", {"gaussian"}}}, "/robustness/disturbance/families/0"},
      {"disturbance",
       {{"amplitude_fraction", {0.9, 0.5}}},
       "/robustness/disturbance/amplitude_fraction"},
      {"trace_bins", 0, "/robustness/trace_bins"},
      {"sampels", 10, "/robustness/sampels"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.key);
    nlohmann::json j = RobustSpec();
    j["robustness"][c.key] = c.value;
    const std::string spec = WriteSpec(dir, j);
    ExpectRejected({"robust", spec, "-o", out}, out, {spec, c.path});
  }
}

TEST(Robust, ReplayWritesOneSample) {
  const TempDir dir;
  const std::string spec = WriteSpec(dir, RobustSpec());
  const std::string out = dir.File("out");
  const RunResult r = RunTsmTune({"robust", spec, "-o", out, "--replay", "5"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(Contains(r.out, "sample 5 (seed 4)"));
  const fs::path replay = fs::path(out) / "replay_5";
  EXPECT_TRUE(fs::exists(replay / "sample.json"));
  EXPECT_TRUE(fs::exists(replay / "variant_1.csv"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "summary.json")) << "a replay writes no report";
  // The same sample as in a full run's checkpoint.
  const std::string full = dir.File("full");
  ASSERT_EQ(RunTsmTune({"robust", spec, "-o", full}).exit_code, 0);
  const nlohmann::json replayed = nlohmann::json::parse(ReadFile(replay / "sample.json"));
  bool found = false;
  for (const std::string& line : Lines(ReadFile(fs::path(full) / "samples.jsonl"))) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (!j.contains("index") || j["index"] != 5) continue;
    found = true;
    EXPECT_EQ(replayed["sample"], j["sample"]);
    EXPECT_EQ(replayed["variants"][0]["joints"], j["variants"][0]["joints"]);
  }
  EXPECT_TRUE(found);
}

int CountLines(const fs::path& path) {
  const std::string text = ReadFile(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

bool ProcessGone(int pid) {
  if (kill(pid, 0) != 0) return true;
  // A zombie waiting for its (re)parent counts as gone.
  const std::string stat = ReadFile("/proc/" + std::to_string(pid) + "/stat");
  const size_t close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] == 'Z';
}

/// tsm-tune started in the background by a subshell that records its pid
/// and, once it ends, its exit code.
class BackgroundRun {
 public:
  BackgroundRun(const TempDir& dir, const std::vector<std::string>& args)
      : pidfile_(dir.File("pid")), rcfile_(dir.File("rc")) {
    std::string run = ShellQuote(TSM_TUNE_EXE);
    for (const std::string& a : args) run += " " + ShellQuote(a);
    const std::string command = "( " + run + " >" + ShellQuote(dir.File("bg_stdout")) + " 2>" +
                                ShellQuote(dir.File("bg_stderr")) + " </dev/null & echo $! > " +
                                ShellQuote(pidfile_) + "; wait $!; echo $? > " +
                                ShellQuote(rcfile_) + " ) >/dev/null 2>&1 &";
    if (std::system(command.c_str()) != 0) ADD_FAILURE() << "cannot start " << command;
    err_ = dir.File("bg_stderr");
  }
  /// Waits (up to 60 s) until `path` has `lines` lines; returns the pid (0 on time-out).
  int WaitForLines(const fs::path& path, int lines) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      if (pid_ == 0) pid_ = std::atoi(ReadFile(pidfile_).c_str());
      if (pid_ > 0 && CountLines(path) >= lines) return pid_;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return 0;
  }
  /// Waits until the process is gone; its exit code when the subshell saw it
  /// end (-1 if it does not within 60 s).
  int WaitForExit() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      const std::string rc = ReadFile(rcfile_);
      if (!rc.empty() && rc.back() == '\n' && ProcessGone(pid_)) return std::atoi(rc.c_str());
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return -1;
  }
  std::string err() const { return ReadFile(err_); }

 private:
  std::string pidfile_, rcfile_, err_;
  int pid_ = 0;
};

TEST(Robust, KillNineThenRerunResumesToTheSameSummary) {
  const TempDir dir;
  // ~1.5 ms a sample (1 s sampled at 1 kHz): killed after a few samples, the
  // rest runs on resume.
  const int samples = 800;
  const std::string spec = WriteSpec(dir, RobustSpec(samples, 1.0));
  const std::string killed = dir.File("killed"), reference = dir.File("reference");
  const fs::path checkpoint = fs::path(killed) / "samples.jsonl";
  BackgroundRun run(dir, {"robust", spec, "-o", killed, "--threads", "1"});
  const int pid = run.WaitForLines(checkpoint, 6);
  ASSERT_GT(pid, 0) << "the run did not start or write its checkpoint";
  ASSERT_EQ(kill(pid, SIGKILL), 0) << "tsm-tune " << pid << " already gone";
  EXPECT_EQ(run.WaitForExit(), 128 + SIGKILL);
  const int done = CountLines(checkpoint) - 1;
  ASSERT_GE(done, 5);
  ASSERT_LT(done, samples) << "the run finished before it was killed: use more samples";
  ASSERT_FALSE(fs::exists(fs::path(killed) / "summary.json")) << "killed before the report";

  const RunResult resumed = RunTsmTune({"robust", spec, "-o", killed, "--threads", "2"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed;
  EXPECT_TRUE(Contains(resumed.out, "resumed after "));
  const RunResult one = RunTsmTune({"robust", spec, "-o", reference, "--threads", "2"});
  ASSERT_EQ(one.exit_code, 0) << one;
  EXPECT_EQ(ReadFile(fs::path(killed) / "summary.json"),
            ReadFile(fs::path(reference) / "summary.json"));
  EXPECT_EQ(CountLines(checkpoint), samples + 1);
}

TEST(Robust, InterruptExits130AndRerunResumes) {
  for (int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig == SIGINT ? "SIGINT" : "SIGTERM");
    const TempDir dir;
    const int samples = 400;
    const std::string spec = WriteSpec(dir, RobustSpec(samples, 1.0));
    const std::string out = dir.File("out");
    const fs::path checkpoint = fs::path(out) / "samples.jsonl";
    BackgroundRun run(dir, {"robust", spec, "-o", out, "--threads", "2"});
    const int pid = run.WaitForLines(checkpoint, 4);
    ASSERT_GT(pid, 0) << "the run did not start or write its checkpoint";
    ASSERT_EQ(kill(pid, sig), 0);
    EXPECT_EQ(run.WaitForExit(), 130) << run.err();
    EXPECT_TRUE(Contains(run.err(), "interrupted"));
    EXPECT_TRUE(Contains(run.err(), "run the same command again to resume"));
    const std::string text = ReadFile(checkpoint);
    EXPECT_EQ(text.back(), '\n') << "an interrupted run leaves complete lines";
    const int done = CountLines(checkpoint) - 1;
    ASSERT_LT(done, samples) << "the run finished before it was interrupted";
    EXPECT_FALSE(fs::exists(fs::path(out) / "summary.json"));
    const RunResult resumed = RunTsmTune({"robust", spec, "-o", out, "--threads", "2"});
    ASSERT_EQ(resumed.exit_code, 0) << resumed;
    EXPECT_TRUE(Contains(resumed.out, "resumed after " + std::to_string(done)));
    EXPECT_TRUE(fs::exists(fs::path(out) / "summary.json"));
  }
}

TEST(Robust, RerunOfAnotherStudyInTheSameFolderIsBadInput) {
  const TempDir dir;
  const std::string spec = WriteSpec(dir, RobustSpec(6));
  const std::string out = dir.File("out");
  ASSERT_EQ(RunTsmTune({"robust", spec, "-o", out}).exit_code, 0);
  const RunResult r = RunTsmTune({"robust", spec, "-o", out, "--seed", "5"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "another study"));
  EXPECT_TRUE(Contains(r.err, "/robustness/seed"));
}

TEST(Merge, ShardFoldersMergeToTheOneRunSummary) {
  const TempDir dir;
  const std::string spec = WriteSpec(dir, RobustSpec(12));
  const std::string a = dir.File("a"), b = dir.File("b"), c = dir.File("c"), one = dir.File("one");
  ASSERT_EQ(RunTsmTune({"robust", spec, "-o", a, "--shard", "1/2"}).exit_code, 0);
  const RunResult second = RunTsmTune({"robust", spec, "-o", b, "--shard", "2/2"});
  ASSERT_EQ(second.exit_code, 0) << second;
  EXPECT_TRUE(Contains(second.out, "shard 2/2"));
  ASSERT_EQ(RunTsmTune({"robust", spec, "-o", one, "--threads", "1"}).exit_code, 0);
  const RunResult merged = RunTsmTune({"merge", a, b, "-o", c, "--spec", spec});
  ASSERT_EQ(merged.exit_code, 0) << merged;
  EXPECT_TRUE(Contains(merged.out, "merged 12 samples from 2 folder(s)"));
  EXPECT_TRUE(Contains(merged.out, "8 records chosen at random (seed 4) recomputed and equal"));
  EXPECT_EQ(ReadFile(fs::path(c) / "summary.json"), ReadFile(fs::path(one) / "summary.json"));
  EXPECT_EQ(ReadFile(fs::path(c) / "samples.jsonl"), ReadFile(fs::path(one) / "samples.jsonl"));
  EXPECT_TRUE(fs::exists(fs::path(c) / "report.html"));

  const std::string d = dir.File("d");
  const RunResult missing = RunTsmTune({"merge", a, "-o", d, "--spec", spec});
  EXPECT_EQ(missing.exit_code, 2) << missing;
  EXPECT_TRUE(Contains(missing.err, "6 of 12 samples"));
  EXPECT_TRUE(Contains(missing.err, "shard"));
  EXPECT_FALSE(fs::exists(fs::path(d) / "summary.json"));
  // The study merge is given must be the shards' own.
  const RunResult other = RunTsmTune({"merge", a, b, "-o", d, "--spec", spec, "--seed", "5"});
  EXPECT_EQ(other.exit_code, 2) << other;
  EXPECT_TRUE(Contains(other.err, "another study"));
  EXPECT_TRUE(Contains(other.err, "/robustness/seed"));
  EXPECT_FALSE(fs::exists(fs::path(d) / "summary.json"));
  const RunResult empty = RunTsmTune({"merge", a, dir.File("nowhere"), "-o", d, "--spec", spec});
  EXPECT_EQ(empty.exit_code, 2) << empty;
  EXPECT_TRUE(Contains(empty.err, "nowhere"));
}

}  // namespace
}  // namespace tsm::cli_test
