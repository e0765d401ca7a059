#include "dancecut/skeleton/euler.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace dancecut {
namespace {

constexpr double k_deg = std::numbers::pi / 180.0;

Eigen::Vector3d unit(int a) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[a] = 1.0;
  return v;
}

// The nearest value to `ref` of `angle` + k * 360 (degrees).
double unwrap_near(double angle_deg, double ref_deg) {
  return angle_deg + 360.0 * std::round((ref_deg - angle_deg) / 360.0);
}

}  // namespace

std::array<double, 3> solve_tait_bryan_deg(const Eigen::Matrix3d& r, int i, int j, int k,
                                           const std::array<double, 3>& ref) {
  // s = +1 for a cyclic order (XYZ, YZX, ZXY), -1 otherwise.
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  const double sin_b = std::clamp(s * r(i, k), -1.0, 1.0);
  const double b = std::asin(sin_b);
  double a = 0.0, c = 0.0;
  if (std::abs(std::cos(b)) > 1e-7) {
    a = std::atan2(-s * r(j, k), r(k, k));
    c = std::atan2(-s * r(i, j), r(i, i));
  } else {
    c = ref[2] * k_deg;
    const Eigen::Matrix3d rest = r * Eigen::AngleAxisd(-c, unit(k)).toRotationMatrix() *
                                 Eigen::AngleAxisd(-b, unit(j)).toRotationMatrix();
    a = std::atan2(s * rest(k, j), rest(j, j));
  }
  const std::array<std::array<double, 3>, 2> candidates = {{
      {a / k_deg, b / k_deg, c / k_deg},
      {(a + std::numbers::pi) / k_deg, (std::numbers::pi - b) / k_deg, (c + std::numbers::pi) / k_deg},
  }};
  std::array<double, 3> best{};
  double best_cost = INFINITY;
  for (const auto& cand : candidates) {
    std::array<double, 3> u{};
    double cost = 0.0;
    for (std::size_t q = 0; q < 3; ++q) {
      u[q] = unwrap_near(cand[q], ref[q]);
      const double d = u[q] - ref[q];
      cost += d * d;
    }
    if (cost < best_cost) {
      best_cost = cost;
      best = u;
    }
  }
  return best;
}

}  // namespace dancecut
