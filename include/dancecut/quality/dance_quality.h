// Quality scores of a dance, the ones music-to-dance synthesis papers report, computed with the
// same code for a composed dance and for the captured takes it was built from, so the two can be
// compared side by side (docs/quality.md):
//
//   Beat Align Score (Li et al. 2021, "AI Choreographer", AIST++/FACT; google-research/mint
//     tools/calculate_beat_scores.py): kinematic beats are the local minima of the body's mean
//     joint speed (Gaussian-smoothed); each kinematic beat scores exp(-d^2 / (2 sigma^2)) by its
//     distance d to the nearest music beat, and the score is the mean over the KINEMATIC beats
//     (mint's direction). Bailando (Siyao et al. 2022) averages over the MUSIC beats instead
//     (each music beat by its nearest kinematic beat); both are reported. sigma = 0.05 s: both
//     codes use 3 frames at AIST++'s 60 fps.
//   Physical Foot Contact (Tseng et al. 2023, EDGE, eval/eval_pfc.py): per frame, the root's
//     acceleration (its upward part only when positive), divided by its maximum over the dance,
//     times the two feet's horizontal speeds (each foot the slower of its ankle and toe), averaged
//     over the frames. A root that accelerates while both feet slide scores high; lower is better.
//     EDGE measures foot speed in metres per frame at 30 fps; here in leg lengths per second, so
//     the score is comparable across bodies, units and frame rates (leg^2/s^2).
//   Toe slide: the mean horizontal speed of a toe while it is planted (features/foot_contact.h,
//     a toe rising over the lift height taken off: scored_feature_options), leg lengths per second.
//   Seam jerk ratio: the mean jerk (third time derivative of the joint positions, body heights per
//     s^3, averaged over the joints) in the frames within `join_window_s` of each join, over the
//     mean jerk in all other frames inside the units (between the first and the last music beat,
//     when beats are given: a lead-in held still is not inside a unit). 1 means the joins cannot be
//     told from the inside of the units.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// Every parameter of the scores, with its unit.
struct quality_options {
  // Gaussian sigma of the Beat Align Score's matching, seconds (mint and Bailando: 3 frames at 60 fps).
  double beat_sigma_s = 0.05;
  // Gaussian sigma of the mean joint speed before its minima are taken, seconds (Bailando smooths
  // with sigma 5 frames at 60 fps).
  double kinetic_smoothing_s = 5.0 / 60.0;
  // Frames within this many seconds of a join count as "at the join" for the seam ratio (a third
  // of a beat at 120 BPM: the blend window plus the frames the derivative stencil reaches).
  double join_window_s = 0.15;
  // The toe slide's contacts take a planted toe off once it rises over the lift height
  // (contact_thresholds::takeoff_on_lift, features/foot_contact.h), for the source takes and the
  // composed dances alike: a step danced slower than its take speeds up too gently for the
  // paper's take-off rule, and a whole step, the toe 0.16 leg in the air, read as planted
  // (docs/quality.md, "Take-off on lift"). false: the segmentation's contacts.
  bool takeoff_on_lift = true;

  // Fails (error_code::value) naming the field when a value is not finite and positive.
  status validate() const;
};

struct dance_quality {
  double duration_s = 0.0;
  std::vector<double> kinematic_beats_s;  // local minima of the smoothed mean joint speed
  std::size_t music_beats = 0;
  double beat_align_score = 0.0;          // mint: mean over kinematic beats (0..1, higher is better)
  double beat_align_score_music = 0.0;    // Bailando: mean over music beats (0..1, higher is better)
  double physical_foot_contact = 0.0;     // EDGE PFC, leg^2/s^2 (lower is better)
  double toe_slide_leg_per_s = 0.0;       // mean horizontal toe speed while planted (lower is better)
  std::size_t joins = 0;
  double seam_jerk_ratio = 0.0;           // jerk at joins / jerk elsewhere; 0 when there are no joins
  double jerk_at_joins_height_per_s3 = 0.0;
  double jerk_elsewhere_height_per_s3 = 0.0;
  quality_options options;
};

// Scores motion `m` against the music's beats (capture seconds, increasing) and, for the seam
// ratio, the times of its joins (capture seconds; empty for a captured take). `roles` defaults
// to find_body_roles(m.skeleton). Fails with error_code::missing when hips, ankles or toes cannot
// be found, error_code::value when the motion has fewer than 8 frames, an option is out of range
// or a beat time is not finite. Linear in frames x points; runs forward kinematics once.
result<dance_quality> score_dance(const motion& m, std::span<const double> music_beats_s,
                                  std::span<const double> join_times_s = {}, const quality_options& options = {},
                                  const body_roles* roles = nullptr);

// The Beat Align Score of kinematic beats against music beats (both in seconds): the mean over
// `kinematic_s` of exp(-d^2 / (2 sigma^2)), d the distance to the nearest music beat. 0 when
// either list is empty. Swap the arguments for Bailando's direction.
double beat_align_score(std::span<const double> kinematic_s, std::span<const double> music_s, double sigma_s);

// The kinematic beats of poses `p` (`rate` frames per second): the strict local minima of the mean
// speed of `points` (central differences), Gaussian-smoothed with sigma `smoothing_s` seconds, in
// seconds from p's first frame. The Beat Align Score's kinematic beats (score_dance); the
// composer's motion beats (compose.h). Empty with fewer than 3 frames or no points.
std::vector<double> kinematic_beats(const poses& p, std::span<const std::size_t> points, double rate,
                                    double smoothing_s);

// The mean over `points` of the jerk magnitude of their world positions at poses frame `frame`
// (the central third difference, frames frame-2..frame+2, which must exist), in position units
// per s^3 at `rate` frames per second: the seam ratio's kernel.
double mean_joint_jerk(const poses& p, std::span<const std::size_t> points, std::size_t frame, double rate);

// The horizontal speed of point `point` (the up axis `up`, 0 x 1 y 2 z, left out) at every frame
// of poses `p`: central differences, one-sided at the first and last frame (0 with one frame),
// in position units per second at `rate` frames per second, divided by `unit` (the leg length
// for leg lengths per second). The toe slide's kernel (score_dance), and the composer's planted
// toes' own speed that its foot hold compares with foot_hold_max_speed (compose.h).
std::vector<double> floor_speeds(const poses& p, std::size_t point, int up, double rate, double unit);

// The feature options the scores read the toes' contacts with: the features' defaults
// (features/feature_set.h) with contact.takeoff_on_lift as given. compose's contact rules use
// the same, so that a composed dance is held to the contacts it is scored by.
feature_options scored_feature_options(bool takeoff_on_lift);

// The points the scores read (kinematic beats, joint jerk): every joint but End Sites.
std::vector<std::size_t> scored_joints(const skeleton& s);

// The scores as a JSON object (every option in a "parameters" block), `indent` spaces.
std::string dance_quality_json(const dance_quality& q, int indent = 2);

}  // namespace dancecut
