#include "dancecut/skeleton/motion_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dancecut/features/signal.h"
#include "dancecut/skeleton/forward_kinematics.h"

namespace dancecut {

namespace {

// Common capture and animation rates, for the rate a suspicious take most likely has.
constexpr double k_common_fps[] = {24, 25, 30, 40, 48, 50, 60, 90, 100, 120, 240};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  return percentile(v, 50.0);
}

}  // namespace

frame_rate_check check_frame_rate(const motion& m, const body_roles& roles, const body_measures& body,
                                  const frame_rate_options& options) {
  frame_rate_check out;
  out.limit_bh_per_s = options.max_foot_p95_bh_per_s;
  const skeleton& s = m.skeleton;
  std::vector<int> feet;
  for (role r : {role::left_ankle, role::right_ankle}) {
    if (roles.has(r)) feet.push_back(roles[r]);
  }
  const double dt = m.frame_time_s;
  const auto k = static_cast<std::size_t>(std::max(1.0, std::round(options.window_s / std::max(dt, 1e-9))));
  if (feet.size() < 2 || !roles.has(role::hips) || !(body.height > 0.0) || !(dt > 0.0) ||
      m.num_frames < k + 2)
    return out;
  std::vector<std::size_t> wanted = {static_cast<std::size_t>(feet[0]), static_cast<std::size_t>(feet[1]),
                                     static_cast<std::size_t>(roles[role::hips])};
  const std::vector<std::uint8_t> keep = points_with_ancestors(s, wanted);
  const fk_plan plan(s, keep, false);
  std::vector<Eigen::Vector3d> pos(s.num_points()), later(s.num_points());
  std::vector<Eigen::Quaterniond> rot(s.num_points());
  // At most 4000 windows spread over the take: enough for a 95th percentile.
  const std::size_t windows = m.num_frames - k;
  const std::size_t step = std::max<std::size_t>(1, windows / 4000);
  std::vector<double> foot, hips;
  const double scale = 1.0 / (static_cast<double>(k) * dt * body.height);
  for (std::size_t f = 0; f < windows; f += step) {
    plan.run(m.frame(f), pos, rot);
    plan.run(m.frame(f + k), later, rot);
    double fastest = 0.0;
    for (std::size_t i = 0; i < 2; ++i)
      fastest = std::max(fastest, (later[wanted[i]] - pos[wanted[i]]).norm() * scale);
    foot.push_back(fastest);
    hips.push_back((later[wanted[2]] - pos[wanted[2]]).norm() * scale);
  }
  out.measured = true;
  out.foot_p95_bh_per_s = percentile(foot, 95.0);
  out.hips_p95_bh_per_s = percentile(hips, 95.0);
  if (out.foot_p95_bh_per_s > out.limit_bh_per_s) {
    out.suspicious = true;
    // The common rate that brings the feet to the middle of the shared takes' range (1.3 BH/s).
    const double fps = m.fps();
    double best = 0.0, miss = 1e9;
    for (double c : k_common_fps) {
      if (c >= fps) continue;
      const double speed = out.foot_p95_bh_per_s * c / fps;
      const double d = std::abs(std::log(speed / 1.3));
      if (d < miss) {
        miss = d;
        best = c;
      }
    }
    out.likely_fps = best;
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "the feet move at %.2f body heights per second (95th percentile; a dancing foot stays "
                  "under %.1f) at the "
                  "header's %.6g fps: the declared frame rate is probably wrong%s",
                  out.foot_p95_bh_per_s, out.limit_bh_per_s, fps,
                  best > 0.0 ? "" : " (too fast at any common rate)");
    out.message = buf;
    if (best > 0.0) {
      std::snprintf(
          buf, sizeof buf,
          "; at %.6g fps they would move at %.2f: rerun with --fps %.6g if that is the capture rate", best,
          out.foot_p95_bh_per_s * best / fps, best);
      out.message += buf;
    }
  }
  return out;
}

status override_frame_rate(motion& m, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps) || fps > 100000.0) {
    return make_error(error_code::value, "--fps must be a frame rate in (0, 100000] frames per second");
  }
  m.frame_time_s = 1.0 / fps;
  return ok_status();
}

std::string_view position_channels_name(position_channels k) {
  switch (k) {
    case position_channels::offset_copy:
      return "offset_copy";
    case position_channels::animated:
      return "animated";
    case position_channels::world:
      return "world";
  }
  return "animated";
}

channel_report inspect_channels(const motion& m, double height) {
  channel_report out;
  const skeleton& s = m.skeleton;
  const std::size_t n = s.num_points();
  std::vector<int> children(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (s.parents[i] >= 0) ++children[static_cast<std::size_t>(s.parents[i])];
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (s.end_site[i]) continue;
    if (children[i] == 0) ++out.leaf_joints;
    bool pos = false, rot = false;
    for (std::size_t c = 0; c < s.channel_count[i]; ++c) {
      if (is_rotation(s.channels[s.channel_begin[i] + c]))
        rot = true;
      else
        pos = true;
    }
    if (s.parents[i] < 0 && rot && !pos) out.rotation_only_root = true;
  }
  // Sampled frames, and the same frames with every non-root position channel set to its OFFSET.
  const std::size_t samples = std::min<std::size_t>(64, m.num_frames);
  std::vector<std::size_t> frames;
  for (std::size_t i = 0; i < samples; ++i)
    frames.push_back(samples > 1 ? i * (m.num_frames - 1) / (samples - 1) : 0);
  std::vector<std::vector<double>> pinned;
  for (std::size_t f : frames) {
    auto row = m.frame(f);
    std::vector<double> v(row.begin(), row.end());
    for (std::size_t i = 0; i < n; ++i) {
      if (s.parents[i] < 0) continue;
      for (std::size_t c = 0; c < s.channel_count[i]; ++c) {
        const std::size_t k = s.channel_begin[i] + c;
        if (!is_rotation(s.channels[k]))
          v[k] = s.offsets[i][static_cast<std::size_t>(channel_axis(s.channels[k]))];
      }
    }
    pinned.push_back(std::move(v));
  }
  const fk_plan plan(s);
  std::vector<std::vector<Eigen::Vector3d>> world;
  std::vector<Eigen::Vector3d> pos(n);
  std::vector<Eigen::Quaterniond> rot(n);
  for (const auto& v : pinned) {
    plan.run(v, pos, rot);
    world.push_back(pos);
  }
  const double scale = height > 0.0 ? height : 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.parents[i] < 0 || s.end_site[i]) continue;
    std::vector<std::size_t> ks;
    for (std::size_t c = 0; c < s.channel_count[i]; ++c) {
      if (!is_rotation(s.channels[s.channel_begin[i] + c])) ks.push_back(s.channel_begin[i] + c);
    }
    if (ks.empty()) continue;
    const Eigen::Vector3d off(s.offsets[i][0], s.offsets[i][1], s.offsets[i][2]);
    std::vector<double> dev, to_world;
    for (std::size_t j = 0; j < frames.size(); ++j) {
      auto row = m.frame(frames[j]);
      Eigen::Vector3d t = off;
      for (std::size_t k : ks) t[channel_axis(s.channels[k])] = row[k];
      dev.push_back((t - off).norm());
      double w = 0.0;  // only the axes the channels give
      for (std::size_t k : ks) {
        const int a = channel_axis(s.channels[k]);
        w += std::pow(t[a] - world[j][i][a], 2);
      }
      to_world.push_back(std::sqrt(w));
    }
    channel_report::joint jr;
    jr.point = static_cast<int>(i);
    jr.deviation = median(dev);
    const double bone = std::max(off.norm(), 1e-3 * scale);
    if (jr.deviation <= 0.01 * bone) {
      jr.kind = position_channels::offset_copy;
      ++out.offset_copies;
    } else if (median(to_world) < 0.02 * scale && jr.deviation > 0.1 * scale) {
      jr.kind = position_channels::world;
      ++out.world;
    } else {
      jr.kind = position_channels::animated;
      ++out.animated;
    }
    out.position_joints.push_back(jr);
  }
  char buf[300];
  if (out.offset_copies > 0) {
    std::snprintf(
        buf, sizeof buf,
        "%zu joint(s) carry position channels that repeat their OFFSET: read as the bone (rest lengths kept)",
        out.offset_copies);
    out.assumptions.emplace_back(buf);
  }
  if (out.animated > 0) {
    std::snprintf(buf, sizeof buf,
                  "%zu non-root joint(s) have position channels that move: each replaces that joint's "
                  "OFFSET, as three.js, "
                  "assimp and Blender read them",
                  out.animated);
    out.assumptions.emplace_back(buf);
  }
  if (out.world > 0) {
    std::snprintf(
        buf, sizeof buf,
        "%zu joint(s) have position channels holding world coordinates: ignored, their OFFSET is used so the "
        "bones keep their rest lengths",
        out.world);
    out.assumptions.emplace_back(buf);
  }
  if (out.rotation_only_root) {
    out.assumptions.emplace_back(
        "a root has rotation channels only: the body turns in place and does not travel");
  }
  if (out.leaf_joints > 0) {
    std::snprintf(buf, sizeof buf,
                  "%zu joint(s) end a chain with no End Site: the joint itself is the chain's end",
                  out.leaf_joints);
    out.assumptions.emplace_back(buf);
  }
  return out;
}

std::size_t pin_world_position_channels(motion& m, const channel_report& report) {
  const skeleton& s = m.skeleton;
  std::size_t changed = 0;
  for (const auto& j : report.position_joints) {
    if (j.kind != position_channels::world) continue;
    const auto i = static_cast<std::size_t>(j.point);
    for (std::size_t f = 0; f < m.num_frames; ++f) {
      auto row = m.frame(f);
      for (std::size_t c = 0; c < s.channel_count[i]; ++c) {
        const std::size_t k = s.channel_begin[i] + c;
        if (!is_rotation(s.channels[k]))
          row[k] = s.offsets[i][static_cast<std::size_t>(channel_axis(s.channels[k]))];
      }
    }
    ++changed;
  }
  return changed;
}

std::vector<std::string> prepare_for_analysis(motion& m, bool pin_world_positions, bool check_rate) {
  std::vector<std::string> warnings;
  const body_roles roles = find_body_roles(m);
  const body_measures body = measure_body(m, roles);
  if (pin_world_positions) {
    const channel_report ch = inspect_channels(m, body.height);
    if (ch.world > 0) {
      pin_world_position_channels(m, ch);
      warnings.push_back(std::to_string(ch.world) +
                         " joint(s) have position channels holding world coordinates: ignored, the OFFSETs "
                         "are used so the bones keep their rest lengths");
    }
  }
  if (check_rate) {
    const frame_rate_check fr = check_frame_rate(m, roles, body);
    if (fr.suspicious) warnings.push_back(fr.message);
  }
  return warnings;
}

}  // namespace dancecut
