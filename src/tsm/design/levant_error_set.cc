#include "tsm/design/levant_error_set.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "tsm/common/error.h"
#include "tsm/design/invariant_paving.h"

namespace tsm {
namespace {

constexpr int kCells = 384;
constexpr int kMaxDoublings = 80;
constexpr int kMaxRounds = 12;
constexpr double kImprovement = 0.01;
constexpr double kShrinkMargin = 1.25;  // the domain around a set found: its hull this much wider
constexpr double kMaxHalfWidth = 1e6;   // [rad] and [rad/s]: beyond it there is no set
constexpr double kTwistSamples = 6.0;   // the sets' e0 over T e1 (measured: 5.5 at 1 kHz)

// σ = e0 − n over the states in `e0`, |n| <= n_bar.
Enclosure SigmaOf(const Enclosure& e0, double n_bar) {
  return Rounded(e0 + Symmetric(n_bar), std::max(norm(e0), n_bar));
}

Enclosure SignOf(const Enclosure& x) {
  if (x.lower() > 0.0) return Enclosure(1.0);
  if (x.upper() < 0.0) return Enclosure(-1.0);
  return Enclosure(-1.0, 1.0);
}

// h(σ) = σ − c sig(σ)^½ falls on |σ| < (c/2)² and rises outside: its
// smallest and largest values over [lo, hi] are at the ends or at ±(c/2)².
double RootStep(double v, double c) { return v - c * std::copysign(std::sqrt(std::fabs(v)), v); }
double RootStepMin(double lo, double hi, double c) {
  const double turn = 0.25 * c * c;
  double out = std::min(RootStep(lo, c), RootStep(hi, c));
  if (lo < turn && turn < hi) out = std::min(out, RootStep(turn, c));
  return out;
}
double RootStepMax(double lo, double hi, double c) {
  const double turn = -0.25 * c * c;
  double out = std::max(RootStep(lo, c), RootStep(hi, c));
  if (lo < turn && turn < hi) out = std::max(out, RootStep(turn, c));
  return out;
}

// The range of e0 − c sig(e0 − n)^½ over e0 in `e0`, |n| <= n_bar. It rises
// with n, so it is h(e0 + n̄) − n̄ at its least and h(e0 − n̄) + n̄ at its
// most: a range over e0 alone, where one over σ and n apart would be 2 n̄
// wider than the cell whatever its size.
Enclosure RootStepRange(const Enclosure& e0, double n_bar, double c) {
  const double lo = RootStepMin(e0.lower() + n_bar, e0.upper() + n_bar, c) - n_bar;
  const double hi = RootStepMax(e0.lower() - n_bar, e0.upper() - n_bar, c) + n_bar;
  const double largest = norm(e0) + n_bar + c * std::sqrt(norm(e0) + n_bar);
  return Rounded(Enclosure(lo, hi), largest);
}

double SupEstimateError(const LevantDifferentiator& d, const Paving& p) {
  double out = 0.0;
  p.ForEachMarked([&](const Box2& cell) { out = std::max(out, norm(d.EstimateError(cell))); });
  return out;
}

Box2 Centred(double e_half, double edot_half) { return {Symmetric(e_half), Symmetric(edot_half)}; }

// The paving on `domain` closed under the map from `seed`, doubling the
// domain while the closure escapes it; null when it escapes kMaxHalfWidth.
// Only the axes an image left through are doubled: the sets are long and
// thin, and a grid of the wrong aspect is too coarse on the other axis.
std::unique_ptr<Paving> CloseFrom(const LevantDifferentiator& d, const Box2& seed, Box2 domain) {
  for (int k = 0; k < kMaxDoublings; ++k) {
    if (!(norm(domain.e) <= kMaxHalfWidth && norm(domain.edot) <= kMaxHalfWidth)) break;
    auto p = std::make_unique<Paving>(domain, kCells, kCells);
    bool out_e = !subset(seed.e, domain.e), out_edot = !subset(seed.edot, domain.edot);
    p->CloseUnion(seed, [&](const Box2& x, std::vector<Box2>& out) {
      d.Images(x, out);
      for (const Box2& b : out) {
        out_e = out_e || !subset(b.e, domain.e);
        out_edot = out_edot || !subset(b.edot, domain.edot);
      }
    });
    if (!p->escaped()) return p;
    domain =
        Centred((out_e ? 2.0 : 1.0) * norm(domain.e), (out_edot ? 2.0 : 1.0) * norm(domain.edot));
  }
  return nullptr;
}

// The first domain tried: a few times the error's steady orders, e1 ~ λ0 L T
// or √(L |n|) when the noise dominates, and e0 ~ a few samples of e1 (the
// sets' shape: e0 is the integral of e1 over a twist of the error).
Box2 FirstDomain(const LevantDifferentiator& d) {
  const double t = d.period, l = d.lipschitz;
  const double edot = 4.0 * (kLevantLambda0 * l * t + std::sqrt(l * d.q_error) + d.qdot_error);
  return Centred(std::max(4.0 * (d.q_error + l * t * t), kTwistSamples * t * edot), edot);
}

std::string NoSetReason(const LevantDifferentiator& d) {
  return "the levant differentiator's error (L = " + FormatValue(d.lipschitz) +
         " rad/s^2) has no invariant set within " + FormatValue(kMaxHalfWidth);
}

}  // namespace

void LevantDifferentiator::Images(const Box2& x, std::vector<Box2>& out) const {
  const double t = period, l = lipschitz;
  const double c = t * kLevantLambda1 * std::sqrt(l), jump = t * kLevantLambda0 * l;
  const double r0 = 0.5 * l * t * t, r1 = l * t;  // q's and q̇'s change beyond T q̇ over the sample
  const Enclosure sigma = SigmaOf(x.e, q_error);
  // e0's part is the same on each side of σ's sign (a range over the whole
  // cell); e1 jumps by the sign.
  const Enclosure e0 = Rounded(RootStepRange(x.e, q_error, c) + t * x.edot + Symmetric(r0),
                               std::max({norm(x.e) + q_error, t * norm(x.edot), r0}));
  auto side = [&](double sign) {
    out.push_back(
        {e0, Rounded(x.edot - sign * jump + Symmetric(r1), std::max({norm(x.edot), jump, r1}))});
  };
  if (sigma.upper() > 0.0) side(1.0);
  if (sigma.lower() < 0.0) side(-1.0);
  if (zero_in(sigma)) side(0.0);  // the controller's sign(0) is 0
}

Enclosure LevantDifferentiator::EstimateError(const Box2& x) const {
  const Enclosure sigma = SigmaOf(x.e, q_error);
  const Enclosure jump = (period * kLevantLambda0 * lipschitz) * SignOf(sigma);
  return Rounded(x.edot - jump, std::max(norm(x.edot), norm(jump)));
}

namespace {

// The set closed from `seed`, its domain found from `first` (CloseFrom),
// then shrunk around the set (never below the seed) while the bound improves.
LevantErrorSet Refined(const LevantDifferentiator& d, const Box2& seed, const Box2& first) {
  LevantErrorSet best;
  std::unique_ptr<Paving> p = CloseFrom(d, seed, first);
  for (int round = 0; p && round < kMaxRounds; ++round) {
    const double bound = SupEstimateError(d, *p);
    const bool improved = !best.ok || bound < (1.0 - kImprovement) * best.estimate_error;
    if (!best.ok || bound <= best.estimate_error) {
      best.ok = true;
      best.estimate_error = bound;
      best.hull = p->Hull();
      best.cells = p->count();
    }
    if (!improved) break;
    const Box2 h = p->Hull();
    const Box2 domain = Centred(
        std::max(kShrinkMargin * norm(h.e) + 2.0 * width(p->domain().e) / kCells, norm(seed.e)),
        std::max(kShrinkMargin * norm(h.edot) + 2.0 * width(p->domain().edot) / kCells,
                 norm(seed.edot)));
    auto next = std::make_unique<Paving>(domain, kCells, kCells);
    next->CloseUnion(seed, [&](const Box2& x, std::vector<Box2>& out) { d.Images(x, out); });
    if (next->escaped()) break;  // shrunk too far: keep the last set that held
    p = std::move(next);
  }
  if (!best.ok) best.reason = NoSetReason(d);
  return best;
}

}  // namespace

LevantErrorSet SteadyLevantError(const LevantDifferentiator& d) {
  return Refined(d, {Enclosure(0.0), Enclosure(0.0)}, FirstDomain(d));
}

LevantErrorSet LevantErrorFrom(const LevantDifferentiator& d, double qdot0) {
  const double t = d.period, l = d.lipschitz;
  // Before the second sample's update: z0 = q^m(0), z1 = q̇^m(0).
  const Box2 start{Widen(Enclosure(-t * qdot0), d.q_error + 0.5 * l * t * t),
                   Symmetric(d.qdot_error + l * t)};
  const Box2 first = FirstDomain(d);
  LevantErrorSet out = Refined(d, start,
                               Centred(std::max(norm(first.e), 1.5 * norm(start.e)),
                                       std::max(norm(first.edot), 1.5 * norm(start.edot))));
  if (!out.ok) {
    out.reason += " from the run's first samples";
    return out;
  }
  out.estimate_error = std::max(out.estimate_error, d.qdot_error);  // the first sample's
  return out;
}

}  // namespace tsm
