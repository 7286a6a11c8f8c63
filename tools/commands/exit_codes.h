#pragma once
// Exit codes of tsm-tune (README, "Exit codes").
namespace tsm::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;    ///< a bug or an unexpected failure
inline constexpr int kExitBadInput = 2;    ///< bad spec, gains file, option or output path
inline constexpr int kExitInfeasible = 3;  ///< no point of the search box meets the analytic bounds
inline constexpr int kExitNotFound = 4;    ///< the search found no gains meeting every constraint
inline constexpr int kExitViolation = 5;   ///< falsify found a run that violates the specs
inline constexpr int kExitInterrupted = 130;  ///< robust stopped by SIGINT/SIGTERM; rerun resumes

}  // namespace tsm::cli
