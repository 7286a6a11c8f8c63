#include "command_hint.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <numeric>

namespace tsm::cli {

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);  // distances from a[0, i) to b[0, j)
  std::iota(row.begin(), row.end(), 0);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::optional<std::string> MisspeltCommand(const std::string& arg,
                                           const std::vector<std::string>& commands) {
  constexpr int kMaxDistance = 2;
  const bool word = !arg.empty() && std::all_of(arg.begin(), arg.end(), [](unsigned char c) {
    return std::isalpha(c) != 0;
  });
  if (!word || std::find(commands.begin(), commands.end(), arg) != commands.end()) {
    return std::nullopt;
  }
  std::error_code ec;
  if (std::filesystem::exists(arg, ec)) return std::nullopt;
  std::optional<std::string> best;
  int best_distance = kMaxDistance + 1;
  for (const std::string& c : commands) {
    const int d = EditDistance(arg, c);
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace tsm::cli
