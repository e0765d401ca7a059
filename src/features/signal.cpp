#include "dancecut/features/signal.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dancecut {
namespace {

// exp(-x^2 / 2) at x = k / sigma for k = -radius..radius.
std::vector<double> gaussian_kernel(std::ptrdiff_t radius, double sigma_samples) {
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  for (std::ptrdiff_t k = -radius; k <= radius; ++k) {
    const double x = static_cast<double>(k) / sigma_samples;
    kernel[static_cast<std::size_t>(k + radius)] = std::exp(-0.5 * x * x);
  }
  return kernel;
}

}  // namespace

void gaussian_smooth(std::span<const double> in, double sigma_samples, std::span<double> out) {
  assert(in.size() == out.size());
  const std::size_t n = in.size();
  if (!(sigma_samples > 0.0) || n == 0) {
    std::copy(in.begin(), in.end(), out.begin());
    return;
  }
  // A kernel wider than the signal adds nothing: its size is bounded by the signal's, whatever sigma.
  const auto radius = static_cast<std::ptrdiff_t>(std::min(std::ceil(3.0 * sigma_samples), static_cast<double>(n)));
  const std::vector<double> kernel = gaussian_kernel(radius, sigma_samples);
  const auto sn = static_cast<std::ptrdiff_t>(n);
  for (std::ptrdiff_t i = 0; i < sn; ++i) {
    const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(0, i - radius);
    const std::ptrdiff_t hi = std::min<std::ptrdiff_t>(sn - 1, i + radius);
    double sum = 0.0, weight = 0.0;
    for (std::ptrdiff_t j = lo; j <= hi; ++j) {
      const double w = kernel[static_cast<std::size_t>(j - i + radius)];
      sum += w * in[static_cast<std::size_t>(j)];
      weight += w;
    }
    out[static_cast<std::size_t>(i)] = sum / weight;
  }
}

void gaussian_smooth_circular(std::span<const double> in, double sigma_samples, std::span<double> out) {
  assert(in.size() == out.size());
  const std::size_t n = in.size();
  if (!(sigma_samples > 0.0) || n == 0) {
    std::copy(in.begin(), in.end(), out.begin());
    return;
  }
  const auto radius = static_cast<std::ptrdiff_t>(std::ceil(3.0 * sigma_samples));
  const auto sn = static_cast<std::ptrdiff_t>(n);
  const std::vector<double> kernel = gaussian_kernel(radius, sigma_samples);
  for (std::ptrdiff_t i = 0; i < sn; ++i) {
    double sum = 0.0, weight = 0.0;
    for (std::ptrdiff_t k = -radius; k <= radius; ++k) {
      const std::ptrdiff_t j = ((i + k) % sn + sn) % sn;
      const double w = kernel[static_cast<std::size_t>(k + radius)];
      sum += w * in[static_cast<std::size_t>(j)];
      weight += w;
    }
    out[static_cast<std::size_t>(i)] = sum / weight;
  }
}

void derivative(std::span<const double> x, double dt, std::span<double> out) {
  assert(x.size() == out.size() && dt > 0.0);
  const std::size_t n = x.size();
  if (n == 0) return;
  if (n == 1) {
    out[0] = 0.0;
    return;
  }
  out[0] = (x[1] - x[0]) / dt;
  out[n - 1] = (x[n - 1] - x[n - 2]) / dt;
  for (std::size_t i = 1; i + 1 < n; ++i) out[i] = (x[i + 1] - x[i - 1]) / (2.0 * dt);
}

std::vector<std::size_t> local_minima(std::span<const double> x, std::size_t half_window) {
  std::vector<std::size_t> out;
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= half_window ? i - half_window : 0;
    const std::size_t hi = std::min(n - 1, i + half_window);
    bool is_min = true, some_larger = false;
    for (std::size_t j = lo; j <= hi && is_min; ++j) {
      if (x[j] < x[i]) is_min = false;
      else if (x[j] > x[i]) some_larger = true;
      else if (j < i && x[j] == x[i] && j + 1 == i) is_min = false;  // not the first of a plateau
    }
    if (is_min && some_larger) out.push_back(i);
  }
  return out;
}

double percentile(std::span<const double> x, double p) {
  std::vector<double> v;
  v.reserve(x.size());
  for (double d : x)
    if (std::isfinite(d)) v.push_back(d);
  if (v.empty()) return std::nan("");
  p = std::clamp(p, 0.0, 100.0);
  const double pos = p / 100.0 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(lo), v.end());
  const double a = v[lo];
  if (lo + 1 >= v.size()) return a;
  const double b = *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(lo) + 1, v.end());
  return a + (pos - static_cast<double>(lo)) * (b - a);
}

double quantile_nearest_rank(std::span<const double> x, double q) {
  if (x.empty()) return 0.0;
  std::vector<double> v(x.begin(), x.end());
  const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace dancecut
