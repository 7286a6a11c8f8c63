#include "tsm/report/paper_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/paper_study_once.h"
#include "support/temp_dir.h"

namespace tsm {
namespace {

// Regenerates the paper report into a temporary folder (as README's command
// does into reports/yu2005), checks its headline rows and figures, and that
// the committed report's text is the same.
TEST(PaperReportTest, RegeneratesReportWithPaperNumbersAndFigures) {
  const test::TempDir temp;
  const std::string dir = temp.path().string();
  WritePaperReport(test::PaperStudyOnce(), dir);
  std::ifstream in(dir + "/README.md");
  std::stringstream md;
  md << in.rdbuf();
  const std::string text = md.str();
  EXPECT_NE(text.find("| Δ2 | (35) | 0.00032 | 0.00032 | yes |"), std::string::npos);
  EXPECT_NE(text.find("| Δ1 | (34) | 0.2 | 0.2 | yes |"), std::string::npos);
  EXPECT_NE(text.find("1.47712 | yes"), std::string::npos);  // γ_max, eq. (41)
  EXPECT_NE(text.find("Best agreement among the γ the paper allows (γ ≤ 1.48): **γ = 1.48**"),
            std::string::npos);
  EXPECT_NE(text.find("not reproduced"), std::string::npos);
  // The law added through the registry has its rows in the Figs. 1-3 tables.
  for (const char* row : {"| — | double_power_tsm | continuous, RK4 1e-4 | ",
                          "| — | double_power_tsm | sampled 1 kHz | "}) {
    EXPECT_NE(text.find(row), std::string::npos) << row;
  }
  // The committed report is this one, but for the folder it names
  // (regenerate it with the command it quotes when this fails).
  std::ifstream committed_in("reports/yu2005/README.md");
  std::stringstream committed;
  committed << committed_in.rdbuf();
  std::string expected = committed.str();
  const std::string folder = "-o reports/yu2005`";
  const size_t at = expected.find(folder);
  ASSERT_NE(at, std::string::npos);
  expected.replace(at, folder.size(), "-o " + dir + "`");
  std::istringstream now_lines(text), committed_lines(expected);
  std::string now_line, committed_line;
  for (int line = 1; std::getline(committed_lines, committed_line); ++line) {
    std::getline(now_lines, now_line);
    EXPECT_EQ(now_line, committed_line)
        << "reports/yu2005/README.md line " << line << " no longer follows from the code";
  }
  EXPECT_FALSE(std::getline(now_lines, now_line)) << "lines beyond the committed report";
  for (const char* svg :
       {"fig1.svg", "fig2.svg", "fig3.svg", "fig4.svg", "fig4_log.svg", "s_decay.svg",
        "fig1_1khz.svg", "fig3_1khz.svg", "double_power_tsm.svg", "double_power_tsm_1khz.svg"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + svg)) << svg;
    EXPECT_NE(text.find(std::string("(") + svg + ")"), std::string::npos) << svg;
  }
}

}  // namespace
}  // namespace tsm
