// Internal: the features and the tempo's motion signals computed from one pose pass
// (analysis/detail/pose_pass.h). analyse_motion (analysis/analysed_motion.h) is the public way in.
#pragma once

#include <span>

#include "analysis/detail/pose_pass.h"
#include "dancecut/core/error.h"
#include "dancecut/features/body_signals.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/tempo/motion_novelty.h"

namespace dancecut::detail {

// The roles the body signals (features/body_signals.h) read: the feature roles' hips, hip
// joints, ankles and shoulders, and the neck and head.
std::span<const role> body_signal_roles();

// The points extract_features reads from a pass: every feature role (feature_roles()) and every
// body signal role (body_signal_roles()) the roles have.
std::vector<std::uint8_t> feature_points(const skeleton& s, const body_roles& roles);

// The body signals (features/body_signals.h) over frames [f.first_frame, end) from `pass`, which
// must start at or before f.first_frame and store the roles the signals read (feature_points
// does). Expects f's body measures, floor height and first frame to be set.
body_signals body_signals_from_pass(const motion& m, const body_roles& roles, const feature_set& f,
                                    const pose_pass& pass);

// The features over frames [first analysed frame, end) from `pass`, which must start at or before
// the first analysed frame (options.include_reference_pose decides it) and store feature_points,
// with the hips as its body point. Checks as extract_features does.
result<feature_set> features_from_pass(const motion& m, const feature_options& options,
                                       const body_roles& roles, const body_measures& body,
                                       const reference_pose& reference, const pose_pass& pass);

// The tempo's motion signals from `pass`, which must start at or before the frame after the
// reference pose and store every point of the skeleton.
result<motion_signals> signals_from_pass(const motion& m, const body_roles& roles, const body_measures& body,
                                         const reference_pose& reference, const pose_pass& pass,
                                         const motion_signal_options& options);

}  // namespace dancecut::detail
