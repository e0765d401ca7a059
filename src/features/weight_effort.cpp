#include "dancecut/features/weight_effort.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dancecut {

double rotation_angle_rad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // For unit quaternions with a.b >= 0 (b's sign flipped otherwise: q and -q are the same
  // rotation), the chord |a - b| is 2 sin(theta / 4), so theta = 4 asin(|a - b| / 2): accurate
  // for tiny angles (no cancellation) and no quaternion product. The Weight Effort takes one per
  // joint per frame, and consecutive frames differ little (under 0.25 rad, i.e. 10 rad/s at 40 fps,
  // nearly always), so small chords use asin's Taylor series: below 1/16 the terms through x^11
  // leave a relative error under 1e-16 (the next term is 0.0174 x^13). Was 2 atan2(|v|, |w|) of
  // a^-1 b, the same angle; the atan2 call was a seventh of the feature pass (docs/performance.md).
  const double dot = a.coeffs().dot(b.coeffs());
  const Eigen::Vector4d d = dot >= 0.0 ? Eigen::Vector4d(a.coeffs() - b.coeffs()) : Eigen::Vector4d(a.coeffs() + b.coeffs());
  const double x = std::min(1.0, 0.5 * d.norm());
  if (x < 0.0625) {
    const double z = x * x;
    return 4.0 * x *
           (1.0 + z * (1.0 / 6.0 + z * (3.0 / 40.0 + z * (5.0 / 112.0 + z * (35.0 / 1152.0 + z * (63.0 / 2816.0))))));
  }
  return 4.0 * std::asin(x);
}

double weight_effort_between(std::span<const Eigen::Quaterniond> prev, std::span<const Eigen::Quaterniond> next,
                             double dt_s) {
  assert(prev.size() == next.size() && dt_s > 0.0);
  double sum = 0.0;
  for (std::size_t i = 0; i < prev.size(); ++i) sum += rotation_angle_rad(prev[i], next[i]);
  return sum / dt_s;
}

void weight_effort_per_frame(std::span<const double> forward, std::span<double> out) {
  const std::size_t n = out.size();
  assert(n == forward.size() + 1);
  if (n == 1) {
    out[0] = 0.0;
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0) out[i] = forward[0];
    else if (i + 1 == n) out[i] = forward[n - 2];
    else out[i] = 0.5 * (forward[i - 1] + forward[i]);
  }
}

}  // namespace dancecut
