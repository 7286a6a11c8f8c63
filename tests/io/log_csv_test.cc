// Tests for the robot-log reader (tsm/io/log_csv.h): columns by name and by
// index, row selection, the torque scale, and for each bad input a message
// that names the file, the line and column, and what was expected.
#include "tsm/io/log_csv.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "support/expect_invalid.h"
#include "support/temp_dir.h"
#include "support/test_vectors.h"

namespace tsm {
namespace {

using test::ExpectInvalid;
using test::Message;

const char kLog[] =
    "time,q1,q2,dq1,dq2,tau1,tau2\n"
    "0.000,0.10,0.20,1.0,2.0,5.0,6.0\n"
    "0.001,0.11,0.21,1.1,2.1,5.1,6.1\n"
    "0.002,0.12,0.22,1.2,2.2,5.2,6.2\n"
    "0.003,0.13,0.23,1.3,2.3,5.3,6.3\n";

LogColumn Named(const std::string& name) { return {name, -1}; }
LogColumn At(int index) { return {"", index}; }

/// t, q, qdot and tau of kLog by their header names (no qddot).
LogFormat ByNames() {
  LogFormat f;
  f.columns.t = Named("time");
  f.columns.q = {Named("q1"), Named("q2")};
  f.columns.qdot = {Named("dq1"), Named("dq2")};
  f.columns.tau = {Named("tau1"), Named("tau2")};
  return f;
}

TEST(ReadJointLog, ColumnsByName) {
  test::TempDir dir;
  const std::string path = dir.Write("log.csv", kLog);
  const JointLog log = ReadJointLog(path, ByNames(), 2);
  EXPECT_EQ(log.file, path);
  ASSERT_EQ(log.t.size(), 4);
  EXPECT_DOUBLE_EQ(log.t(3), 0.003);
  ASSERT_EQ(log.q.rows(), 4);
  ASSERT_EQ(log.q.cols(), 2);
  EXPECT_DOUBLE_EQ(log.q(1, 0), 0.11);
  EXPECT_DOUBLE_EQ(log.q(2, 1), 0.22);
  EXPECT_DOUBLE_EQ(log.qdot(3, 1), 2.3);
  EXPECT_DOUBLE_EQ(log.tau(0, 1), 6.0);
  EXPECT_EQ(log.qddot.rows(), 0);
  EXPECT_EQ(log.qddot.cols(), 0);
}

TEST(ReadJointLog, ColumnsByIndexWithoutHeader) {
  test::TempDir dir;
  // Columns in another order, qddot logged, no qdot.
  const std::string path = dir.Write("log.csv",
                                     "0.5,7.0,0.1,-1\n"
                                     "0.7,8.0,0.2,-2\n"
                                     "0.8,9.0,0.3,-3\n");
  LogFormat f;
  f.header = false;
  f.columns.t = At(0);
  f.columns.q = {At(2)};
  f.columns.qddot = {At(3)};
  f.columns.tau = {At(1)};
  const JointLog log = ReadJointLog(path, f, 1);
  ASSERT_EQ(log.t.size(), 3);
  EXPECT_DOUBLE_EQ(log.t(1), 0.7);
  EXPECT_DOUBLE_EQ(log.q(2, 0), 0.3);
  EXPECT_DOUBLE_EQ(log.qddot(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(log.tau(1, 0), 8.0);
  EXPECT_EQ(log.qdot.size(), 0);
}

TEST(ReadJointLog, IndicesWithAHeader) {
  test::TempDir dir;
  const std::string path = dir.Write("log.csv", kLog);
  LogFormat f = ByNames();
  f.columns.q = {At(1), Named("q2")};
  f.columns.tau = {At(6), At(5)};
  const JointLog log = ReadJointLog(path, f, 2);
  EXPECT_DOUBLE_EQ(log.q(0, 0), 0.10);
  EXPECT_DOUBLE_EQ(log.tau(0, 0), 6.0);
  EXPECT_DOUBLE_EQ(log.tau(0, 1), 5.0);
}

TEST(ReadJointLog, RowSelectionSkipsTheRowsOutside) {
  test::TempDir dir;
  // The first row has a bad time and the last is cut off: outside [1, 2],
  // neither is checked.
  const std::string path = dir.Write("log.csv",
                                     "time,q1,q2,dq1,dq2,tau1,tau2\n"
                                     "oops,0.10,0.20,1.0,2.0,5.0,6.0\n"
                                     "0.001,0.11,0.21,1.1,2.1,5.1,6.1\n"
                                     "0.002,0.12,0.22,1.2,2.2,5.2,6.2\n"
                                     "0.003,0.13,0.2");
  LogFormat f = ByNames();
  f.rows = std::make_pair(1L, 2L);
  const JointLog log = ReadJointLog(path, f, 2);
  ASSERT_EQ(log.t.size(), 2);
  EXPECT_DOUBLE_EQ(log.t(0), 0.001);
  EXPECT_DOUBLE_EQ(log.q(1, 1), 0.22);
}

TEST(ReadJointLog, ScalesTau) {
  test::TempDir dir;
  const std::string path = dir.Write("log.csv", kLog);
  LogFormat f = ByNames();
  f.tau_scale = test::Vec2(2.0, -0.5);
  const JointLog log = ReadJointLog(path, f, 2);
  EXPECT_DOUBLE_EQ(log.tau(1, 0), 10.2);
  EXPECT_DOUBLE_EQ(log.tau(1, 1), -3.05);
  EXPECT_DOUBLE_EQ(log.q(1, 0), 0.11);  // only tau
}

TEST(ReadJointLog, ToleratesSpacesQuotesCrLfBlankLinesAndAByteOrderMark) {
  test::TempDir dir;
  const std::string path = dir.Write("log.csv",
                                     "\xEF\xBB\xBF\"time\", q1 ,q2,dq1,dq2,tau1,tau2\r\n"
                                     "\r\n"
                                     " 0 , 0.1,\"0.2\",1,2,5,6\r\n"
                                     "   \r\n"
                                     "1e-3,0.11,0.21,1.1,2.1,5.1,\" 6.1 \"\r\n");
  const JointLog log = ReadJointLog(path, ByNames(), 2);
  ASSERT_EQ(log.t.size(), 2);
  EXPECT_DOUBLE_EQ(log.t(1), 0.001);
  EXPECT_DOUBLE_EQ(log.q(0, 1), 0.2);
  EXPECT_DOUBLE_EQ(log.tau(1, 1), 6.1);
}

// --- bad files: the field is the file, the message says line, column and what
// was expected.

/// kLog with line `line` (1-based) replaced by `text`.
std::string WithLine(int line, const std::string& text) {
  std::string out;
  int k = 0;
  for (size_t begin = 0; begin < sizeof kLog - 1;) {
    const size_t end = std::string(kLog).find('\n', begin) + 1;
    out += ++k == line ? text + "\n" : std::string(kLog + begin, kLog + end);
    begin = end;
  }
  return out;
}

void ExpectBadFile(const std::string& content, const std::string& expected,
                   const LogFormat& format = ByNames(), int joints = 2) {
  test::TempDir dir;
  const std::string path = dir.Write("bad.csv", content);
  ExpectInvalid([&] { ReadJointLog(path, format, joints); }, path, path + ": " + expected,
                Message::kEquals);
}

TEST(ReadJointLog, MissingFile) {
  test::TempDir dir;
  const std::string path = dir.File("none.csv");
  ExpectInvalid([&] { ReadJointLog(path, ByNames(), 2); }, path,
                path + ": cannot open the file (does it exist and is it readable?)");
  ExpectInvalid([&] { ReadJointLog(dir.path().string(), ByNames(), 2); }, dir.path().string(),
                "is a folder; expected a CSV file", Message::kStartsWithFieldHas);
}

TEST(ReadJointLog, NamedColumnNotInTheHeader) {
  LogFormat f = ByNames();
  f.columns.tau[1] = Named("tau3");
  ExpectBadFile(kLog,
                "line 1: no column \"tau3\" for tau of joint 2 (format.columns.tau[1]) in the "
                "header; it has \"time\", \"q1\", \"q2\", \"dq1\", \"dq2\", \"tau1\", \"tau2\"",
                f);
}

TEST(ReadJointLog, AmbiguousName) {
  ExpectBadFile(WithLine(1, "time,q1,q2,dq1,q1,tau1,tau2"),
                "line 1: the column name \"q1\" for q of joint 1 appears more than once in the "
                "header (columns 2 and 5); name it by index");
}

TEST(ReadJointLog, IndexBeyondTheRow) {
  LogFormat f = ByNames();
  f.columns.qdot[0] = At(7);
  ExpectBadFile(kLog,
                "line 1: column index 7 (0-based) for qdot of joint 1 (format.columns.qdot[0]) "
                "is beyond the 7 columns of this row",
                f);
  LogFormat g;
  g.header = false;
  g.columns.t = At(0);
  g.columns.q = {At(1)};
  g.columns.tau = {At(3)};
  ExpectBadFile("\n0,1,2\n1,2,3\n",
                "line 2: column index 3 (0-based) for tau of joint 1 (format.columns.tau[0]) is "
                "beyond the 3 columns of this row",
                g, 1);
}

TEST(ReadJointLog, BadCells) {
  ExpectBadFile(WithLine(3, "0.001,abc,0.21,1.1,2.1,5.1,6.1"),
                "line 3: column 2 \"q1\" (q of joint 1): expected a finite number, found \"abc\"");
  ExpectBadFile(WithLine(3, "0.001,0.11,0.21,1.1,2.1,5.1x,6.1"),
                "line 3: column 6 \"tau1\" (tau of joint 1): expected a finite number, found "
                "\"5.1x\"");
  ExpectBadFile(WithLine(4, "0.002,0.12,0.22,,2.2,5.2,6.2"),
                "line 4: column 4 \"dq1\" (qdot of joint 1): expected a finite number, found an "
                "empty cell");
  ExpectBadFile(WithLine(2, "0.000,0.10,nan,1.0,2.0,5.0,6.0"),
                "line 2: column 3 \"q2\" (q of joint 2): expected a finite number, found \"nan\"");
  ExpectBadFile(WithLine(5, "0.003,0.13,0.23,1.3,2.3,5.3,-inf"),
                "line 5: column 7 \"tau2\" (tau of joint 2): expected a finite number, found "
                "\"-inf\"");
  ExpectBadFile(WithLine(5, "0.003,0.13,0.23,1.3,2.3,5.3,1e999"),
                "line 5: column 7 \"tau2\" (tau of joint 2): expected a finite number, found "
                "\"1e999\"");
}

TEST(ReadJointLog, LineNumbersCountBlankLines) {
  ExpectBadFile(std::string("\n") + WithLine(3, "\n0.001,abc,0.21,1.1,2.1,5.1,6.1"),
                "line 5: column 2 \"q1\" (q of joint 1): expected a finite number, found \"abc\"");
}

TEST(ReadJointLog, RowWithAnotherNumberOfFields) {
  ExpectBadFile(WithLine(4, "0.002,0.12,0.22,1.2,2.2,5.2"),
                "line 4: expected 7 fields as the header (line 1), got 6");
  ExpectBadFile(WithLine(4, "0.002,0.12,0.22,1.2,2.2,5.2,6.2,"),
                "line 4: expected 7 fields as the header (line 1), got 8");
}

TEST(ReadJointLog, TimeNotStrictlyIncreasing) {
  ExpectBadFile(WithLine(4, "0.001,0.12,0.22,1.2,2.2,5.2,6.2"),
                "line 4: column 1 \"time\" (t): time 0.001 s is not after 0.001 s at line 3; "
                "expected strictly increasing times");
}

TEST(ReadJointLog, FewerThanTwoRows) {
  ExpectBadFile("time,q1,q2,dq1,dq2,tau1,tau2\n0,0,0,0,0,0,0\n",
                "expected at least 2 data rows, got 1");
  ExpectBadFile("", "no header line (the file is empty); expected the column names");
  LogFormat f = ByNames();
  f.rows = std::make_pair(2L, 2L);
  ExpectBadFile(kLog, "expected at least 2 data rows in format.rows, got 1", f);
}

TEST(ReadJointLog, MalformedCsv) {
  ExpectBadFile(WithLine(3, "0.001,\"0.11\"x,0.21,1.1,2.1,5.1,6.1"),
                "line 3: malformed CSV (error parsing data while strict checking enabled): a "
                "quote inside an unquoted field, or text after a closing quote");
  ExpectBadFile(std::string(kLog) + "0.004,\"0.1",
                "line 6: a quoted field is not closed before the end of the file");
}

// --- bad formats: the field is the format's, the message names the file.

void ExpectBadFormat(const LogFormat& format, int joints, const std::string& field,
                     const std::string& expected) {
  test::TempDir dir;
  const std::string path = dir.Write("log.csv", kLog);
  ExpectInvalid([&] { ReadJointLog(path, format, joints); }, field,
                field + ": " + expected + " (reading " + path + ")");
}

TEST(ReadJointLog, ColumnCountsMustMatchTheJoints) {
  ExpectBadFormat(ByNames(), 3, "format.columns.q", "expected 3 columns (one per joint), got 2");
  LogFormat f = ByNames();
  f.columns.qdot.pop_back();
  ExpectBadFormat(f, 2, "format.columns.qdot",
                  "expected 2 columns (one per joint, or none when not logged), got 1");
  f = ByNames();
  f.columns.tau.push_back(Named("tau3"));
  ExpectBadFormat(f, 2, "format.columns.tau", "expected 2 columns (one per joint), got 3");
  ExpectBadFormat(ByNames(), 0, "joints", "expected at least 1, got 0");
}

TEST(ReadJointLog, EachColumnByNameOrIndex) {
  LogFormat f = ByNames();
  f.columns.q[1] = {"q2", 2};
  ExpectBadFormat(f, 2, "format.columns.q[1]", "set either a name or a 0-based index, not both");
  f = ByNames();
  f.columns.t = {};
  ExpectBadFormat(f, 2, "format.columns.t", "set either a name or a 0-based index, got neither");
  f = ByNames();
  f.header = false;
  ExpectBadFormat(f, 2, "format.columns.t",
                  "the column \"time\" is named, but the format has no header: name it by index");
}

TEST(ReadJointLog, BadTauScale) {
  LogFormat f = ByNames();
  f.tau_scale = Vec::Ones(3);
  ExpectBadFormat(f, 2, "format.tau_scale", "expected 2 factors (one per joint) or none, got 3");
  f.tau_scale = test::Vec2(1.0, 0.0);
  ExpectBadFormat(f, 2, "format.tau_scale[1]", "0 must be finite and nonzero");
  f.tau_scale = test::Vec2(std::numeric_limits<double>::quiet_NaN(), 1.0);
  ExpectBadFormat(f, 2, "format.tau_scale[0]", "NaN must be finite and nonzero");
}

TEST(ReadJointLog, BadRows) {
  LogFormat f = ByNames();
  f.rows = std::make_pair(2L, 1L);
  ExpectBadFormat(f, 2, "format.rows", "expected 0 <= first <= last, got [2, 1]");
  f.rows = std::make_pair(-1L, 1L);
  ExpectBadFormat(f, 2, "format.rows", "expected 0 <= first <= last, got [-1, 1]");
  test::TempDir dir;
  const std::string path = dir.Write("log.csv", kLog);
  f.rows = std::make_pair(2L, 4L);
  ExpectInvalid(
      [&] { ReadJointLog(path, f, 2); }, "format.rows",
      "format.rows: [2, 4] is beyond the data rows of " + path + " (rows 0 to 3 after the header)");
}

}  // namespace
}  // namespace tsm
