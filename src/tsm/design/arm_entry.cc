#include "tsm/design/arm_entry.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "tsm/common/format.h"
#include "tsm/design/coupling_extra.h"

namespace tsm {
namespace {

// A tube whose hull has not shrunk by kStallShrink in kStallSamples has
// reached what its grid can show: coarse cells give way to fine ones, fine
// ones to the fixed grid. Far from the set a coarse grid is enough (and
// cheap); near it, its rounding outgrows what the law contracts in a sample.
constexpr int kStallSamples = 100;
constexpr double kStallShrink = 0.01;
// The fixed grid: S's cells on S's domain times a power of 2, at most this.
constexpr double kMaxGridScale = 64.0;
// Once entered, a set on a coarse grid moves onto finer ones: at most this
// many times S's cells per axis (and never cells finer than S's).
constexpr int kMaxFineness = 2;
// Rounds of w̄ = d̄ + drift(w̄) + clipped(w̄) + reference term at one sample.
constexpr int kWBarRounds = 20;
constexpr double kWBarGrowth = 1.01;
// An estimate's lag error is raised to this over its fixed point once a set holds.
constexpr double kLagCover = 1.01;
// A delayed input's moves are taken at least this times d times the latest sample's.
constexpr double kAgeCover = 1.01;

Box2 Join(const Box2& a, const Box2& b) { return {hull(a.e, b.e), hull(a.edot, b.edot)}; }

Box2 HullOf(const std::vector<Box2>& boxes) {
  Box2 h = boxes.front();
  for (const Box2& b : boxes) h = Join(h, b);
  return h;
}

bool Inside(const Box2& x, const Box2& d) {
  return d.e.lower() < x.e.lower() && x.e.upper() < d.e.upper() &&
         d.edot.lower() < x.edot.lower() && x.edot.upper() < d.edot.upper();
}

Box2 Scaled(const Box2& d, double f) { return {f * d.e, f * d.edot}; }

std::vector<Box2> CellsOf(const Paving& p) {
  std::vector<Box2> out;
  out.reserve(p.count());
  p.ForEachMarked([&](const Box2& c) { out.push_back(c); });
  return out;
}

// The cells of a cells × cells grid on the boxes' hull that they touch.
std::vector<Box2> Regrid(const std::vector<Box2>& boxes, int cells) {
  Box2 h = HullOf(boxes);
  h = {Widen(h.e, Slack(norm(h.e), 4)), Widen(h.edot, Slack(norm(h.edot), 4))};
  Paving grid(h, cells, cells);
  for (const Box2& b : boxes) grid.Mark(b);
  return CellsOf(grid);
}

// One joint's reachable states at the current sample.
struct Tube {
  std::vector<Box2> boxes;          // the states (the fixed grid's cells in stage 2)
  std::vector<Enclosure> commands;  // the law's output on each box
  double command = 0.0;             // sup |u| over the boxes
  std::shared_ptr<Paving> grid;     // stage 2: the states on a fixed grid; null before
  double scale = 0.0;               // stage 2: the grid's domain over S's
  int fineness = 1;                 // stage 2: the grid's cells per axis over S's (<= scale)
  bool shrunk = false;              // once entered: the set maps onto itself, or is on S's grid
  bool fine = false;                // stage 1: fine cells
  // stage 1: the closest the tube came to the origin per axis, and the samples since
  double closest_e = HUGE_VAL, closest_edot = HUGE_VAL;
  int since_closer = 0;
  double held_with = -1.0;  // stage 2: the grid's next set lay inside it under this w̄
  double held_edot = -1.0;  // ... and this bound on the law's q̇ input error
  MeasurementError commands_for{-1.0, -1.0};  // the input errors `commands` were taken with
  std::string failure;

  void SetBoxes(std::vector<Box2> b) {
    boxes = std::move(b);
    commands.clear();
  }
};

// A delayed command: the law's input at sample k is the measurement of
// sample k − d, which differs from the state at k by what the tube moved in
// between (docs/sampled_certificate.md, "The entry time"), and the first d
// samples apply no torque.
class InputAge {
 public:
  InputAge(int delay, double period) : delay_(delay), period_(period) {}
  int delay() const { return delay_; }
  /// The input errors on top of `m` at the current sample, per joint: the
  /// moves of the last d samples, and at least d times the latest (so that
  /// a set that holds also holds with the moves it allows itself).
  MeasurementError Of(int i, const MeasurementError& m) const {
    double de = 0.0, dedot = 0.0;
    for (const Move& mv : moves_) {
      de += mv.e(i);
      dedot += mv.edot(i);
    }
    if (!moves_.empty()) {
      de = std::max(de, kAgeCover * delay_ * moves_.back().e(i));
      dedot = std::max(dedot, kAgeCover * delay_ * moves_.back().edot(i));
    }
    return {m.e + de, m.edot + dedot};
  }
  /// One sample with sup|q̃̇| and sup|ë| per joint over it.
  void Push(const Vec& qdot_sup, const Vec& accel) {
    if (delay_ == 0) return;
    moves_.push_back({period_ * (qdot_sup + period_ * accel), period_ * accel});
    if (static_cast<int>(moves_.size()) > delay_) moves_.erase(moves_.begin());
  }
  /// Whether the errors `used` cover d times the moves of a sample at
  /// sup|q̃̇| `qdot_sup` and sup|ë| `accel` (those of a set that holds).
  bool Covers(const MeasurementError& used, const MeasurementError& m, double qdot_sup,
              double accel) const {
    return used.e - m.e >= delay_ * period_ * (qdot_sup + period_ * accel) &&
           used.edot - m.edot >= delay_ * period_ * accel;
  }

 private:
  struct Move {
    Vec e, edot;
  };
  int delay_;
  double period_;
  std::vector<Move> moves_;
};

// ë per joint while the actuator applies no torque (the delay's first
// samples), over t in [t0, t1] and the tubes' hulls: the nominal model's
// unactuated acceleration less q̈_d, taken at the hulls' corners (as the
// clipped torque, through M0).
std::vector<Enclosure> Unactuated(const Manipulator& nominal, const Reference& reference,
                                  const std::vector<Box2>& hulls, double t0, double t1) {
  const int n = static_cast<int>(hulls.size());
  std::vector<Enclosure> out;
  const std::unique_ptr<ManipulatorData> data = nominal.CreateData();
  const Vec zero = Vec::Zero(n);
  for (double t : {t0, t1}) {
    const ReferenceSample r = reference.Evaluate(t);
    for (long corner = 0; corner < (1L << (2 * n)); ++corner) {
      Vec q = r.q, qdot = r.qdot;
      for (int i = 0; i < n; ++i) {
        q(i) += (corner >> (2 * i)) & 1 ? hulls[i].e.upper() : hulls[i].e.lower();
        qdot(i) += (corner >> (2 * i + 1)) & 1 ? hulls[i].edot.upper() : hulls[i].edot.lower();
      }
      const Vec a = nominal.ForwardDynamics(q, qdot, zero, *data) - r.qddot;
      for (int i = 0; i < n; ++i) {
        if (static_cast<int>(out.size()) <= i) out.emplace_back(a(i));
        out[i] = hull(out[i], Enclosure(a(i)));
      }
    }
  }
  return out;
}

// The lag part of a q̇ estimate's error along the transient: the estimate
// keeps ρ of its error a sample and adds (1 − ρ) lag · sup|q̈| of the sample
// (docs/sampled_certificate.md, "The entry time"); it starts from the
// measured q̇, so at 0. Its fixed point lag · sup|q̈| is the term S uses.
struct LagError {
  double lag = 0.0, memory = 0.0;
  double value = 0.0;        // [rad/s] at the current sample
  std::vector<double> past;  // at the samples a delayed input may come from
  int keep = 0;              // how many of those (the delay)

  // The bound for an input up to `keep` samples old.
  double Used() const {
    double u = value;
    for (double p : past) u = std::max(u, p);
    return u;
  }
  // Whether the error cannot grow while sup|q̈| stays at most `accel`.
  // (Used() then cannot grow either: later values replace the past ones.)
  bool Settled(double accel) const { return value >= lag * accel; }
  // To the next sample; `cover`: at least lag · accel (a larger bound is as
  // sound), so that a set that holds is not kept waiting for an error that
  // approaches its fixed point from below.
  void Advance(double accel, bool cover) {
    if (keep > 0) {
      past.push_back(value);
      if (static_cast<int>(past.size()) > keep) past.erase(past.begin());
    }
    value = memory * value + (1.0 - memory) * lag * accel;
    if (cover) value = std::max(value, kLagCover * lag * accel);
  }
};

bool operator!=(const MeasurementError& a, const MeasurementError& b) {
  return a.e != b.e || a.edot != b.edot;
}

// The law's output on each box for inputs within `m`; or, when `unactuated`
// is given (the delay's first samples), either that or no torque's ë.
void UpdateCommands(Tube& tube, const SampledErrorMap& map, const MeasurementError& m,
                    const Enclosure* unactuated) {
  if (!unactuated && !tube.commands.empty() && !(tube.commands_for != m)) return;
  tube.commands.clear();
  tube.commands_for = m;
  tube.command = 0.0;
  for (const Box2& b : tube.boxes) {
    const Enclosure u = map.Command(SampledErrorMap::Measured(b, m));
    tube.commands.push_back(unactuated ? hull(u, *unactuated) : u);
    tube.command = std::max(tube.command, norm(tube.commands.back()));
  }
}

// Stage 1: whether the tube stays a tube (else it moves onto the fixed grid).
bool StepTube(Tube& tube, const std::vector<Box2>& images, const Box2& domain,
              const EntryOptions& options) {
  const Box2 h = HullOf(images);
  // progress: the tube comes closer to the origin in q~ or in q~dot
  const bool closer_e = norm(h.e) < (1.0 - kStallShrink) * tube.closest_e;
  const bool closer_edot = norm(h.edot) < (1.0 - kStallShrink) * tube.closest_edot;
  if (closer_e) tube.closest_e = norm(h.e);
  if (closer_edot) tube.closest_edot = norm(h.edot);
  tube.since_closer = closer_e || closer_edot ? 0 : tube.since_closer + 1;
  if (tube.since_closer >= kStallSamples && !tube.fine) {
    tube.fine = true;
    tube.since_closer = 0;
  }
  if (Inside(h, domain) || tube.since_closer >= kStallSamples) return false;
  tube.SetBoxes(Regrid(images, tube.fine ? options.fine_cells : options.coarse_cells));
  return true;
}

// Stage 2: the states on the fixed grid; true when the next set lies inside
// the current one. That one is kept, or, once entered (`shrink`), replaced
// by the next (itself invariant, F(next) ⊆ F(current) ⊆ next), which moves
// onto the grid of half the scale when it fits there.
bool StepGrid(Tube& tube, const std::vector<Box2>& images, const Paving& set, double w_bar,
              double edot_error, bool shrink) {
  auto grid_at = [&](double scale) {
    return std::make_shared<Paving>(Scaled(set.domain(), scale), tube.fineness * set.cells_e(),
                                    tube.fineness * set.cells_edot());
  };
  std::shared_ptr<Paving> next = tube.grid ? grid_at(tube.scale) : nullptr;
  bool fits = next != nullptr;
  for (const Box2& b : images) fits = fits && next->Mark(b);
  if (fits && next->Within(*tube.grid)) {
    tube.held_with = w_bar;
    tube.held_edot = edot_error;
    if (!shrink) return true;
    // finer cells, down to S's: a smaller domain, or more cells on this one
    const bool smaller =
        tube.scale > 1.0 && Inside(HullOf(images), Scaled(set.domain(), 0.5 * tube.scale));
    const bool finer = tube.fineness < std::min(static_cast<int>(tube.scale), kMaxFineness);
    if (!smaller && !finer && next->count() == tube.grid->count()) {
      tube.shrunk = true;  // F(E) = E on the finest grid it may take: it shrinks no more
      return true;
    }
    if (smaller || finer) {
      if (smaller) {
        tube.scale *= 0.5;
        tube.fineness = std::min(tube.fineness, static_cast<int>(tube.scale));
      } else {
        tube.fineness *= 2;
      }
      next = grid_at(tube.scale);
      for (const Box2& b : images) next->Mark(b);
      tube.held_with = tube.held_edot = -1.0;  // held again on the finer grid first
    }
    tube.grid = next;
    tube.SetBoxes(CellsOf(*next));
    return tube.held_with >= 0.0;
  }
  if (!fits) {  // a larger grid: the states are no longer compared with the last grid's
    const Box2 h = HullOf(images);
    tube.scale = std::max(tube.scale, 0.5);
    tube.fineness = 1;
    do {
      tube.scale *= 2.0;
    } while (tube.scale <= kMaxGridScale && !Inside(h, Scaled(set.domain(), tube.scale)));
    if (tube.scale > kMaxGridScale) {
      tube.failure = "the transient does not come within " + FormatValue(kMaxGridScale) +
                     " times the certified set's domain";
      return false;
    }
    next = grid_at(tube.scale);
    for (const Box2& b : images) next->Mark(b);
  }
  tube.grid = next;
  tube.held_with = -1.0;
  tube.held_edot = -1.0;
  tube.SetBoxes(CellsOf(*next));
  return false;
}

// One sample of one joint's tube under `map`, the law's inputs within `m`;
// true when its set holds.
bool Step(Tube& tube, const SampledErrorMap& map, const MeasurementError& m, const Paving& set,
          const EntryOptions& options, bool shrink) {
  // the images shrink with w̄ and with the input error
  // (and once entered, only a set on a coarser grid than S's moves on)
  if ((!shrink || tube.shrunk || tube.scale <= 1.0) && tube.grid && tube.held_with >= map.w_bar() &&
      tube.held_edot >= m.edot)
    return true;
  std::vector<Box2> images;
  images.reserve(tube.boxes.size());
  for (size_t b = 0; b < tube.boxes.size(); ++b)
    images.push_back(map.Advance(tube.boxes[b], tube.commands[b]));
  if (!tube.grid && StepTube(tube, images, set.domain(), options)) return false;
  return StepGrid(tube, images, set, map.w_bar(), m.edot, shrink);
}

// Whether some joint's |q̃| bound in `a` is below 1 − kStallShrink of its bound in `b`.
bool Tighter(const ArmEntry& a, const ArmEntry& b) {
  for (size_t i = 0; i < a.joints.size(); ++i)
    if (a.joints[i].q_error < (1.0 - kStallShrink) * b.joints[i].q_error) return true;
  return false;
}

JointEntry EntryOf(const Tube& tube, const SampledErrorMap& map, const MeasurementError& m) {
  JointEntry e;
  e.w_bar = map.w_bar();
  e.cells = tube.grid->count();
  for (const Box2& cell : tube.boxes) {
    const Box2 between = map.Between(cell, m);
    e.q_error = std::max(e.q_error, norm(between.e));
    e.qdot_error = std::max(e.qdot_error, norm(between.edot));
    e.s = std::max(e.s, norm(SlidingVariable(between, map.beta(), map.gamma())));
  }
  return e;
}

// w̄ = base + drift(w̄) + clipped(w̄) for the tubes' `reach`, from `w`: the
// need grows with w̄, so a w̄ that covers its need may be lowered to that
// need, which then covers its own (so w̄ follows the tubes down). False when
// it does not settle.
bool SettleWBar(const InverseDynamicsDrift& drift, double period,
                const std::vector<SampledMeasurement>& measurement, const Vec& torque_limit,
                const Vec& base, const TimeWindow& window, std::vector<JointReach>& reach, Vec& w) {
  for (int round = 0; round < kWBarRounds; ++round) {
    for (size_t i = 0; i < reach.size(); ++i) reach[i].w_bar = w(i);
    const Vec needed =
        base + ExtraOf(drift, period, measurement, reach, torque_limit, window).Total();
    const bool settled = (needed.array() <= w.array()).all();
    w = settled ? needed : w.cwiseMax(kWBarGrowth * needed);
    if (settled) return true;
  }
  return false;
}

}  // namespace

ArmEntry CertifyEntry(const ArmCertificateInput& in, const ArmCertificate& certificate,
                      const Vec& e0, const Vec& edot0, const EntryOptions& options) {
  ArmEntry out;
  if (!certificate.certified()) {
    out.reason = "no certified set to enter";
    return out;
  }
  const int n = in.nominal->dof();
  const InverseDynamicsDrift drift(*in.nominal, *in.reference, in.horizon);
  const double t = in.period;
  const double max_time = options.max_time > 0.0 ? options.max_time : 10.0;
  const Vec base = certificate.d_bar + certificate.reference_term;
  std::vector<Tube> tubes(n);
  std::vector<SampledErrorMap> maps;
  std::vector<LagError> lag(n);
  // The law's input errors at the current sample: the estimate's lag error
  // is carried (as an input error, no longer as a lag) into the drift.
  std::vector<SampledMeasurement> now = in.measurement;
  std::vector<MeasurementError> errors(n);
  InputAge age(static_cast<int>(std::lround(in.measurement.at(0).age / t)), t);
  for (int i = 0; i < n; ++i) {
    tubes[i].SetBoxes({{Enclosure(e0(i)), Enclosure(edot0(i))}});
    maps.emplace_back(t, in.beta(i), in.gamma(i), in.law, i, certificate.w_bar(i));
    lag[i].lag = in.measurement[i].velocity_lag;
    lag[i].memory = in.measurement[i].velocity_memory;
    lag[i].keep = age.delay();
    now[i].velocity_lag = 0.0;
  }
  auto each_joint = [&](const std::function<void(std::size_t)>& f) {
    if (options.pool) {
      options.pool->ForEach(n, f);
    } else {
      for (int i = 0; i < n; ++i) f(i);
    }
  };
  // w̄ over this sample (a tube that follows the transient), and over the
  // rest of the horizon (a set on the fixed grid, which must hold from now on).
  Vec w_now = base, w_rest = base, w = base;
  std::vector<char> held(n);
  std::optional<ArmEntry> best;  // the tightest sets entered so far
  int since_tighter = 0;
  // Ends with the tightest sets entered, if any, else with why none.
  auto stop = [&](std::string reason) {
    if (best) return *best;
    out.reason = std::move(reason);
    return out;
  };
  for (int k = 0; k * t <= max_time; ++k) {
    std::vector<MeasurementError> measured(n);  // the input errors but for its age
    for (int i = 0; i < n; ++i) {
      measured[i] = {in.measurement[i].e_error, in.measurement[i].edot_error + lag[i].Used()};
      errors[i] = age.Of(i, measured[i]);
      now[i].e_error = errors[i].e;
      now[i].edot_error = errors[i].edot;
    }
    std::vector<Enclosure> unactuated;
    if (k < age.delay()) {
      std::vector<Box2> hulls;
      for (const Tube& u : tubes) hulls.push_back(HullOf(u.boxes));
      unactuated = Unactuated(*in.nominal, *in.reference, hulls, k * t, (k + 1) * t);
    }
    each_joint([&](std::size_t i) {
      UpdateCommands(tubes[i], maps[i], errors[i], unactuated.empty() ? nullptr : &unactuated[i]);
    });
    // w̄ at this sample: what the tubes' reach needs, found by iteration
    std::vector<JointReach> reach(n);
    for (int i = 0; i < n; ++i) {
      const Box2 h = HullOf(tubes[i].boxes);
      reach[i] = {norm(h.e), norm(h.edot), tubes[i].command, 0.0};
      if (i < in.region_radius.size() && !(reach[i].q_error <= in.region_radius(i))) {
        return stop("joint " + std::to_string(i + 1) + ": the transient reaches |q~| = " +
                    FormatValue(reach[i].q_error) + " rad, beyond region_radius");
      }
    }
    const double from = std::max(0.0, k * t - in.measurement.at(0).age);
    if (!SettleWBar(drift, t, now, in.torque_limit, base, {from, (k + 1) * t}, reach, w_now))
      return stop("the drift of the held torque along the transient did not settle");
    if (std::any_of(tubes.begin(), tubes.end(), [](const Tube& u) { return u.grid != nullptr; })) {
      std::vector<JointReach> reach_rest = reach;  // SettleWBar sets each w̄ in it
      if (!SettleWBar(drift, t, now, in.torque_limit, base, {from, in.horizon}, reach_rest, w_rest))
        return stop("the drift of the held torque along the transient did not settle");
      w_rest = w_rest.cwiseMax(w_now);
    }
    for (int i = 0; i < n; ++i) w(i) = tubes[i].grid ? w_rest(i) : w_now(i);
    Vec accel(n);  // sup |q̈| over this sample
    for (int i = 0; i < n; ++i)
      accel(i) = drift.reference_acceleration()(i) + tubes[i].command + w(i);
    each_joint([&](std::size_t i) {
      maps[i] = SampledErrorMap(t, in.beta(i), in.gamma(i), in.law, static_cast<int>(i), w(i));
      held[i] =
          Step(tubes[i], maps[i], errors[i], *certificate.joints[i].set, options, best.has_value());
    });
    for (int i = 0; i < n; ++i) {
      if (!tubes[i].failure.empty())
        return stop("joint " + std::to_string(i + 1) + ": " + tubes[i].failure);
    }
    bool steady = k >= age.delay();  // no unactuated sample to come, no error to grow
    for (int i = 0; i < n; ++i) {
      steady = steady && lag[i].Settled(accel(i)) &&
               age.Covers(errors[i], measured[i], reach[i].qdot_error, accel(i));
    }
    if (steady && std::all_of(held.begin(), held.end(), [](char h) { return h != 0; })) {
      // Every joint's next set lies in its current one under the w̄ and the
      // input errors the current sets need, and no estimate's error can grow
      // there: the sets are invariant, and the run is in them at sample k
      // (once entered, the tubes hold the next sets, at sample k + 1). Sets
      // on a coarser grid than S's are then followed on while they shrink.
      ArmEntry now_in = out;
      now_in.samples = best ? k + 1 : k;
      now_in.time = now_in.samples * t;
      for (int i = 0; i < n; ++i) now_in.joints.push_back(EntryOf(tubes[i], maps[i], errors[i]));
      if (!best || Tighter(now_in, *best)) {
        best = std::move(now_in);
        since_tighter = 0;
      }
      // on S's grid already (what following on would gain is not worth its
      // cost), or no longer shrinking
      if (std::all_of(tubes.begin(), tubes.end(),
                      [](const Tube& u) { return u.shrunk || u.scale <= 1.0; }))
        return *best;
    }
    if (best && ++since_tighter > kStallSamples) return *best;
    for (int i = 0; i < n; ++i) lag[i].Advance(accel(i), held[i] != 0);
    Vec qdot_sup(n);
    for (int i = 0; i < n; ++i) qdot_sup(i) = reach[i].qdot_error;
    age.Push(qdot_sup, accel);
  }
  return stop("the runs are not in an invariant set within " + FormatValue(max_time) + " s");
}

}  // namespace tsm
