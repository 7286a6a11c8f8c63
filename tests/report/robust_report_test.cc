// report.html of a robustness study (report/robust_report.h) is written for
// people: the specs and findings in words, no raw JSON in its prose, numbers
// at 4 significant digits and a unit in every column header.
#include "tsm/report/robust_report.h"

#include <gtest/gtest.h>

#include "support/robust_summary_fixture.h"

namespace tsm {
namespace {

/// The page up to its configuration appendix (which echoes the JSON on purpose).
std::string BeforeConfiguration(const std::string& html) {
  return html.substr(0, html.find("<h2>Configuration"));
}

/// Its text, without tags (a number may sit in a <span> that keeps it on one
/// line). Not std::regex, in which GCC 12 warns under the sanitizers.
std::string Prose(const std::string& html) {
  std::string text;
  bool in_tag = false;
  for (char c : BeforeConfiguration(html)) {
    if (c == '<') in_tag = true;
    if (!in_tag) text += c;
    if (c == '>') in_tag = false;
  }
  return text;
}

TEST(RobustReportTest, ProseHasNoRawJson) {
  RobustSummary s = test::HandMadeSummary();
  AnalyticCheck& a = *s.variants[0].analytic_check;
  a.d_bar = {3.0};
  a.settling_estimate = {2.876764501497308};
  a.final_window_start = 4.5;
  a.q_bound_checked = {true};
  const std::string html = RobustReportHtml(s, ".", {});
  const std::string prose = Prose(html);
  for (const char* json : {"[true", "{\"", "\":", "[3]", "[2.87"}) {
    EXPECT_EQ(prose.find(json), std::string::npos) << json;
  }
  EXPECT_NE(prose.find("rad/s (joint 1)"), std::string::npos);       // the specs in words
  EXPECT_NE(prose.find("diverged: 1, ok: 2"), std::string::npos);    // not {"diverged":1,...}
  EXPECT_NE(prose.find("2.877 s) ends before"), std::string::npos);  // 4 digits
  EXPECT_NE(prose.find("here on joint 1."), std::string::npos);      // not [true]
  EXPECT_EQ(prose.find("2.876764501497308"), std::string::npos);
  EXPECT_NE(html.find("<h2>Configuration"), std::string::npos);
}

TEST(RobustReportTest, EveryColumnHeaderHasAUnit) {
  RobustSummary s = test::HandMadeSummary();
  CertifiedCheck c{1000.0, true, "", {3.0}, {3.7e-4}, {0.02}, {true}, 2, 1, {}, {}, {}};
  c.violations = {{4, 0, 4e-4, 3.7e-4, 0.01, 0.02}};  // its table too
  s.variants[0].certified_check = c;
  const std::string html = RobustReportHtml(s, ".", {});
  EXPECT_NE(html.find("certified bound (sampled law at 1000 Hz): 1 of 2 samples within d_bar "
                      "violate it"),
            std::string::npos);
  const std::string prose = BeforeConfiguration(html);
  // Identifiers (variant, metric name, joint, sample, status, disturbance) need none.
  // (Searched without std::regex, in which GCC 12 warns under the sanitizers.)
  int headers = 0;
  for (size_t at = prose.find("<th>"); at != std::string::npos; at = prose.find("<th>", at)) {
    at += 4;
    const size_t end = prose.find('<', at);
    ASSERT_NE(end, std::string::npos);
    const std::string h = prose.substr(at, end - at);
    ++headers;
    const bool identifier =
        h == "variant" || h == "joint" || h == "sample" || h == "status" || h == "disturbance";
    EXPECT_TRUE(identifier || h.find('[') != std::string::npos) << "no unit in \"" << h << "\"";
  }
  EXPECT_GT(headers, 15);
}

}  // namespace
}  // namespace tsm
