#include "dancecut/skeleton/body.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <nlohmann/json.hpp>

#include "dancecut/core/input_file.h"

namespace dancecut {

namespace {

constexpr std::array<std::string_view, k_num_roles> k_role_names = {
    "hips",          "chest",        "neck",          "head",          "left_shoulder",
    "left_elbow",    "left_wrist",   "left_hip",      "left_knee",     "left_ankle",
    "left_toe",      "left_toe_end", "right_shoulder", "right_elbow",  "right_wrist",
    "right_hip",     "right_knee",   "right_ankle",   "right_toe",     "right_toe_end"};

// Candidate joint names per role, by convention, compared case-insensitively after removing a
// namespace prefix ("mixamorig:", "Character1_") . {L} / {R} stand for the side spellings.
struct role_candidates {
  role r;
  std::vector<std::string_view> names;  // written for the left side, or side-free
};

// Side-free roles.
const std::vector<role_candidates>& center_candidates() {
  static const std::vector<role_candidates> c = {
      {role::hips, {"Hips", "Pelvis", "Root", "joint_Root", "Hip", "mixamorig:Hips", "Bip01_Pelvis"}},
      {role::chest, {"Chest", "Spine1", "Spine2", "UpperChest", "Chest2", "Spine", "Torso", "Spine3"}},
      {role::neck, {"Neck", "Neck1"}},
      {role::head, {"Head"}},
  };
  return c;
}

// Per side: the Left spelling in each convention; the Right one is derived.
struct side_role {
  role left;
  role right;
  std::vector<std::string_view> names;  // with "Left" / "_L" / "L" markers, see side_variants
};

const std::vector<side_role>& side_candidates() {
  // Order matters within a role: earlier names win. Perfume first, then CMU, Bandai Namco,
  // Mixamo (same as CMU after the prefix), and common variants.
  static const std::vector<side_role> c = {
      {role::left_shoulder, role::right_shoulder, {"LeftShoulder@perfume", "LeftArm", "UpperArm_L", "LeftUpArm", "L_UpperArm", "LeftUpperArm"}},
      {role::left_elbow, role::right_elbow, {"LeftElbow", "LeftForeArm", "LowerArm_L", "LeftLowArm", "L_Forearm", "LeftLowerArm"}},
      {role::left_wrist, role::right_wrist, {"LeftWrist", "LeftHand", "Hand_L", "L_Hand"}},
      {role::left_hip, role::right_hip, {"LeftHip@perfume", "LeftUpLeg", "UpperLeg_L", "LeftThigh", "L_Thigh", "LeftUpperLeg"}},
      {role::left_knee, role::right_knee, {"LeftKnee", "LeftLeg", "LowerLeg_L", "LeftShin", "L_Calf", "LeftLowLeg", "LeftLowerLeg"}},
      {role::left_ankle, role::right_ankle, {"LeftAnkle", "LeftFoot", "Foot_L", "L_Foot"}},
      {role::left_toe, role::right_toe, {"LeftToe", "LeftToeBase", "Toes_L", "LeftToes", "L_Toe"}},
  };
  return c;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return out;
}

// Removes a namespace prefix: "mixamorig:LeftArm" -> "LeftArm", "Character1_LeftArm" kept.
std::string_view strip_prefix(std::string_view name) {
  const auto colon = name.rfind(':');
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
  return name;
}

// The right-side spelling of a left-side name.
std::string mirror_name(std::string_view left) {
  std::string s(left);
  auto replace = [&](std::string_view from, std::string_view to) {
    const auto pos = s.find(from);
    if (pos == std::string::npos) return false;
    s.replace(pos, from.size(), to);
    return true;
  };
  if (replace("Left", "Right")) return s;
  if (replace("_L", "_R")) return s;
  if (replace("L_", "R_")) return s;
  return s;
}

// The naming convention of a skeleton, from its elbow joint's name.
std::string convention_of_skeleton(const skeleton& s);

// Index of the first non-End-Site point whose stripped name matches `name` (case-insensitive).
int find_joint(const skeleton& s, std::string_view name) {
  const std::string want = lower(name);
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    if (s.end_site[i]) continue;
    if (lower(strip_prefix(s.names[i])) == want) return static_cast<int>(i);
  }
  return -1;
}

// First child of `point` (or -1).
int first_child(const skeleton& s, int point) {
  for (std::size_t i = static_cast<std::size_t>(point) + 1; i < s.num_points(); ++i) {
    if (s.parents[i] == point) return static_cast<int>(i);
  }
  return -1;
}

std::string convention_of_skeleton(const skeleton& s) {
  bool mixamo = false;
  for (const auto& n : s.names) mixamo = mixamo || lower(n).rfind("mixamorig", 0) == 0;
  if (mixamo) return "mixamo";
  if (find_joint(s, "LeftElbow") >= 0) return "perfume";
  if (find_joint(s, "LeftForeArm") >= 0) return "cmu";
  if (find_joint(s, "LowerArm_L") >= 0) return "bandai_namco";
  return "other";
}

}  // namespace

std::string_view role_name(role r) { return k_role_names[static_cast<std::size_t>(r)]; }

std::optional<role> role_from_name(std::string_view name) {
  for (std::size_t i = 0; i < k_num_roles; ++i) {
    if (k_role_names[i] == name) return static_cast<role>(i);
  }
  return std::nullopt;
}

result<joint_mapping> read_joint_mapping(const std::filesystem::path& path) {
  auto text = read_input_file(path, "a JSON joint mapping");
  if (!text) return std::move(text).take_error();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::parse_error& ex) {
    error e = make_error(error_code::syntax, std::string("not valid JSON: ") + ex.what());
    e.file = path.string();
    return e;
  }
  if (!j.is_object()) {
    error e = make_error(error_code::syntax, "expected a JSON object mapping role names to joint names, "
                                             "e.g. {\"left_elbow\": \"L_Elbow\"}");
    e.file = path.string();
    return e;
  }
  joint_mapping m;
  for (auto it = j.begin(); it != j.end(); ++it) {
    auto r = role_from_name(it.key());
    if (!r) {
      std::string known;
      for (auto n : k_role_names) known += (known.empty() ? "" : ", ") + std::string(n);
      error e = make_error(error_code::value, "unknown role '" + it.key() + "'; expected one of: " + known);
      e.file = path.string();
      return e;
    }
    if (!it.value().is_string()) {
      error e = make_error(error_code::value, "role '" + it.key() + "' must map to a joint name (a string)");
      e.file = path.string();
      return e;
    }
    m.entries.emplace_back(*r, it.value().get<std::string>());
  }
  return m;
}

body_roles find_body_roles(const skeleton& s, const joint_mapping* mapping) {
  body_roles out;
  out.point.fill(-1);
  std::vector<std::string> conventions;
  auto set = [&](role r, int point, std::string conv) {
    if (point < 0 || out.has(r)) return;
    out.point[static_cast<std::size_t>(r)] = point;
    conventions.push_back(std::move(conv));
  };
  if (mapping) {
    for (const auto& [r, name] : mapping->entries) {
      int p = s.find(name);
      if (p < 0) p = find_joint(s, name);
      set(r, p, "mapping");
    }
  }
  for (const auto& c : center_candidates()) {
    for (auto name : c.names) {
      int p = find_joint(s, strip_prefix(name));
      if (p >= 0) {
        set(c.r, p, "");
        break;
      }
    }
  }
  // Perfume's "LeftShoulder" is the upper arm (its parent is LeftCollar); CMU's "LeftShoulder" is
  // the clavicle and its "LeftArm" the upper arm. The "@perfume" names only count when the
  // skeleton is Perfume-like, i.e. has a "LeftElbow" joint.
  const bool perfume_like = find_joint(s, "LeftElbow") >= 0;
  for (const auto& c : side_candidates()) {
    for (auto raw : c.names) {
      std::string_view name = raw;
      const auto at = name.find('@');
      if (at != std::string_view::npos) {
        if (name.substr(at + 1) != "perfume" || !perfume_like) continue;
        name = name.substr(0, at);
      }
      const int l = find_joint(s, name);
      const int r = find_joint(s, mirror_name(name));
      if (l >= 0 || r >= 0) {
        set(c.left, l, "names");
        set(c.right, r, "names");
        if (l >= 0 && r >= 0) break;
      }
    }
  }
  // Toe ends: the End Site (or first child) below each toe.
  for (auto [toe, end] : {std::pair{role::left_toe, role::left_toe_end}, std::pair{role::right_toe, role::right_toe_end}}) {
    if (out.has(toe) && !out.has(end)) set(end, first_child(s, out[toe]), "");
  }
  bool mapped = false;
  for (const auto& c : conventions) mapped = mapped || c == "mapping";
  out.convention = mapped ? "mapping" : convention_of_skeleton(s);
  return out;
}

namespace {
// The skeleton's joint names for a message: the first 40, then how many more (a 10,000-joint
// skeleton made this list one 69 KB line).
std::string joint_names_for_message(const skeleton& s) {
  constexpr std::size_t k_shown = 40;
  std::string names;
  std::size_t listed = 0, joints = 0;
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    if (s.end_site[i]) continue;
    ++joints;
    if (listed == k_shown) continue;
    names += (names.empty() ? "" : ", ") + s.names[i];
    ++listed;
  }
  if (joints > listed) names += " and " + std::to_string(joints - listed) + " more (dancecut info --json lists them)";
  return names;
}
}  // namespace

status check_joint_mapping(const skeleton& s, const joint_mapping& mapping) {
  for (const auto& [r, name] : mapping.entries) {
    if (s.find(name) >= 0 || find_joint(s, name) >= 0) continue;
    return make_error(error_code::value, "the --joints mapping gives " + std::string(role_name(r)) + " = \"" + name +
                                             "\", but the file has no joint of that name. Joints in the file: " +
                                             joint_names_for_message(s));
  }
  return ok_status();
}

status require_roles(const skeleton& s, const body_roles& roles, std::span<const role> needed) {
  std::string missing;
  for (role r : needed) {
    if (!roles.has(r)) missing += (missing.empty() ? "" : ", ") + std::string(role_name(r));
  }
  if (missing.empty()) return ok_status();
  const std::string names = joint_names_for_message(s);
  return make_error(error_code::missing,
                    "cannot find the joint(s) for: " + missing + ". Joints in the file: " + names +
                        ". Map them with --joints FILE.json, a JSON object from role to joint name, e.g. "
                        "{\"left_elbow\": \"L_Elbow\", \"right_toe\": \"R_Toe\"} (roles: hips, chest, neck, head, "
                        "left_/right_ shoulder, elbow, wrist, hip, knee, ankle, toe, toe_end).");
}

namespace {
int up_of(const Eigen::Vector3d& d);
void guess_unit(body_measures& out);
}  // namespace

body_measures measure_body(const skeleton& s, const body_roles& roles) {
  body_measures out;
  const std::size_t n = s.num_points();
  std::vector<Eigen::Vector3d> rest(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d off(s.offsets[i][0], s.offsets[i][1], s.offsets[i][2]);
    rest[i] = s.parents[i] < 0 ? off : rest[static_cast<std::size_t>(s.parents[i])] + off;
  }
  if (n == 0) return out;
  Eigen::Vector3d lo = rest[0], hi = rest[0];
  for (const auto& p : rest) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d extent = hi - lo;
  // Up axis: the axis from the toes to the head, when those roles exist; else the longest extent
  // among Y and Z (a T-pose is wider along X than tall, so X is never taken as up).
  int up = 1;
  const int head = roles.has(role::head) ? roles[role::head] : -1;
  const int ltoe = roles.has(role::left_toe) ? roles[role::left_toe] : (roles.has(role::left_ankle) ? roles[role::left_ankle] : -1);
  if (head >= 0 && ltoe >= 0) {
    up = up_of(rest[static_cast<std::size_t>(head)] - rest[static_cast<std::size_t>(ltoe)]);
  } else {
    up = extent.z() > extent.y() ? 2 : 1;
  }
  out.up = static_cast<axis>(up);
  // Height: from the lowest point to the highest along up (End Sites included: the head top).
  out.height = extent[up];
  // Leg length: hip -> knee -> ankle per side.
  auto bone = [&](role a, role b) -> double {
    if (!roles.has(a) || !roles.has(b)) return 0.0;
    return (rest[static_cast<std::size_t>(roles[a])] - rest[static_cast<std::size_t>(roles[b])]).norm();
  };
  const double left = bone(role::left_hip, role::left_knee) + bone(role::left_knee, role::left_ankle);
  const double right = bone(role::right_hip, role::right_knee) + bone(role::right_knee, role::right_ankle);
  if (left > 0 && right > 0) out.leg_length = 0.5 * (left + right);
  else out.leg_length = std::max(left, right);
  if (out.leg_length <= 0.0) out.leg_length = 0.45 * out.height;  // anthropometric ratio (Winter 2009: 0.485-0.53 H incl. foot)
  guess_unit(out);
  return out;
}

namespace {
// The up axis of points along `d` (head minus feet): the axis of its largest component.
int up_of(const Eigen::Vector3d& d) {
  int up = std::abs(d.z()) > std::abs(d.y()) ? 2 : 1;
  if (std::abs(d.x()) > std::max(std::abs(d.y()), std::abs(d.z()))) up = 0;
  return up;
}
}  // namespace

namespace {
void guess_unit(body_measures& out) {
  // Units from the height, for an adult of 1.2-2.2 m; the closest to 1.65 m wins.
  struct unit { const char* name; double to_m; };
  static constexpr unit units[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"inch", 0.0254}, {"cmu", 0.0254 / 0.45}};
  out.unit_guess = "unknown";
  double best = 1e9;
  for (const auto& u : units) {
    const double h_m = out.height * u.to_m;
    if (h_m >= 1.2 && h_m <= 2.2) {
      const double miss = std::abs(std::log(h_m / 1.65));
      if (miss < best) {
        best = miss;
        out.unit_guess = u.name;
        out.unit_to_m = u.to_m;
      }
    }
  }
}
}  // namespace

body_measures measure_body(const motion& m, const body_roles& roles) {
  const skeleton& s = m.skeleton;
  body_measures rest = measure_body(s, roles);
  const int head = roles.has(role::head) ? roles[role::head] : -1;
  std::vector<int> feet;
  for (role r : {role::left_toe, role::right_toe, role::left_ankle, role::right_ankle, role::left_toe_end, role::right_toe_end}) {
    if (roles.has(r)) feet.push_back(roles[r]);
  }
  if (head < 0 || feet.empty() || m.num_frames == 0) return rest;
  // The head top: the End Site (or first child) below the head when there is one.
  int top = head;
  for (std::size_t i = static_cast<std::size_t>(head) + 1; i < s.num_points(); ++i) {
    if (s.parents[i] == head) {
      top = static_cast<int>(i);
      break;
    }
  }
  // Is the rest pose a standing body? Its head must stand above its feet along its up axis by
  // more than half its extent there.
  std::vector<Eigen::Vector3d> pos(s.num_points());
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    const Eigen::Vector3d off(s.offsets[i][0], s.offsets[i][1], s.offsets[i][2]);
    pos[i] = s.parents[i] < 0 ? off : pos[static_cast<std::size_t>(s.parents[i])] + off;
  }
  const int rest_up = static_cast<int>(rest.up);
  double lowest_foot = pos[static_cast<std::size_t>(feet[0])][rest_up];
  for (int f : feet) lowest_foot = std::min(lowest_foot, pos[static_cast<std::size_t>(f)][rest_up]);
  const double rest_rise = pos[static_cast<std::size_t>(top)][rest_up] - lowest_foot;
  if (rest.up != axis::x && rest_rise > 0.5 * rest.height) return rest;

  // Measure the poses instead: up to 200 frames spread over the motion.
  body_measures out = rest;
  out.from_rest_pose = false;
  const std::size_t samples = std::min<std::size_t>(200, m.num_frames);
  std::vector<Eigen::Quaterniond> rot(s.num_points());
  std::vector<std::vector<Eigen::Vector3d>> posed;
  Eigen::Vector3d mean_rise = Eigen::Vector3d::Zero();
  const fk_plan plan(s);
  for (std::size_t k = 0; k < samples; ++k) {
    const std::size_t f = samples > 1 ? k * (m.num_frames - 1) / (samples - 1) : 0;
    plan.run(m.frame(f), pos, rot);
    Eigen::Vector3d foot = Eigen::Vector3d::Zero();
    for (int p : feet) foot += pos[static_cast<std::size_t>(p)];
    foot /= static_cast<double>(feet.size());
    mean_rise += pos[static_cast<std::size_t>(top)] - foot;
    posed.push_back(pos);
  }
  const int up = up_of(mean_rise);
  out.up = static_cast<axis>(up);
  const double sign = mean_rise[up] >= 0.0 ? 1.0 : -1.0;
  double height = 0.0;
  for (const auto& p : posed) {
    double low = sign * p[static_cast<std::size_t>(feet[0])][up];
    for (int f : feet) low = std::min(low, sign * p[static_cast<std::size_t>(f)][up]);
    height = std::max(height, sign * p[static_cast<std::size_t>(top)][up] - low);
  }
  out.height = height;
  if (rest.leg_length <= 0.0 || rest.leg_length == 0.45 * rest.height) out.leg_length = 0.45 * height;
  out.unit_guess = "unknown";
  out.unit_to_m = 0.0;
  guess_unit(out);
  return out;
}

reference_pose detect_reference_pose(const motion& m) {
  reference_pose out;
  const skeleton& s = m.skeleton;
  if (m.num_frames < 3) {
    out.reason = "fewer than 3 frames";
    return out;
  }
  // Mean absolute change of the rotation channels (degrees) between two frames.
  auto rot_change = [&](std::size_t a, std::size_t b) {
    double sum = 0.0;
    std::size_t n = 0;
    auto fa = m.frame(a), fb = m.frame(b);
    for (std::size_t c = 0; c < s.num_channels(); ++c) {
      if (!is_rotation(s.channels[c])) continue;
      double d = std::abs(fa[c] - fb[c]);
      d = std::fmod(d, 360.0);
      sum += std::min(d, 360.0 - d);
      ++n;
    }
    return n ? sum / static_cast<double>(n) : 0.0;
  };
  // How zero frame 0's rotations are (non-root joints).
  double max_rot0 = 0.0;
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    if (s.parents[i] < 0) continue;
    for (std::size_t c = 0; c < s.channel_count[i]; ++c) {
      const std::size_t k = s.channel_begin[i] + c;
      if (is_rotation(s.channels[k])) max_rot0 = std::max(max_rot0, std::abs(m.frame(0)[k]));
    }
  }
  const double jump01 = rot_change(0, 1);
  // Typical frame-to-frame change: median over the first 200 frames after frame 1.
  std::vector<double> steps;
  for (std::size_t f = 1; f + 1 < m.num_frames && steps.size() < 200; ++f) steps.push_back(rot_change(f, f + 1));
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  const double typical = steps.empty() ? 0.0 : steps[steps.size() / 2];
  // Frame 0 is a reference pose when its joint rotations are all zero (a bind pose written as
  // zeros: Perfume, many exporters) and the motion leaves it at once, or when the step from
  // frame 0 to 1 is far larger (20x, and over 2 degrees on average) than the motion's usual step.
  char buf[200];
  if (max_rot0 < 1e-6 && jump01 > 0.5) {
    out.present = true;
    std::snprintf(buf, sizeof buf, "frame 0 has every joint rotation at 0 (a bind/T-pose) and frame 1 differs by %.1f deg on average", jump01);
  } else if (jump01 > 2.0 && jump01 > 20.0 * std::max(typical, 1e-3)) {
    out.present = true;
    std::snprintf(buf, sizeof buf, "frame 0 -> 1 changes %.1f deg on average, %.0fx the usual %.2f deg per frame", jump01,
                  jump01 / std::max(typical, 1e-3), typical);
  } else {
    std::snprintf(buf, sizeof buf, "frame 0 -> 1 changes %.2f deg on average (usual %.2f): continuous", jump01, typical);
  }
  out.reason = buf;
  out.frame = 0;
  return out;
}

}  // namespace dancecut
