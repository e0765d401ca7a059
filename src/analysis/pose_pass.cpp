// The one forward-kinematics pass of an analysis (src/analysis/detail/pose_pass.h).
#include "analysis/detail/pose_pass.h"

#include <algorithm>

#include "dancecut/core/parallel.h"
#include "dancecut/features/weight_effort.h"
#include "dancecut/skeleton/forward_kinematics.h"

namespace dancecut::detail {

std::vector<std::size_t> weight_effort_joints(const skeleton& sk) {
  std::vector<std::size_t> out;
  for (std::size_t p = 0; p < sk.num_points(); ++p) {
    if (sk.parents[p] < 0 || sk.end_site[p]) continue;
    bool has_rot = false;
    for (std::size_t c = 0; c < sk.channel_count[p]; ++c)
      if (is_rotation(sk.channels[sk.channel_begin[p] + c])) has_rot = true;
    if (has_rot) out.push_back(p);
  }
  return out;
}

pose_pass run_pose_pass(const motion& m, std::span<const std::uint8_t> store, std::size_t body_point,
                        std::size_t first_frame) {
  const skeleton& sk = m.skeleton;
  const std::size_t np = sk.num_points();
  pose_pass out;
  out.first_frame = first_frame;
  out.num_frames = m.num_frames > first_frame ? m.num_frames - first_frame : 0;
  const std::size_t na = out.num_frames;
  out.slot.assign(np, -1);
  std::vector<std::size_t> stored;
  for (std::size_t p = 0; p < np && p < store.size(); ++p) {
    if (!store[p]) continue;
    out.slot[p] = static_cast<std::int32_t>(stored.size());
    stored.push_back(p);
  }
  std::vector<std::size_t> wanted = stored;
  const bool want_body = body_point < np;
  if (want_body) wanted.push_back(body_point);
  out.xyz.resize(stored.size() * 3 * na);  // every value is written below, by the thread of its frame
  if (want_body) out.body_rotation.resize(na);
  out.forward_effort.assign(na > 0 ? na - 1 : 0, 0.0);
  out.forward_root_turn.assign(na > 0 ? na - 1 : 0, 0.0);
  if (na == 0) return out;
  const std::vector<std::size_t> effort_joints = weight_effort_joints(sk);
  std::vector<std::size_t> roots;
  for (std::size_t p = 0; p < np; ++p) {
    if (sk.parents[p] < 0 && !sk.end_site[p] && sk.channel_count[p] > 0) roots.push_back(p);
  }
  const fk_plan plan(sk, points_with_ancestors(sk, wanted), true);
  const double dt = m.frame_time_s;

  // Frames are independent but for the Weight Effort's difference, so the range is cut into chunks
  // that each also pose the frame after their end.
  const auto run_chunk = [&](std::size_t begin, std::size_t end) {
    std::vector<Eigen::Vector3d> pos(np);
    std::vector<Eigen::Quaterniond> rot(np), local(np);
    std::vector<Eigen::Quaterniond> local_prev(effort_joints.size()), local_cur(effort_joints.size());
    std::vector<Eigen::Quaterniond> root_prev(roots.size()), root_cur(roots.size());
    const std::size_t last = std::min(end + 1, na);  // one frame more for the effort difference
    for (std::size_t i = begin; i < last; ++i) {
      plan.run(m.frame(first_frame + i), pos, rot, local);
      for (std::size_t j = 0; j < effort_joints.size(); ++j) local_cur[j] = local[effort_joints[j]];
      for (std::size_t j = 0; j < roots.size(); ++j) root_cur[j] = local[roots[j]];
      if (i > begin) {
        out.forward_effort[i - 1] = weight_effort_between(local_prev, local_cur, dt);
        out.forward_root_turn[i - 1] = weight_effort_between(root_prev, root_cur, dt);
      }
      std::swap(local_prev, local_cur);
      std::swap(root_prev, root_cur);
      if (i == end) break;  // the extra frame only closes the last difference
      for (std::size_t s = 0; s < stored.size(); ++s) {
        const Eigen::Vector3d& x = pos[stored[s]];
        for (std::size_t a = 0; a < 3; ++a) out.xyz[(s * 3 + a) * na + i] = x[static_cast<Eigen::Index>(a)];
      }
      if (want_body) out.body_rotation[i] = rot[body_point];
    }
  };
  constexpr std::size_t k_frames_per_thread = 8192;  // below this a thread costs more than it saves
  const std::size_t parts = available_threads() > 1 && na >= 2 * k_frames_per_thread ? 2 : 1;
  const std::size_t mid = parts == 2 ? na / 2 : na;
  parallel_for(parts, [&](std::size_t i) { i == 0 ? run_chunk(0, mid) : run_chunk(mid, na); });
  return out;
}

}  // namespace dancecut::detail
