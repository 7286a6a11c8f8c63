#pragma once
// What every fuzz harness checks (README "Fuzzing"): an input is either read,
// and the result then passes the harness's property, or rejected with one of
// the errors tsm-tune maps to exit code 2, with a message. Anything else — a
// crash, a sanitizer report, another exception, a violated property —
// reaches libFuzzer (or the replay) as a crash.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/spec_error.h"
#include "tsm/spec/problem_spec.h"

namespace tsm::fuzz {

/// Prints the violated property and aborts (a crash for libFuzzer).
[[noreturn]] void Violated(const std::string& what);
inline void Require(bool ok, const std::string& what) {
  if (!ok) Violated(what);
}

/// Runs `read`: true when it returns, false when it throws a bad-input
/// error (SpecError, InvalidArgument, OutputError: exit code 2 at the CLI),
/// which must say something. Any other exception passes through.
template <typename F>
bool ReadOrReject(F&& read) {
  try {
    read();
    return true;
  } catch (const SpecError& e) {
    Require(*e.what() != '\0', "a SpecError without a message");
  } catch (const InvalidArgument& e) {
    Require(*e.what() != '\0', "an InvalidArgument without a message");
  } catch (const OutputError& e) {
    Require(*e.what() != '\0', "an OutputError without a message");
  }
  return false;
}

/// Whether every number in `j` is finite. nlohmann::json holds any double a
/// reader stores (and would write NaN and inf as null).
bool AllFinite(const nlohmann::json& j);
/// Requires AllFinite(j), naming `what` and the first non-finite value's path.
void RequireFinite(const nlohmann::json& j, const std::string& what);

/// The fuzz input as a string.
inline std::string Text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}
/// The lines of `text` (split at '\n'; no empty line after a final '\n').
std::vector<std::string> Lines(const std::string& text);

/// A folder of this process (under the system's temporary folder, removed at
/// exit) for what a harness writes.
const std::filesystem::path& ScratchDir();

/// A small valid spec (the paper's Fig. 4 task, 2 joints), read once: what
/// the gains and option harnesses apply their input to.
const ProblemSpec& Fig4Spec();

}  // namespace tsm::fuzz
