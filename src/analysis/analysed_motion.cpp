// One analysis of a take (include/dancecut/analysis/analysed_motion.h).
#include "dancecut/analysis/analysed_motion.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "analysis/detail/from_pass.h"
#include "dancecut/core/format.h"
#include "dancecut/core/parallel.h"

namespace dancecut {

status analysis_options::validate() const {
  if (auto s = features.validate(); !s) return s;
  auto bad = [](const std::string& what, double v, const std::string& expected) -> status {
    return make_error(error_code::value, "motion signal option " + what + " = " + format_number(v) + ": expected " + expected);
  };
  const motion_signal_options& o = signals;
  if (!(o.smooth_s >= 0.0) || !std::isfinite(o.smooth_s)) return bad("smooth_s", o.smooth_s, "a duration >= 0 s");
  if (!(o.highpass_s > 0.0) || !std::isfinite(o.highpass_s)) return bad("highpass_s", o.highpass_s, "a duration > 0 s");
  if (!(o.foot_floor_leg >= 0.0)) return bad("foot_floor_leg", o.foot_floor_leg, ">= 0 leg lengths");
  if (!(o.toe_smooth_s >= 0.0) || !std::isfinite(o.toe_smooth_s)) return bad("toe_smooth_s", o.toe_smooth_s, "a duration >= 0 s");
  if (!(o.landing_max_height_leg > 0.0)) return bad("landing_max_height_leg", o.landing_max_height_leg, "> 0 leg lengths");
  return ok_status();
}

result<analysed_motion> analyse_motion(const motion& m, const analysis_options& o, const joint_mapping* mapping) {
  if (auto s = o.validate(); !s) return s.error();
  analysed_motion a;
  a.source = m.source;
  a.frame_time_s = m.frame_time_s;
  a.num_frames = m.num_frames;
  a.duration_s = m.duration_s();
  a.signal_options = o.signals;
  a.roles = find_body_roles(m, mapping);
  if (o.want_features) {
    if (auto s = require_roles(m.skeleton, a.roles, feature_roles()); !s) return with_file(s.error(), m.source);
  }
  a.body = measure_body(m, a.roles);
  a.reference = detect_reference_pose(m);
  const std::size_t signal_first = a.reference.present ? a.reference.frame + 1 : 0;
  const std::size_t feature_first =
      (a.reference.present && !o.features.include_reference_pose) ? a.reference.frame + 1 : 0;
  std::size_t first = signal_first;
  const std::size_t np = m.skeleton.num_points();
  std::vector<std::uint8_t> store(np, 0);
  std::size_t body_point = np;
  if (o.want_features) {
    store = detail::feature_points(m.skeleton, a.roles);
    body_point = static_cast<std::size_t>(a.roles[role::hips]);
    first = std::min(first, feature_first);
  }
  if (o.want_tempo_signals) std::fill(store.begin(), store.end(), 1);  // the body speed averages every point
  const bool enough = m.frame_time_s > 0.0 && m.num_frames >= first + 3;
  const detail::pose_pass pass = enough ? detail::run_pose_pass(m, store, body_point, first) : detail::pose_pass{};
  // The features and the tempo's signals read the pass and write their own results: with both
  // wanted on a long take they run side by side (the same numbers; the features' error first).
  std::optional<result<feature_set>> features;
  std::optional<result<motion_signals>> signals;
  const auto run_features = [&] {
    if (o.want_features)
      features.emplace(detail::features_from_pass(m, o.features, a.roles, a.body, a.reference, pass));
  };
  const auto run_signals = [&] {
    if (o.want_tempo_signals)
      signals.emplace(detail::signals_from_pass(m, a.roles, a.body, a.reference, pass, o.signals));
  };
  constexpr std::size_t k_concurrent_frames = 4096;  // below this a thread costs more than it saves
  if (o.want_features && o.want_tempo_signals && pass.num_frames >= k_concurrent_frames) {
    parallel_invoke(run_signals, run_features);
  } else {
    run_features();
    run_signals();
  }
  if (features) {
    if (!*features) return std::move(*features).take_error();
    a.features = std::move(**features);
  }
  if (signals) {
    if (!*signals) return std::move(*signals).take_error();
    a.signals = std::move(**signals);
  }
  return a;
}

}  // namespace dancecut
