#pragma once
// Enclosure arithmetic for the sampled-data certificate (docs/sampled_certificate.md):
// Boost.Enclosure with outward rounding of + − × ÷, and monotone (natural)
// extensions of the paper's sig(x)^a and of a reaching law, whose endpoints
// come from libm and are widened outward by a few ulp.
#include <boost/numeric/interval.hpp>

namespace tsm {

using Enclosure = boost::numeric::interval<double>;

/// [−a, a] for a >= 0.
inline Enclosure Symmetric(double a) { return Enclosure(-a, a); }

/// x moved outward by `ulps` units in the last place (and by the smallest
/// subnormal, so that zero moves too): a bound on a libm result's error.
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
