#pragma once
// The files of `tsm-tune excite EXC.json -o DIR`:
//  - excitation.csv: t, q1..qn, qdot1..qdotn, qddot1..qddotn over one period
//    at the spec's rate_hz, plus the instant t = period (s, rad, rad/s, rad/s²);
//  - excitation.json: the Fourier coefficients, q0, ω_f, period, harmonics,
//    the condition numbers (design and random start), the base parameters,
//    each joint's peaks against its limits, the state at t = 0, the seed and
//    the evaluations;
//  - reference.json: the trajectory as a problem spec's "reference" object.
//    The problem specs' reference types are "sinusoid", "sinusoids",
//    "setpoint" and "quintic" (tsm/spec/reference_spec.cc); a Fourier series
//    is exactly a "sinusoids" reference with one term per harmonic, so that
//    is what the file holds (no table: q_d, q̇_d and q̈_d stay analytic).
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/identify/excitation.h"
#include "tsm/spec/excitation_spec.h"

namespace tsm {

/// excitation.json.
nlohmann::json ExcitationJson(const ExcitationSpec& spec, const ExcitationResult& result);

/// The problem-spec reference object of `trajectory`: {"type": "sinusoids",
/// "offset": q0, "terms": [{"amplitude", "omega", "phase"} per harmonic]}.
nlohmann::json ExcitationReference(const FourierTrajectory& trajectory);

/// excitation.csv: one period at `rate_hz` [Hz] (instants k / rate_hz below
/// the period) and the instant t = period.
std::string ExcitationCsv(const FourierTrajectory& trajectory, double rate_hz);

/// A summary for the terminal: condition numbers, base parameters, peaks per joint.
std::string FormatExcitationSummary(const ExcitationSpec& spec, const ExcitationResult& result);

/// Writes the three files into `dir` (created if missing), each atomically.
void WriteExcitationReport(const std::string& dir, const ExcitationSpec& spec,
                           const ExcitationResult& result);

}  // namespace tsm
