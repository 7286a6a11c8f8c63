#include "tsm/report/paper_report.h"

#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tsm/control/law_registry.h"
#include "tsm/io/atomic_file.h"
#include "tsm/report/gnuplot.h"

namespace tsm {
namespace {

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

// "1".."3" for the paper's figures, "—" for the added law.
std::string FigureLabel(int n) { return n == kAddedLaw ? "—" : std::to_string(n); }
// "Fig. 3: continuous_tsm", or the added law's name.
std::string RunTitle(const LawRuns& l) {
  return l.key == kAddedLaw ? l.law : "Fig. " + std::to_string(l.key) + ": " + l.law;
}

// Columns of ErrorTable for a 2-joint run: 1-2 e, 3-4 edot, 5-6 s, 7-8 tau.
// The log panels draw the run's bands (its spec's accuracy specs and SBand).
Figure TrajectoryFigure(const std::string& title, bool log_errors, const MetricThresholds& bands) {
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
      if (log_errors && row == 0) p.hlines = {bands.q_band(joint)};
      if (log_errors && row == 1) p.hlines = {bands.qdot_band(joint)};
      if (log_errors && row == 2) p.hlines = {bands.s_band(joint)};
      if (log_errors) {
        p.y_min = 1e-9;
        p.y_max = 10.0;
      }
      fig.panels.push_back(p);
    }
  }
  return fig;
}

std::string Percent(const std::optional<double>& fraction) {
  return fraction ? F(100.0 * *fraction, "%.2f %%") : "n/a";
}

// The γ sweep's conclusion; the sweep's γ = 1.49 is above the paper's bound.
std::string BestGammaSentence(const PaperStudy& study) {
  if (!study.best_gamma) return "No γ ≤ 1.48 holds all four settle times.";
  const GammaRun& best = study.gammas[*study.best_gamma];
  return "Best agreement among the γ the paper allows (γ ≤ 1.48): **γ = " + F(best.gamma, "%.4g") +
         "** (mean deviation " + Percent(best.mean_deviation) +
         "). Settling gets later as γ decreases; γ = 1.49 would agree slightly better still but "
         "breaks the paper's own γ ≤ 1.48 (eq. 41).";
}

struct Report {
  std::string md;
  void Line(const std::string& s = "") { md += s + "\n"; }
};

void AnalyticSection(const PaperStudy& study, Report& r) {
  const JointAnalysis& j = study.fig4_analysis.joints[0];
  r.Line("## 1. Analytic design of the Fig. 4 task (both joints identical)");
  r.Line();
  r.Line(
      "d̄ = 3, k1 = k2 = 16, η1 = η2 = 1, ρ = 0.2, β = 0.5, η3 = 0.1, γ = 1.48, specs |q̃| ≤ 0.001 "
      "rad, |q̃̇| ≤ 0.01 rad/s (docs/paper.md misprint 3).");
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

void Fig4Section(const PaperStudy& study, const std::string& out_dir, Report& r) {
  const SpecSimulation& sim = study.fig4;
  const JointAnalysis& design = study.fig4_analysis.joints[0];
  r.Line("## 2. Fig. 4: closed-loop simulation, paper vs tool");
  r.Line();
  r.Line("Continuous implementation, RK4 with dt = " + F(study.fig4_dt, "%g") +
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
         " N·m on joint 2 (joint 1's at t = 0, from q̃(0) = 3 rad; joint 2's as it reaches "
         "s = 0). Final-window "
         "max |q̃| = " +
         F(a.final_abs_q_error, "%.3g") + " rad against the eq. (42) bound " +
         F(design.bounds.q_error_bound, "%.3g") + " rad.");
  r.Line();
  RenderSvg(TrajectoryFigure("Fig. 4: continuous TSM (45) with disturbance 3 sin t", false,
                             sim.thresholds),
            ErrorTable(sim), out_dir + "/fig4.svg");
  RenderSvg(TrajectoryFigure("Fig. 4: errors and |s| against the spec bands and Delta (dashed)",
                             true, sim.thresholds),
            ErrorTable(sim), out_dir + "/fig4_log.svg");
  r.Line("![Fig. 4](fig4.svg)");
  r.Line();
  r.Line("![Fig. 4, errors on a log scale against the bands](fig4_log.svg)");
  r.Line();
}

// Which γ reproduces the paper best.
void GammaSweepSection(const PaperStudy& study, Report& r) {
  r.Line("### Which γ reproduces the paper's times");
  r.Line();
  r.Line(
      "| γ | settle q̃ j1 [s] | settle q̃ j2 [s] | settle q̃̇ j1 [s] | settle q̃̇ j2 [s] | "
      "mean \\|deviation\\| |");
  r.Line("|---|---|---|---|---|---|");
  for (const GammaRun& g : study.gammas) {
    r.Line("| " + F(g.gamma, "%.4g") + " | " + F(g.joints[0].settle_time_q) + " | " +
           F(g.joints[1].settle_time_q) + " | " + F(g.joints[0].settle_time_qdot) + " | " +
           F(g.joints[1].settle_time_qdot) + " | " + Percent(g.mean_deviation) + " |");
  }
  r.Line();
  r.Line(BestGammaSentence(study));
  r.Line();
}

// The 0.385 s figure under other readings.
void ReachTimeSection(const PaperStudy& study, Report& r) {
  const JointMetrics& a = study.fig4.joints[0];
  const JointMetrics& b = study.fig4.joints[1];
  const SpecSimulation& at1k = study.fig4_1khz;
  r.Line("### Why \"Δ reached at t = 0.385 s\" is not reproduced");
  r.Line();
  r.Line(
      "With the paper's own gains, |s| enters and then stays within Δ = 0.00032 at " +
      F(a.reach_time_s) + " s (joint 1) and " + F(b.reach_time_s) +
      " s (joint 2) in the continuous "
      "implementation, and at " +
      F(at1k.joints[0].reach_time_s) + " s / " + F(at1k.joints[1].reach_time_s) +
      " s sampled at 1 kHz. The reaching-law estimate of eq. (10) gives " +
      F(study.fig4_analysis.joints[0].reach_time_bound, "%.3f") +
      " s. None of these is near 0.385 s. "
      "The paper does not say how it integrated or sampled the law, nor how it read the time off "
      "its "
      "figure; since the tool reproduces the 2.56 s and 2.6 s settle times within 1 %, the error "
      "dynamics match, and the 0.385 s figure most likely measures something else (for example a "
      "different band, or the instant the plotted s becomes indistinguishable from zero at the "
      "figure's scale). We report it as not reproduced.");
  r.Line();
}

// The chattering table's rows of one law.
std::vector<std::pair<const char*, const SpecSimulation*>> ChatteringRuns(const LawRuns& l) {
  return {{"continuous, RK4 1e-4", &l.rk4_1e4},
          {"continuous, RK4 5e-5", &l.rk4_5e5},
          {"sampled 1 kHz", &l.sampled_1khz}};
}

void ChatteringTable(const PaperStudy& study, Report& r) {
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
  for (const LawRuns& l : study.laws) {
    for (const auto& [label, run] : ChatteringRuns(l)) {
      const std::vector<JointMetrics>& j = run->joints;
      r.Line("| " + FigureLabel(l.key) + " | " + l.law + " | " + label + " | " +
             F(j[0].chattering_index, "%.4g") + " | " + F(j[1].chattering_index, "%.4g") + " | " +
             F(j[0].tau_hf_rms, "%.3g") + " | " + F(j[1].tau_hf_rms, "%.3g") + " | " +
             F(j[0].peak_torque, "%.1f") + " |");
    }
  }
  r.Line();
}

void ChatteringFindings(const PaperStudy& study, Report& r) {
  // Joint 1's chattering index of one run of figure n.
  auto c = [&](int n, SpecSimulation LawRuns::*run) {
    return (study.law(n).*run).joints[0].chattering_index;
  };
  auto peak = [&](int n) { return study.law(n).rk4_1e4.joints[0].peak_torque; };
  const auto rk4_1e4 = &LawRuns::rk4_1e4, rk4_5e5 = &LawRuns::rk4_5e5;
  const auto sampled = &LawRuns::sampled_1khz;
  r.Line(
      "Measured (joint 1): in the continuous implementation the discontinuous law (43) chatters at "
      "the integration step — its index is " +
      F(c(1, rk4_1e4), "%.3g") + " N·m/s at dt = 1e-4 and " + F(c(1, rk4_5e5), "%.3g") +
      " at dt = 5e-5, so it does not converge (it grows as the step shrinks) — while (44) and "
      "(45) give " +
      F(c(2, rk4_1e4), "%.3g") + " and " + F(c(3, rk4_1e4), "%.3g") +
      " N·m/s, the variation of the smooth feed-forward torque: the paper's claims for Figs. 1–3 "
      "hold for the continuous-time laws. Sampled at 1 kHz, (45) with ρ = 0.2 behaves almost like "
      "sign(s) near s = 0 and chatters too: " +
      F(c(3, sampled), "%.3g") + " N·m/s, " + F(c(3, sampled) / c(3, rk4_1e4), "%.0f") +
      "× its continuous-time value and " + F(c(1, sampled) / c(3, sampled), "%.1f") +
      "× below (43) sampled at the same rate, while (44) stays smooth (" +
      F(c(2, sampled), "%.3g") +
      " N·m/s). \"Chattering-free\" is a property of the continuous-time law, not of its digital "
      "implementation. The double-power law (" +
      FindLaw(study.law(kAddedLaw).law)->formula +
      ", problems/yu2005_double_power.json: the Fig. 3 gains with α = 1.5; not in the paper) "
      "chatters like (45), " +
      F(c(kAddedLaw, rk4_1e4), "%.3g") + " N·m/s in continuous time and " +
      F(c(kAddedLaw, sampled), "%.3g") +
      " N·m/s sampled at 1 kHz, since near s = 0 both are dominated by k2 sig(s)^ρ; its α term "
      "raises the initial torque peak from " +
      F(peak(3), "%.0f") + " to " + F(peak(kAddedLaw), "%.0f") + " N·m.");
  r.Line();
}

// |s| of joint 1 under each law, from each law's continuous run: column
// 1 + i is laws[i].
Figure DecayFigure(const PaperStudy& study, DataTable& decay) {
  std::vector<PlotSeries> series;
  for (const LawRuns& l : study.laws) {
    const std::vector<StepRecord>& traj = l.continuous.trajectory;
    for (size_t k = 0; k < traj.size(); ++k) {
      if (decay.size() <= k) decay.push_back({traj[k].t});
      decay[k].push_back(traj[k].s(0));
    }
    series.push_back({static_cast<int>(series.size()) + 1, RunTitle(l)});
  }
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
  return fig;
}

void FiniteTimeSection(const PaperStudy& study, const std::string& out_dir, Report& r) {
  r.Line(
      "Finite-time vs asymptotic: the instant after which |s| stays below each band (RK4, dt = "
      "1e-5, joint 1):");
  r.Line();
  r.Line(
      "| figure | law | \\|s\\| ≤ 1e-2 [s] | \\|s\\| ≤ 1e-4 [s] | \\|s\\| ≤ 1e-6 [s] | "
      "time from 1e-2 to 1e-4 |");
  r.Line("|---|---|---|---|---|---|");
  for (const LawRuns& l : study.laws) {
    const auto& t = l.decay_reach;
    const std::string gap = t[0] && t[1] ? F(*t[1] - *t[0], "%.4f s") : "n/a";
    r.Line("| " + FigureLabel(l.key) + " | " + l.law + " | " + F(t[0]) + " | " + F(t[1]) + " | " +
           F(t[2]) + " | " + gap + " |");
  }
  r.Line();
  r.Line(
      "Under (43) and (45) |s| falls from 1e-2 to 1e-4 within about a millisecond: s reaches zero "
      "in finite time, and what remains is the integrator's floor (it shrinks with the step). "
      "Under (44) the bands are passed at evenly spaced times on a log scale — exponential, i.e. "
      "asymptotic, approach, independent of the step.");
  r.Line();
  DataTable decay;
  const Figure fig = DecayFigure(study, decay);
  RenderSvg(fig, decay, out_dir + "/s_decay.svg");
  r.Line("![|s| under each law](s_decay.svg)");
  r.Line();
  r.Line(
      "A caveat on (43) in the continuous implementation: RK4 applied to sign(s) settles into a "
      "discrete sliding regime with a small offset of s (the plateau near 1e-4 above, which "
      "shrinks with the step), so torques observed at step ends can look smooth for a while and "
      "then switch every step. The sampled implementation is the physically meaningful one for "
      "this law; both are shown.");
  r.Line();
}

void LawFigures(const PaperStudy& study, const std::string& out_dir, Report& r) {
  for (const LawRuns& l : study.laws) {
    const std::string stem = l.key == kAddedLaw ? l.law : "fig" + std::to_string(l.key);
    const std::string title = RunTitle(l);
    RenderSvg(TrajectoryFigure(title + ", continuous", false, l.continuous.thresholds),
              ErrorTable(l.continuous), out_dir + "/" + stem + ".svg");
    RenderSvg(TrajectoryFigure(title + ", sampled at 1 kHz", false, l.sampled_1khz.thresholds),
              ErrorTable(l.sampled_1khz), out_dir + "/" + stem + "_1khz.svg");
    r.Line("![" + title + ", continuous](" + stem + ".svg)");
    r.Line();
    r.Line("![" + title + ", sampled at 1 kHz](" + stem + "_1khz.svg)");
    r.Line();
  }
}

}  // namespace

void WritePaperReport(const PaperStudy& study, const std::string& out_dir) {
  MakeOutputFolder(out_dir);
  Report r;
  r.Line("# Reproduction of Yu, Yu, Shirinzadeh & Man (2005), Section 5");
  r.Line();
  r.Line("Generated by `tsm-paper-report -o " + out_dir +
         "` (tsm-tune " TSM_VERSION
         ") from problems/yu2005_fig{1,2,3,4}.json and problems/yu2005_double_power.json. Do not "
         "edit: regenerate.");
  r.Line();
  AnalyticSection(study, r);
  Fig4Section(study, out_dir, r);
  GammaSweepSection(study, r);
  ReachTimeSection(study, r);
  ChatteringTable(study, r);
  ChatteringFindings(study, r);
  FiniteTimeSection(study, out_dir, r);
  LawFigures(study, out_dir, r);
  WriteFileAtomically(out_dir + "/README.md", r.md);
}

}  // namespace tsm
