#pragma once
// "Did you mean?" for a misspelt subcommand. `tsm-tune SPEC.json` takes the
// spec as its first argument, so `tsm-tune analyse x.json` would otherwise be
// answered "cannot open analyse" or "argument not expected".
#include <optional>
#include <string>
#include <vector>

namespace tsm::cli {

/// Levenshtein distance between a and b (insertions, deletions and
/// substitutions of one character each cost 1).
int EditDistance(const std::string& a, const std::string& b);

/// The command `arg` (the first command-line argument) most likely
/// misspells: one of `commands` within edit distance 2, when `arg` is not a
/// command, not an option and not an existing path, and looks like a word
/// (letters only). std::nullopt otherwise.
std::optional<std::string> MisspeltCommand(const std::string& arg,
                                           const std::vector<std::string>& commands);

}  // namespace tsm::cli
