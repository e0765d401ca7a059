// Small signal kernels shared by the features and the tempo: Gaussian smoothing (edge-renormalised
// and circular), derivatives, local minima, percentiles. One home for each (docs/design.md).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace dancecut {

// Gaussian smoothing with standard deviation `sigma_samples` (kernel truncated at 3 sigma,
// edges handled by renormalising the kernel over the samples that exist, so a constant signal
// stays constant up to the ends). sigma_samples <= 0 copies. `in` and `out` must not overlap.
void gaussian_smooth(std::span<const double> in, double sigma_samples, std::span<double> out);

// Gaussian smoothing of a circular signal (the end wraps to the start: a phase histogram), sigma
// in samples, kernel truncated at 3 sigma. sigma_samples <= 0 copies. `in` and `out` must not overlap.
void gaussian_smooth_circular(std::span<const double> in, double sigma_samples, std::span<double> out);

// Central difference (x[i+1] - x[i-1]) / (2 dt), one-sided at the ends; 0 for a single sample.
void derivative(std::span<const double> x, double dt, std::span<double> out);

// Indices i where x[i] is the minimum of x over [i - half_window, i + half_window] (clipped to
// the signal) and x[i] is strictly smaller than some sample in that window (a flat stretch is
// not a minimum); on a plateau of equal minima only its first index is kept. Ends are eligible.
std::vector<std::size_t> local_minima(std::span<const double> x, std::size_t half_window);

// The p-th percentile (p in [0, 100], linear interpolation between order statistics) of the
// finite values of x; NaN when there are none. Copies x (O(n) with nth_element).
double percentile(std::span<const double> x, double p);

// The q-quantile (q in [0, 1], clamped) by nearest rank: the element at index floor(q * (n - 1))
// of x sorted, with no interpolation and every value counted; 0 for an empty x. Copies x.
double quantile_nearest_rank(std::span<const double> x, double q);

}  // namespace dancecut
