#include "dancecut/features/feature_set.h"

#include <array>
#include <cmath>
#include <algorithm>
#include <limits>
#include <thread>

#include "dancecut/core/time.h"
#include "dancecut/features/elbow_angle.h"
#include "dancecut/features/signal.h"
#include "dancecut/features/symmetry.h"
#include "dancecut/features/weight_effort.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/core/format.h"

namespace dancecut {

namespace {

constexpr std::array<role, 15> k_feature_roles = {
    role::hips,          role::left_shoulder, role::left_elbow, role::left_wrist, role::right_shoulder, role::right_elbow,
    role::right_wrist,   role::left_hip,   role::left_knee,  role::left_ankle,     role::left_toe,
    role::right_hip,     role::right_knee, role::right_ankle, role::right_toe};

status check_options(const feature_options& o) {
  auto bad = [](const std::string& what, double v, const std::string& expected) -> status {
    return make_error(error_code::value, "feature option " + what + " = " + format_number(v) + ": expected " + expected);
  };
  if (!(o.symmetry_threshold_deg > 0.0) || o.symmetry_threshold_deg > 180.0)
    return bad("symmetry_threshold_deg", o.symmetry_threshold_deg, "a value in (0, 180] degrees");
  if (!(o.alpha_s >= 0.0) || !std::isfinite(o.alpha_s)) return bad("alpha_s", o.alpha_s, "a duration >= 0 s");
  if (!(o.contact.landing_speed_leg_per_s > 0.0) || !std::isfinite(o.contact.landing_speed_leg_per_s))
    return bad("landing_speed_leg_per_s", o.contact.landing_speed_leg_per_s, "a speed > 0 leg lengths/s");
  if (!(o.contact.takeoff_accel_leg_per_s2 > 0.0) || !std::isfinite(o.contact.takeoff_accel_leg_per_s2))
    return bad("takeoff_accel_leg_per_s2", o.contact.takeoff_accel_leg_per_s2, "> 0 leg lengths/s^2");
  if (!(o.contact.lift_height_leg >= 0.0) || !std::isfinite(o.contact.lift_height_leg))
    return bad("lift_height_leg", o.contact.lift_height_leg, ">= 0 leg lengths");
  // Smoothing windows: at most a minute (a sigma of 1e9 s was a kernel of 4e10 frames).
  if (!(o.speed_smoothing_s >= 0.0 && o.speed_smoothing_s <= 60.0))
    return bad("speed_smoothing_s", o.speed_smoothing_s, "0 to 60 s");
  if (!(o.floor_percentile >= 0.0 && o.floor_percentile <= 100.0))
    return bad("floor_percentile", o.floor_percentile, "a percentile in [0, 100]");
  if (!(o.effort_smoothing_s >= 0.0 && o.effort_smoothing_s <= 60.0))
    return bad("effort_smoothing_s", o.effort_smoothing_s, "0 to 60 s");
  if (!(o.effort_minima_half_window_s > 0.0 && o.effort_minima_half_window_s <= 60.0))
    return bad("effort_minima_half_window_s", o.effort_minima_half_window_s, "over 0 up to 60 s");
  return ok_status();
}

}  // namespace

std::span<const role> feature_roles() { return k_feature_roles; }

std::vector<std::size_t> effort_minima(const feature_set& f, std::size_t half_window_frames) {
  std::vector<std::size_t> out;
  if (f.first_frame >= f.num_frames) return out;
  const std::span<const double> x(f.weight_effort_smooth_rad_per_s.data() + f.first_frame,
                                  f.num_frames - f.first_frame);
  for (std::size_t i : local_minima(x, half_window_frames)) out.push_back(i + f.first_frame);
  return out;
}

result<feature_set> extract_features(const motion& m, const feature_options& options, const body_roles* roles_in) {
  if (auto s = check_options(options); !s) return s.error();
  if (!(m.frame_time_s > 0.0)) return make_error(error_code::value, "the motion's frame time must be > 0 s");
  const skeleton& sk = m.skeleton;
  const body_roles roles = roles_in ? *roles_in : find_body_roles(sk);
  if (auto s = require_roles(sk, roles, k_feature_roles); !s) {
    error e = s.error();
    if (e.file.empty()) e.file = m.source;
    return e;
  }

  feature_set f;
  f.source = m.source;
  f.num_frames = m.num_frames;
  f.frame_time_s = m.frame_time_s;
  f.options = options;
  f.roles_convention = roles.convention;
  f.body = measure_body(m, roles);
  f.reference = detect_reference_pose(m);
  f.first_frame = (f.reference.present && !options.include_reference_pose) ? f.reference.frame + 1 : 0;
  const double dt = m.frame_time_s;
  const std::size_t n = m.num_frames;
  if (n < f.first_frame + 3) {
    error e = make_error(error_code::missing, "the motion has " + std::to_string(n) + " frame(s) (" +
                                                  std::to_string(f.first_frame) +
                                                  " reference pose); expected at least 3 frames to analyse");
    e.file = m.source;
    return e;
  }
  if (!(f.body.leg_length > 0.0)) {
    error e = make_error(error_code::missing, "the leg length (hip -> knee -> ankle in the rest pose) is 0; "
                                              "expected a skeleton with leg offsets");
    e.file = m.source;
    return e;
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

  // Joints whose local rotation counts towards the Weight Effort: non-root joints with rotation
  // channels (the root's rotation is the whole body's orientation, not a joint angle).
  std::vector<std::size_t> effort_joints;
  for (std::size_t p = 0; p < sk.num_points(); ++p) {
    if (sk.parents[p] < 0 || sk.end_site[p]) continue;
    bool has_rot = false;
    for (std::size_t c = 0; c < sk.channel_count[p]; ++c)
      if (is_rotation(sk.channels[sk.channel_begin[p] + c])) has_rot = true;
    if (has_rot) effort_joints.push_back(p);
  }

  const std::size_t np = sk.num_points();
  const std::size_t na = n - f.first_frame;
  std::vector<Eigen::Vector3d> ltoe(na), rtoe(na);
  std::vector<double> forward_effort(na, 0.0);  // between analysed frame i and i + 1

  // Per analysed frame: FK, elbow angles, wrists in the body frame, toes, and the Weight Effort
  // towards the next frame. Frames are independent but for that last difference, so the range is
  // cut into chunks that each also pose the frame after their end; long takes use two threads.
  const auto P = [&](role r) { return static_cast<std::size_t>(roles[r]); };
  std::vector<std::size_t> wanted;
  for (role r : k_feature_roles) wanted.push_back(P(r));
  const fk_plan plan(sk, points_with_ancestors(sk, wanted), true);
  const auto run_chunk = [&](std::size_t begin, std::size_t end) {
    std::vector<Eigen::Vector3d> pos(np);
    std::vector<Eigen::Quaterniond> rot(np), local(np);
    std::vector<Eigen::Quaterniond> local_prev(effort_joints.size()), local_cur(effort_joints.size());
    const std::size_t last = std::min(end + 1, na);  // one frame more for the effort difference
    for (std::size_t i = begin; i < last; ++i) {
      const std::size_t fr = f.first_frame + i;
      plan.run(m.frame(fr), pos, rot, local);
      for (std::size_t j = 0; j < effort_joints.size(); ++j) local_cur[j] = local[effort_joints[j]];
      if (i > begin) forward_effort[i - 1] = weight_effort_between(local_prev, local_cur, dt);
      std::swap(local_prev, local_cur);
      if (i == end) break;  // the extra frame only closes the last difference
      f.left_elbow_deg[fr] =
          elbow_angle_deg(pos[P(role::left_shoulder)], pos[P(role::left_elbow)], pos[P(role::left_wrist)]);
      f.right_elbow_deg[fr] =
          elbow_angle_deg(pos[P(role::right_shoulder)], pos[P(role::right_elbow)], pos[P(role::right_wrist)]);
      const Eigen::Vector3d& hp = pos[P(role::hips)];
      const Eigen::Quaterniond hq_inv = rot[P(role::hips)].conjugate();
      const double inv_leg = 1.0 / f.body.leg_length;
      f.left_wrist_body_leg[fr] = (hq_inv * (pos[P(role::left_wrist)] - hp)) * inv_leg;
      f.right_wrist_body_leg[fr] = (hq_inv * (pos[P(role::right_wrist)] - hp)) * inv_leg;
      ltoe[i] = pos[P(role::left_toe)];
      rtoe[i] = pos[P(role::right_toe)];
    }
  };
  constexpr std::size_t k_frames_per_thread = 8192;  // below this a thread costs more than it saves
  const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 2);
  if (threads > 1 && na >= 2 * k_frames_per_thread) {
    const std::size_t mid = na / 2;
    std::thread other([&] { run_chunk(mid, na); });
    run_chunk(0, mid);
    other.join();
  } else {
    run_chunk(0, na);
  }

  // Weight Effort at a frame: the mean of the forward differences on either side (a central
  // difference of the joint rotations).
  for (std::size_t i = 0; i < na; ++i) {
    double v;
    if (i == 0) v = forward_effort[0];
    else if (i + 1 == na) v = forward_effort[na - 2];
    else v = 0.5 * (forward_effort[i - 1] + forward_effort[i]);
    f.weight_effort_rad_per_s[f.first_frame + i] = v;
  }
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
  return f;
}

}  // namespace dancecut
