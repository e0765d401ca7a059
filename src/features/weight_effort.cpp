#include "dancecut/features/weight_effort.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dancecut {

double rotation_angle_rad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // |<a, b>| = |cos(theta / 2)| for the relative rotation a^-1 b; the vector-part norm of a^-1 b
  // is |sin(theta / 2)|. atan2 of both stays accurate for tiny angles.
  const Eigen::Quaterniond d = a.conjugate() * b;
  const double s = d.vec().norm();
  const double c = std::abs(d.w());
  return 2.0 * std::atan2(s, c);
}

double weight_effort_between(std::span<const Eigen::Quaterniond> prev, std::span<const Eigen::Quaterniond> next,
                             double dt_s) {
  assert(prev.size() == next.size() && dt_s > 0.0);
  double sum = 0.0;
  for (std::size_t i = 0; i < prev.size(); ++i) sum += rotation_angle_rad(prev[i], next[i]);
  return sum / dt_s;
}

}  // namespace dancecut
