// dancecut info FILE.bvh [--json]: what a motion file holds.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common.h"
#include "dancecut/io/motion_file.h"
#include "dancecut/skeleton/body.h"
#include "motion_input.h"

namespace dancecut::cli {

namespace {

struct info_options {
  std::string path;
  bool json = false;
  std::string joints;
  unsigned threads = 0;
  motion_read_options read;
};

const char* axis_name(axis a) { return a == axis::x ? "x" : a == axis::y ? "y" : "z"; }

void run_info(const info_options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  motion_read_options ro = o.read;
  ro.threads = o.threads;
  motion_file_info file;
  motion m = unwrap(read_motion(o.path, ro, &file));
  const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  joint_mapping mapping;
  if (!o.joints.empty()) mapping = unwrap(read_joint_mapping(o.joints));
  const skeleton& s = m.skeleton;
  const body_roles roles = find_body_roles(s, o.joints.empty() ? nullptr : &mapping);
  const body_measures body = measure_body(m, roles);
  const reference_pose ref = detect_reference_pose(m);

  std::size_t end_sites = 0;
  for (auto e : s.end_site) end_sites += e;
  if (o.json) {
    nlohmann::ordered_json j;
    j["format"] = "dancecut-info";
    j["version"] = 1;
    j["input"] = {
        {"path", o.path}, {"read_s", read_s}, {"format", std::string(motion_format_name(file.format))}};
    nlohmann::ordered_json anims = nlohmann::ordered_json::array();
    for (const animation_info& a : file.animations) {
      anims.push_back(
          {{"name", a.name}, {"duration_s", a.duration_s}, {"key_fps", a.key_fps}, {"channels", a.channels}});
    }
    j["animations"] = anims;
    j["animation"] = file.animation;
    j["joints"] = s.num_joints();
    j["end_sites"] = end_sites;
    j["points"] = s.num_points();
    j["channels"] = s.num_channels();
    j["frames"] = m.num_frames;
    j["frame_time_s"] = m.frame_time_s;
    j["fps"] = m.fps();
    j["duration_s"] = m.duration_s();
    std::size_t roots = 0;
    for (auto p : s.parents) roots += p < 0 ? 1u : 0u;
    j["roots"] = roots;
    j["body"] = {{"height", body.height}, {"leg_length", body.leg_length}, {"unit_guess", body.unit_guess},
                 {"unit_to_m", body.unit_to_m}, {"height_m", body.height * body.unit_to_m}, {"up_axis", axis_name(body.up)},
                 {"measured_on", body.from_rest_pose ? "rest_pose" : "motion"}};
    nlohmann::ordered_json r = nlohmann::ordered_json::object();
    std::vector<std::string> missing;
    for (std::size_t i = 0; i < k_num_roles; ++i) {
      const int p = roles.point[i];
      const auto name = std::string(role_name(static_cast<role>(i)));
      if (p >= 0) r[name] = s.names[static_cast<std::size_t>(p)];
      else missing.push_back(name);
    }
    j["roles"] = r;
    j["roles_missing"] = missing;
    j["role_convention"] = roles.convention;
    j["reference_pose"] = {{"present", ref.present}, {"frame", ref.present ? nlohmann::ordered_json(ref.frame) : nlohmann::ordered_json(nullptr)},
                           {"reason", ref.reason}};
    nlohmann::ordered_json pts = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < s.num_points(); ++i) {
      nlohmann::ordered_json c = nlohmann::ordered_json::array();
      for (std::size_t k = 0; k < s.channel_count[i]; ++k) c.push_back(std::string(channel_name(s.channels[s.channel_begin[i] + k])));
      const auto& off = s.offsets[i];
      pts.push_back({{"name", s.names[i]},
                     {"parent", s.parents[i]},
                     {"end_site", s.end_site[i] != 0},
                     {"offset", {off[0], off[1], off[2]}},
                     {"channels", c}});
    }
    j["skeleton"] = pts;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::ostringstream out;
  out << std::fixed;
  out << o.path << "\n";
  if (file.format != motion_format::bvh) {
    out << "  format        " << motion_format_name(file.format) << ", " << file.animations.size()
        << " animation" << (file.animations.size() == 1 ? "" : "s") << ", read " << file.animation
        << " sampled at " << std::setprecision(3) << file.sample_fps << " fps\n";
    for (std::size_t i = 0; i < file.animations.size(); ++i) {
      const animation_info& a = file.animations[i];
      out << "  animation " << i << (i == file.animation ? "*" : " ") << "  \"" << a.name << "\"  "
          << std::setprecision(3) << a.duration_s << " s, keys at " << a.key_fps << " fps, " << a.channels
          << " nodes\n";
    }
  }
  out << "  joints        " << s.num_joints() << " (+ " << end_sites << " End Sites = " << s.num_points() << " points)\n";
  out << "  channels      " << s.num_channels() << " per frame\n";
  out << "  frames        " << m.num_frames << " at " << std::setprecision(6) << m.frame_time_s << " s ("
      << std::setprecision(3) << m.fps() << " fps), " << std::setprecision(2) << m.duration_s() << " s\n";
  out << "  body          height " << std::setprecision(2) << body.height << " " << body.unit_guess;
  if (body.unit_to_m > 0) out << " (" << std::setprecision(2) << body.height * body.unit_to_m << " m)";
  out << ", leg length " << std::setprecision(2) << body.leg_length << ", up axis " << axis_name(body.up)
      << (body.from_rest_pose ? "" : " (measured on the motion: the rest pose is not a standing body)") << "\n";
  out << "  roles         " << roles.convention << " names:";
  std::string missing;
  for (std::size_t i = 0; i < k_num_roles; ++i) {
    const int p = roles.point[i];
    if (p >= 0) out << " " << role_name(static_cast<role>(i)) << "=" << s.names[static_cast<std::size_t>(p)];
    else missing += " " + std::string(role_name(static_cast<role>(i)));
  }
  out << "\n";
  if (!missing.empty()) out << "  missing roles" << missing << " (map them with --joints FILE.json)\n";
  out << "  reference     " << (ref.present ? "frame 0 is a reference pose: " : "none: ") << ref.reason << "\n";
  out << "  read in       " << std::setprecision(3) << read_s * 1000.0 << " ms\n";
  std::cout << out.str();
}

}  // namespace

void register_info(CLI::App& app) {
  auto o = std::make_shared<info_options>();
  auto* sub = app.add_subcommand("info", "Show what a BVH file holds: joints, channels, frames, body size, roles");
  sub->add_option("file", o->path, "Motion file: BVH, FBX, glTF or Collada")->required();
  add_motion_input_options(*sub, o->read);
  sub->add_flag("--json", o->json, "Write JSON (format dancecut-info, version 1; see docs/cli.md)");
  sub->add_option("--joints", o->joints, "JSON file mapping roles to joint names, for unknown skeletons");
  sub->add_option("--threads", o->threads, "Threads for parsing (0 = one per core on large files)")->default_val(0);
  sub->callback([o] { run_info(*o); });
}

}  // namespace dancecut::cli
