// dancecut info FILE [--json]: what a motion file holds.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common.h"
#include "dancecut/core/format.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion_check.h"
#include "options.h"

namespace dancecut::cli {

namespace {

struct info_options {
  std::string path;
  bool json = false;
  std::string joints;
  unsigned threads = 0;
};

const char* axis_name(axis a) { return a == axis::x ? "x" : a == axis::y ? "y" : "z"; }

// What info reports of a motion: the file, the body found, and what the header and channels claim
// against what the analysis assumes (skeleton/motion_check.h).
struct info_facts {
  motion_read input;
  double read_s = 0.0;
  body_roles roles;
  reference_pose ref;
  channel_report channels;
  body_measures body;
  frame_rate_check rate;
  std::vector<std::string> assumptions;
  std::size_t end_sites = 0;

  void print_json(const info_options& o) const;  // the --json document (docs/cli.md, "info")
  void print_text(const info_options& o) const;  // the text report
};

info_facts gather_facts(const info_options& o) {
  info_facts x;
  const auto t0 = std::chrono::steady_clock::now();
  x.input = read_motion_file(o.path, o.threads);
  motion& m = x.input.m;
  const motion_file_info& file = x.input.file;
  x.read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  joint_mapping mapping;
  if (!o.joints.empty()) {
    mapping = unwrap(read_joint_mapping(o.joints));
    check_in(check_joint_mapping(m.skeleton, mapping), o.path);
  }
  x.roles = find_body_roles(m, o.joints.empty() ? nullptr : &mapping);
  x.ref = detect_reference_pose(m);
  x.channels = inspect_channels(m, measure_body(m, x.roles).height);
  pin_world_position_channels(m, x.channels);
  x.body = measure_body(m, x.roles);
  x.rate = check_frame_rate(m, x.roles, x.body);
  x.assumptions = x.channels.assumptions;
  const body_measures& body = x.body;
  if (file.format == motion_format::bvh) {
    std::ifstream raw(o.path, std::ios::binary);
    std::string head(65536, '\0');
    raw.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(raw.gcount()));
    if (head.find("\r\n") != std::string::npos)
      x.assumptions.emplace_back("CRLF line endings: read as line breaks");
  }
  if (body.up != axis::y || body.unit_guess != "cm") {
    std::string a = "up axis " + std::string(axis_name(body.up)) + " and unit " + body.unit_guess +
                    " guessed from the body (height " + format_fixed(body.height, 2) + " file units";
    if (body.unit_to_m > 0) a += " = " + format_fixed(body.height * body.unit_to_m, 2) + " m";
    a += "); every threshold is in body units (leg lengths, body heights), so neither changes the analysis";
    x.assumptions.push_back(a);
  }
  if (x.rate.suspicious) std::cerr << "dancecut: warning: " << o.path << ": " << x.rate.message << "\n";
  for (auto e : m.skeleton.end_site) x.end_sites += e;
  return x;
}

void info_facts::print_json(const info_options& o) const {
  const motion& m = input.m;
  const motion_file_info& file = input.file;
  const skeleton& s = m.skeleton;
  const double header_fps = input.header_fps;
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
  j["frame_rate"] = {{"source", header_fps > 0.0 ? "--fps" : "header"},
                     {"header_fps", header_fps > 0.0 ? header_fps : m.fps()},
                     {"measured", rate.measured},
                     {"foot_speed_p95_body_heights_per_s", rate.foot_p95_bh_per_s},
                     {"hips_speed_p95_body_heights_per_s", rate.hips_p95_bh_per_s},
                     {"limit_body_heights_per_s", rate.limit_bh_per_s},
                     {"centre_fall_p99_g", rate.centre_fall_p99_g},
                     {"centre_fall_limit_g", rate.fall_limit_g},
                     {"suspicious", rate.suspicious},
                     {"likely_fps", rate.suspicious ? nlohmann::ordered_json(rate.likely_fps)
                                                    : nlohmann::ordered_json(nullptr)},
                     {"warning", rate.message}};
  nlohmann::ordered_json pj = nlohmann::ordered_json::array();
  for (const auto& pc : channels.position_joints) {
    pj.push_back({{"joint", s.names[static_cast<std::size_t>(pc.point)]},
                  {"holds", std::string(position_channels_name(pc.kind))},
                  {"median_offset_deviation", pc.deviation}});
  }
  j["position_channels"] = pj;
  j["assumptions"] = assumptions;
  j["frame_time_s"] = m.frame_time_s;
  j["fps"] = m.fps();
  j["duration_s"] = m.duration_s();
  std::size_t roots = 0;
  for (auto p : s.parents) roots += p < 0 ? 1u : 0u;
  j["roots"] = roots;
  j["body"] = {{"height", body.height},
               {"leg_length", body.leg_length},
               {"unit_guess", body.unit_guess},
               {"unit_to_m", body.unit_to_m},
               {"height_m", body.height * body.unit_to_m},
               {"up_axis", axis_name(body.up)},
               {"measured_on", body.from_rest_pose ? "rest_pose" : "motion"}};
  nlohmann::ordered_json r = nlohmann::ordered_json::object();
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < k_num_roles; ++i) {
    const int p = roles.point[i];
    const auto name = std::string(role_name(static_cast<role>(i)));
    if (p >= 0)
      r[name] = s.names[static_cast<std::size_t>(p)];
    else
      missing.push_back(name);
  }
  j["roles"] = r;
  j["roles_missing"] = missing;
  j["role_convention"] = std::string(convention_name(roles.convention));
  nlohmann::ordered_json how = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < k_num_roles; ++i) {
    if (roles.point[i] < 0) continue;
    how[std::string(role_name(static_cast<role>(i)))] = {
        {"source", std::string(role_source_name(roles.source[i]))},
        {"confidence", std::round(roles.confidence[i] * 100.0) / 100.0}};
  }
  j["roles_found"] = how;
  j["structure"] = {{"humanoid", roles.humanoid},
                    {"judged_on", roles.structure_from_motion ? "motion" : "rest_pose"},
                    {"sides_from_geometry", roles.sides_from_geometry},
                    {"note", roles.structure_note}};
  j["reference_pose"] = {
      {"present", ref.present},
      {"frame", ref.present ? nlohmann::ordered_json(ref.frame) : nlohmann::ordered_json(nullptr)},
      {"reason", ref.reason}};
  nlohmann::ordered_json pts = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    nlohmann::ordered_json c = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < s.channel_count[i]; ++k)
      c.push_back(std::string(channel_name(s.channels[s.channel_begin[i] + k])));
    const auto& off = s.offsets[i];
    pts.push_back({{"name", s.names[i]},
                   {"parent", s.parents[i]},
                   {"end_site", s.end_site[i] != 0},
                   {"offset", {off[0], off[1], off[2]}},
                   {"channels", c}});
  }
  j["skeleton"] = pts;
  std::cout << j.dump(2) << "\n";
}

void info_facts::print_text(const info_options& o) const {
  const motion& m = input.m;
  const motion_file_info& file = input.file;
  const skeleton& s = m.skeleton;
  const double header_fps = input.header_fps;
  std::ostringstream out;
  out << o.path << "\n";
  out << "  joints        " << s.num_joints() << " (+ " << end_sites << " End Sites = " << s.num_points() << " points)\n";
  out << "  channels      " << s.num_channels() << " per frame\n";
  out << "  frames        " << m.num_frames << " at " << format_fixed(m.frame_time_s, 6) << " s ("
      << format_fixed(m.fps(), 3) << " fps), " << format_fixed(m.duration_s(), 2) << " s\n";
  if (file.format != motion_format::bvh) {
    out << "  format        " << motion_format_name(file.format) << ", " << file.animations.size()
        << " animation" << (file.animations.size() == 1 ? "" : "s") << ", read " << file.animation
        << " sampled at " << format_significant(file.sample_fps, 4) << " fps\n";
    for (std::size_t i = 0; i < file.animations.size(); ++i) {
      const animation_info& a = file.animations[i];
      out << "  animation " << i << (i == file.animation ? "*" : " ") << "  \"" << a.name << "\"  "
          << format_fixed(a.duration_s, 3) << " s, keys at " << format_significant(a.key_fps, 4) << " fps, "
          << a.channels << " nodes\n";
    }
  }
  out << "  body          height " << format_fixed(body.height, 2) << " " << body.unit_guess;
  if (body.unit_to_m > 0) out << " (" << format_fixed(body.height * body.unit_to_m, 2) << " m)";
  out << ", leg length " << format_fixed(body.leg_length, 2) << ", up axis " << axis_name(body.up)
      << (body.from_rest_pose ? "" : " (measured on the motion: the rest pose is not a standing body)") << "\n";
  out << "  roles         " << convention_name(roles.convention) << ":";
  std::string missing;
  for (std::size_t i = 0; i < k_num_roles; ++i) {
    const int p = roles.point[i];
    if (p >= 0) out << " " << role_name(static_cast<role>(i)) << "=" << s.names[static_cast<std::size_t>(p)];
    else missing += " " + std::string(role_name(static_cast<role>(i)));
  }
  out << "\n";
  // How each role was found, grouped: "name table (confidence >= 1.00): hips chest ...".
  std::string groups;
  for (role_source src : {role_source::mapping, role_source::name_table, role_source::structure}) {
    std::string names;
    double lo = 1.0;
    for (std::size_t i = 0; i < k_num_roles; ++i) {
      if (roles.point[i] < 0 || roles.source[i] != src) continue;
      names += " " + std::string(role_name(static_cast<role>(i)));
      lo = std::min(lo, roles.confidence[i]);
    }
    if (names.empty()) continue;
    groups += (groups.empty() ? " " : "; ") + std::string(role_source_name(src)) + " (confidence >= " + format_fixed(lo, 2) +
              "):" + names;
  }
  out << "  found by     " << (groups.empty() ? " nothing" : groups) << "\n";
  out << "  structure     " << (roles.humanoid ? "humanoid: " : "not humanoid: ") << roles.structure_note
      << (roles.structure_from_motion ? " (judged on the motion's poses: the rest pose is no standing body)" : "") << "\n";
  if (!roles.humanoid && !missing.empty()) {
    out << "  note          this skeleton does not look humanoid to the structure finder and its names are not in the "
           "tables;\n                map the roles with --joints FILE.json (see docs/conventions.md)\n";
  }
  if (!missing.empty()) out << "  missing roles" << missing << " (map them with --joints FILE.json)\n";
  if (header_fps > 0.0) {
    out << "  frame rate    " << format_fixed(m.fps(), 3) << " fps from --fps (header " << format_fixed(header_fps, 3) << ")\n";
  }
  if (rate.measured) {
    out << "  speeds        feet " << format_fixed(rate.foot_p95_bh_per_s, 2) << ", hips "
        << format_fixed(rate.hips_p95_bh_per_s, 2) << " body heights/s (95th percentile; feet above "
        << format_fixed(rate.limit_bh_per_s, 1) << " mean a wrong frame rate)\n";
    out << "  falls         centre " << format_fixed(rate.centre_fall_p99_g, 2)
        << " g (99th percentile of its downward acceleration; above " << format_fixed(rate.fall_limit_g, 1)
        << " g the frame rate is wrong: nothing but gravity pulls a body down)\n";
  }
  if (rate.suspicious) out << "  WARNING       " << rate.message << "\n";
  for (const auto& a : assumptions) out << "  assumes       " << a << "\n";
  out << "  reference     " << (ref.present ? "frame 0 is a reference pose: " : "none: ") << ref.reason << "\n";
  out << "  read in       " << format_fixed(read_s * 1000.0, 3) << " ms\n";
  std::cout << out.str();
}

void run_info(const info_options& o) {
  const info_facts x = gather_facts(o);
  if (o.json)
    x.print_json(o);
  else
    x.print_text(o);
}

}  // namespace

void register_info(CLI::App& app) {
  auto o = std::make_shared<info_options>();
  auto* sub = app.add_subcommand(
      "info",
      "Show what a motion file holds: joints, channels, frames, body size, roles (and a file's animations)");
  sub->add_option("file", o->path, "Motion file: BVH, FBX, glTF, Collada, or VMD with --model")->required();
  sub->add_flag("--json", o->json, "Write JSON (format dancecut-info, version 1; see docs/cli.md)");
  sub->add_option("--joints", o->joints, "JSON file mapping roles to joint names, for unknown skeletons");
  add_whole(*sub, "--threads", o->threads, 0u, 64u, "", "Threads for parsing (0 = one per core on large files)");
  sub->callback([o] { run_info(*o); });
}

}  // namespace dancecut::cli
