#include "dancecut/features/feature_set.h"

#include <array>
#include <cmath>
#include <algorithm>
#include <limits>

#include "dancecut/core/time.h"
#include "dancecut/features/body_signals.h"
#include "dancecut/features/elbow_angle.h"
#include "dancecut/features/signal.h"
#include "dancecut/features/symmetry.h"
#include "dancecut/features/weight_effort.h"
#include "analysis/detail/from_pass.h"
#include "dancecut/core/format.h"

namespace dancecut {

namespace {

constexpr std::array<role, 15> k_feature_roles = {
    role::hips,          role::left_shoulder, role::left_elbow, role::left_wrist, role::right_shoulder, role::right_elbow,
    role::right_wrist,   role::left_hip,   role::left_knee,  role::left_ankle,     role::left_toe,
    role::right_hip,     role::right_knee, role::right_ankle, role::right_toe};

}  // namespace

status feature_options::validate() const {
  auto bad = [](const std::string& what, double v, const std::string& expected) -> status {
    return make_error(error_code::value, "feature option " + what + " = " + format_number(v) + ": expected " + expected);
  };
  if (!(symmetry_threshold_deg > 0.0) || symmetry_threshold_deg > 180.0)
    return bad("symmetry_threshold_deg", symmetry_threshold_deg, "a value in (0, 180] degrees");
  if (!(alpha_s >= 0.0) || !std::isfinite(alpha_s)) return bad("alpha_s", alpha_s, "a duration >= 0 s");
  if (!(contact.landing_speed_leg_per_s > 0.0) || !std::isfinite(contact.landing_speed_leg_per_s))
    return bad("landing_speed_leg_per_s", contact.landing_speed_leg_per_s, "a speed > 0 leg lengths/s");
  if (!(contact.takeoff_accel_leg_per_s2 > 0.0) || !std::isfinite(contact.takeoff_accel_leg_per_s2))
    return bad("takeoff_accel_leg_per_s2", contact.takeoff_accel_leg_per_s2, "> 0 leg lengths/s^2");
  if (!(contact.lift_height_leg >= 0.0) || !std::isfinite(contact.lift_height_leg))
    return bad("lift_height_leg", contact.lift_height_leg, ">= 0 leg lengths");
  // Smoothing windows: at most a minute (a sigma of 1e9 s was a kernel of 4e10 frames).
  if (!(speed_smoothing_s >= 0.0 && speed_smoothing_s <= 60.0))
    return bad("speed_smoothing_s", speed_smoothing_s, "0 to 60 s");
  if (!(floor_percentile >= 0.0 && floor_percentile <= 100.0))
    return bad("floor_percentile", floor_percentile, "a percentile in [0, 100]");
  if (!(effort_smoothing_s >= 0.0 && effort_smoothing_s <= 60.0))
    return bad("effort_smoothing_s", effort_smoothing_s, "0 to 60 s");
  if (!(effort_minima_half_window_s > 0.0 && effort_minima_half_window_s <= 60.0))
    return bad("effort_minima_half_window_s", effort_minima_half_window_s, "over 0 up to 60 s");
  return ok_status();
}

std::span<const role> feature_roles() { return k_feature_roles; }

std::vector<std::size_t> effort_minima(const feature_set& f, std::size_t half_window_frames) {
  std::vector<std::size_t> out;
  if (f.first_frame >= f.num_frames) return out;
  const std::span<const double> x(f.weight_effort_smooth_rad_per_s.data() + f.first_frame,
                                  f.num_frames - f.first_frame);
  for (std::size_t i : local_minima(x, half_window_frames)) out.push_back(i + f.first_frame);
  return out;
}

std::vector<std::uint8_t> detail::feature_points(const skeleton& sk, const body_roles& roles) {
  std::vector<std::uint8_t> keep(sk.num_points(), 0);
  for (const std::span<const role> list : {feature_roles(), detail::body_signal_roles()}) {
    for (role r : list) {
      if (roles.has(r) && static_cast<std::size_t>(roles[r]) < keep.size())
        keep[static_cast<std::size_t>(roles[r])] = 1;
    }
  }
  return keep;
}

result<feature_set> extract_features(const motion& m, const feature_options& options, const body_roles* roles_in) {
  if (auto s = options.validate(); !s) return s.error();
  const body_roles roles = roles_in ? *roles_in : find_body_roles(m);
  if (auto s = require_roles(m.skeleton, roles, k_feature_roles); !s) return with_file(s.error(), m.source);
  const reference_pose ref = detect_reference_pose(m);
  const std::size_t first = (ref.present && !options.include_reference_pose) ? ref.frame + 1 : 0;
  const detail::pose_pass pass = detail::run_pose_pass(m, detail::feature_points(m.skeleton, roles),
                                                       static_cast<std::size_t>(roles[role::hips]), first);
  return detail::features_from_pass(m, options, roles, measure_body(m, roles), ref, pass);
}

result<feature_set> detail::features_from_pass(const motion& m, const feature_options& options, const body_roles& roles,
                                               const body_measures& body, const reference_pose& reference,
                                               const pose_pass& pass) {
  if (auto s = options.validate(); !s) return s.error();
  if (!(m.frame_time_s > 0.0)) return make_error(error_code::value, "the motion's frame time must be > 0 s");
  const skeleton& sk = m.skeleton;
  if (auto s = require_roles(sk, roles, k_feature_roles); !s) return with_file(s.error(), m.source);

  feature_set f;
  f.source = m.source;
  f.num_frames = m.num_frames;
  f.frame_time_s = m.frame_time_s;
  f.options = options;
  f.roles_convention = std::string(convention_name(roles.convention));
  f.body = body;
  f.reference = reference;
  f.first_frame = (f.reference.present && !options.include_reference_pose) ? f.reference.frame + 1 : 0;
  const double dt = m.frame_time_s;
  const std::size_t n = m.num_frames;
  if (n < f.first_frame + 3) {
    return with_file(make_error(error_code::missing, "the motion has " + std::to_string(n) + " frame(s) (" +
                                                         std::to_string(f.first_frame) +
                                                         " reference pose); expected at least 3 frames to analyse"),
                     m.source);
  }
  if (!(f.body.leg_length > 0.0)) {
    return with_file(make_error(error_code::missing, "the leg length (hip -> knee -> ankle in the rest pose) is 0; "
                                                     "expected a skeleton with leg offsets"),
                     m.source);
  }
  f.alpha_frames = static_cast<std::size_t>(std::max<std::int64_t>(0, frame_at(options.alpha_s, dt)));
  const int up = static_cast<int>(f.body.up);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  f.left_elbow_deg.assign(n, nan);
  f.right_elbow_deg.assign(n, nan);
  f.symmetric_raw.assign(n, 0);
  f.symmetric.assign(n, 0);
  f.weight_effort_rad_per_s.assign(n, nan);
  f.weight_effort_smooth_rad_per_s.assign(n, nan);
  f.left_wrist_body_leg.assign(n, Eigen::Vector3d::Constant(nan));
  f.right_wrist_body_leg.assign(n, Eigen::Vector3d::Constant(nan));
  for (foot_signals* ft : {&f.left_foot, &f.right_foot}) {
    ft->speed_leg_per_s.assign(n, nan);
    ft->accel_leg_per_s2.assign(n, nan);
    ft->height_leg.assign(n, nan);
    ft->contact.assign(n, 0);
  }

  // Per analysed frame from the pass: elbow angles, wrists in the body frame, toes.
  const std::size_t na = n - f.first_frame;
  const std::size_t off = f.first_frame - pass.first_frame;  // pass frame of analysed frame 0
  const auto P = [&](role r) { return static_cast<std::size_t>(roles[r]); };
  std::vector<Eigen::Vector3d> ltoe(na), rtoe(na);
  const double inv_leg = 1.0 / f.body.leg_length;
  for (std::size_t i = 0; i < na; ++i) {
    const std::size_t fr = f.first_frame + i, q = off + i;
    const auto at = [&](role r) { return pass.position(P(r), q); };
    f.left_elbow_deg[fr] = elbow_angle_deg(at(role::left_shoulder), at(role::left_elbow), at(role::left_wrist));
    f.right_elbow_deg[fr] = elbow_angle_deg(at(role::right_shoulder), at(role::right_elbow), at(role::right_wrist));
    const Eigen::Vector3d hp = at(role::hips);
    const Eigen::Quaterniond hq_inv = pass.body_rotation[q].conjugate();
    f.left_wrist_body_leg[fr] = (hq_inv * (at(role::left_wrist) - hp)) * inv_leg;
    f.right_wrist_body_leg[fr] = (hq_inv * (at(role::right_wrist) - hp)) * inv_leg;
    ltoe[i] = at(role::left_toe);
    rtoe[i] = at(role::right_toe);
  }
  const std::span<const double> forward_effort(pass.forward_effort.data() + off, na > 0 ? na - 1 : 0);

  // Weight Effort at a frame: the mean of the forward differences on either side.
  weight_effort_per_frame(forward_effort, std::span<double>(f.weight_effort_rad_per_s.data() + f.first_frame, na));
  {
    const std::span<const double> raw(f.weight_effort_rad_per_s.data() + f.first_frame, na);
    const std::span<double> sm(f.weight_effort_smooth_rad_per_s.data() + f.first_frame, na);
    gaussian_smooth(raw, options.effort_smoothing_s / dt, sm);
  }
  f.effort_minima_half_window =
      static_cast<std::size_t>(std::max<std::int64_t>(1, frame_at(options.effort_minima_half_window_s, dt)));
  f.effort_minima = effort_minima(f, f.effort_minima_half_window);

  // Symmetry.
  {
    const std::span<const double> l(f.left_elbow_deg.data() + f.first_frame, na);
    const std::span<const double> r(f.right_elbow_deg.data() + f.first_frame, na);
    const std::span<std::uint8_t> raw(f.symmetric_raw.data() + f.first_frame, na);
    const std::span<std::uint8_t> clean(f.symmetric.data() + f.first_frame, na);
    symmetry_states(l, r, options.symmetry_threshold_deg, raw);
    clean_short_runs(raw, f.alpha_frames, clean);
    for (std::size_t s : state_switches(clean)) f.symmetry_switches.push_back(s + f.first_frame);
  }

  // Feet: floor from both toes, then kinematics and contacts.
  {
    std::vector<double> heights;
    heights.reserve(2 * na);
    for (std::size_t i = 0; i < na; ++i) {
      heights.push_back(ltoe[i][up]);
      heights.push_back(rtoe[i][up]);
    }
    f.floor_height = percentile(heights, options.floor_percentile);
  }
  const double sigma = options.speed_smoothing_s / dt;
  for (int side = 0; side < 2; ++side) {
    foot_signals& ft = side == 0 ? f.left_foot : f.right_foot;
    const std::vector<Eigen::Vector3d>& toe = side == 0 ? ltoe : rtoe;
    const std::span<double> sp(ft.speed_leg_per_s.data() + f.first_frame, na);
    const std::span<double> ac(ft.accel_leg_per_s2.data() + f.first_frame, na);
    const std::span<double> ht(ft.height_leg.data() + f.first_frame, na);
    toe_kinematics(toe, dt, f.body.leg_length, up, f.floor_height, sigma, sp, ac, ht);
    const contact_events ev =
        detect_contacts(sp, ac, ht, options.contact, std::span<std::uint8_t>(ft.contact.data() + f.first_frame, na));
    for (std::size_t l : ev.landings) ft.landings.push_back(l + f.first_frame);
    for (std::size_t t : ev.takeoffs) ft.takeoffs.push_back(t + f.first_frame);
  }
  f.body_motion = detail::body_signals_from_pass(m, roles, f, pass);  // the same pass: no FK of its own
  return f;
}

}  // namespace dancecut
