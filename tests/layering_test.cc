// The layers of src/tsm (docs/development.md, "Layout") include only layers
// below them: common → json / model / reference → control → design → sim →
// tune / robust / identify → io → spec → study → report. JSON helpers sit low
// so that file formats (io) do not need the spec layer. The CMake libraries follow the
// same order; this test also catches header-only arrows back, which no
// linker sees.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace {

namespace fs = std::filesystem;

// The layer of a line `#include "tsm/LAYER/..."`, or "" (no std::regex:
// GCC 12 warns inside it under the sanitizers).
std::string IncludedLayer(const std::string& line) {
  const std::string prefix = "#include \"tsm/";
  if (line.rfind(prefix, 0) != 0) return "";
  const size_t end = line.find('/', prefix.size());
  return end == std::string::npos ? "" : line.substr(prefix.size(), end - prefix.size());
}

// Rank of each layer. Layers that share a rank (json, model and reference;
// tune, robust and identify) may not include each other.
const std::map<std::string, int>& Ranks() {
  static const std::map<std::string, int> ranks = {
      {"common", 0}, {"json", 1}, {"model", 1}, {"reference", 1}, {"control", 2},
      {"design", 3}, {"sim", 4},  {"tune", 5},  {"robust", 5},    {"identify", 5},
      {"io", 6},     {"spec", 7}, {"study", 8}, {"report", 9}};
  return ranks;
}

TEST(LayeringTest, EveryIncludePointsDown) {
  const fs::path root = "src/tsm";
  ASSERT_TRUE(fs::is_directory(root)) << "run from the project root";
  int checked = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    const std::string layer = fs::relative(e.path(), root).begin()->string();
    ASSERT_TRUE(Ranks().count(layer)) << "unknown layer " << layer << " (add it to this test)";
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line);) {
      const std::string to_layer = IncludedLayer(line);
      if (to_layer.empty() || to_layer == layer) continue;
      ++checked;
      const auto to = Ranks().find(to_layer);
      ASSERT_NE(to, Ranks().end()) << e.path() << ": " << line;
      EXPECT_LT(to->second, Ranks().at(layer))
          << e.path() << " (" << layer << ") includes " << line;
    }
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
