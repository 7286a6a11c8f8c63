#pragma once
// Smoothing and differentiation of logged joint signals before identification:
// positions are low-passed without phase lag, then differentiated twice, so
// the filter runs in double precision and leaves no transients at the ends.
#include <Eigen/Core>

namespace tsm {

/// Lowest cutoff relative to the sample rate (f_c / f_s): liquid-dsp designs
/// the filter in single precision, and below this ratio its coefficients miss
/// the Butterworth response by more than 2e-3 in |H|².
inline constexpr double kMinCutoffRatio = 1e-3;

/// `x` sampled at `fs` [Hz] through a Butterworth low-pass of order `order`
/// (1..8) and cutoff `cutoff_hz` [Hz], run forward and backward (filtfilt):
/// zero phase, and the squared magnitude 1 / (1 + (w/w_c)^(2N)) with
/// w = tan(π f / f_s) (the bilinear transform's prewarping). Both ends are
/// padded by odd reflection, 3 (2 S + 1) samples for S second-order sections
/// (or n - 1 when shorter), and each pass starts in the steady state of the
/// straight line through its first padded samples, so that constants and
/// ramps pass unchanged, ends included. Throws InvalidArgument for an order
/// outside 1..8, fs <= 0, a cutoff outside [kMinCutoffRatio fs, fs / 2),
/// fewer than 2 samples or a non-finite sample.
Eigen::VectorXd ZeroPhaseLowPass(const Eigen::VectorXd& x, double fs, double cutoff_hz, int order);

/// The lag [samples] over which ZeroPhaseLowPass leaves white noise correlated,
/// for a Newey–West covariance of filtered residuals: 2 f_s / f_c, two periods of
/// the cutoff. With Bartlett's weights at this lag the estimate counts 93–95 % of
/// the filtered noise's long-run variance for orders 2 to 8 (docs/identification.md).
int CorrelationLag(double fs, double cutoff_hz);

/// dx/dt at strictly increasing, not necessarily uniform, times `t` [s]: the
/// three-point formula for unequal spacing inside (second order, exact on
/// quadratics), one-sided differences at the two ends (first order). Throws
/// InvalidArgument when the sizes differ, there are fewer than 2 samples, or
/// `t` is not finite and strictly increasing.
Eigen::VectorXd CentralDifference(const Eigen::VectorXd& t, const Eigen::VectorXd& x);

}  // namespace tsm
