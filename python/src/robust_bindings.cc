// tsm_tune.robust and its Study: `tsm-tune robust`, with the summary as a
// dict (summary.json) and the per-sample records as a NumPy structured array.
#include <pybind11/numpy.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>

#include "bindings.h"
#include "interruptible.h"
#include "json_object.h"
#include "spec_bindings.h"
#include "tsm/common/error.h"
#include "tsm/common/thread_pool.h"
#include "tsm/io/atomic_file.h"
#include "tsm/report/robust_report.h"
#include "tsm/report/robust_summary_report.h"
#include "tsm/sim/metric_table.h"
#include "tsm/study/robust_merge.h"
#include "tsm/study/robust_run.h"
#include "tsm/study/robust_summary.h"

namespace py = pybind11;

namespace tsm::python {
namespace {

struct Study {
  py::object summary, records, samples;
  std::vector<std::string> variants;
  std::optional<std::string> output;
  py::list rejected;  ///< checkpoint lines dropped and run again: {"message", "index"}
};

/// A fresh folder under the system's temporary directory, removed with the object.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::string name = (std::filesystem::temp_directory_path() / "tsm_tune_robust_XXXXXX").string();
    if (!mkdtemp(name.data())) throw OutputError("cannot create a temporary folder " + name);
    path_ = name;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// One row per (sample, variant): index, variant, status, then every
/// JointMetrics field and max_lumped_disturbance as (dof,) float64, with a
/// time not held or a value JSON cannot hold as +inf.
py::object RecordsArray(const std::vector<SampleRecord>& records, int dof) {
  std::vector<Metric> stored;  // every JointMetrics field, in the metric table's order
  std::vector<std::string> metrics;
  for (const MetricInfo& i : MetricTable()) {
    if (!IsStored(i)) continue;
    stored.push_back(i.id);
    metrics.emplace_back(i.name);
  }
  metrics.push_back(std::string(Info(Metric::kMaxLumpedDisturbance).name));
  size_t rows = 0;
  for (const SampleRecord& r : records) rows += r.variants.size();
  std::vector<std::uint64_t> index;
  std::vector<std::int32_t> variant;
  py::list status;
  std::vector<std::vector<double>> values(metrics.size());
  for (const SampleRecord& r : records) {
    for (size_t v = 0; v < r.variants.size(); ++v) {
      const VariantRecord& vr = r.variants[v];
      index.push_back(r.index);
      variant.push_back(static_cast<std::int32_t>(v));
      status.append(vr.status);
      for (int j = 0; j < dof; ++j) {
        for (size_t k = 0; k < stored.size(); ++k) {
          const double x = ValueOr(stored[k], vr.joints[j], INFINITY);
          values[k].push_back(std::isfinite(x) ? x : INFINITY);
        }
        values.back().push_back(vr.max_lumped_disturbance(j));
      }
    }
  }
  const py::module_ np = py::module_::import("numpy");
  py::list fields;
  fields.append(py::make_tuple("index", "u8"));
  fields.append(py::make_tuple("variant", "i4"));
  fields.append(py::make_tuple("status", "U32"));
  for (const std::string& name : metrics) fields.append(py::make_tuple(name, "f8", dof));
  py::object out = np.attr("zeros")(rows, np.attr("dtype")(fields));
  const auto n = static_cast<py::ssize_t>(rows);
  out.attr("__setitem__")("index", py::array_t<std::uint64_t>(n, index.data()));
  out.attr("__setitem__")("variant", py::array_t<std::int32_t>(n, variant.data()));
  out.attr("__setitem__")("status", status);
  for (size_t k = 0; k < metrics.size(); ++k) {
    out.attr("__setitem__")(
        metrics[k], py::array_t<double>({n, static_cast<py::ssize_t>(dof)}, values[k].data()));
  }
  return out;
}

RobustStudy StudyOf(const ProblemSpec& spec, const py::object& gains,
                    std::optional<std::uint64_t> samples, std::optional<std::uint64_t> seed,
                    const std::vector<py::object>& compare,
                    const std::vector<std::string>& engines) {
  RobustnessSetup setup = MakeRobustnessSetup(spec);
  ApplyOverrides({samples, seed, engines}, setup);
  std::vector<GainsDocument> others;
  for (const py::object& g : compare) {
    if (g.is_none()) throw InvalidArgument("compare", "expected tsm_tune.Gains, found None");
    others.push_back(*GainsOf(g));
  }
  return MakeRobustStudy(ControllerChoices(spec, GainsOf(gains), others), setup);
}

Study StudyResult(const RobustStudy& study, const RobustSummary& summary,
                  const CheckpointContent& content, int dof,
                  const std::optional<std::string>& output,
                  const std::vector<RejectedLine>& rejected) {
  Study out{ToPython(ToJson(summary)),
            RecordsArray(content.records, dof),
            py::list(),
            {},
            output,
            py::list()};
  for (const Variant& v : study.variants) out.variants.push_back(v.label());
  for (const RejectedLine& line : rejected) {
    py::dict d;
    d["message"] = line.message;
    d["index"] = line.index ? py::object(py::int_(*line.index)) : py::object(py::none());
    out.rejected.append(d);
  }
  py::list drawn;
  for (const SampleRecord& r : content.records) drawn.append(ToPython(r.sample));
  out.samples = drawn;
  return out;
}

Study Robust(const ProblemSpec& spec, const py::object& gains, std::optional<std::uint64_t> samples,
             std::optional<std::uint64_t> seed, std::optional<int> threads,
             const std::vector<py::object>& compare, const std::vector<std::string>& engines,
             const std::optional<std::string>& output, const py::object& progress) {
  const RobustStudy study = StudyOf(spec, gains, samples, seed, compare, engines);
  const int thread_count = ThreadsArgument(threads);
  std::optional<TemporaryFolder> temporary;
  if (!output) temporary.emplace();
  const std::string dir = output ? *output : temporary->path();
  MakeOutputFolder(dir);
  StudyRunOptions run;
  run.threads = ThreadCount(thread_count);
  Interruptible call(progress);
  run.stop = &call.stop();
  run.progress = call.Progress("samples");
  const auto [result, summary] = call.Run([&] {
    StudyRunResult r = RunRobustStudy(study, dir, run);
    if (!r.complete) return std::make_pair(std::move(r), RobustSummary{});
    RobustSummary s = output ? WriteRobustReport(dir, r.content, run.shard)
                             : SummarizeCheckpoint(r.content, run.shard);
    return std::make_pair(std::move(r), std::move(s));
  });
  if (!result.complete) RaiseInterrupted();
  return StudyResult(study, summary, result.content, spec.dof, output, result.rejected);
}

Study Merge(const std::vector<std::string>& dirs, const std::string& output,
            const ProblemSpec& spec, const py::object& gains, std::optional<std::uint64_t> samples,
            std::optional<std::uint64_t> seed, const std::vector<py::object>& compare,
            const std::vector<std::string>& engines, std::uint64_t verify,
            std::optional<int> threads) {
  const RobustStudy study = StudyOf(spec, gains, samples, seed, compare, engines);
  MergeOptions options;
  options.verify = verify;
  options.threads = ThreadCount(ThreadsArgument(threads));
  const MergeResult merged = [&] {
    py::gil_scoped_release release;
    return MergeCheckpoints(study, dirs, options);
  }();
  const RobustSummary summary = WriteMergedStudy(output, merged);
  return StudyResult(study, summary, merged.content, spec.dof, output, merged.rejected);
}

}  // namespace

void RegisterRobust(py::module_& m) {
  py::class_<Study>(m, "Study", "A finished robustness study.")
      .def_readonly("summary", &Study::summary, "summary.json as a dict")
      .def_readonly("records", &Study::records,
                    "One row per (sample, variant): index, variant, status and every metric "
                    "per joint (NumPy structured array)")
      .def_readonly("samples", &Study::samples, "The drawn parameters of each sample, by index")
      .def_readonly("variants", &Study::variants, "Variant labels, by records['variant']")
      .def_readonly("output", &Study::output, "The report folder, when one was written")
      .def_readonly("rejected", &Study::rejected,
                    "Lines of the output folder's checkpoint that were no valid record (torn, "
                    "edited, failing their checksum) and whose samples were run again: a list of "
                    "{'message': str, 'index': int or None}");
  m.def("robust", &Robust, py::arg("spec"), py::arg("gains") = py::none(),
        py::arg("samples") = py::none(), py::arg("seed") = py::none(),
        py::arg("threads") = py::none(), py::arg("compare") = std::vector<py::object>{},
        py::arg("engines") = std::vector<std::string>{}, py::arg("output") = py::none(),
        py::arg("progress") = py::none(),
        "The Monte-Carlo robustness study of `tsm-tune robust`. With `output`, the report folder "
        "is written there (and an interrupted run resumes from it); without, the study runs in a "
        "temporary folder that is removed. Ctrl-C stops it (KeyboardInterrupt).");
  m.def("merge", &Merge, py::arg("dirs"), py::arg("output"), py::arg("spec"),
        py::arg("gains") = py::none(), py::arg("samples") = py::none(),
        py::arg("seed") = py::none(), py::arg("compare") = std::vector<py::object>{},
        py::arg("engines") = std::vector<std::string>{},
        py::arg("verify") = kDefaultVerifiedRecords, py::arg("threads") = py::none(),
        "`tsm-tune merge`: the output folders of one study's shards (robust --shard K/N) "
        "combined into the report folder `output` one run would have written; `spec`, `gains`, "
        "`compare`, `samples`, `seed` and `engines` must be the shards' own. A line that is no "
        "record is recomputed (Study.rejected) and `verify` records chosen at random are "
        "recomputed and must be equal.");
}

}  // namespace tsm::python
