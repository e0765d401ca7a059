// The tempo stage's two inner loops that run several lanes at once (core/detail/lanes.h): the
// Fourier tempogram's phasor sums and the comb search. Each gives the numbers of one lane at a
// time; declared here for their tests.
#pragma once

#include <cstddef>
#include <vector>

#include "dancecut/tempo/novelty_envelope.h"

namespace dancecut::detail {

// Tempi a phasor_sums call takes (a multiple of 4): twelve recursions in flight hide the latency
// of each one's rotation (a multiply and an add per step); on a 10-minute take 12 lanes took
// 245-262 ms of CPU for `dancecut tempo`, 8 lanes 270-305 ms, 16 lanes 247-255 ms.
constexpr std::size_t k_phasor_lanes = 12;

// Fourier sums of v[0, n) at k_phasor_lanes frequencies, each given by the cosine c[k] and sine
// s[k] of its step w_k: re[k] = sum_i v[i] cos(i w_k), im[k] = -sum_i v[i] sin(i w_k), the
// phasor advanced by one complex rotation per sample (p <- p (c + i s), from p = 1): a recursion
// per lane, its rounding that of the scalar recursion.
void phasor_sums(const double* v, std::size_t n, const double* c, const double* s, double* re, double* im);

struct comb_best {
  double value = -1.0, period = 0.0, phase_s = 0.0;
};

// The comb search over periods[begin, end): per period, every phase in 5 ms steps from 0 while
// below the period; the grid whose beats from from_s + phase to end_s (each beat the last plus
// the period) have the largest mean of `sm`, sampled linearly at `env`'s rate and start (0 outside
// it). Ties keep the first met (periods in order, phases rising). Returns value -1 when no period.
// `per_period`, when given, gets each period's own best grid (end - begin entries, in order).
comb_best comb_search(const std::vector<double>& sm, const novelty_envelope& env,
                      const std::vector<double>& periods, std::size_t begin, std::size_t end, double from_s,
                      double end_s, std::vector<comb_best>* per_period = nullptr);

// The comb's peak over its periods (`values`, one per period, in order): the largest value that is
// also the largest within `reach` periods on either side, with all of them in the window; when no
// value has its whole reach inside (a short window), the largest. The comb's maximum over periods
// is jagged and can climb to a window's edge towards a grid a few per cent off (docs/tempo.md,
// "The octave and the comb on composed dances"): the edge is no peak then. Ties keep the first.
std::size_t comb_peak(const std::vector<double>& values, std::size_t reach);

}  // namespace dancecut::detail
