// Global tempo search (include/dancecut/tempo/tempo_search.h).
//
// Salience(f) = F(f) * max(0, A(f)): F is the mean magnitude of a Hann-windowed Fourier tempogram
// over 8 s windows (Grosche & Mueller 2011), A the mean normalised autocorrelation at the period
// 60/f over the same windows. F peaks at the tempo and its multiples, A at the tempo and its
// sub-multiples, so their product keeps the tempo itself (Peeters 2007). Local windows (hop 2 s)
// keep a drifting tempo from smearing the peak; at most k_max_windows of them are averaged.
#include "dancecut/tempo/tempo_search.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/detail/lanes.h"
#include "dancecut/core/parallel.h"
#include "tempo/detail/lane_kernels.h"

namespace dancecut {

// The lanes side by side, four a vector (core/detail/lanes.h); what it computes: lane_kernels.h.
DANCECUT_AVX2_CLONES
void detail::phasor_sums(const double* v, std::size_t n, const double* c, const double* s, double* re,
                         double* im) {
  using detail::lanes4;
  constexpr std::size_t k_vectors = detail::k_phasor_lanes / 4;
  lanes4 cv[k_vectors], sv[k_vectors], rev[k_vectors], imv[k_vectors], prv[k_vectors], piv[k_vectors];
  for (std::size_t q = 0; q < k_vectors; ++q) {
    cv[q] = lanes4{c[4 * q], c[4 * q + 1], c[4 * q + 2], c[4 * q + 3]};
    sv[q] = lanes4{s[4 * q], s[4 * q + 1], s[4 * q + 2], s[4 * q + 3]};
    rev[q] = imv[q] = piv[q] = lanes4{0.0, 0.0, 0.0, 0.0};
    prv[q] = lanes4{1.0, 1.0, 1.0, 1.0};
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double x = v[i];
    const lanes4 vx = {x, x, x, x};
    for (std::size_t q = 0; q < k_vectors; ++q) {
      rev[q] += vx * prv[q];
      imv[q] -= vx * piv[q];
      const lanes4 npr = prv[q] * cv[q] - piv[q] * sv[q];
      piv[q] = prv[q] * sv[q] + piv[q] * cv[q];
      prv[q] = npr;
    }
  }
  for (std::size_t q = 0; q < k_vectors; ++q) {
    for (std::size_t k = 0; k < 4; ++k) {
      re[4 * q + k] = rev[q][k];
      im[4 * q + k] = imv[q][k];
    }
  }
}

namespace {

constexpr double k_window_s = 8.0;             // local tempogram window, seconds (>= 8 beats at 60 BPM)
constexpr double k_search_rate_hz = 100.0;     // envelopes faster than this are resampled down first
constexpr double k_relative_tolerance = 0.03;  // a relative (x2, x2/3, ...) is looked for within +-3 %
// At most this many windows are averaged: a long take (10 minutes = 300 windows at the 2 s hop)
// is sampled by windows spread evenly over it instead, which keeps the mean salience (it is an
// average of the same local estimates) and bounds the cost; takes under ~1.7 minutes keep the
// 2 s hop. (48 windows of 8 s still see 384 s of a 10-minute dance.)
constexpr std::size_t k_max_windows = 48;
// From this many envelope samples x grid tempi (about 2 ms of tempogram) the grid is split over
// two threads; a thread costs ~0.1 ms to start.
constexpr double k_parallel_work = 2e6;

struct windowed_analysis {
  std::vector<double> fourier;  // per grid tempo, mean magnitude
  std::vector<double> acf;      // per grid tempo, mean normalised autocorrelation
};

// The windowed analysis of `e` over the tempi grid_bpm; the Fourier means only for the tempi
// [fourier_begin, fourier_end) (the others stay 0), the autocorrelation only when `want_acf` (else
// 0). Each tempo's sums run over the windows in the same order whatever the range, so parts of
// the grid computed apart are the numbers of the whole.
windowed_analysis analyse(const novelty_envelope& e, std::span<const double> grid_bpm,
                          std::size_t fourier_begin, std::size_t fourier_end, bool want_acf) {
  windowed_analysis out;
  out.fourier.assign(grid_bpm.size(), 0.0);
  out.acf.assign(grid_bpm.size(), 0.0);
  const std::size_t n = e.values.size();
  if (n < 4) return out;
  const double rate = e.rate_hz;
  const std::size_t win = std::min(n, static_cast<std::size_t>(std::round(k_window_s * rate)));
  std::size_t hop = std::max<std::size_t>(1, win / 4);
  if ((n - win) / hop + 1 > k_max_windows) hop = std::max(hop, (n - win) / (k_max_windows - 1));
  double max_lag = 0.0;
  for (double f : grid_bpm) max_lag = std::max(max_lag, 60.0 / f * rate);
  const std::size_t lag_count = std::min(win - 1, static_cast<std::size_t>(std::ceil(max_lag)) + 2);
  std::vector<double> hann(win);
  for (std::size_t i = 0; i < win; ++i) {
    hann[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * (static_cast<double>(i) + 0.5) / static_cast<double>(win));
  }
  std::vector<double> seg(win), wseg(win), r(lag_count + 1);
  std::vector<std::size_t> starts;
  for (std::size_t begin = 0; begin + win <= n; begin += hop) starts.push_back(begin);
  if (starts.empty() || starts.back() + win < n) starts.push_back(n - win);  // the last window ends at the end
  std::size_t windows = 0;
  for (const std::size_t begin : starts) {
    double mean = 0.0;
    for (std::size_t i = 0; i < win; ++i) mean += e.values[begin + i];
    mean /= static_cast<double>(win);
    double energy = 0.0;
    for (std::size_t i = 0; i < win; ++i) {
      seg[i] = e.values[begin + i] - mean;
      energy += seg[i] * seg[i];
    }
    if (energy <= 1e-12) continue;  // a silent window says nothing about tempo
    ++windows;
    // Autocorrelation (unbiased, normalised by lag 0). Four lags at a time: each lag's sum keeps
    // its own order (the same numbers as one lag at a time), the four chains overlap in the CPU.
    // A grid of one tempo (periodicity_at) needs lag 0 and the two lags around its period only.
    std::size_t l = 0;
    if (!want_acf) {
      l = lag_count + 1;
    } else if (grid_bpm.size() == 1) {
      const auto l0 = static_cast<std::size_t>(60.0 / grid_bpm[0] * rate);
      for (const std::size_t lag : {std::size_t{0}, l0, l0 + 1}) {
        if (lag > lag_count) continue;
        double s0 = 0.0;
        for (std::size_t i = 0; i + lag < win; ++i) s0 += seg[i] * seg[i + lag];
        r[lag] = s0 / static_cast<double>(win - lag);
      }
      l = lag_count + 1;
    }
    for (; l + 3 <= lag_count; l += 4) {
      double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
      const std::size_t common = win - (l + 3);
      for (std::size_t i = 0; i < common; ++i) {
        const double x = seg[i];
        s0 += x * seg[i + l];
        s1 += x * seg[i + l + 1];
        s2 += x * seg[i + l + 2];
        s3 += x * seg[i + l + 3];
      }
      for (std::size_t i = common; i + l < win; ++i) s0 += seg[i] * seg[i + l];
      for (std::size_t i = common; i + l + 1 < win; ++i) s1 += seg[i] * seg[i + l + 1];
      for (std::size_t i = common; i + l + 2 < win; ++i) s2 += seg[i] * seg[i + l + 2];
      r[l] = s0 / static_cast<double>(win - l);
      r[l + 1] = s1 / static_cast<double>(win - l - 1);
      r[l + 2] = s2 / static_cast<double>(win - l - 2);
      r[l + 3] = s3 / static_cast<double>(win - l - 3);
    }
    for (; l <= lag_count; ++l) {
      double s0 = 0.0;
      for (std::size_t i = 0; i + l < win; ++i) s0 += seg[i] * seg[i + l];
      r[l] = s0 / static_cast<double>(win - l);
    }
    const double r0 = r[0];
    for (std::size_t g = 0; want_acf && g < grid_bpm.size(); ++g) {
      const double lag = 60.0 / grid_bpm[g] * rate;
      const auto l0 = static_cast<std::size_t>(lag);
      const double w = lag - static_cast<double>(l0);
      if (l0 + 1 > lag_count) continue;
      out.acf[g] += ((1.0 - w) * r[l0] + w * r[l0 + 1]) / r0;
    }
    // Fourier tempogram by phasor recursion (phasor_sums), normalised by the window's energy.
    const double norm = std::sqrt(energy);
    for (std::size_t i = 0; i < win; ++i) wseg[i] = seg[i] * hann[i];
    for (std::size_t g0 = fourier_begin; g0 < fourier_end; g0 += detail::k_phasor_lanes) {
      const std::size_t lanes = std::min(detail::k_phasor_lanes, fourier_end - g0);
      double c[detail::k_phasor_lanes], s[detail::k_phasor_lanes], re[detail::k_phasor_lanes],
          im[detail::k_phasor_lanes];
      for (std::size_t k = 0; k < detail::k_phasor_lanes; ++k) {
        const double omega = 2.0 * std::numbers::pi * grid_bpm[g0 + std::min(k, lanes - 1)] / 60.0 / rate;
        c[k] = std::cos(omega);
        s[k] = std::sin(omega);
      }
      detail::phasor_sums(wseg.data(), win, c, s, re, im);
      for (std::size_t k = 0; k < lanes; ++k) out.fourier[g0 + k] += std::sqrt(re[k] * re[k] + im[k] * im[k]) / norm;
    }
  }
  if (windows > 0) {
    for (double& v : out.fourier) v /= static_cast<double>(windows);
    for (double& v : out.acf) v /= static_cast<double>(windows);
  }
  return out;
}

novelty_envelope for_search(const novelty_envelope& e) {
  if (e.rate_hz > k_search_rate_hz * 1.01) return resample_envelope(e, k_search_rate_hz);
  return e;
}

double score_near(std::span<const double> grid, std::span<const double> score, double bpm, double& at_bpm) {
  double best = 0.0;
  at_bpm = 0.0;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    if (std::abs(grid[g] / bpm - 1.0) <= k_relative_tolerance && score[g] > best) {
      best = score[g];
      at_bpm = grid[g];
    }
  }
  return best;
}

}  // namespace

std::string_view tempo_relation_name(tempo_relation r) {
  switch (r) {
    case tempo_relation::best: return "best";
    case tempo_relation::given: return "given";
    case tempo_relation::x2: return "x2";
    case tempo_relation::x1_2: return "x1/2";
    case tempo_relation::x3_2: return "x3/2";
    case tempo_relation::x2_3: return "x2/3";
    case tempo_relation::x2_rejected_by_parity: return "x2 (rejected by parity)";
    case tempo_relation::x1_2_rejected_by_offbeats: return "x1/2 (rejected by off-beats)";
  }
  return "best";
}

double tempo_prior(double bpm, double prior_bpm, double prior_octaves) {
  const double octaves = std::log2(bpm / prior_bpm) / prior_octaves;
  return std::exp(-0.5 * octaves * octaves);
}

std::vector<double> tempo_grid(const tempo_search_options& o) {
  std::vector<double> grid;
  for (double f = o.min_bpm; f <= o.max_bpm + 1e-9; f += o.step_bpm) grid.push_back(f);
  return grid;
}

std::vector<double> tempo_salience(const novelty_envelope& e, std::span<const double> grid_bpm) {
  const novelty_envelope s = for_search(e);
  // The grid's two halves on two threads when the work pays for one (the first half also takes
  // the autocorrelation, a few per cent of the work): the same numbers as one pass.
  const std::size_t tempi = grid_bpm.size();
  const double work = static_cast<double>(s.values.size()) * static_cast<double>(tempi);
  const std::size_t parts = work >= k_parallel_work && tempi >= 2 && available_threads() > 1 ? 2 : 1;
  const std::size_t mid = parts == 2 ? tempi / 2 : tempi;
  windowed_analysis halves[2];
  parallel_for(parts, [&](std::size_t i) {
    halves[i] = i == 0 ? analyse(s, grid_bpm, 0, mid, true) : analyse(s, grid_bpm, mid, tempi, false);
  });
  windowed_analysis& a = halves[0];
  if (parts == 2)
    std::copy(halves[1].fourier.begin() + static_cast<std::ptrdiff_t>(mid), halves[1].fourier.end(),
              a.fourier.begin() + static_cast<std::ptrdiff_t>(mid));
  double fmax = 0.0;
  for (double v : a.fourier) fmax = std::max(fmax, v);
  std::vector<double> sal(grid_bpm.size(), 0.0);
  if (fmax <= 0.0) return sal;
  for (std::size_t g = 0; g < grid_bpm.size(); ++g) sal[g] = a.fourier[g] / fmax * std::max(0.0, a.acf[g]);
  return sal;
}

double channel_vote(std::span<const double> grid, std::span<const std::vector<double>> saliences,
                    std::span<const double> weights, double bpm, double fraction) {
  if (grid.empty() || !(fraction < 1.0)) return 0.0;
  const double half_step = grid.size() > 1 ? 0.5 * (grid[1] - grid[0]) : 0.0;
  auto nearest = [&](double f) -> std::ptrdiff_t {
    if (!(f >= grid.front() - half_step && f <= grid.back() + half_step)) return -1;
    std::size_t g = static_cast<std::size_t>(std::lower_bound(grid.begin(), grid.end(), f) - grid.begin());
    if (g > 0 && (g == grid.size() || f - grid[g - 1] < grid[g] - f)) --g;
    return static_cast<std::ptrdiff_t>(g);
  };
  double vote = 0.0;
  for (std::size_t i = 0; i < saliences.size() && i < weights.size(); ++i) {
    const std::vector<double>& s = saliences[i];
    if (s.size() != grid.size()) continue;
    const double smax = *std::max_element(s.begin(), s.end());
    if (!(smax > 0.0)) continue;
    double best = 0.0;
    for (const double r : {1.0, 0.5, 2.0}) {
      const std::ptrdiff_t g = nearest(r * bpm);
      if (g >= 0)
        best = std::max(best, (s[static_cast<std::size_t>(g)] / smax - fraction) / (1.0 - fraction));
    }
    vote += weights[i] * best;
  }
  return vote;
}

double periodicity_at(const novelty_envelope& e, double bpm) {
  const novelty_envelope s = for_search(e);
  const double grid[1] = {bpm};
  const windowed_analysis a = analyse(s, grid, 0, 0, true);
  return std::clamp(a.acf[0], 0.0, 1.0);
}

tempo_support supported_tempi(std::span<const double> grid, std::span<const double> salience, double bpm,
                              double fraction) {
  tempo_support out;
  if (grid.empty() || salience.size() != grid.size() || !(bpm >= grid.front() && bpm <= grid.back()))
    return out;
  std::size_t g = static_cast<std::size_t>(std::lower_bound(grid.begin(), grid.end(), bpm) - grid.begin());
  if (g > 0 && (g == grid.size() || bpm - grid[g - 1] < grid[g] - bpm)) --g;
  for (;;) {  // climb to the local maximum
    if (g + 1 < grid.size() && salience[g + 1] > salience[g]) {
      ++g;
    } else if (g > 0 && salience[g - 1] > salience[g]) {
      --g;
    } else {
      break;
    }
  }
  const double top = salience[g];
  if (!(top > 0.0)) return out;
  out.found = true;
  out.peak_bpm = grid[g];
  if (g > 0 && g + 1 < grid.size()) {
    const double y0 = salience[g - 1], y1 = top, y2 = salience[g + 1];
    const double den = y0 - 2.0 * y1 + y2;
    if (den < 0.0) out.peak_bpm += std::clamp(0.5 * (y0 - y2) / den, -0.5, 0.5) * (grid[g + 1] - grid[g]);
  }
  const double floor_value = fraction * top;
  std::size_t lo = g, hi = g;
  while (lo > 0 && salience[lo - 1] >= floor_value) --lo;
  while (hi + 1 < grid.size() && salience[hi + 1] >= floor_value) ++hi;
  out.low_bpm = std::min(grid[lo], out.peak_bpm);
  out.high_bpm = std::max(grid[hi], out.peak_bpm);
  return out;
}

tempo_search_result pick_tempo(std::span<const double> grid_bpm, std::span<const double> salience,
                               double periodicity, const tempo_search_options& o) {
  tempo_search_result out;
  out.grid_bpm.assign(grid_bpm.begin(), grid_bpm.end());
  out.salience.assign(salience.begin(), salience.end());
  if (grid_bpm.empty()) return out;
  double smax = 0.0;
  for (double v : salience) smax = std::max(smax, v);
  std::vector<double> score(grid_bpm.size(), 0.0);
  for (std::size_t g = 0; g < grid_bpm.size(); ++g) {
    score[g] = (smax > 0.0 ? salience[g] / smax : 0.0) * tempo_prior(grid_bpm[g], o.prior_bpm, o.prior_octaves);
  }
  std::size_t b = 0;
  const bool windowed = o.best_max_bpm > 0.0;
  for (std::size_t g = 0; g < grid_bpm.size(); ++g) {
    if (windowed && !(grid_bpm[g] >= o.best_min_bpm && grid_bpm[g] <= o.best_max_bpm)) continue;
    if (windowed && !(grid_bpm[b] >= o.best_min_bpm && grid_bpm[b] <= o.best_max_bpm))
      b = g;  // the window's first
    if (score[g] > score[b]) b = g;
  }
  double best_bpm = grid_bpm[b];
  if (b > 0 && b + 1 < score.size()) {  // parabolic refinement between grid points
    const double y0 = score[b - 1], y1 = score[b], y2 = score[b + 1];
    const double den = y0 - 2.0 * y1 + y2;
    if (den < 0.0) best_bpm += std::clamp(0.5 * (y0 - y2) / den, -0.5, 0.5) * (grid_bpm[b + 1] - grid_bpm[b]);
  }
  const double best_score = score[b];
  out.bpm = best_bpm;
  out.candidates.push_back({best_bpm, best_score, tempo_relation::best});
  const std::pair<double, tempo_relation> relatives[] = {
      {2.0, tempo_relation::x2}, {0.5, tempo_relation::x1_2}, {1.5, tempo_relation::x3_2}, {2.0 / 3.0, tempo_relation::x2_3}};
  double worst_margin_score = 0.0;
  for (const auto& [factor, relation] : relatives) {
    const double target = best_bpm * factor;
    if (target < o.min_bpm * (1.0 - k_relative_tolerance) || target > o.max_bpm * (1.0 + k_relative_tolerance)) continue;
    double at = 0.0;
    const double s = score_near(grid_bpm, score, target, at);
    out.candidates.push_back({at > 0.0 ? at : target, s, relation});
    worst_margin_score = std::max(worst_margin_score, s);
  }
  std::stable_sort(out.candidates.begin() + 1, out.candidates.end(),
                   [](const tempo_candidate& x, const tempo_candidate& y) { return x.score > y.score; });
  out.periodicity = std::clamp(periodicity, 0.0, 1.0);
  const double margin = best_score > 0.0 ? 1.0 - worst_margin_score / best_score : 0.0;
  out.confidence = std::clamp(std::sqrt(out.periodicity) * margin, 0.0, 1.0);
  return out;
}

}  // namespace dancecut
