#pragma once
// Spec and Gains as the other bindings take them.
#include <pybind11/pybind11.h>

#include <optional>

#include "tsm/spec/gains_spec.h"
#include "tsm/spec/problem_spec.h"

namespace tsm::python {

/// A tsm_tune.Gains: a gains file's content (as `tsm-tune SPEC.json` writes it).
struct PyGains {
  GainsDocument doc;
};

/// The spec with `gains` (None or a Gains) applied; SpecError when they do not fit.
ProblemSpec WithGains(const ProblemSpec& spec, const pybind11::object& gains);

/// None or a Gains as a document.
std::optional<GainsDocument> GainsOf(const pybind11::object& gains);

/// The `threads` argument of tune and robust: 0 (all cores, also for None)
/// to 256, as the CLI's --threads; InputError otherwise.
int ThreadsArgument(const std::optional<int>& threads);

}  // namespace tsm::python
