#include "tsm/io/shard.h"

#include <optional>

#include "tsm/common/error.h"

namespace tsm {
namespace {

/// A decimal integer of 1 to 9 digits, or nothing.
std::optional<std::uint64_t> Digits(const std::string& text) {
  if (text.empty() || text.size() > 9) return std::nullopt;
  std::uint64_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = 10 * value + static_cast<std::uint64_t>(c - '0');
  }
  return value;
}

}  // namespace

Shard ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash != std::string::npos) {
    const auto k = Digits(text.substr(0, slash)), n = Digits(text.substr(slash + 1));
    if (k && n && *n >= 1 && *k >= 1 && *k <= *n) return Shard{*k, *n};
  }
  throw InvalidArgument("--shard",
                        "expected K/N with 1 <= K <= N (e.g. 2/8), found \"" + text + "\"");
}

}  // namespace tsm
