// Foot landings and take-offs from the toe joint (Okada et al. 2015, section 4.3.1).
//
// The paper's three rules, with thresholds relative to the body (leg lengths) so they carry over
// between dancers, files and units:
//   - landing: the instant the toe speed falls under a threshold (and, our addition, the toe is
//     within landing_max_height_leg of the floor: at the top of a jump the toe also stops, and
//     that is not a landing; set it to infinity for the paper's bare rule);
//   - take-off: the instant the toe's acceleration (the rate of change of its speed) rises over a
//     threshold;
//   - a take-off after which the toe never rises above a height threshold over the floor before
//     the next landing is not a take-off (the foot stayed down: a heel lift, a pivot, a slide).
// The toe (not the ankle) is used because dancers often stay on the ball of the foot.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace dancecut {

// Thresholds of the landing detector (defaults: see features_options and docs/features.md).
struct contact_thresholds {
  double landing_speed_leg_per_s = 0.5;     // speed under which a moving toe has landed
  double takeoff_accel_leg_per_s2 = 8.0;    // speed-up rate over which a planted toe takes off
  double lift_height_leg = 0.06;            // a take-off counts only if the toe rises this high
  double landing_max_height_leg = 0.15;     // a toe stopping higher than this is not landing
  // Our addition, off (0) by default: in the air, a toe that comes this close to the floor has
  // landed whatever its speed (a toe that slides on as it lands; 1 degree of joint jitter moves a
  // planted toe at about the landing speed).
  double touchdown_height_leg = 0.0;
  // Off by default (the segmentation's and the tempo's contacts are the paper's rules). On: a
  // planted toe that was under lift_height_leg in this contact and rises over it has taken off,
  // even when its acceleration never passed takeoff_accel_leg_per_s2 (or its tentative take-off
  // was dropped while it still sped up under the landing speed): a step danced slower than its
  // take speeds up gently, its acceleration falling with the square of the slow-down, and with
  // the paper's rule alone a whole step, the toe in the air, reads as planted. The take-off is
  // the frame after the toe was last under the landing speed (the instant it stopped being slow;
  // the frame it rose over the lift height if it was slow all the way); and a landing over the lift
  // height (a slowed swing slows under the landing speed at its top) whose toe moves again (at the
  // landing speed, or the take-off acceleration) before it comes under the lift height was no
  // landing. The quality scores and compose's contact rules turn it on (quality/dance_quality.h,
  // docs/quality.md).
  bool takeoff_on_lift = false;
};

// Toe kinematics from positions, all in leg lengths: speed (central differences of position,
// leg/s), acceleration (central difference of the speed, leg/s^2, positive while speeding up) and
// height above `floor_height` along the up axis `up_axis` (0 x, 1 y, 2 z), in leg lengths.
// `speed_smoothing_samples` is the Gaussian sigma applied to the speed before differentiating
// (0 for none). Expects equal sizes, dt > 0, leg_length > 0.
void toe_kinematics(std::span<const Eigen::Vector3d> toe, double dt, double leg_length, int up_axis,
                    double floor_height, double speed_smoothing_samples, std::span<double> speed_leg_per_s,
                    std::span<double> accel_leg_per_s2, std::span<double> height_leg);

// Landings and take-offs (frame indices into the signals), and the contact state per frame.
struct contact_events {
  std::vector<std::size_t> landings;
  std::vector<std::size_t> takeoffs;
};

// Runs the three rules over the signals. The foot starts planted when its first sample is both
// slow and under the lift height, else in the air. In the air, the first frame whose speed is
// under the landing threshold while the toe is under landing_max_height_leg is a landing, or
// (touchdown_height_leg > 0) the first frame whose toe is under touchdown_height_leg. Planted, the first
// frame whose acceleration is over the take-off threshold starts a tentative take-off at that frame; it is
// confirmed (and recorded) when the height exceeds the lift threshold before the speed falls under the
// landing threshold again; otherwise the foot is still down and nothing is recorded. contact[i] = 1 while
// planted (including tentative take-offs that were not confirmed). With takeoff_on_lift, a planted toe that
// was under the lift height in this contact and rises over it takes off at the frame after its speed was last
// under the landing threshold (at most the frame it rose), a toe lifted that way lands only once it has moved
// or is back under the lift height, and a landing over the lift height is undone (landing and contact frames)
// when the toe moves again before it comes down. Expects equal sizes.
contact_events detect_contacts(std::span<const double> speed_leg_per_s, std::span<const double> accel_leg_per_s2,
                               std::span<const double> height_leg, const contact_thresholds& thresholds,
                               std::span<std::uint8_t> contact);

}  // namespace dancecut
