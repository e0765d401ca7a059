// Novelty envelopes: resampling, post-processing, sums (include/dancecut/tempo/novelty_envelope.h).
#include "dancecut/tempo/novelty_envelope.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "dancecut/core/time.h"

namespace dancecut {

double novelty_envelope::time_of(std::size_t i) const {
  return start_s + time_at(static_cast<std::int64_t>(i), 1.0 / rate_hz);
}

double novelty_envelope::duration_s() const {
  return values.size() < 2 ? 0.0 : time_at(static_cast<std::int64_t>(values.size() - 1), 1.0 / rate_hz);
}

novelty_envelope resample_envelope(const novelty_envelope& e, double rate_hz) {
  assert(rate_hz > 0.0 && e.rate_hz > 0.0);
  novelty_envelope out;
  out.rate_hz = rate_hz;
  out.start_s = e.start_s;
  out.name = e.name;
  if (e.values.empty()) return out;
  const double duration = e.duration_s();
  const auto n = static_cast<std::size_t>(frame_at(duration, 1.0 / rate_hz, rounding::floor)) + 1;
  out.values.resize(n);
  const double ratio = e.rate_hz / rate_hz;
  const std::size_t last = e.values.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) * ratio;
    const auto i0 = std::min(static_cast<std::size_t>(x), last);
    const std::size_t i1 = std::min(i0 + 1, last);
    const double w = x - static_cast<double>(i0);
    out.values[i] = (1.0 - w) * e.values[i0] + w * e.values[i1];
  }
  return out;
}

void highpass_rectify_normalise(std::vector<double>& values, double rate_hz, double window_s) {
  const std::size_t n = values.size();
  if (n == 0) return;
  const auto half = static_cast<std::size_t>(std::max(1.0, std::round(0.5 * window_s * rate_hz)));
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + values[i];
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= half ? i - half : 0;
    const std::size_t hi = std::min(n, i + half + 1);
    const double mean = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
    out[i] = std::max(0.0, values[i] - mean);
  }
  double sum = 0.0, sum2 = 0.0;
  for (double v : out) {
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / static_cast<double>(n);
  const double var = sum2 / static_cast<double>(n) - mean * mean;
  const double sd = var > 0.0 ? std::sqrt(var) : 0.0;
  if (sd > 1e-12) {
    for (double& v : out) v /= sd;
  } else {
    std::fill(out.begin(), out.end(), 0.0);
  }
  values = std::move(out);
}

novelty_envelope sum_envelopes(std::span<const novelty_envelope> parts, std::span<const double> weights,
                               std::string name) {
  novelty_envelope out;
  out.name = std::move(name);
  if (parts.empty()) return out;
  out.rate_hz = parts[0].rate_hz;
  out.start_s = parts[0].start_s;
  std::size_t n = 0;
  for (const novelty_envelope& p : parts) n = std::max(n, p.values.size());
  out.values.assign(n, 0.0);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const double w = k < weights.size() ? weights[k] : 1.0;
    for (std::size_t i = 0; i < parts[k].values.size(); ++i) out.values[i] += w * parts[k].values[i];
  }
  return out;
}

}  // namespace dancecut
