#include "tsm/design/arm_entry.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "tsm/common/format.h"
#include "tsm/design/coupling_extra.h"
#include "tsm/design/levant_error_set.h"
#include "tsm/design/tube_memory.h"

namespace tsm {
namespace {

// A tube whose hull has not shrunk by kStallShrink in kStallSamples has
// reached what its grid can show: coarse cells give way to fine ones, fine
// ones to the fixed grid. Far from the set a coarse grid is enough (and
// cheap); near it, its rounding outgrows what the law contracts in a sample.
constexpr int kStallSamples = 100;
constexpr double kStallShrink = 0.01;
// A tube that remembers (a delay, an estimated q̇) moves onto the fixed grid
// when it stops coming closer only within this many times S's domain: the
// grid's bounds over the whole set are too wide for it further out.
constexpr double kRememberedStallScale = 4.0;
// A tube on fine cells this many times (per axis) the closest it came is diverging.
constexpr double kGrown = 4.0;
// The fixed grid: S's cells on S's domain times a power of 2, at most this.
constexpr double kMaxGridScale = 64.0;
// Once entered, a set on a coarse grid moves onto finer ones: at most this
// many times S's cells per axis (and never cells finer than S's).
constexpr int kMaxFineness = 2;
// Beyond this |q̃| [rad] (or |q̃̇| [rad/s]) the transient has no bound (as for S).
constexpr double kMaxReach = 1e3;
// Rounds of w̄ = d̄ + drift(w̄) + clipped(w̄) + reference term at one sample.
constexpr int kWBarRounds = 20;
constexpr double kWBarGrowth = 1.01;
// A set on the fixed grid is stepped with w̄ and input errors this much above
// the sample's, so that it still holds when they rise by a rounding's worth.
constexpr double kHeldCover = 1e-3;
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

// The cells of a cells × cells grid on the boxes' hull that they touch; with
// `memory` (one per box), each cell's is the hull of those of the boxes
// touching it.
std::vector<Box2> Regrid(const std::vector<Box2>& boxes, int cells,
                         std::vector<BoxMemory>* memory = nullptr) {
  Box2 h = HullOf(boxes);
  h = {Widen(h.e, Slack(norm(h.e), 4)), Widen(h.edot, Slack(norm(h.edot), 4))};
  Paving grid(h, cells, cells);
  for (const Box2& b : boxes) grid.Mark(b);
  if (!memory) return CellsOf(grid);
  std::vector<std::optional<BoxMemory>> at(static_cast<size_t>(cells) * cells);
  for (size_t b = 0; b < boxes.size(); ++b) {
    int i0, i1, j0, j1;
    grid.Touched(boxes[b], i0, i1, j0, j1);
    for (int i = i0; i <= i1; ++i) {
      for (int j = j0; j <= j1; ++j) {
        std::optional<BoxMemory>& m = at[static_cast<size_t>(i) * cells + j];
        if (m) {
          m->HullWith((*memory)[b]);
        } else {
          m = (*memory)[b];
        }
      }
    }
  }
  std::vector<Box2> out;
  memory->clear();
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) {
      if (!grid.Marked(i, j)) continue;
      out.push_back(grid.Cell(i, j));
      memory->push_back(*at[static_cast<size_t>(i) * cells + j]);
    }
  }
  return out;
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
  // stage 2: the set of the sample before on the same grid, and the w̄ and q̇
  // input error it was stepped with (a set that alternates with it)
  std::shared_ptr<Paving> previous;
  double previous_w = -1.0, previous_edot = -1.0;
  MeasurementError commands_for{-1.0, -1.0};  // the input errors `commands` were taken with
  std::string failure;
  // With a torque-rate limit: each box of the last step and its image.
  std::vector<std::pair<Box2, Box2>> moves;
  // Stage 1 with a delay or an estimated q̇: what each box remembers, and
  // the command its law computes at this sample (`commands` holds the one applied).
  std::vector<BoxMemory> memory;
  std::vector<Enclosure> computed;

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
  if (tube.fine && norm(h.e) > kGrown * tube.closest_e &&
      norm(h.edot) > kGrown * tube.closest_edot) {
    tube.failure = "the transient's tube grows to " + FormatValue(kGrown) +
                   " times the closest it came to the certified set";
    return false;
  }
  // A tube that remembers stays a tube until it is near S's domain: on the
  // grid its commands take the delay and the estimate as bounds over the set.
  const bool stalled = tube.since_closer >= kStallSamples &&
                       (tube.memory.empty() || Inside(h, Scaled(domain, kRememberedStallScale)));
  if (Inside(h, domain) || stalled) return false;
  const int cells = tube.fine ? options.fine_cells : options.coarse_cells;
  if (tube.memory.empty()) {
    tube.SetBoxes(Regrid(images, cells));
  } else {
    std::vector<BoxMemory> memory = std::move(tube.memory);
    tube.SetBoxes(Regrid(images, cells, &memory));
    tube.memory = std::move(memory);
  }
  return true;
}

// Stage 2: the states on the fixed grid; true when the next set lies inside
// the current one. That one is kept, or, once entered (`shrink`), replaced
// by the next (itself invariant, F(next) ⊆ F(current) ⊆ next), which moves
// onto the grid of half the scale when it fits there.
bool StepGrid(Tube& tube, const std::vector<Box2>& images, const Paving& set, double w_bar,
              double edot_error, bool shrink) {
  // on the fixed grid the input errors bound the delay and the estimate over the whole set
  tube.memory.clear();
  tube.computed.clear();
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
    tube.previous = nullptr;
  } else if (tube.previous && w_bar <= tube.previous_w && edot_error <= tube.previous_edot) {
    // P_(k+1) ⊆ P_k ∪ P_(k−1): the union Q holds, F(Q) ⊆ P_(k+1) ∪ F_(k−1)(P_(k−1)) = P_(k+1) ∪ P_k
    // (F grows with w̄ and the input error, which have not grown since k − 1)
    auto both = std::make_shared<Paving>(*tube.grid);
    both->Add(*tube.previous);
    if (next->Within(*both)) {
      tube.grid = both;
      tube.previous = nullptr;
      tube.held_with = w_bar;
      tube.held_edot = edot_error;
      tube.SetBoxes(CellsOf(*both));
      return true;
    }
  }
  if (fits) {
    tube.previous = tube.grid;
    tube.previous_w = w_bar;
    tube.previous_edot = edot_error;
  }
  tube.grid = next;
  tube.held_with = -1.0;
  tube.held_edot = -1.0;
  tube.SetBoxes(CellsOf(*next));
  return false;
}

// One sample of one joint's tube under `map`, the law's inputs within `m`;
// true when its set holds.
// Stage 1 with what the boxes remember: the joint's rule, q̈_d's range over
// the sample, and the sample.
struct Remembering {
  const TubeMemoryRule& rule;
  Enclosure qddot_ref;
  int k;
};

// The law's command on each box from its own memory (`unactuated` before the
// first command arrives), and the one applied over the sample.
void RememberedCommands(Tube& tube, const SampledErrorMap& map, const TubeMemoryRule& rule,
                        const Enclosure& unactuated, int k) {
  tube.commands.clear();
  tube.computed.clear();
  tube.command = 0.0;
  for (size_t b = 0; b < tube.boxes.size(); ++b) {
    const Enclosure u = map.Command(InputOf(rule, tube.boxes[b], tube.memory[b]));
    tube.computed.push_back(u);
    tube.commands.push_back(Applied(rule, tube.memory[b], u, unactuated, k));
    tube.command = std::max({tube.command, norm(u), norm(tube.commands.back())});
  }
}

bool Step(Tube& tube, const SampledErrorMap& map, const MeasurementError& m, const Paving& set,
          const EntryOptions& options, bool shrink, bool keep_moves, const Remembering* remember) {
  // the images shrink with w̄ and with the input error
  // (and once entered, only a set on a coarser grid than S's moves on)
  if ((!shrink || tube.shrunk || tube.scale <= 1.0) && tube.grid && tube.held_with >= map.w_bar() &&
      tube.held_edot >= m.edot)
    return true;
  std::vector<Box2> images;
  images.reserve(tube.boxes.size());
  for (size_t b = 0; b < tube.boxes.size(); ++b)
    images.push_back(map.Advance(tube.boxes[b], tube.commands[b]));
  const Box2 h = HullOf(images);
  if (!(norm(h.e) <= kMaxReach && norm(h.edot) <= kMaxReach)) {
    tube.failure = "the transient's reach grows beyond " + FormatValue(kMaxReach) + " rad, rad/s";
    return false;
  }
  if (keep_moves) {
    tube.moves.clear();
    for (size_t b = 0; b < images.size(); ++b) tube.moves.emplace_back(tube.boxes[b], images[b]);
  }
  if (remember && !tube.memory.empty()) {
    for (size_t b = 0; b < images.size(); ++b)
      tube.memory[b] = NextMemory(remember->rule, tube.memory[b], tube.computed[b],
                                  tube.commands[b], remember->qddot_ref, map.w_bar(), remember->k);
  }
  if (!tube.grid && (StepTube(tube, images, set.domain(), options) || !tube.failure.empty()))
    return false;
  return StepGrid(tube, images, set, map.w_bar(), m.edot, shrink);
}

// sup |u_(k+1) − u_k| over the tube's last step, the inputs within `m`.
double CommandStepOn(const Tube& tube, const SampledErrorMap& map, const MeasurementError& m) {
  double out = 0.0;
  for (const auto& [from, to] : tube.moves)
    out = std::max(out, width(map.Command(SampledErrorMap::Measured(Join(from, to), m))));
  return out;
}

MeasurementError Larger(const MeasurementError& a, const MeasurementError& b) {
  return {std::max(a.e, b.e), std::max(a.edot, b.edot)};
}

// A torque-rate limit's lag g behind the command (docs/sampled_certificate.md,
// "A torque-rate limit"): the actuator starts at no torque, and
// |g_k| <= max(0, |g_(k−1)| + |τ_k − τ_(k−1)| − limit · T).
struct RateLag {
  Vec step_limit;       // limit · T [N·m]; empty: no limit
  Vec lag;              // bound on |g| at the current sample [N·m]
  int first_held = -1;  // the first sample with a lag

  bool active() const { return step_limit.size() != 0; }
  // To sample k, the command having moved by `command_step` since the last.
  void Advance(const Vec& command_step, int k) {
    lag = (lag + command_step - step_limit).cwiseMax(0.0);
    if (first_held < 0 && lag.maxCoeff() > 0.0) first_held = k;
  }
  bool CaughtUp() const { return !active() || lag.maxCoeff() <= 0.0; }
};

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

// The first command's size [N·m]: the actuator moves to it from no torque.
Vec FirstCommand(const InverseDynamicsDrift& drift, const std::vector<Tube>& tubes,
                 const std::vector<JointReach>& reach, const std::vector<MeasurementError>& errors,
                 const TimeWindow& sample) {
  const int n = static_cast<int>(tubes.size());
  Vec reach_q(n), reach_qdot(n), command(n);
  for (int i = 0; i < n; ++i) {
    reach_q(i) = reach[i].q_error + errors[i].e;
    reach_qdot(i) = reach[i].qdot_error + errors[i].edot;
    command(i) = tubes[i].command;
  }
  return drift.LargestCommand(reach_q, reach_qdot, command, sample);
}

// How far the command [N·m] moves between two samples while each joint's
// tube takes its last step (from `reach`), the law's inputs within `m`.
Vec TubesCommandStep(const InverseDynamicsDrift& drift, double period,
                     const std::vector<Tube>& tubes, const std::vector<SampledErrorMap>& maps,
                     std::vector<SampledMeasurement> now, const std::vector<MeasurementError>& m,
                     std::vector<JointReach> reach, const TimeWindow& window) {
  for (size_t i = 0; i < tubes.size(); ++i) {
    now[i].e_error = m[i].e;
    now[i].edot_error = m[i].edot;
    reach[i].command_step = CommandStepOn(tubes[i], maps[i], m[i]);
  }
  return CommandStepOf(drift, period, now, reach, window);
}

// How far the command moved from the last sample to this one: the inputs
// within either sample's errors.
Vec CommandStepSince(const InverseDynamicsDrift& drift, double period,
                     const std::vector<Tube>& tubes, const std::vector<SampledErrorMap>& maps,
                     const std::vector<SampledMeasurement>& now,
                     const std::vector<MeasurementError>& errors,
                     const std::vector<MeasurementError>& last_errors,
                     const std::vector<JointReach>& last_reach, const TimeWindow& sample) {
  std::vector<MeasurementError> both;
  for (size_t i = 0; i < errors.size(); ++i) both.push_back(Larger(errors[i], last_errors[i]));
  return TubesCommandStep(drift, period, tubes, maps, now, both, last_reach,
                          TimeWindow{std::max(0.0, sample.t0 - period), sample.t1});
}

// Whether a torque-rate limit stays idle from this sample on, were the
// tubes' sets (just held) entered: its lag is gone, and the command moves
// within the limit on the sets. Else says why in `reason`.
bool RateIdleOn(const InverseDynamicsDrift& drift, const ArmCertificateInput& in,
                const std::vector<Tube>& tubes, const std::vector<SampledErrorMap>& maps,
                const std::vector<SampledMeasurement>& now,
                const std::vector<MeasurementError>& errors, const std::vector<JointReach>& reach,
                const RateLag& rate, const TimeWindow& rest, std::string& reason) {
  if (!rate.active()) return true;
  if (!rate.CaughtUp()) {
    int i = 0;
    rate.lag.maxCoeff(&i);
    reason = "joint " + std::to_string(i + 1) + ": the torque-rate limit still holds the " +
             "command back by up to " + FormatValue(rate.lag(i)) + " N.m where the sets hold";
    return false;
  }
  const Vec step = TubesCommandStep(drift, in.period, tubes, maps, now, errors, reach, rest);
  reason = RateLimitReason(step / in.period, in.torque_rate_limit, "entered set");
  return reason.empty();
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
  std::vector<TubeMemoryRule> rules;
  std::vector<LevantErrorSet> levant(n);  // Levant's error from the run's start on
  const Vec qdot_start = edot0 + in.reference->Evaluate(0.0).qdot;
  for (int i = 0; i < n; ++i) {
    if (const auto& d = in.measurement[i].levant) {
      levant[i] = LevantErrorFrom(*d, qdot_start(i));
      if (!levant[i].ok) {
        out.reason = "joint " + std::to_string(i + 1) + ": " + levant[i].reason;
        return out;
      }
    }
    tubes[i].SetBoxes({{Enclosure(e0(i)), Enclosure(edot0(i))}});
    rules.push_back(TubeMemoryRule::Of(in.measurement[i], t));
    if (rules[i].needed()) tubes[i].memory = {BoxMemory::Start(rules[i])};
    maps.emplace_back(t, in.beta(i), in.gamma(i), in.law, i, certificate.w_bar(i));
    lag[i].lag = in.measurement[i].velocity_lag;
    lag[i].memory = in.measurement[i].velocity_memory;
    lag[i].keep = age.delay();
    now[i].velocity_lag = 0.0;
  }
  // w̄ over this sample (a tube that follows the transient), and over the
  // rest of the horizon (a set on the fixed grid, which must hold from now on).
  Vec w_now = base, w_rest = base, w = base;
  std::vector<char> held(n);
  RateLag rate;
  if (in.torque_rate_limit.size()) {
    rate.step_limit = t * in.torque_rate_limit;
    rate.lag = Vec::Zero(n);
  }
  std::vector<JointReach> last_reach;  // the last sample's, with the w̄ it was stepped with
  std::vector<MeasurementError> last_errors;
  std::string rate_reason;       // why sets that held did not count
  std::optional<ArmEntry> best;  // the tightest sets entered so far
  int since_tighter = 0;
  // Ends with the tightest sets entered, if any, else with why none.
  auto stop = [&](std::string reason) {
    if (best) return *best;
    out.reason = std::move(reason);
    if (rate.active() && rate.lag.maxCoeff() > 0.0)
      out.reason += " (the torque-rate limit holds the command back from t = " +
                    FormatShort(rate.first_held * t) +
                    " s on, its lag taken as a disturbance of either sign)";
    return out;
  };
  for (int k = 0; k * t <= max_time; ++k) {
    std::vector<MeasurementError> measured(n);  // the input errors but for its age
    for (int i = 0; i < n; ++i) {
      measured[i] = {in.measurement[i].e_error, in.measurement[i].edot_error + lag[i].Used()};
      if (levant[i].ok) measured[i].edot = levant[i].estimate_error;
      errors[i] = age.Of(i, measured[i]);
      if (tubes[i].grid)
        errors[i] = {(1.0 + kHeldCover) * errors[i].e, (1.0 + kHeldCover) * errors[i].edot};
      now[i].e_error = errors[i].e;
      now[i].edot_error = errors[i].edot;
    }
    std::vector<Enclosure> unactuated;
    if (k < age.delay()) {
      std::vector<Box2> hulls;
      for (const Tube& u : tubes) hulls.push_back(HullOf(u.boxes));
      unactuated = Unactuated(*in.nominal, *in.reference, hulls, k * t, (k + 1) * t);
    }
    ForEachOn(options.pool, n, [&](std::size_t i) {
      if (!tubes[i].memory.empty()) {
        RememberedCommands(tubes[i], maps[i], rules[i],
                           unactuated.empty() ? Enclosure(0.0) : unactuated[i], k);
      } else {
        UpdateCommands(tubes[i], maps[i], errors[i], unactuated.empty() ? nullptr : &unactuated[i]);
      }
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
    const TimeWindow sample{from, (k + 1) * t};
    Vec base_k = base;
    if (rate.active() && k >= age.delay()) {
      rate.Advance(k == age.delay() ? FirstCommand(drift, tubes, reach, errors, sample)
                                    : CommandStepSince(drift, t, tubes, maps, now, errors,
                                                       last_errors, last_reach, sample),
                   k);
      base_k += drift.Acceleration(rate.lag, sample);
    }
    if (!SettleWBar(drift, t, now, in.torque_limit, base_k, sample, reach, w_now))
      return stop("the drift of the held torque along the transient did not settle");
    if (std::any_of(tubes.begin(), tubes.end(), [](const Tube& u) { return u.grid != nullptr; })) {
      std::vector<JointReach> reach_rest = reach;  // SettleWBar sets each w̄ in it
      if (!SettleWBar(drift, t, now, in.torque_limit, base_k, {from, in.horizon}, reach_rest,
                      w_rest))
        return stop("the drift of the held torque along the transient did not settle");
      w_rest = w_rest.cwiseMax(w_now);
    }
    for (int i = 0; i < n; ++i) {
      w(i) = tubes[i].grid ? (1.0 + kHeldCover) * w_rest(i) : w_now(i);
      reach[i].w_bar = w(i);
    }
    last_reach = reach;
    last_errors = errors;
    Vec accel(n);  // sup |q̈| over this sample
    for (int i = 0; i < n; ++i)
      accel(i) = drift.reference_acceleration()(i) + tubes[i].command + w(i);
    if (const std::string r = LevantLimitReason(in.measurement, accel, "transient"); !r.empty())
      return stop(r);
    const Vec qddot_ref = in.reference->Evaluate(k * t).qddot;
    ForEachOn(options.pool, n, [&](std::size_t i) {
      maps[i] = SampledErrorMap(t, in.beta(i), in.gamma(i), in.law, static_cast<int>(i), w(i));
      // q̈_d over the sample: within T sup|q⃛_d| of its value at the sample
      const Remembering remember{rules[i],
                                 Widen(Enclosure(qddot_ref(i)), t * drift.reference_jerk()(i)), k};
      held[i] = Step(tubes[i], maps[i], errors[i], *certificate.joints[i].set, options,
                     best.has_value(), rate.active(), &remember);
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
    if (steady && std::all_of(held.begin(), held.end(), [](char h) { return h != 0; }) &&
        RateIdleOn(drift, in, tubes, maps, now, errors, reach, rate, {from, in.horizon},
                   rate_reason)) {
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
  return stop(rate_reason.empty()
                  ? "the runs are not in an invariant set within " + FormatValue(max_time) + " s"
                  : rate_reason);
}

}  // namespace tsm
