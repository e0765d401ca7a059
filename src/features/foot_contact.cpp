#include "dancecut/features/foot_contact.h"

#include <algorithm>
#include <cassert>
#include <vector>

#include "dancecut/features/signal.h"

namespace dancecut {

void toe_kinematics(std::span<const Eigen::Vector3d> toe, double dt, double leg_length, int up_axis,
                    double floor_height, double speed_smoothing_samples, std::span<double> speed_leg_per_s,
                    std::span<double> accel_leg_per_s2, std::span<double> height_leg) {
  const std::size_t n = toe.size();
  assert(speed_leg_per_s.size() == n && accel_leg_per_s2.size() == n && height_leg.size() == n);
  assert(dt > 0.0 && leg_length > 0.0 && up_axis >= 0 && up_axis < 3);
  if (n == 0) return;
  const double inv_leg = 1.0 / leg_length;
  std::vector<double> raw(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    height_leg[i] = (toe[i][up_axis] - floor_height) * inv_leg;
    if (n == 1) continue;
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == n ? n - 1 : i + 1;
    raw[i] = (toe[b] - toe[a]).norm() * inv_leg / (static_cast<double>(b - a) * dt);
  }
  gaussian_smooth(raw, speed_smoothing_samples, speed_leg_per_s);
  derivative(speed_leg_per_s, dt, accel_leg_per_s2);
}

contact_events detect_contacts(std::span<const double> speed, std::span<const double> accel,
                               std::span<const double> height, const contact_thresholds& t,
                               std::span<std::uint8_t> contact) {
  const std::size_t n = speed.size();
  assert(accel.size() == n && height.size() == n && contact.size() == n);
  contact_events ev;
  if (n == 0) return ev;
  enum class state { planted, tentative, air };
  state s = (speed[0] < t.landing_speed_leg_per_s && height[0] < t.lift_height_leg) ? state::planted : state::air;
  std::size_t tentative_start = 0;
  // takeoff_on_lift: whether the toe was under the lift height in this contact, the last frame it
  // was under the landing speed, and whether it has moved since a take-off (a toe lifted while
  // still slow lands only once it has been at the landing speed or is back under the lift
  // height: else it would land on the frame after it lifted).
  bool was_down = s == state::planted;
  bool moved = true;
  std::size_t last_slow = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s != state::air) {
      if (height[i] <= t.lift_height_leg) was_down = true;
      if (speed[i] < t.landing_speed_leg_per_s) last_slow = i;
    } else if (speed[i] >= t.landing_speed_leg_per_s || height[i] <= t.lift_height_leg) {
      moved = true;
    }
    switch (s) {
      case state::air:
        if ((moved && speed[i] < t.landing_speed_leg_per_s && height[i] < t.landing_max_height_leg) ||
            (t.touchdown_height_leg > 0.0 && height[i] < t.touchdown_height_leg)) {
          ev.landings.push_back(i);
          s = state::planted;
          was_down = height[i] <= t.lift_height_leg;
          last_slow = i;
        }
        break;
      case state::planted:
        if (t.takeoff_on_lift && !was_down &&
            (speed[i] >= t.landing_speed_leg_per_s || accel[i] > t.takeoff_accel_leg_per_s2)) {
          // Landed over the lift height (a slowed swing stops at its top) and moving again
          // without having come down: it was no landing.
          assert(!ev.landings.empty());
          const std::size_t landed = ev.landings.back();
          ev.landings.pop_back();
          for (std::size_t j = landed; j < i; ++j) contact[j] = 0;
          s = state::air;
          moved = speed[i] >= t.landing_speed_leg_per_s;
        } else if (accel[i] > t.takeoff_accel_leg_per_s2) {
          s = state::tentative;
          tentative_start = i;
        } else if (t.takeoff_on_lift && was_down && height[i] > t.lift_height_leg) {
          const std::size_t off = std::min(last_slow + 1, i);
          ev.takeoffs.push_back(off);
          for (std::size_t j = off; j < i; ++j) contact[j] = 0;
          s = state::air;
          moved = speed[i] >= t.landing_speed_leg_per_s;
        }
        break;
      case state::tentative:
        if (height[i] > t.lift_height_leg) {
          ev.takeoffs.push_back(tentative_start);
          for (std::size_t j = tentative_start; j < i; ++j) contact[j] = 0;
          s = state::air;
        } else if (speed[i] < t.landing_speed_leg_per_s) {
          s = state::planted;  // the toe never rose: it stayed down
        }
        break;
    }
    if (s == state::tentative && height[i] > t.lift_height_leg) {
      // Confirmed on the same frame it started.
      ev.takeoffs.push_back(tentative_start);
      s = state::air;
    }
    contact[i] = s == state::air ? std::uint8_t{0} : std::uint8_t{1};
  }
  return ev;
}

}  // namespace dancecut
