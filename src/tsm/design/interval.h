#pragma once
// Interval arithmetic for the sampled-data certificate (docs/sampled_certificate.md):
// Boost.Interval in the default (round-to-nearest) mode, and monotone
// (natural) extensions of the paper's sig(x)^a and of a reaching law, whose
// endpoints come from libm and are widened outward by a few ulp. Boost's
// directed rounding switches the FPU mode at every operation, which took
// 40 % of a certificate's time; instead each enclosure the map returns is
// widened once by Slack() of its terms (sampled_error_map.cc).
#include <boost/numeric/interval.hpp>

namespace tsm {

using Enclosure =
    boost::numeric::interval<double, boost::numeric::interval_lib::policies<
                                         boost::numeric::interval_lib::rounded_arith_exact<double>,
                                         boost::numeric::interval_lib::checking_base<double>>>;

/// At least `ulps` units in the last place of x, plus the smallest
/// subnormal (so that zero moves too).
double Slack(double x, int ulps);

/// [−a, a] for a >= 0.
inline Enclosure Symmetric(double a) { return Enclosure(-a, a); }

/// x widened on both sides by `slack` >= 0.
inline Enclosure Widen(const Enclosure& x, double slack) {
  return Enclosure(x.lower() - slack, x.upper() + slack);
}

/// x widened by `ulps` units in the last place of its largest term: room
/// for the rounding of a sum of round-to-nearest terms. The default covers
/// a sum of at most four terms, each from at most four operations on
/// enclosures (the one-sample maps of sampled_error_map.h, levant_error_set.h).
inline Enclosure Rounded(const Enclosure& x, double largest_term, int ulps = 32) {
  return Widen(x, Slack(largest_term, ulps));
}
/// x moved outward by Slack(x, ulps): room for a libm result's error.
double WidenDown(double x, int ulps);
double WidenUp(double x, int ulps);

/// sig(x)^a over an interval (eq. 12): monotone in x for a > 0, so its
/// endpoints are sig(lo)^a and sig(hi)^a, widened by 2 ulp.
Enclosure SigPow(const Enclosure& x, double a);

/// The image of x under a nondecreasing f (double → double), its endpoints
/// widened by `ulps`.
template <class F>
Enclosure MonotoneImage(const Enclosure& x, F f, int ulps) {
  return Enclosure(WidenDown(f(x.lower()), ulps), WidenUp(f(x.upper()), ulps));
}

/// A box in the (q̃, q̃̇) plane of one joint.
struct Box2 {
  Enclosure e, edot;
};

}  // namespace tsm
