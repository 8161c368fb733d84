// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TraceNoise.h
 * @brief How noisy a traced cloud is, read from the cloud alone.
 *
 * A leaflet is smooth on the scale of the point spacing, so the third differences of its traced
 * points, along each column and around each row, are nearly zero, and what is left of them is
 * tracing noise: for independent noise of standard deviation σ in each coordinate, one third
 * difference (−1, 3, −3, 1) has standard deviation σ·√20. The estimate is the median of their
 * absolute values over every coordinate, divided by 0.6745·√20 (the median of |N(0, 1)| is
 * 0.6745). The median ignores the few large differences of a real feature, such as the side of a
 * prolapsing scallop or a commissural notch, which a mean or a root mean square would count as
 * noise.
 */
#ifndef MitralKit_TraceNoise_h
#define MitralKit_TraceNoise_h

#include "LeafletSurface.h"

namespace mitral
{
struct TraceNoiseEstimate
{
  double Noise = 0.0;   ///< mm, the estimated standard deviation of the tracing noise
  double Spacing = 0.0; ///< mm, the median distance between consecutive traced points
  /// Noise ÷ spacing (0 when the spacing is 0).
  double Ratio() const { return this->Spacing > 0.0 ? this->Noise / this->Spacing : 0.0; }
};

/// Noise above this fraction of the point spacing makes an interpolated leaflet rough enough to
/// matter: on the synthetic valve family, meshed as traced, the members whose noise was 0.15 and
/// 0.18 of their spacing came out 8 and 6 % too large in anterior area, those at 0.08 and 0.09
/// within 2.4 %. Below it, meshing the cloud as traced keeps every feature, where a smoothing
/// spline also lowers a narrow prolapsing scallop.
constexpr double NoisyTraceRatio = 0.1;

/// The noise of @p cloud (columns ≥ 4 and rows ≥ 4; zeros otherwise).
TraceNoiseEstimate EstimateTraceNoise(const PointCloud& cloud);
}

#endif
