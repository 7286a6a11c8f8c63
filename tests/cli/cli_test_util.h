#pragma once
// Helpers of the tsm-tune CLI tests: run the executable (path TSM_TUNE_EXE,
// set by CMake) capturing stdout, stderr and the exit code; temporary
// folders; temp specs from JSON. Tests run from the project root.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/temp_dir.h"

#ifndef TSM_TUNE_EXE
#error "TSM_TUNE_EXE (the path of tsm-tune) must be defined by the build"
#endif

namespace tsm::cli_test {

namespace fs = std::filesystem;

inline constexpr const char* kFig4Path = "problems/yu2005_fig4.json";

inline std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void WriteFile(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

using tsm::test::TempDir;

/// `s` quoted for /bin/sh.
inline std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct RunResult {
  int exit_code = -1;  ///< WEXITSTATUS, or -1 when the process did not exit normally
  std::string out, err;
};

inline std::ostream& operator<<(std::ostream& os, const RunResult& r) {
  return os << "exit code " << r.exit_code << "\n--- stdout ---\n"
            << r.out.substr(0, 2000) << "\n--- stderr ---\n"
            << r.err.substr(0, 2000);
}

/// Runs tsm-tune with `args`.
inline RunResult RunTsmTune(const std::vector<std::string>& args) {
  const TempDir capture;
  const std::string out = capture.File("stdout"), err = capture.File("stderr");
  std::string command = ShellQuote(TSM_TUNE_EXE);
  for (const std::string& a : args) command += " " + ShellQuote(a);
  command += " >" + ShellQuote(out) + " 2>" + ShellQuote(err) + " </dev/null";
  const int status = std::system(command.c_str());
  RunResult r;
  r.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  return r;
}

/// Runs tsm-tune with `args` in the background, waits until `started`
/// exists (e.g. the output folder, made just before the work), then
/// `delay`, sends SIGINT and returns the exit code; stderr goes to `err`.
/// -1 (and a test failure) when it did not start or stop within a minute.
inline int RunAndInterrupt(const TempDir& dir, const std::vector<std::string>& args,
                           const fs::path& started, std::chrono::milliseconds delay,
                           const std::string& err) {
  const std::string rc = dir.File("rc"), pid = dir.File("pid");
  std::string command = "( " + ShellQuote(TSM_TUNE_EXE);
  for (const std::string& a : args) command += " " + ShellQuote(a);
  command += " >/dev/null 2>" + ShellQuote(err) + " </dev/null & echo $! > " + ShellQuote(pid) +
             "; wait $!; echo $? > " + ShellQuote(rc) + " ) >/dev/null 2>&1 &";
  if (std::system(command.c_str()) != 0) return -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(started) || ReadFile(pid).empty()) {
    if (std::chrono::steady_clock::now() > deadline) {
      ADD_FAILURE() << "tsm-tune did not start";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(delay);
  if (kill(std::atoi(ReadFile(pid).c_str()), SIGINT) != 0) return -1;
  while (ReadFile(rc).empty() || ReadFile(rc).back() != '\n') {
    if (std::chrono::steady_clock::now() > deadline) {
      ADD_FAILURE() << "tsm-tune did not stop";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return std::atoi(ReadFile(rc).c_str());
}

/// problems/yu2005_fig4.json, with the horizon shortened (0 keeps the spec's
/// 6 s) for tests whose result does not matter.
inline nlohmann::json Fig4Spec(double horizon = 0.5) {
  std::ifstream in(kFig4Path);
  if (!in) throw std::runtime_error(std::string("cannot open ") + kFig4Path);
  nlohmann::json j = nlohmann::json::parse(in);
  if (horizon > 0.0) j["simulation"]["horizon"] = horizon;
  return j;
}

/// Writes `spec` as `name` in `dir`; returns its path.
inline std::string WriteSpec(const TempDir& dir, const nlohmann::json& spec,
                             const std::string& name = "spec.json") {
  return dir.Write(name, spec.dump(2));
}

inline ::testing::AssertionResult Contains(const std::string& haystack, const std::string& needle) {
  if (haystack.find(needle) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << needle << "\" not found in:\n" << haystack;
}

inline ::testing::AssertionResult LacksTemporaryFiles(const TempDir& dir) {
  for (const std::string& name : dir.Entries()) {
    if (name.find(".tmp.") != std::string::npos) {
      return ::testing::AssertionFailure() << "temporary file left behind: " << name;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace tsm::cli_test
