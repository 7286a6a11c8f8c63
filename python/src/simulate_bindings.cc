// tsm_tune.simulate and its Result: one closed-loop run, its trajectory as
// NumPy arrays (views of the result's own matrices) and its metrics.
#include <pybind11/eigen.h>

#include <Eigen/Dense>
#include <optional>

#include "bindings.h"
#include "interruptible.h"
#include "json_object.h"
#include "spec_bindings.h"
#include "tsm/common/error.h"
#include "tsm/common/format.h"
#include "tsm/control/law_registry.h"
#include "tsm/io/scenario_json.h"
#include "tsm/report/convergence_report.h"
#include "tsm/report/simulation_report.h"
#include "tsm/spec/engine_spec.h"
#include "tsm/study/convergence_check.h"

namespace py = pybind11;

namespace tsm::python {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The recorded trajectory, one row per record (spec.record_interval apart).
struct Result {
  std::string law;
  Eigen::VectorXd t;
  RowMatrix q, qdot, q_d, qdot_d, q_error, qdot_error, s, tau_cmd, tau, disturbance;
  nlohmann::json metrics;
};

Result MakeResult(const ProblemSpec& spec, const SpecSimulation& sim, nlohmann::json metrics) {
  const auto rows = static_cast<Eigen::Index>(sim.trajectory.size());
  Result r{sim.law, Eigen::VectorXd(rows), {}, {}, {}, {}, {}, {}, {}, {}, {},
           {},      std::move(metrics)};
  RowMatrix* columns[] = {&r.q,          &r.qdot, &r.q_d,     &r.qdot_d, &r.q_error,
                          &r.qdot_error, &r.s,    &r.tau_cmd, &r.tau,    &r.disturbance};
  for (RowMatrix* c : columns) c->resize(rows, spec.dof);
  for (Eigen::Index k = 0; k < rows; ++k) {
    const StepRecord& x = sim.trajectory[k];
    r.t(k) = x.t;
    const Vec* values[] = {&x.q,    &x.qdot, &x.ref.q,   &x.ref.qdot, &x.e,
                           &x.edot, &x.s,    &x.tau_cmd, &x.tau,      &x.disturbance};
    for (size_t c = 0; c < std::size(columns); ++c) columns[c]->row(k) = values[c]->transpose();
  }
  return r;
}

Result Simulate(const ProblemSpec& spec, const py::object& gains,
                const std::optional<std::string>& law, const std::optional<std::string>& engine,
                bool check_convergence, const py::object& scenario) {
  ProblemSpec s = WithGains(spec, gains);
  std::optional<Realisation> under;
  if (!scenario.is_none()) {
    if (law || check_convergence)
      throw InvalidArgument("scenario", "runs the spec's own law, without check_convergence");
    under = py::isinstance<py::str>(scenario)
                ? ReadScenarioFile(scenario.cast<std::string>(), s.dof)
                : ScenarioFromJson(FromPython(scenario, "scenario"), "scenario", s.dof);
  }
  if (law) {
    const std::vector<std::string> names = LawNames();
    if (std::find(names.begin(), names.end(), *law) == names.end())
      throw InvalidArgument("law",
                            "expected one of " + JoinNames(names) + ", found \"" + *law + "\"");
  }
  if (engine) SelectEngine(s, *engine);
  Interruptible call{py::none()};
  return call.Run([&] {
    const SpecSimulation sim = under ? SimulateSample(s, ToSample(*under), /*record=*/true)
                                     : SimulateSpec(s, law.value_or(""), /*record=*/true);
    nlohmann::json metrics = ToJson(s, sim);
    if (check_convergence) metrics["convergence"] = ToJson(CheckConvergence(s, sim));
    return MakeResult(s, sim, std::move(metrics));
  });
}

}  // namespace

void RegisterSimulate(py::module_& m) {
  py::class_<Result> result(m, "Result",
                            "One closed-loop run: arrays of n_steps rows (x n_joints), read-only "
                            "views of the result, and the metrics of `simulate --json`.");
  result.def_property_readonly("law", [](const Result& r) { return r.law; })
      .def_property_readonly(
          "t", [](const Result& r) -> const Eigen::VectorXd& { return r.t; },
          py::return_value_policy::reference_internal, "time [s]")
      .def_property_readonly("metrics", [](const Result& r) { return ToPython(r.metrics); });
  const std::pair<const char*, RowMatrix Result::*> arrays[] = {
      {"q", &Result::q},
      {"qdot", &Result::qdot},
      {"q_d", &Result::q_d},
      {"qdot_d", &Result::qdot_d},
      {"q_error", &Result::q_error},
      {"qdot_error", &Result::qdot_error},
      {"s", &Result::s},
      {"tau_cmd", &Result::tau_cmd},
      {"tau", &Result::tau},
      {"disturbance", &Result::disturbance}};
  for (const auto& [name, member] : arrays) {
    result.def_property_readonly(
        name, [member = member](const Result& r) -> const RowMatrix& { return r.*member; },
        py::return_value_policy::reference_internal);
  }
  m.def("simulate", &Simulate, py::arg("spec"), py::arg("gains") = py::none(),
        py::arg("law") = py::none(), py::arg("engine") = py::none(),
        py::arg("check_convergence") = false, py::arg("scenario") = py::none(),
        "One closed-loop run of the spec's controller (or `gains`, or another `law`), recorded "
        "every spec record_interval; `simulate --json` as result.metrics. `scenario` (a "
        "falsifier's worst.json, as a path or its dict) runs it under that case, as "
        "`simulate --scenario`.");
}

}  // namespace tsm::python
