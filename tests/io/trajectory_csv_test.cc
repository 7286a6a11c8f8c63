// Tests for the trajectory CSV (tsm/io/trajectory_csv.h): header, column
// order per joint, one row per record, full precision.
#include "tsm/io/trajectory_csv.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace tsm {
namespace {

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

StepRecord Record(double t, int n, double base) {
  StepRecord r;
  r.t = t;
  auto v = [&](double offset) {
    Vec x(n);
    for (int i = 0; i < n; ++i) x(i) = base + offset + 0.1 * i;
    return x;
  };
  r.q = v(1);
  r.qdot = v(2);
  r.ref = {v(3), v(4), v(99)};
  r.e = v(5);
  r.edot = v(6);
  r.s = v(7);
  r.tau_cmd = v(8);
  r.tau = v(9);
  r.disturbance = v(10);
  return r;
}

TEST(TrajectoryCsv, HeaderPerJoint) {
  const std::string csv = TrajectoryCsv({Record(0.0, 2, 0.0)});
  const std::vector<std::string> lines = Split(csv, '\n');
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0],
            "t,q_1,qdot_1,qd_1,qdotd_1,e_1,edot_1,s_1,tau_cmd_1,tau_1,d_1,"
            "q_2,qdot_2,qd_2,qdotd_2,e_2,edot_2,s_2,tau_cmd_2,tau_2,d_2");
}

TEST(TrajectoryCsv, OneRowPerRecordInColumnOrder) {
  const std::vector<StepRecord> records = {Record(0.0, 2, 0.0), Record(0.001, 2, 10.0),
                                           Record(0.002, 2, 20.0)};
  const std::string csv = TrajectoryCsv(records);
  ASSERT_EQ(csv.back(), '\n');
  const std::vector<std::string> lines = Split(csv, '\n');
  ASSERT_EQ(lines.size(), 4u);
  for (size_t k = 0; k < records.size(); ++k) {
    const std::vector<std::string> cells = Split(lines[k + 1], ',');
    ASSERT_EQ(cells.size(), 21u) << lines[k + 1];
    EXPECT_DOUBLE_EQ(std::strtod(cells[0].c_str(), nullptr), records[k].t);
    for (int i = 0; i < 2; ++i) {
      for (int c = 0; c < 10; ++c) {
        // Column c of joint i holds base + (c + 1) + 0.1 i.
        const double expected = 10.0 * k + (c + 1) + 0.1 * i;
        EXPECT_DOUBLE_EQ(std::strtod(cells[1 + 10 * i + c].c_str(), nullptr), expected)
            << "row " << k << " joint " << i << " column " << c;
      }
    }
  }
}

TEST(TrajectoryCsv, KeepsTenSignificantDigits) {
  StepRecord r = Record(1.0 / 3.0, 1, 0.0);
  r.q(0) = 3.14159265358979;
  r.tau(0) = -1.234567890123e-7;
  const std::vector<std::string> lines = Split(TrajectoryCsv({r}), '\n');
  const std::vector<std::string> cells = Split(lines[1], ',');
  EXPECT_NEAR(std::strtod(cells[0].c_str(), nullptr), 1.0 / 3.0, 1e-9);
  EXPECT_EQ(cells[1], "3.141592654");
  EXPECT_NEAR(std::strtod(cells[9].c_str(), nullptr), -1.234567890123e-7, 1e-16);
}

TEST(TrajectoryCsv, NoRecordsGiveAHeaderOnly) { EXPECT_EQ(TrajectoryCsv({}), "t\n"); }

}  // namespace
}  // namespace tsm
