#pragma once
// `--shard K/N`: the share of a robustness study's samples one run owns.
#include <cstdint>
#include <string>

namespace tsm {

/// `--shard K/N`: the samples i with i mod N = K − 1 (K in 1..N).
struct Shard {
  std::uint64_t k = 1, n = 1;
  bool Owns(std::uint64_t index) const { return index % n == k - 1; }
  std::string ToString() const { return std::to_string(k) + "/" + std::to_string(n); }
};
/// Parses "K/N" (1 <= K <= N); throws InvalidArgument("--shard", ...).
Shard ParseShard(const std::string& text);

}  // namespace tsm
