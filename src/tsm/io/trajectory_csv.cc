#include "tsm/io/trajectory_csv.h"

#include <cstdio>

namespace tsm {

std::string TrajectoryCsv(const std::vector<StepRecord>& records) {
  std::string out = "t";
  const int n = records.empty() ? 0 : static_cast<int>(records.front().q.size());
  static const char* const kColumns[] = {"q",    "qdot", "qd",      "qdotd", "e",
                                         "edot", "s",    "tau_cmd", "tau",   "d"};
  for (int i = 1; i <= n; ++i) {
    for (const char* c : kColumns) out += std::string(",") + c + "_" + std::to_string(i);
  }
  out += "\n";
  char buf[32];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.10g", v);
    out += buf;
  };
  for (const StepRecord& r : records) {
    std::snprintf(buf, sizeof buf, "%.9g", r.t);
    out += buf;
    for (int i = 0; i < n; ++i) {
      for (double v : {r.q(i), r.qdot(i), r.ref.q(i), r.ref.qdot(i), r.e(i), r.edot(i), r.s(i),
                       r.tau_cmd(i), r.tau(i), r.disturbance(i)}) {
        put(v);
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace tsm
