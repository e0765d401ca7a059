// Dynamic-programming beat tracking after Ellis 2007 (include/dancecut/tempo/beat_tracker.h).
#include "dancecut/tempo/beat_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dancecut/core/time.h"
#include "dancecut/features/signal.h"

namespace dancecut {

double fit_bpm(const std::vector<double>& times_s) {
  const std::size_t n = times_s.size();
  if (n < 2) return 0.0;
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = static_cast<double>(i);
    sx += x;
    sy += times_s[i];
    sxx += x * x;
    sxy += x * times_s[i];
  }
  const auto dn = static_cast<double>(n);
  const double slope = (dn * sxy - sx * sy) / (dn * sxx - sx * sx);
  return slope > 0.0 ? 60.0 / slope : 0.0;
}

namespace {

// Librosa's local score: the onset envelope over unit standard deviation, lightly smoothed (a
// Gaussian of sigma period/32). Empty when the envelope is flat.
std::vector<double> local_score(const std::vector<double>& onset, double period) {
  const std::size_t n = onset.size();
  double sum = 0.0, sum2 = 0.0;
  for (double v : onset) {
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / static_cast<double>(n);
  const double sd = std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - mean * mean));
  if (sd <= 1e-12) return {};
  const double sigma = std::max(0.5, period / 32.0);
  std::vector<double> local(n, 0.0);
  gaussian_smooth(onset, sigma, local);
  for (double& v : local) v /= sd;
  return local;
}

// The Ellis recursion C(t) = O(t) + max_{tau in [t - 2p, t - p/2]} C(tau) - tightness * log((t - tau) / p)^2,
// then the beats backtracked from the best score in the final beat period (sample indices, increasing).
std::vector<std::size_t> dp_beats(const std::vector<double>& local, double period, double tightness) {
  const std::size_t n = local.size();
  const auto lo_gap = static_cast<std::size_t>(std::max(1.0, std::round(period / 2.0)));
  const auto hi_gap = static_cast<std::size_t>(std::round(2.0 * period));
  std::vector<double> penalty(hi_gap + 1, 0.0);
  for (std::size_t g = lo_gap; g <= hi_gap; ++g) {
    const double lr = std::log(static_cast<double>(g) / period);
    penalty[g] = -tightness * lr * lr;
  }
  std::vector<double> score(n, 0.0);
  std::vector<std::ptrdiff_t> back(n, -1);
  for (std::size_t t = 0; t < n; ++t) {
    double best = -std::numeric_limits<double>::infinity();
    std::ptrdiff_t arg = -1;
    if (t >= lo_gap) {
      const std::size_t g_max = std::min(hi_gap, t);
      for (std::size_t g = lo_gap; g <= g_max; ++g) {
        const double v = score[t - g] + penalty[g];
        if (v > best) {
          best = v;
          arg = static_cast<std::ptrdiff_t>(t - g);
        }
      }
    }
    // A chain may start anywhere in the first beat period; later it must continue one.
    if (arg < 0 || (static_cast<double>(t) < period && best < 0.0)) {
      score[t] = local[t];
      back[t] = -1;
    } else {
      score[t] = local[t] + best;
      back[t] = arg;
    }
  }
  const auto tail = static_cast<std::size_t>(std::max(1.0, std::round(period)));
  std::size_t end = n - 1;
  double end_score = -std::numeric_limits<double>::infinity();
  for (std::size_t t = n > tail ? n - tail : 0; t < n; ++t) {
    if (score[t] > end_score) {
      end_score = score[t];
      end = t;
    }
  }
  std::vector<std::size_t> beats;
  for (std::ptrdiff_t t = static_cast<std::ptrdiff_t>(end); t >= 0; t = back[static_cast<std::size_t>(t)]) {
    beats.push_back(static_cast<std::size_t>(t));
  }
  std::reverse(beats.begin(), beats.end());
  return beats;
}

// The beats before trimming: each moved to the envelope's peak within +-refine samples (sub-sample,
// parabolic), with its time, local maximum and strength (local maximum / the envelope's 95th percentile).
struct refined_beats {
  std::vector<double> times, strength, local_max;
};

// Times are envelope_start_s + (first + position) * dt (first: the envelope sample of onset[0]).
refined_beats refine_to_peaks(const std::vector<double>& onset, const std::vector<std::size_t>& beats,
                              std::ptrdiff_t refine, double envelope_start_s, double first, double dt) {
  const auto n = static_cast<std::ptrdiff_t>(onset.size());
  const double p95 = quantile_nearest_rank(onset, 0.95);
  refined_beats out;
  for (std::size_t b : beats) {
    std::ptrdiff_t best_i = static_cast<std::ptrdiff_t>(b);
    double best_v = onset[b];
    for (std::ptrdiff_t k = -refine; k <= refine; ++k) {
      const std::ptrdiff_t j = static_cast<std::ptrdiff_t>(b) + k;
      if (j < 0 || j >= n) continue;
      if (onset[static_cast<std::size_t>(j)] > best_v) {
        best_v = onset[static_cast<std::size_t>(j)];
        best_i = j;
      }
    }
    double pos = static_cast<double>(best_i);
    if (best_v > 0.0 && best_i > 0 && best_i + 1 < n) {
      const double y0 = onset[static_cast<std::size_t>(best_i - 1)], y1 = best_v,
                   y2 = onset[static_cast<std::size_t>(best_i + 1)];
      const double den = y0 - 2.0 * y1 + y2;
      if (den < 0.0) pos += std::clamp(0.5 * (y0 - y2) / den, -0.5, 0.5);
    } else if (best_v <= 0.0) {
      pos = static_cast<double>(b);
    }
    out.times.push_back(envelope_start_s + (first + pos) * dt);
    out.local_max.push_back(best_v);
    // A sparse envelope (an impulse train: 95 % of it zero) has p95 = 0: any beat on an event is
    // then as strong as can be.
    out.strength.push_back(p95 > 0.0 ? std::min(1.0, best_v / p95) : (best_v > 0.0 ? 1.0 : 0.0));
  }
  return out;
}

// Even against odd beats: the weaker parity's mean envelope over the stronger's (x1/2 evidence).
void parity_of(beat_track& out) {
  double par[2] = {0.0, 0.0};
  std::size_t cnt[2] = {0, 0};
  for (std::size_t i = 0; i < out.envelope_at_beat.size(); ++i) {
    par[i % 2] += out.envelope_at_beat[i];
    ++cnt[i % 2];
  }
  if (cnt[0] > 0 && cnt[1] > 0) {
    const double m0 = par[0] / static_cast<double>(cnt[0]), m1 = par[1] / static_cast<double>(cnt[1]);
    out.strong_parity = m1 > m0 ? 1 : 0;
    const double hi = std::max(m0, m1);
    out.parity_ratio = hi > 0.0 ? std::min(m0, m1) / hi : 1.0;
  }
}

// Off-beat evidence: the envelope's maximum near each half-way point between kept beats over the
// beats' own (x2 evidence).
double offbeat_ratio_of(const std::vector<double>& onset, const refined_beats& r, std::size_t keep_begin,
                        std::size_t keep_end, std::ptrdiff_t refine, double envelope_start_s, double first,
                        double dt) {
  const auto n = static_cast<std::ptrdiff_t>(onset.size());
  double on = 0.0, off = 0.0;
  std::size_t count = 0;
  for (std::size_t i = keep_begin; i + 1 < keep_end; ++i) {
    const double mid_s = 0.5 * (r.times[i] + r.times[i + 1]);
    const double rel = (mid_s - envelope_start_s) / dt - first;
    const auto c = static_cast<std::ptrdiff_t>(std::round(rel));
    double m = 0.0;
    for (std::ptrdiff_t k = -refine; k <= refine; ++k) {
      const std::ptrdiff_t j = c + k;
      if (j >= 0 && j < n) m = std::max(m, onset[static_cast<std::size_t>(j)]);
    }
    off += m;
    on += r.local_max[i];
    ++count;
  }
  return count > 0 && on > 0.0 ? off / on : 0.0;
}

}  // namespace

result<beat_track> track_beats(const novelty_envelope& e, double bpm, const beat_track_options& o) {
  if (!(bpm > 0.0) || !std::isfinite(bpm))
    return make_error(error_code::value,
                      "beat tracking: bpm = " + std::to_string(bpm) + "; expected a tempo > 0 BPM");
  if (!(e.rate_hz > 0.0) || !std::isfinite(e.rate_hz))
    return make_error(error_code::value,
                      "beat tracking: envelope rate = " + std::to_string(e.rate_hz) + " Hz; expected > 0");
  if (!(o.tightness >= 0.0))
    return make_error(error_code::value,
                      "beat tracking: tightness = " + std::to_string(o.tightness) + "; expected >= 0");
  beat_track out;
  if (e.values.size() < 4) return out;
  const double dt = 1.0 / e.rate_hz;
  const std::int64_t n_all = static_cast<std::int64_t>(e.values.size());
  std::int64_t first = 0, last = n_all - 1;
  if (o.begin_s >= 0.0)
    first = std::clamp<std::int64_t>(frame_at(o.begin_s - e.start_s, dt, rounding::ceil), 0, n_all - 1);
  if (o.end_s >= 0.0)
    last = std::clamp<std::int64_t>(frame_at(o.end_s - e.start_s, dt, rounding::floor), first, n_all - 1);
  const auto n = static_cast<std::size_t>(last - first + 1);
  const double period = 60.0 / bpm * e.rate_hz;  // samples per beat
  if (static_cast<double>(n) < 2.0 * period) return out;
  const std::vector<double> onset(e.values.begin() + first, e.values.begin() + last + 1);
  const std::vector<double> local = local_score(onset, period);
  if (local.empty()) return out;
  const std::vector<std::size_t> beats = dp_beats(local, period, o.tightness);
  const auto refine = static_cast<std::ptrdiff_t>(std::max(1.0, std::round(o.refine_fraction * period)));
  const auto first_sample = static_cast<double>(first);
  const refined_beats r = refine_to_peaks(onset, beats, refine, e.start_s, first_sample, dt);
  // Trim leading / trailing beats on silence.
  std::size_t keep_begin = 0, keep_end = r.times.size();
  if (o.trim && !r.local_max.empty()) {
    const double median = quantile_nearest_rank(r.local_max, 0.5);
    const double floor_v = o.trim_fraction * median;
    while (keep_begin < keep_end && r.local_max[keep_begin] < floor_v) ++keep_begin;
    while (keep_end > keep_begin && r.local_max[keep_end - 1] < floor_v) --keep_end;
  }
  const auto b = static_cast<std::ptrdiff_t>(keep_begin), en = static_cast<std::ptrdiff_t>(keep_end);
  out.times_s.assign(r.times.begin() + b, r.times.begin() + en);
  out.strength.assign(r.strength.begin() + b, r.strength.begin() + en);
  out.envelope_at_beat.assign(r.local_max.begin() + b, r.local_max.begin() + en);
  parity_of(out);
  out.bpm = fit_bpm(out.times_s);
  double ssum = 0.0;
  for (double s : out.strength) ssum += s;
  out.score = out.strength.empty() ? 0.0 : ssum / static_cast<double>(out.strength.size());
  out.offbeat_ratio = offbeat_ratio_of(onset, r, keep_begin, keep_end, refine, e.start_s, first_sample, dt);
  return out;
}

}  // namespace dancecut
