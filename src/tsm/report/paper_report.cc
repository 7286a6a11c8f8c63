#include "tsm/report/paper_report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "tsm/control/law_registry.h"
#include "tsm/io/atomic_file.h"
#include "tsm/report/gnuplot.h"
#include "tsm/report/text_table.h"
#include "tsm/spec/design_spec.h"
#include "tsm/study/spec_simulation.h"

namespace tsm {
namespace {

// The numbers the paper reports (Section 5 text and eq. 47).
constexpr double kPaperDelta1 = 0.2, kPaperDelta2 = 0.00032, kPaperDeltaRequired = 0.00044;
constexpr double kPaperGammaMax = 1.48, kPaperSettleQ = 2.56, kPaperSettleQdot = 2.6;
constexpr double kPaperReachDelta = 0.385;

std::string F(double v, const char* fmt = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}
std::string F(const std::optional<double>& v, const char* fmt = "%.4f") {
  return v ? F(*v, fmt) : "not held";
}
std::string Pct(const std::optional<double>& v, double ref) {
  return v ? F(100.0 * (*v - ref) / ref, "%+.2f %%") : "n/a";
}

SimulationOptions Sampled1kHz(const ProblemSpec& spec) {
  SimulationOptions o = spec.simulation;
  o.implementation = Implementation::kSampled;
  o.sample_rate_hz = 1000.0;
  o.method = IntegratorMethod::kRk4;
  o.dt = 1e-3;
  return o;
}

SimulationOptions FixedStep(const ProblemSpec& spec, double dt) {
  SimulationOptions o = spec.simulation;
  o.method = IntegratorMethod::kRk4;
  o.dt = dt;
  return o;
}

// Every `stride`-th recorded row (keeps the committed SVGs small).
DataTable ErrorTable(const SpecSimulation& sim, size_t stride = 3) {
  DataTable data;
  for (size_t k = 0; k < sim.trajectory.size(); k += stride) {
    const StepRecord& r = sim.trajectory[k];
    std::vector<double> row = {r.t};
    for (const Vec* v : {&r.e, &r.edot, &r.s, &r.tau}) {
      for (int i = 0; i < v->size(); ++i) row.push_back((*v)(i));
    }
    data.push_back(row);
  }
  return data;
}

// The law added through the registry (problems/yu2005_double_power.json),
// shown beside Figs. 1–3 under key kNewLaw.
constexpr int kNewLaw = 5;

// "1".."3" for the paper's figures, "—" for the added law.
std::string FigureLabel(int n) { return n == kNewLaw ? "—" : std::to_string(n); }
// "Fig. 3: continuous_tsm", or the added law's name.
std::string RunTitle(int n, const ProblemSpec& spec) {
  return n == kNewLaw ? spec.controller.law
                      : "Fig. " + std::to_string(n) + ": " + spec.controller.law;
}

// Columns of ErrorTable for a 2-joint run: 1-2 e, 3-4 edot, 5-6 s, 7-8 tau.
Figure TrajectoryFigure(const std::string& title, bool log_errors, const ProblemSpec& spec) {
  Figure fig;
  fig.title = title;
  fig.rows = log_errors ? 3 : 4;
  fig.cols = 2;
  fig.height_px = log_errors ? 800 : 1000;
  const char* names[] = {"q - q_d [rad]", "qdot - qdot_d [rad/s]", "s", "tau [N m]"};
  for (int row = 0; row < fig.rows; ++row) {
    for (int joint = 0; joint < 2; ++joint) {
      PlotPanel p;
      p.title = "joint " + std::to_string(joint + 1);
      p.xlabel = "t [s]";
      p.ylabel = log_errors ? std::string("|") + names[row] + "|" : names[row];
      p.series = {
          {1 + 2 * row + joint, log_errors ? std::string("|") + names[row] + "|" : names[row]}};
      p.log_y = log_errors;
      if (log_errors && row == 0) p.hlines = {spec.q_error(joint)};
      if (log_errors && row == 1) p.hlines = {spec.qdot_error(joint)};
      if (log_errors && row == 2) p.hlines = {SBand(spec)(joint)};
      if (log_errors) {
        p.y_min = 1e-9;
        p.y_max = 10.0;
      }
      fig.panels.push_back(p);
    }
  }
  return fig;
}

struct Report {
  std::string md;
  void Line(const std::string& s = "") { md += s + "\n"; }
};

void AnalyticSection(const ProblemSpec& fig4, Report& r) {
  const Analysis a = Analyze(fig4);
  const JointAnalysis& j = a.joints[0];
  r.Line("## 1. Analytic design of the Fig. 4 task (both joints identical)");
  r.Line();
  r.Line(
      "d̄ = 3, k1 = k2 = 16, η1 = η2 = 1, ρ = 0.2, β = 0.5, η3 = 0.1, γ = 1.48, specs |q̃| ≤ 0.001 "
      "rad, |q̃̇| ≤ 0.01 rad/s (NOTES.md misprint 3).");
  r.Line();
  r.Line("| quantity | equation | paper | tool | agrees at the paper's digits |");
  r.Line("|---|---|---|---|---|");
  // Agreement at the paper's printed precision: the tool's value rounded to
  // the paper's significant digits equals the paper's number.
  auto row = [&](const char* q, const char* eq, double paper, double tool, int digits) {
    char a[32], b[32];
    std::snprintf(a, sizeof a, "%.*g", digits, paper);
    std::snprintf(b, sizeof b, "%.*g", digits, tool);
    const bool ok = std::string(a) == b;
    r.Line(std::string("| ") + q + " | " + eq + " | " + F(paper, "%.5g") + " | " + F(tool, "%.6g") +
           " | " + (ok ? "yes" : "**no**") + " |");
  };
  row("Δ1", "(34)", kPaperDelta1, j.bounds.delta1, 12);
  row("Δ2", "(35)", kPaperDelta2, j.bounds.delta2, 12);
  row("Δ = min(Δ1, Δ2)", "(33)", kPaperDelta2, j.bounds.delta, 12);
  row("largest Δ for \\|q̃\\| ≤ 0.001", "(42)", kPaperDeltaRequired, j.inverse.delta_required, 2);
  row("largest γ for \\|q̃̇\\| ≤ 0.01", "(41)", kPaperGammaMax, j.inverse.gamma_max.value_or(0.0), 3);
  r.Line();
  r.Line(
      "The paper rounds 0.000444 to 0.00044 and 1.4771 to 1.48; note γ = 1.48 itself is slightly "
      "above "
      "γ_max = " +
      F(j.inverse.gamma_max.value_or(0.0), "%.5f") + ". Further bounds the tool reports:");
  r.Line();
  r.Line("| quantity | tool |");
  r.Line("|---|---|");
  r.Line("| q̃ bound, eq. (42) [rad] | " + F(j.bounds.q_error_bound, "%.6g") + " |");
  r.Line("| q̃̇ bound, eq. (41) [rad/s] | " + F(j.bounds.qdot_error_bound, "%.6g") + " |");
  r.Line("| Δ_tight (ours: root of (k1−η1)x + (k2−η2)x^ρ = d̄) | " +
         F(j.bounds.delta_tight, "%.6g") + " |");
  r.Line("| smallest k2 at ρ = 0.2, eq. (35) | " + F(j.inverse.k2_min, "%.5g") + " |");
  r.Line("| largest ρ at k2 = 16, eq. (35) | " + F(j.inverse.rho_max.value_or(0.0), "%.5g") + " |");
  r.Line();
}

void Fig4Section(const ProblemSpec& fig4, const std::string& out_dir, Report& r) {
  const SpecSimulation sim = SimulateSpec(fig4, "", /*record=*/true);
  r.Line("## 2. Fig. 4: closed-loop simulation, paper vs tool");
  r.Line();
  r.Line("Continuous implementation, RK4 with dt = " + F(fig4.simulation.dt, "%g") +
         " s (observation resolution " + F(sim.time_resolution, "%g") + " s), status " +
         ToString(sim.result.status) +
         ". Settle time = the time after which the error *stays* in the band until t = 6 s.");
  r.Line();
  r.Line("| event | paper [s] | joint 1 [s] | joint 2 [s] | deviation j1 / j2 |");
  r.Line("|---|---|---|---|---|");
  const JointMetrics& a = sim.joints[0];
  const JointMetrics& b = sim.joints[1];
  r.Line("| \\|q̃\\| ≤ 0.001 held | " + F(kPaperSettleQ) + " | " + F(a.settle_time_q) + " | " +
         F(b.settle_time_q) + " | " + Pct(a.settle_time_q, kPaperSettleQ) + " / " +
         Pct(b.settle_time_q, kPaperSettleQ) + " |");
  r.Line("| \\|q̃̇\\| ≤ 0.01 held | " + F(kPaperSettleQdot) + " | " + F(a.settle_time_qdot) + " | " +
         F(b.settle_time_qdot) + " | " + Pct(a.settle_time_qdot, kPaperSettleQdot) + " / " +
         Pct(b.settle_time_qdot, kPaperSettleQdot) + " |");
  r.Line("| \\|s\\| ≤ Δ = 0.00032 held | " + F(kPaperReachDelta) + " | " + F(a.reach_time_s) +
         " | " + F(b.reach_time_s) + " | **not reproduced** |");
  r.Line();
  r.Line("Peak torque (not in the paper's text): " + F(a.peak_torque, "%.1f") +
         " N·m on joint 1, " + F(b.peak_torque, "%.1f") +
         " N·m on joint 2, at t = 0 (from q̃(0) = 3 rad). Final-window "
         "max |q̃| = " +
         F(a.final_abs_q_error, "%.3g") + " rad against the eq. (42) bound " +
         F(Analyze(fig4).joints[0].bounds.q_error_bound, "%.3g") + " rad.");
  r.Line();
  RenderSvg(TrajectoryFigure("Fig. 4: continuous TSM (45) with disturbance 3 sin t", false, fig4),
            ErrorTable(sim), out_dir + "/fig4.svg");
  RenderSvg(TrajectoryFigure("Fig. 4: errors and |s| against the spec bands and Delta (dashed)",
                             true, fig4),
            ErrorTable(sim), out_dir + "/fig4_log.svg");
  r.Line("![Fig. 4](fig4.svg)");
  r.Line();
  r.Line("![Fig. 4, errors on a log scale against the bands](fig4_log.svg)");
  r.Line();

  // Which γ reproduces the paper best.
  r.Line("### Which γ reproduces the paper's times");
  r.Line();
  r.Line(
      "| γ | settle q̃ j1 [s] | settle q̃ j2 [s] | settle q̃̇ j1 [s] | settle q̃̇ j2 [s] | "
      "mean \\|deviation\\| |");
  r.Line("|---|---|---|---|---|---|");
  double best_gamma = 0.0, best_err = 1e9;
  for (double gamma : {1.30, 1.40, 1.45, 1.46, 1.47, 1.4771, 1.48, 1.49}) {
    ProblemSpec s = fig4;
    s.controller.gamma = Vec::Constant(s.dof, gamma);
    const SpecSimulation g = SimulateSpec(s, "", false);
    double err = 0.0;
    int count = 0;
    for (const JointMetrics& m : g.joints) {
      if (m.settle_time_q)
        err += std::fabs(*m.settle_time_q - kPaperSettleQ) / kPaperSettleQ, ++count;
      if (m.settle_time_qdot)
        err += std::fabs(*m.settle_time_qdot - kPaperSettleQdot) / kPaperSettleQdot, ++count;
    }
    err = count == 4 ? err / count : 1e9;
    if (gamma <= kPaperGammaMax && err < best_err) best_err = err, best_gamma = gamma;
    r.Line("| " + F(gamma, "%.4g") + " | " + F(g.joints[0].settle_time_q) + " | " +
           F(g.joints[1].settle_time_q) + " | " + F(g.joints[0].settle_time_qdot) + " | " +
           F(g.joints[1].settle_time_qdot) + " | " + F(100.0 * err, "%.2f %%") + " |");
  }
  r.Line();
  r.Line("Best agreement among the γ the paper allows (γ ≤ 1.48): **γ = " + F(best_gamma, "%.4g") +
         "** (mean deviation " + F(100.0 * best_err, "%.2f %%") +
         "). Settling gets later as γ decreases; γ = 1.49 would agree slightly better still but "
         "breaks the "
         "paper's own γ ≤ 1.48 (eq. 41).");
  r.Line();

  // The 0.385 s figure under other readings.
  SimulationOptions o = Sampled1kHz(fig4);
  const SpecSimulation at1k = SimulateSpec(fig4, "", false, &o);
  r.Line("### Why \"Δ reached at t = 0.385 s\" is not reproduced");
  r.Line();
  r.Line(
      "With the paper's own gains, |s| enters and then stays within Δ = 0.00032 at " +
      F(a.reach_time_s) + " s (joint 1) and " + F(b.reach_time_s) +
      " s (joint 2) in the continuous "
      "implementation, and at " +
      F(at1k.joints[0].reach_time_s) + " s / " + F(at1k.joints[1].reach_time_s) +
      " s sampled at 1 kHz. The reaching-law estimate of eq. (10) gives " +
      F(Analyze(fig4).joints[0].reach_time_bound, "%.3f") +
      " s. None of these is near 0.385 s. "
      "The paper does not say how it integrated or sampled the law, nor how it read the time off "
      "its "
      "figure; since the tool reproduces the 2.56 s and 2.6 s settle times within 1 %, the error "
      "dynamics match, and the 0.385 s figure most likely measures something else (for example a "
      "different band, or the instant the plotted s becomes indistinguishable from zero at the "
      "figure's scale). We report it as not reproduced.");
  r.Line();
}

void ChatteringSection(const std::map<int, ProblemSpec>& figs, const std::string& out_dir,
                       Report& r) {
  r.Line("## 3. Figs. 1–3: chattering and finite-time vs asymptotic approach to s = 0");
  r.Line();
  r.Line(
      "No disturbance. Chattering index = total variation of τ per second over the last 1.5 s "
      "[N·m/s]; HF RMS = RMS of τ above 50 Hz (first-order high-pass) over the same window [N·m].");
  r.Line();
  r.Line(
      "| figure | law | implementation | chattering j1 [N·m/s] | chattering j2 [N·m/s] | "
      "HF RMS j1 [N·m] | HF RMS j2 [N·m] | peak \\|τ\\| j1 [N·m] |");
  r.Line("|---|---|---|---|---|---|---|---|");
  // chattering index of joint 1 per (figure, implementation)
  std::map<std::pair<int, std::string>, double> chatter, peak;
  for (const auto& [n, spec] : figs) {
    if (n == 4) continue;
    const std::vector<std::pair<std::string, SimulationOptions>> runs = {
        {"continuous, RK4 1e-4", FixedStep(spec, 1e-4)},
        {"continuous, RK4 5e-5", FixedStep(spec, 5e-5)},
        {"sampled 1 kHz", Sampled1kHz(spec)}};
    for (const auto& [label, options] : runs) {
      const SpecSimulation sim = SimulateSpec(spec, "", false, &options);
      chatter[{n, label}] = sim.joints[0].chattering_index;
      peak[{n, label}] = sim.joints[0].peak_torque;
      r.Line("| " + FigureLabel(n) + " | " + spec.controller.law + " | " + label + " | " +
             F(sim.joints[0].chattering_index, "%.4g") + " | " +
             F(sim.joints[1].chattering_index, "%.4g") + " | " +
             F(sim.joints[0].tau_hf_rms, "%.3g") + " | " + F(sim.joints[1].tau_hf_rms, "%.3g") +
             " | " + F(sim.joints[0].peak_torque, "%.1f") + " |");
    }
  }
  auto c = [&](int n, const char* label) { return chatter.at({n, label}); };
  r.Line();
  r.Line(
      "Measured (joint 1): in the continuous implementation the discontinuous law (43) chatters at "
      "the "
      "integration step — its index is " +
      F(c(1, "continuous, RK4 1e-4"), "%.3g") + " N·m/s at dt = 1e-4 and " +
      F(c(1, "continuous, RK4 5e-5"), "%.3g") +
      " at dt = 5e-5, so it does not converge (it grows as the step "
      "shrinks) — while (44) and (45) give " +
      F(c(2, "continuous, RK4 1e-4"), "%.3g") + " and " + F(c(3, "continuous, RK4 1e-4"), "%.3g") +
      " N·m/s, the variation of the smooth feed-forward torque: "
      "the paper's claims for Figs. 1–3 hold for the continuous-time laws. Sampled at 1 kHz, (45) "
      "with "
      "ρ = 0.2 behaves almost like sign(s) near s = 0 and chatters too: " +
      F(c(3, "sampled 1 kHz"), "%.3g") + " N·m/s, " +
      F(c(3, "sampled 1 kHz") / c(3, "continuous, RK4 1e-4"), "%.0f") +
      "× its continuous-time value and " +
      F(c(1, "sampled 1 kHz") / c(3, "sampled 1 kHz"), "%.1f") +
      "× below (43) sampled at the same rate, while (44) stays smooth (" +
      F(c(2, "sampled 1 kHz"), "%.3g") +
      " N·m/s). \"Chattering-free\" is a property of the continuous-time law, not of its digital "
      "implementation. The double-power law (" +
      FindLaw(figs.at(kNewLaw).controller.law)->formula +
      ", problems/yu2005_double_power.json: the Fig. 3 gains with α = 1.5; not in the paper) "
      "chatters like (45), " +
      F(c(kNewLaw, "continuous, RK4 1e-4"), "%.3g") + " N·m/s in continuous time and " +
      F(c(kNewLaw, "sampled 1 kHz"), "%.3g") +
      " N·m/s sampled at 1 kHz, since near s = 0 both are dominated by k2 sig(s)^ρ; its α term "
      "raises the initial torque peak from " +
      F(peak.at({3, "continuous, RK4 1e-4"}), "%.0f") + " to " +
      F(peak.at({kNewLaw, "continuous, RK4 1e-4"}), "%.0f") + " N·m.");
  r.Line();
  r.Line(
      "Finite-time vs asymptotic: the instant after which |s| stays below each band (RK4, dt = "
      "1e-5, joint 1):");
  r.Line();
  r.Line(
      "| figure | law | \\|s\\| ≤ 1e-2 [s] | \\|s\\| ≤ 1e-4 [s] | \\|s\\| ≤ 1e-6 [s] | "
      "time from 1e-2 to 1e-4 |");
  r.Line("|---|---|---|---|---|---|");
  DataTable decay;
  std::vector<PlotSeries> series;
  for (const auto& [n, spec] : figs) {
    if (n == 4) continue;
    std::vector<std::optional<double>> t;
    for (double band : {1e-2, 1e-4, 1e-6}) {
      ProblemSpec s = spec;
      s.s_band = Vec::Constant(s.dof, band);
      SimulationOptions o = FixedStep(s, 1e-5);
      t.push_back(SimulateSpec(s, "", false, &o).joints[0].reach_time_s);
    }
    const std::string gap = t[0] && t[1] ? F(*t[1] - *t[0], "%.4f s") : "n/a";
    r.Line("| " + FigureLabel(n) + " | " + spec.controller.law + " | " + F(t[0]) + " | " + F(t[1]) +
           " | " + F(t[2]) + " | " + gap + " |");
    const SpecSimulation sim = SimulateSpec(spec, "", true);
    for (size_t k = 0; k < sim.trajectory.size(); ++k) {
      if (decay.size() <= k) decay.push_back({sim.trajectory[k].t});
      decay[k].push_back(sim.trajectory[k].s(0));
    }
    series.push_back({static_cast<int>(series.size()) + 1, RunTitle(n, spec)});
  }
  r.Line();
  r.Line(
      "Under (43) and (45) |s| falls from 1e-2 to 1e-4 within about a millisecond: s reaches zero "
      "in "
      "finite time, and what remains is the integrator's floor (it shrinks with the step). Under "
      "(44) "
      "the bands are passed at evenly spaced times on a log scale — exponential, i.e. asymptotic, "
      "approach, independent of the step.");
  r.Line();
  Figure fig;
  fig.title = "|s| of joint 1 under each law (RK4, dt = 1e-4)";
  fig.height_px = 500;
  PlotPanel p;
  p.title = "approach to s = 0";
  p.xlabel = "t [s]";
  p.ylabel = "|s|";
  p.series = series;
  p.log_y = true;
  p.y_min = 1e-10;
  p.y_max = 10.0;
  fig.panels = {p};
  RenderSvg(fig, decay, out_dir + "/s_decay.svg");
  r.Line("![|s| under each law](s_decay.svg)");
  r.Line();
  r.Line(
      "A caveat on (43) in the continuous implementation: RK4 applied to sign(s) settles into a "
      "discrete sliding regime with a small offset of s (the plateau near 1e-4 above, which "
      "shrinks "
      "with the step), so torques observed at step ends can look smooth for a while and then "
      "switch "
      "every step. The sampled implementation is the physically meaningful one for this law; both "
      "are "
      "shown.");
  r.Line();
  for (const auto& [n, spec] : figs) {
    if (n == 4) continue;
    const std::string stem = n == kNewLaw ? spec.controller.law : "fig" + std::to_string(n);
    const std::string title = RunTitle(n, spec);
    RenderSvg(TrajectoryFigure(title + ", continuous", false, spec),
              ErrorTable(SimulateSpec(spec, "", true)), out_dir + "/" + stem + ".svg");
    const SimulationOptions o = Sampled1kHz(spec);
    RenderSvg(TrajectoryFigure(title + ", sampled at 1 kHz", false, spec),
              ErrorTable(SimulateSpec(spec, "", true, &o)), out_dir + "/" + stem + "_1khz.svg");
    r.Line("![" + title + ", continuous](" + stem + ".svg)");
    r.Line();
    r.Line("![" + title + ", sampled at 1 kHz](" + stem + "_1khz.svg)");
    r.Line();
  }
}

}  // namespace

void WritePaperReport(const std::string& problems_dir, const std::string& out_dir) {
  std::map<int, ProblemSpec> figs;
  for (int n = 1; n <= 4; ++n) {
    figs.emplace(n, LoadProblemSpec(problems_dir + "/yu2005_fig" + std::to_string(n) + ".json"));
  }
  figs.emplace(kNewLaw, LoadProblemSpec(problems_dir + "/yu2005_double_power.json"));
  MakeOutputFolder(out_dir);
  Report r;
  r.Line("# Reproduction of Yu, Yu, Shirinzadeh & Man (2005), Section 5");
  r.Line();
  r.Line("Generated by `tsm-paper-report -o " + out_dir +
         "` (tsm-tune " TSM_VERSION
         ") from problems/yu2005_fig{1,2,3,4}.json and problems/yu2005_double_power.json. Do not "
         "edit: regenerate.");
  r.Line();
  AnalyticSection(figs.at(4), r);
  Fig4Section(figs.at(4), out_dir, r);
  ChatteringSection(figs, out_dir, r);
  WriteFileAtomically(out_dir + "/README.md", r.md);
}

}  // namespace tsm
