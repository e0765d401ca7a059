// One analysis of a take that every consumer reads: features, tempo, segmentation, plots, the
// viewer, clips and the library index.
//
// The way in is one line of library calls (docs/design.md, "Data flow"):
//
//   motion + analysis_options --analyse_motion--> analysed_motion
//          --estimate_rhythm (tempo/rhythm.h)--> rhythm_estimate
//          --count_grid_from_estimate / resolve_tempo (analysis/tempo_request.h)--> count_grid
//          --segment (segment/segmentation.h)--> segmentation
//
// analyse_motion finds the body roles, measures the body, detects the reference pose and makes ONE
// forward-kinematics pass over the points the requested analyses use (the features' roles; every
// point when the tempo's motion signals are wanted, whose body speed averages them all), with the
// local rotations the Weight Effort (Shiratori et al. 2006) needs. From that pass come the
// per-frame features (Okada et al. 2015: features/feature_set.h) and the tempo's novelty signals,
// toe landings and pose (tempo/motion_novelty.h). Like ozz-animation's runtime Skeleton, it is built
// once and read by every job.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "dancecut/core/error.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"
#include "dancecut/tempo/motion_novelty.h"

namespace dancecut {

// What to analyse and with which thresholds.
struct analysis_options {
  feature_options features{};         // the segmentation's per-frame features
  motion_signal_options signals{};    // the tempo's motion signals
  bool want_features = true;          // extract the features (needs every feature role, toes included)
  bool want_tempo_signals = true;     // compute the tempo's signals (not needed when the tempo is given)

  // ok, or error_code::value naming the first field out of range.
  status validate() const;
};

// A take analysed once.
struct analysed_motion {
  std::string source;                  // motion::source
  double frame_time_s = 0.0;
  std::size_t num_frames = 0;
  double duration_s = 0.0;             // motion::duration_s()
  body_roles roles;
  body_measures body;
  reference_pose reference;
  std::optional<feature_set> features;      // when analysis_options::want_features
  std::optional<motion_signals> signals;    // when analysis_options::want_tempo_signals
  motion_signal_options signal_options;     // the options the signals were computed with
};

// Analyses `m` (roles from `mapping` when given, else the known naming conventions). Fails with
// extract_features' errors when features are wanted, compute_motion_signals' when the tempo's
// signals are, and error_code::value for an option out of range.
result<analysed_motion> analyse_motion(const motion& m, const analysis_options& options = {},
                                       const joint_mapping* mapping = nullptr);

}  // namespace dancecut
