#include "dancecut/features/pose_trajectory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "dancecut/core/time.h"

namespace dancecut {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

// Samples of one descriptor: `dims` values per sample, S samples per count interval.
struct sampled {
  std::size_t dims = 0, per_count = 0;
  std::vector<double> v;  // [interval][sample][dim], NaN when the sample's frame is not analysed
  const double* at(std::size_t k, std::size_t s) const { return &v[(k * per_count + s) * dims]; }
};

// RMS over the samples of the Euclidean distance between the W-count trajectories from counts a
// and b; NaN when fewer than half the samples are finite in both.
double trajectory_distance(const sampled& x, std::size_t a, std::size_t b, std::size_t w) {
  double acc = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < w; ++i)
    for (std::size_t s = 0; s < x.per_count; ++s) {
      const double* p = x.at(a + i, s);
      const double* q = x.at(b + i, s);
      double d2 = 0.0;
      bool finite = true;
      for (std::size_t j = 0; j < x.dims; ++j) {
        const double d = p[j] - q[j];
        finite = finite && std::isfinite(d);
        d2 += d * d;
      }
      if (finite) acc += d2, ++n;
    }
  return 2 * n >= w * x.per_count && n > 0 ? std::sqrt(acc / static_cast<double>(n)) : k_nan;
}

// The change at each count: the distance of the W counts after it to the W counts before it, or
// to the W before those when that is smaller (the figure repeats with period 2W).
std::vector<double> changes(const sampled& x, std::size_t num_counts, std::size_t w) {
  std::vector<double> out(num_counts, 0.0);
  const std::size_t intervals = num_counts > 0 ? num_counts - 1 : 0;
  for (std::size_t k = w; k + w <= intervals; ++k) {
    double d = trajectory_distance(x, k - w, k, w);
    if (k >= 2 * w) {
      const double rep = trajectory_distance(x, k - 2 * w, k, w);
      if (std::isfinite(rep) && !(d <= rep)) d = rep;
    }
    out[k] = std::isfinite(d) ? d : 0.0;
  }
  return out;
}

}  // namespace

pose_trajectory_changes pose_trajectory_change(const feature_set& f, const count_grid& grid,
                                               const pose_trajectory_options& o) {
  pose_trajectory_changes c;
  const std::size_t K = grid.size();
  c.arm_change_leg.assign(K, 0.0);
  c.foot_change_leg.assign(K, 0.0);
  c.foot_lift_change_leg.assign(K, 0.0);
  c.arm_motion_change_leg.assign(K, 0.0);
  if (K < 2 || f.num_frames == 0) return c;
  const auto w = static_cast<std::size_t>(std::clamp(o.window_counts, 1, 16));
  const auto S = static_cast<std::size_t>(std::clamp(o.samples_per_count, 1, 32));
  const std::size_t I = K - 1;
  sampled arms{6, S, std::vector<double>(I * S * 6, k_nan)};
  sampled feet{2, S, std::vector<double>(I * S * 2, k_nan)};
  // The frame at count phase k + offset + s / S (local beat of the count it falls in), or -1.
  const auto frame_of = [&](std::size_t k, double offset, std::size_t s) -> std::int64_t {
    double u = static_cast<double>(k) + offset + static_cast<double>(s) / static_cast<double>(S);
    if (u < 0.0) return -1;
    const auto j = std::min(static_cast<std::size_t>(u), I - 1);
    const double t = grid.time_s(j) + (u - static_cast<double>(j)) * (grid.time_s(j + 1) - grid.time_s(j));
    const std::int64_t fr = frame_at(t, f.frame_time_s);
    return fr < static_cast<std::int64_t>(f.first_frame) || fr >= static_cast<std::int64_t>(f.num_frames)
               ? -1
               : fr;
  };
  for (std::size_t k = 0; k < I; ++k)
    for (std::size_t s = 0; s < S; ++s) {
      if (const std::int64_t fr = frame_of(k, o.arm_phase_offset_counts, s); fr >= 0) {
        const auto i = static_cast<std::size_t>(fr);
        double* a = &arms.v[(k * S + s) * 6];
        for (int d = 0; d < 3; ++d) {
          a[d] = f.left_wrist_body_leg[i][d];
          a[3 + d] = f.right_wrist_body_leg[i][d];
        }
      }
      if (const std::int64_t fr = frame_of(k, o.foot_phase_offset_counts, s); fr >= 0) {
        const auto i = static_cast<std::size_t>(fr);
        double* p = &feet.v[(k * S + s) * 2];
        p[0] = f.left_foot.height_leg[i] + f.right_foot.height_leg[i];
        p[1] = std::abs(f.left_foot.height_leg[i] - f.right_foot.height_leg[i]);
      }
    }
  c.arm_change_leg = changes(arms, K, w);
  c.foot_change_leg = changes(feet, K, w);
  // Each wrist's path over the W counts from each count (the sum of the steps between samples),
  // leg lengths per count: a held pose against a moving arm.
  std::vector<std::array<double, 2>> path(I, {k_nan, k_nan});
  for (std::size_t a = 0; a + w <= I; ++a)
    for (std::size_t side = 0; side < 2; ++side) {
      double len = 0.0;
      std::size_t n = 0;
      for (std::size_t j = 0; j + 1 < w * S; ++j) {
        const double* p = arms.at(a + j / S, j % S) + 3 * side;
        const double* q = arms.at(a + (j + 1) / S, (j + 1) % S) + 3 * side;
        const double d = std::sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) +
                                   (q[2] - p[2]) * (q[2] - p[2]));
        if (std::isfinite(d)) len += d, ++n;
      }
      if (2 * n >= w * S)
        path[a][side] =
            len * static_cast<double>(w * S - 1) / static_cast<double>(n) / static_cast<double>(w);
    }
  for (std::size_t k = w; k + w <= I; ++k) {
    double d = 0.0;
    for (std::size_t side = 0; side < 2; ++side) {
      const double x = std::abs(path[k][side] - path[k - w][side]);
      if (std::isfinite(x)) d = std::max(d, x);
    }
    c.arm_motion_change_leg[k] = d;
  }
  // The highest toe over the W counts from each count, (sum + |difference|) / 2 = max of the two.
  std::vector<double> lift(I, k_nan);
  // A window whose samples start before count 0 is left out: before count 0 a dance is usually
  // still (a lead-in), and a window reaching into it shows a change that is only the dance starting.
  const auto first = static_cast<std::size_t>(std::max(0.0, std::ceil(-o.foot_phase_offset_counts)));
  for (std::size_t a = first; a + w <= I; ++a) {
    double hi = k_nan;
    std::size_t n = 0;
    for (std::size_t i = 0; i < w; ++i)
      for (std::size_t s = 0; s < S; ++s) {
        const double* p = feet.at(a + i, s);
        const double v = 0.5 * (p[0] + p[1]);
        if (!std::isfinite(v)) continue;
        hi = std::isfinite(hi) ? std::max(hi, v) : v;
        ++n;
      }
    if (2 * n >= w * S) lift[a] = hi;
  }
  for (std::size_t k = w; k + w <= I; ++k) {
    const double d = std::abs(lift[k] - lift[k - w]);
    c.foot_lift_change_leg[k] = std::isfinite(d) ? d : 0.0;
  }
  return c;
}

}  // namespace dancecut
