// tsm_tune.falsify and its Falsification: `tsm-tune falsify`, with the worst
// case (worst.json) and the search's record (falsify.json) as dicts.
#include <optional>
#include <string>

#include "bindings.h"
#include "interruptible.h"
#include "json_object.h"
#include "spec_bindings.h"
#include "tsm/common/error.h"
#include "tsm/common/format.h"
#include "tsm/common/thread_pool.h"
#include "tsm/io/atomic_file.h"
#include "tsm/report/falsify_report.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/robustness_spec.h"

namespace py = pybind11;

namespace tsm::python {
namespace {

struct Falsification {
  double margin = 0.0;
  py::object worst, summary;
  std::vector<double> history;  ///< least margin so far, per evaluation
  std::optional<std::string> output;
};

Falsification FalsifyBinding(const ProblemSpec& spec, const py::object& gains, int budget,
                             std::uint64_t seed, const std::string& family, int segments,
                             bool compare_random, int random_samples, std::optional<int> threads,
                             const std::optional<std::string>& output, const py::object& progress) {
  const std::optional<FalsifyFamily> f = ParseFalsifyFamily(family);
  if (!f)
    throw InvalidArgument("family", "expected one of " + JoinNames(FalsifyFamilyNames()) +
                                        ", found \"" + family + "\"");
  if (budget < 10) throw InvalidArgument("budget", "expected at least 10 evaluations");
  if (segments < 1 || segments > 64) throw InvalidArgument("segments", "expected 1 to 64");
  ProblemSpec s = spec;
  if (const std::optional<GainsDocument> g = GainsOf(gains)) ApplyGains(*g, s);
  const RobustnessSetup setup = MakeRobustnessSetup(s);
  if (output) MakeOutputFolder(*output);
  ThreadPool pool(ThreadCount(ThreadsArgument(threads)));
  FalsifyOptions o;
  o.budget = budget;
  o.seed = seed;
  o.family = *f;
  o.segments = segments;
  o.compare_random = compare_random;
  o.random_samples = random_samples;
  o.pool = &pool;
  Interruptible call(progress);
  o.stop = &call.stop();
  const auto search = call.IntProgress("evaluations"), random = call.IntProgress("random samples");
  o.progress = [&](const std::string& what, int done, int total) {
    (what == "search" ? search : random)(done, total);
  };
  const FalsifyResult r = call.Run([&] { return Falsify(s, setup, o); });
  if (r.interrupted) RaiseInterrupted();
  if (output) WriteFalsifyReport(*output, s, r, o);
  const nlohmann::json summary = FalsifyJson(s, r, o);
  return {r.worst.margin.value, ToPython(WorstJson(s, r)), ToPython(summary),
          summary.at("history").get<std::vector<double>>(), output};
}

}  // namespace

void RegisterFalsify(py::module_& m) {
  py::class_<Falsification>(m, "Falsification", "The worst case a falsification found.")
      .def_readonly("margin", &Falsification::margin,
                    "The least margin found: (spec - achieved) / spec over joints and specs; < 0 "
                    "is a violation")
      .def_readonly("worst", &Falsification::worst,
                    "worst.json as a dict: the margin, the search coordinates and the scenario "
                    "(simulate(spec, scenario=...) replays it)")
      .def_readonly("summary", &Falsification::summary, "falsify.json as a dict")
      .def_readonly("history", &Falsification::history,
                    "The least margin found so far, per evaluation")
      .def_readonly("output", &Falsification::output, "The report folder, when one was written");
  m.def("falsify", &FalsifyBinding, py::arg("spec"), py::arg("gains") = py::none(),
        py::arg("budget") = 1000, py::arg("seed") = 1,
        py::arg("family") = std::string("piecewise_constant"), py::arg("segments") = 8,
        py::arg("compare_random") = true, py::arg("random_samples") = 0,
        py::arg("threads") = py::none(), py::arg("output") = py::none(),
        py::arg("progress") = py::none(),
        "The search of `tsm-tune falsify` for the run that violates the specs most. With "
        "`output`, worst.json, falsify.json and report.html are written there. Ctrl-C stops it "
        "(KeyboardInterrupt).");
}

}  // namespace tsm::python
