#include "tsm/report/gnuplot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/temp_dir.h"

namespace tsm {
namespace {

TEST(GnuplotTest, RendersSvgAndCleansUp) {
  ASSERT_TRUE(GnuplotAvailable()) << "gnuplot-nox is a dependency (tools/install_deps.sh)";
  const test::TempDir temp;
  const std::string dir = temp.path().string();
  DataTable data;
  for (int k = 0; k <= 100; ++k) data.push_back({0.01 * k, std::sin(0.1 * k), std::exp(-0.1 * k)});
  Figure fig;
  fig.title = "test figure";
  fig.rows = 1;
  fig.cols = 2;
  PlotPanel a;
  a.title = "sine";
  a.series = {{1, "sin"}};
  a.hlines = {0.5};
  PlotPanel b;
  b.title = "decay";
  b.series = {{2, "exp"}};
  b.log_y = true;
  b.y_min = 1e-6;
  b.y_max = 10;
  fig.panels = {a, b};
  const std::string svg = dir + "/f.svg";
  RenderSvg(fig, data, svg);
  std::ifstream in(svg);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
  EXPECT_NE(text.str().find("test figure"), std::string::npos);
  // Only the figure remains: no data, script or log files.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(GnuplotTest, FailureThrowsAndLeavesNoFile) {
  // Without gnuplot on PATH the render must fail loudly and leave nothing.
  const test::TempDir temp;
  const std::string dir = temp.path().string();
  const std::string path = getenv("PATH");
  setenv("PATH", "/nonexistent", 1);
  Figure fig;
  PlotPanel p;
  p.series = {{1, "x"}};
  fig.panels = {p};
  EXPECT_FALSE(GnuplotAvailable());
  EXPECT_THROW(RenderSvg(fig, {{0, 1}, {1, 2}}, dir + "/bad.svg"), std::runtime_error);
  setenv("PATH", path.c_str(), 1);
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ADD_FAILURE() << "left behind: " << e.path();
  }
}

}  // namespace
}  // namespace tsm
