#include "dancecut/skeleton/body.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "body_structure.h"

#include "dancecut/core/input_file.h"

namespace dancecut {

namespace {

constexpr std::array<std::string_view, k_num_roles> k_role_names = {
    "hips",        "chest",     "neck",       "head",        "left_shoulder", "left_elbow",     "left_wrist",
    "left_hip",    "left_knee", "left_ankle", "left_toe",    "left_toe_end",  "right_shoulder", "right_elbow",
    "right_wrist", "right_hip", "right_knee", "right_ankle", "right_toe",     "right_toe_end"};

// A joint name split into its side and its core: "mixamorig:LeftForeArm" -> ('L', "forearm"),
// "CC_Base_R_Calf" -> ('R', "calf"), "DEF-thigh.L" -> ('L', "thigh"), "左ひじ" -> ('L', "ひじ"),
// "lShldr" -> ('L', "shldr"), "hips_JNT" -> (0, "hips"). The core is lower case without
// separators ("_", ".", " ", "-"); Japanese stays as written (UTF-8).
struct parsed_name {
  char side = 0;  // 'L', 'R' or 0
  std::string core;
};

bool ieq_prefix(std::string_view s, std::string_view p) {
  if (s.size() < p.size()) return false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(s[i])) != std::tolower(static_cast<unsigned char>(p[i])))
      return false;
  }
  return true;
}
bool ieq_suffix(std::string_view s, std::string_view p) {
  return s.size() >= p.size() && ieq_prefix(s.substr(s.size() - p.size()), p);
}

std::string core_of(std::string_view t) {
  std::string c;
  for (char ch : t) {
    if (ch == '_' || ch == '.' || ch == ' ' || ch == '-') continue;
    c.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(ch))));
  }
  return c;
}

// CMU's ASF bone names, written with a bare l/r prefix: lfemur, rtibia, lhumerus...
bool is_asf_core(std::string_view c) {
  for (const char* k : {"femur", "tibia", "foot", "toes", "humerus", "radius", "wrist", "hand", "clavicle",
                        "fingers", "thumb", "hipjoint"}) {
    if (c == k) return true;
  }
  return false;
}

constexpr std::string_view k_jp_left = "\xe5\xb7\xa6";   // 左
constexpr std::string_view k_jp_right = "\xe5\x8f\xb3";  // 右

parsed_name parse_name(std::string_view t) {
  const auto cut = t.find_last_of(":|");
  if (cut != std::string_view::npos) t.remove_prefix(cut + 1);
  bool vrm = false;
  for (bool again = true; again;) {
    again = false;
    for (std::string_view p :
         {"DEF-", "ORG-", "CC_Base_", "J_Bip_", "Bip01_", "Bip01 ", "Bip001_", "Bip001 "}) {
      if (ieq_prefix(t, p) && t.size() > p.size()) {
        vrm = vrm || p == "J_Bip_";
        t.remove_prefix(p.size());
        again = true;
      }
    }
    if (ieq_prefix(t, "mixamorig") && t.size() > 9) {
      t.remove_prefix(9);
      while (!t.empty() && std::isdigit(static_cast<unsigned char>(t[0]))) t.remove_prefix(1);
      if (!t.empty() && t[0] == '_') t.remove_prefix(1);
      again = true;
    }
  }
  if (ieq_suffix(t, "_jnt") && t.size() > 4) t.remove_suffix(4);
  if (vrm && ieq_prefix(t, "C_")) t.remove_prefix(2);
  parsed_name out;
  auto sep = [](char ch) { return ch == '_' || ch == '.' || ch == ' ' || ch == '-'; };
  if (ieq_prefix(t, "left") && t.size() > 4) {
    out.side = 'L';
    t.remove_prefix(4);
  } else if (ieq_prefix(t, "right") && t.size() > 5) {
    out.side = 'R';
    t.remove_prefix(5);
  } else if (t.size() > 2 && (t[0] == 'L' || t[0] == 'l' || t[0] == 'R' || t[0] == 'r') && sep(t[1])) {
    out.side = static_cast<char>(std::toupper(static_cast<unsigned char>(t[0])));
    t.remove_prefix(2);
  } else if (t.size() > 2 && sep(t[t.size() - 2]) &&
             (t.back() == 'L' || t.back() == 'l' || t.back() == 'R' || t.back() == 'r')) {
    out.side = static_cast<char>(std::toupper(static_cast<unsigned char>(t.back())));
    t.remove_suffix(2);
  } else if (t.size() > 3 && t.substr(0, 3) == k_jp_left) {
    out.side = 'L';
    t.remove_prefix(3);
  } else if (t.size() > 3 && t.substr(0, 3) == k_jp_right) {
    out.side = 'R';
    t.remove_prefix(3);
  } else if (t.size() > 2 && (t[0] == 'L' || t[0] == 'l' || t[0] == 'R' || t[0] == 'r') &&
             std::isupper(static_cast<unsigned char>(t[1]))) {
    out.side = static_cast<char>(std::toupper(static_cast<unsigned char>(t[0])));  // lShldr, LHipJoint
    t.remove_prefix(1);
  } else if (t.size() > 2 && (t[0] == 'l' || t[0] == 'r') && is_asf_core(core_of(t.substr(1)))) {
    out.side = static_cast<char>(std::toupper(static_cast<unsigned char>(t[0])));  // lfemur, rtibia
    t.remove_prefix(1);
  }
  out.core = core_of(t);
  return out;
}

// The cores of every family, per role, best first (docs/conventions.md has the table).
struct core_list {
  role r;
  std::vector<std::string_view> cores;
};

const std::vector<core_list>& center_cores() {
  static const std::vector<core_list> c = {
      {role::hips,
       {"hips", "pelvis", "root", "jointroot", "hip", "\xe4\xb8\x8b\xe5\x8d\x8a\xe8\xba\xab" /* 下半身 */,
        "lowerbody", "\xe3\x82\xbb\xe3\x83\xb3\xe3\x82\xbf\xe3\x83\xbc" /* センター */, "center"}},
      {role::chest,
       {"chest", "spine1", "spine2", "upperchest", "chest2", "spine", "torso", "spine3", "thorax",
        "chestupper", "chestlower", "\xe4\xb8\x8a\xe5\x8d\x8a\xe8\xba\xab\x32" /* 上半身2 */, "upperbody2",
        "\xe4\xb8\x8a\xe5\x8d\x8a\xe8\xba\xab" /* 上半身 */, "upperbody", "spine02", "spine01", "upperback"}},
      {role::neck,
       {"neck", "neck1", "lowerneck", "necklower", "neck01", "\xe9\xa6\x96" /* 首 */, "necktwist01"}},
      {role::head, {"head", "\xe9\xa0\xad" /* 頭 */}},
  };
  return c;
}

// Rigify's spine is one chain: spine (the hips), spine.001-.003, spine.004-.005 (neck), spine.006.
const std::vector<core_list>& rigify_center_cores() {
  static const std::vector<core_list> c = {{role::hips, {"spine"}},
                                           {role::chest, {"spine003"}},
                                           {role::neck, {"spine004"}},
                                           {role::head, {"spine006"}}};
  return c;
}

struct side_cores {
  role left, right;
  std::vector<std::string_view> cores;
};

// "shoulder" (the upper arm in Perfume, the clavicle elsewhere) and "leg" (the shin in CMU, the
// thigh in MMD's English names) are resolved after these.
const std::vector<side_cores>& sided_cores() {
  static const std::vector<side_cores> c = {
      {role::left_shoulder,
       role::right_shoulder,
       {"arm", "upperarm", "uparm", "humerus", "shldr", "shldrbend", "\xe8\x85\x95" /* 腕 */}},
      {role::left_elbow,
       role::right_elbow,
       {"elbow", "forearm", "lowerarm", "lowarm", "radius", "forearmbend",
        "\xe3\x81\xb2\xe3\x81\x98" /* ひじ */}},
      {role::left_wrist, role::right_wrist, {"wrist", "hand", "\xe6\x89\x8b\xe9\xa6\x96" /* 手首 */}},
      {role::left_hip,
       role::right_hip,
       {"upleg", "upperleg", "thigh", "thighbend", "femur", "hip", "\xe8\xb6\xb3" /* 足 */}},
      {role::left_knee,
       role::right_knee,
       {"knee", "lowerleg", "lowleg", "shin", "calf", "tibia", "\xe3\x81\xb2\xe3\x81\x96" /* ひざ */}},
      {role::left_ankle, role::right_ankle, {"ankle", "foot", "\xe8\xb6\xb3\xe9\xa6\x96" /* 足首 */}},
      {role::left_toe,
       role::right_toe,
       {"toe", "toebase", "toes", "\xe3\x81\xa4\xe3\x81\xbe\xe5\x85\x88" /* つま先 */,
        "\xe8\xb6\xb3\xe5\x85\x88\x65\x78" /* 足先ex */}},
  };
  return c;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return out;
}

// Index of the first non-End-Site point whose name, without letter case and namespace prefix,
// is `name` (for --joints values).
int find_joint(const skeleton& s, std::string_view name) {
  std::string want = lower(name);
  if (const auto c = want.find_last_of(':'); c != std::string::npos) want.erase(0, c + 1);
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    if (s.end_site[i]) continue;
    std::string_view n = s.names[i];
    if (const auto c = n.find_last_of(':'); c != std::string_view::npos) n.remove_prefix(c + 1);
    if (lower(n) == want) return static_cast<int>(i);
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

bool is_ancestor(const skeleton& s, int a, int b) {
  for (int x = b; x >= 0; x = s.parents[static_cast<std::size_t>(x)]) {
    if (x == a) return true;
  }
  return false;
}

// The family of a skeleton's names, from its markers and its elbow.
role_convention convention_of(const skeleton& s, const std::vector<parsed_name>& parsed) {
  bool any_jp = false, any_rigify = false, mmd_en = false;
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    const std::string& n = s.names[i];
    const std::string l = lower(n);
    if (l.find("mixamorig") != std::string::npos) return role_convention::mixamo;
    if (l.find("cc_base_") != std::string::npos) return role_convention::iclone;
    if (l.find("j_bip_") != std::string::npos) return role_convention::vrm;
    if (ieq_suffix(l, "_jnt")) return role_convention::deepmotion;
    if (l.rfind("def-", 0) == 0 || l.rfind("org-", 0) == 0 || l.find("upper_arm.") != std::string::npos ||
        l.find("spine.00") != std::string::npos)
      any_rigify = true;
    if (n.find(k_jp_left) != std::string::npos || n.find(k_jp_right) != std::string::npos ||
        n.find("\xe4\xb8\x8a\xe5\x8d\x8a\xe8\xba\xab") != std::string::npos)
      any_jp = true;
    if (l == "elbow_l" || l == "knee_l" || l == "upper body") mmd_en = true;
  }
  if (any_rigify) return role_convention::rigify;
  if (any_jp || mmd_en) return role_convention::mmd;
  auto has = [&](char side, std::string_view core, bool exact_case_name = false, std::string_view name = {}) {
    for (std::size_t i = 0; i < parsed.size(); ++i) {
      if (s.end_site[i]) continue;
      if (exact_case_name) {
        if (lower(s.names[i]) == lower(name)) return true;
      } else if (parsed[i].side == side && parsed[i].core == core) {
        return true;
      }
    }
    return false;
  };
  if (has('L', "elbow")) return role_convention::perfume;
  if (has('L', "radius") || has('L', "humerus") || has('L', "femur")) return role_convention::cmu_asf;
  if (has('L', "shldr") || has('L', "shldrbend")) return role_convention::poser_daz;
  if (has(0, {}, true, "LowerArm_L")) return role_convention::bandai_namco;
  if (has(0, {}, true, "LeftLowerArm") || has(0, {}, true, "LeftUpperLeg")) return role_convention::unity;
  if (has('L', "forearm")) return role_convention::cmu;
  return role_convention::other;
}

}  // namespace

std::string_view role_name(role r) { return k_role_names[static_cast<std::size_t>(r)]; }

std::optional<role> role_from_name(std::string_view name) {
  for (std::size_t i = 0; i < k_num_roles; ++i) {
    if (k_role_names[i] == name) return static_cast<role>(i);
  }
  return std::nullopt;
}

std::string_view convention_name(role_convention c) {
  switch (c) {
    case role_convention::other:
      return "other";
    case role_convention::perfume:
      return "perfume";
    case role_convention::cmu:
      return "cmu";
    case role_convention::cmu_asf:
      return "cmu_asf";
    case role_convention::bandai_namco:
      return "bandai_namco";
    case role_convention::mixamo:
      return "mixamo";
    case role_convention::poser_daz:
      return "poser_daz";
    case role_convention::iclone:
      return "iclone";
    case role_convention::deepmotion:
      return "deepmotion";
    case role_convention::unity:
      return "unity";
    case role_convention::vrm:
      return "vrm";
    case role_convention::mmd:
      return "mmd";
    case role_convention::rigify:
      return "rigify";
    case role_convention::structure:
      return "structure";
    case role_convention::mapping:
      return "mapping";
  }
  return "other";
}

std::string_view role_source_name(role_source s) {
  switch (s) {
    case role_source::none:
      return "none";
    case role_source::mapping:
      return "mapping";
    case role_source::name_table:
      return "name table";
    case role_source::structure:
      return "structure";
  }
  return "none";
}

result<joint_mapping> read_joint_mapping(const std::filesystem::path& path) {
  auto text = read_input_file(path, "a JSON joint mapping");
  if (!text) return std::move(text).take_error();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::parse_error& ex) {
    return with_file(make_error(error_code::syntax, std::string("not valid JSON: ") + ex.what()),
                     path.string());
  }
  if (!j.is_object()) {
    return with_file(make_error(error_code::syntax,
                                "expected a JSON object mapping role names to joint names, "
                                "e.g. {\"left_elbow\": \"L_Elbow\"}"),
                     path.string());
  }
  joint_mapping m;
  for (auto it = j.begin(); it != j.end(); ++it) {
    auto r = role_from_name(it.key());
    if (!r) {
      std::string known;
      for (auto n : k_role_names) known += (known.empty() ? "" : ", ") + std::string(n);
      return with_file(
          make_error(error_code::value, "unknown role '" + it.key() + "'; expected one of: " + known),
          path.string());
    }
    if (!it.value().is_string()) {
      return with_file(
          make_error(error_code::value, "role '" + it.key() + "' must map to a joint name (a string)"),
          path.string());
    }
    m.entries.emplace_back(*r, it.value().get<std::string>());
  }
  return m;
}

namespace {

constexpr std::array<std::pair<role, role>, 8> k_sided = {{{role::left_shoulder, role::right_shoulder},
                                                           {role::left_elbow, role::right_elbow},
                                                           {role::left_wrist, role::right_wrist},
                                                           {role::left_hip, role::right_hip},
                                                           {role::left_knee, role::right_knee},
                                                           {role::left_ankle, role::right_ankle},
                                                           {role::left_toe, role::right_toe},
                                                           {role::left_toe_end, role::right_toe_end}}};

// Roles from the name tables (source name_table), into `out` where not yet set.
void find_by_names(const skeleton& s, body_roles& out) {
  std::vector<parsed_name> parsed(s.num_points());
  for (std::size_t i = 0; i < s.num_points(); ++i) parsed[i] = parse_name(s.names[i]);
  const role_convention conv = convention_of(s, parsed);
  out.convention = conv;
  auto find = [&](char side, std::string_view core) {
    for (std::size_t i = 0; i < s.num_points(); ++i) {
      if (!s.end_site[i] && parsed[i].side == side && parsed[i].core == core) return static_cast<int>(i);
    }
    return -1;
  };
  auto set = [&](role r, int p) {
    const auto k = static_cast<std::size_t>(r);
    if (p < 0 || out.point[k] >= 0) return;
    out.point[k] = p;
    out.source[k] = role_source::name_table;
    out.confidence[k] = 1.0;
  };
  for (const auto& c : conv == role_convention::rigify ? rigify_center_cores() : center_cores()) {
    for (auto core : c.cores) {
      if (const int p = find(0, core); p >= 0) {
        set(c.r, p);
        break;
      }
    }
  }
  // Which core found each sided role, to resolve "shoulder" and "leg".
  std::array<std::string_view, k_num_roles> via{};
  for (const auto& c : sided_cores()) {
    for (const auto& [r, side] : {std::pair{c.left, 'L'}, std::pair{c.right, 'R'}}) {
      for (auto core : c.cores) {
        const int p = find(side, core);
        if (p < 0) continue;
        if (out.point[static_cast<std::size_t>(r)] < 0) via[static_cast<std::size_t>(r)] = core;
        set(r, p);
        break;
      }
    }
  }
  for (const auto& [r, side] : {std::pair{role::left_shoulder, 'L'}, std::pair{role::right_shoulder, 'R'}}) {
    const role elbow = r == role::left_shoulder ? role::left_elbow : role::right_elbow;
    // Perfume: Collar -> Shoulder (the upper arm) -> Elbow; elsewhere "Shoulder" is the clavicle.
    if (via[static_cast<std::size_t>(elbow)] == "elbow") set(r, find(side, "shoulder"));
  }
  for (const auto& [hip, knee, side] : {std::tuple{role::left_hip, role::left_knee, 'L'},
                                        std::tuple{role::right_hip, role::right_knee, 'R'}}) {
    // CMU: UpLeg -> Leg (the shin); MMD English: leg (the thigh) -> knee.
    if (out.point[static_cast<std::size_t>(hip)] >= 0)
      set(knee, find(side, "leg"));
    else if (via[static_cast<std::size_t>(knee)] == "knee")
      set(hip, find(side, "leg"));
  }
}

// The name-table and mapping roles agree with the structure's at role r: the same point, or for
// the chest any joint of the spine between the pelvis and the structure's chest.
bool agrees(const skeleton& s, const body_roles& out, const detail::structure_roles& sr, role r) {
  const int mine = out[r], theirs = sr.point[static_cast<std::size_t>(r)];
  if (theirs < 0 || mine == theirs) return true;
  if (r == role::chest && out.has(role::hips))
    return is_ancestor(s, out[role::hips], mine) && is_ancestor(s, mine, theirs);
  return false;
}

body_roles find_roles(const skeleton& s, const joint_mapping* mapping, const motion* m) {
  body_roles out;
  out.point.fill(-1);
  out.source.fill(role_source::none);
  out.confidence.fill(0.0);
  bool mapped = false;
  if (mapping) {
    for (const auto& [r, name] : mapping->entries) {
      int p = s.find(name);
      if (p < 0) p = find_joint(s, name);
      const auto k = static_cast<std::size_t>(r);
      if (p < 0 || out.point[k] >= 0) continue;
      out.point[k] = p;
      out.source[k] = role_source::mapping;
      out.confidence[k] = 1.0;
      mapped = true;
    }
  }
  find_by_names(s, out);
  const role_convention names_conv = out.convention;
  // Toe ends: the End Site (or first child) below each toe, found the way the toe was.
  auto toe_ends = [&] {
    for (auto [toe, end] :
         {std::pair{role::left_toe, role::left_toe_end}, std::pair{role::right_toe, role::right_toe_end}}) {
      const auto t = static_cast<std::size_t>(toe), e = static_cast<std::size_t>(end);
      if (out.point[t] < 0 || out.point[e] >= 0) continue;
      out.point[e] = first_child(s, out.point[t]);
      if (out.point[e] >= 0) {
        out.source[e] = out.source[t];
        out.confidence[e] = out.confidence[t];
      }
    }
  };
  toe_ends();

  // The structure: on the rest pose, or on the motion's poses when the rest pose is no standing body.
  detail::pose_set poses = detail::rest_poses(s);
  detail::structure_roles sr = detail::find_roles_by_structure(s, poses);
  if (!sr.standing && m && m->num_frames > 0) {
    detail::pose_set moving = detail::sampled_poses(*m, 32);
    detail::structure_roles from_motion = detail::find_roles_by_structure(s, moving);
    if (from_motion.humanoid && (!sr.humanoid || from_motion.standing)) {
      sr = std::move(from_motion);
      poses = std::move(moving);
      out.structure_from_motion = true;
    }
  }
  out.humanoid = sr.humanoid;
  out.structure_note = sr.note;

  // Left and right of the names against the body: a mirrored file keeps its names on the other side.
  auto named = [&](role r) { return out.has(r) && out.source_of(r) == role_source::name_table; };
  if (sr.humanoid && sr.standing && named(role::left_hip) && named(role::right_hip) &&
      named(role::left_ankle) && named(role::right_ankle) && out.has(role::hips)) {
    const int up = out.has(role::chest)  ? out[role::chest]
                   : out.has(role::neck) ? out[role::neck]
                                         : out[role::head];
    const double score =
        up < 0 ? 0.0
               : detail::left_side_score(s, poses, out[role::hips], up, out[role::left_hip],
                                         out[role::right_hip], out[role::left_ankle], out[role::right_ankle],
                                         out[role::left_toe], out[role::right_toe]);
    if (score < -0.5) {
      out.sides_from_geometry = true;
      for (auto [l, r] : k_sided) {
        const auto a = static_cast<std::size_t>(l), b = static_cast<std::size_t>(r);
        if (out.source[a] == role_source::mapping || out.source[b] == role_source::mapping) continue;
        std::swap(out.point[a], out.point[b]);
        std::swap(out.source[a], out.source[b]);
        std::swap(out.confidence[a], out.confidence[b]);
      }
      char buf[160];
      std::snprintf(buf, sizeof buf, "; the names' left is the body's right (%.2f): sides follow the body",
                    score);
      out.structure_note += buf;
    }
  }
  // Names the structure contradicts are less sure; roles the names left are the structure's.
  bool any_structure = false;
  for (std::size_t k = 0; k < k_num_roles; ++k) {
    const auto r = static_cast<role>(k);
    if (out.point[k] >= 0) {
      if (sr.humanoid && out.source[k] == role_source::name_table && !agrees(s, out, sr, r))
        out.confidence[k] = 0.8;
      continue;
    }
    if (!sr.humanoid || sr.point[k] < 0) continue;
    out.point[k] = sr.point[k];
    out.source[k] = role_source::structure;
    out.confidence[k] = sr.confidence[k];
    any_structure = true;
  }
  toe_ends();
  if (mapped)
    out.convention = role_convention::mapping;
  else if (names_conv == role_convention::other && any_structure)
    out.convention = role_convention::structure;
  return out;
}

}  // namespace

body_roles find_body_roles(const skeleton& s, const joint_mapping* mapping) {
  return find_roles(s, mapping, nullptr);
}

body_roles find_body_roles(const motion& m, const joint_mapping* mapping) {
  return find_roles(m.skeleton, mapping, &m);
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
  const int ltoe = roles.has(role::left_toe) ? roles[role::left_toe]
                                             : (roles.has(role::left_ankle) ? roles[role::left_ankle] : -1);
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
  if (left > 0 && right > 0)
    out.leg_length = 0.5 * (left + right);
  else
    out.leg_length = std::max(left, right);
  if (out.leg_length <= 0.0)
    out.leg_length = 0.45 * out.height;  // anthropometric ratio (Winter 2009: 0.485-0.53 H incl. foot)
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
  struct unit {
    const char* name;
    double to_m;
  };
  static constexpr unit units[] = {
      {"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"inch", 0.0254}, {"cmu", 0.0254 / 0.45}};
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
  for (role r : {role::left_toe, role::right_toe, role::left_ankle, role::right_ankle, role::left_toe_end,
                 role::right_toe_end}) {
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
  for (std::size_t f = 1; f + 1 < m.num_frames && steps.size() < 200; ++f)
    steps.push_back(rot_change(f, f + 1));
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  const double typical = steps.empty() ? 0.0 : steps[steps.size() / 2];
  // Frame 0 is a reference pose when its joint rotations are all zero (a bind pose written as
  // zeros: Perfume, many exporters) and the motion leaves it at once, or when the step from
  // frame 0 to 1 is far larger (20x, and over 2 degrees on average) than the motion's usual step.
  char buf[200];
  if (max_rot0 < 1e-6 && jump01 > 0.5) {
    out.present = true;
    std::snprintf(
        buf, sizeof buf,
        "frame 0 has every joint rotation at 0 (a bind/T-pose) and frame 1 differs by %.1f deg on average",
        jump01);
  } else if (jump01 > 2.0 && jump01 > 20.0 * std::max(typical, 1e-3)) {
    out.present = true;
    std::snprintf(buf, sizeof buf,
                  "frame 0 -> 1 changes %.1f deg on average, %.0fx the usual %.2f deg per frame", jump01,
                  jump01 / std::max(typical, 1e-3), typical);
  } else {
    std::snprintf(buf, sizeof buf, "frame 0 -> 1 changes %.2f deg on average (usual %.2f): continuous",
                  jump01, typical);
  }
  out.reason = buf;
  out.frame = 0;
  return out;
}

}  // namespace dancecut
