// Body roles on every skeleton family (names and structure as those tools write them), on renamed
// copies of the shared takes (structure alone) and on mirrored copies (sides from the body).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "dancecut/bvh/reader.h"
#include "dancecut/skeleton/body.h"
#include "test_support.h"

namespace dancecut {
namespace {

// A standing humanoid in centimetres, Y up, facing +Z, its left at +X, built from per-family
// names. "{S}" in a name is replaced by the side's spelling.
struct family {
  const char* label;
  std::pair<const char*, const char*> side;  // spelling of left, right
  std::string hips, pelvis;                  // pelvis: a joint between the hips and the legs, or ""
  std::vector<std::string> spine;            // from the hips up; the arms and neck leave the last
  std::vector<std::string> neck;             // neck joints (may be empty), then head
  std::string head;
  std::string collar, upper_arm, forearm, hand;
  std::vector<std::string> fingers;  // children of the hand (each a 2-joint chain)
  std::string thigh, shin, foot, toe;
  std::string upper_arm_twist_inline;   // between upper arm and forearm (DAZ), or ""
  std::string upper_arm_twist_sibling;  // beside the forearm, under the upper arm (iClone), or ""
  std::string elbow_share_sibling;      // a ShareBone beside the forearm (iClone), or ""
  std::string thigh_twist_sibling;      // beside the shin, under the thigh (iClone), or ""
  role_convention convention;
};

std::string sided(const std::string& t, const char* side) {
  std::string s = t;
  const auto p = s.find("{S}");
  if (p != std::string::npos) s.replace(p, 3, side);
  return s;
}

motion build(const family& f) {
  motion m;
  skeleton& s = m.skeleton;
  const std::vector<channel> rot = {channel::z_rotation, channel::x_rotation, channel::y_rotation};
  const std::vector<channel> root_ch = {channel::x_position, channel::y_position, channel::z_position,
                                        channel::z_rotation, channel::x_rotation, channel::y_rotation};
  const int hips = s.add_point(f.hips, -1, {0, 95, 0}, false, root_ch);
  const int leg_parent = f.pelvis.empty() ? hips : s.add_point(f.pelvis, hips, {0, -2, 0}, false, rot);
  for (int k = 0; k < 2; ++k) {
    const char* side = k == 0 ? f.side.first : f.side.second;
    const double x = k == 0 ? 1.0 : -1.0;
    const int thigh = s.add_point(sided(f.thigh, side), leg_parent, {9 * x, -5, 0}, false, rot);
    const int shin = s.add_point(sided(f.shin, side), thigh, {0, -42, 0}, false, rot);
    if (!f.thigh_twist_sibling.empty()) {
      const int tw = s.add_point(sided(f.thigh_twist_sibling, side), thigh, {0, -20, 0}, false, rot);
      s.add_point(sided(f.thigh_twist_sibling, side) + "_End", tw, {0, -1, 0}, true, {});
    }
    const int foot = s.add_point(sided(f.foot, side), shin, {0, -40, 0}, false, rot);
    const int toe = s.add_point(sided(f.toe, side), foot, {0, -6, 13}, false, rot);
    s.add_point(sided(f.toe, side) + "_End", toe, {0, 0, 6}, true, {});
  }
  int top = hips;
  for (const auto& n : f.spine) top = s.add_point(n, top, {0, 12, -0.5}, false, rot);
  int h = top;
  for (const auto& n : f.neck) h = s.add_point(n, h, {0, 8, 0}, false, rot);
  h = s.add_point(f.head, h, {0, 10, 1}, false, rot);
  s.add_point(f.head + "_End", h, {0, 18, 0}, true, {});
  for (int k = 0; k < 2; ++k) {
    const char* side = k == 0 ? f.side.first : f.side.second;
    const double x = k == 0 ? 1.0 : -1.0;
    int p = top;
    if (!f.collar.empty()) p = s.add_point(sided(f.collar, side), p, {3 * x, 8, 0}, false, rot);
    const int upper = s.add_point(sided(f.upper_arm, side), p, {14 * x, 0, 0}, false, rot);
    int before_fore = upper;
    double fore_x = 28;
    if (!f.upper_arm_twist_inline.empty()) {
      before_fore = s.add_point(sided(f.upper_arm_twist_inline, side), upper, {12 * x, 0, 0}, false, rot);
      fore_x = 16;
    }
    if (!f.upper_arm_twist_sibling.empty()) {
      const int tw = s.add_point(sided(f.upper_arm_twist_sibling, side), upper, {10 * x, 0, 0}, false, rot);
      const int tw2 =
          s.add_point(sided(f.upper_arm_twist_sibling, side) + "2", tw, {10 * x, 0, 0}, false, rot);
      s.add_point(sided(f.upper_arm_twist_sibling, side) + "_End", tw2, {2 * x, 0, 0}, true, {});
    }
    if (!f.elbow_share_sibling.empty()) {
      const int sh = s.add_point(sided(f.elbow_share_sibling, side), upper, {fore_x * x, 0, 0}, false, rot);
      s.add_point(sided(f.elbow_share_sibling, side) + "_End", sh, {3 * x, 0, 0}, true, {});
    }
    const int fore = s.add_point(sided(f.forearm, side), before_fore, {fore_x * x, 0, 0}, false, rot);
    const int hand = s.add_point(sided(f.hand, side), fore, {25 * x, 0, 0}, false, rot);
    if (f.fingers.empty()) s.add_point(sided(f.hand, side) + "_End", hand, {8 * x, 0, 0}, true, {});
    double z = 3;
    for (const auto& fn : f.fingers) {
      const int f1 = s.add_point(sided(fn, side), hand, {8 * x, 0, z}, false, rot);
      const int f2 = s.add_point(sided(fn, side) + "2", f1, {3 * x, 0, 0}, false, rot);
      s.add_point(sided(fn, side) + "_End", f2, {2 * x, 0, 0}, true, {});
      z -= 1.5;
    }
  }
  m.frame_time_s = 1.0 / 30.0;
  m.num_frames = 2;
  m.values.assign(2 * s.num_channels(), 0.0);
  m.values[1] = 95.0;
  m.values[s.num_channels() + 1] = 95.0;
  return m;
}

std::string at(const motion& m, const body_roles& r, role x) {
  return r.has(x) ? m.skeleton.names[static_cast<std::size_t>(r[x])] : "<missing>";
}

const std::vector<std::string> k_fingers = {"{S}Thumb1", "{S}Index1", "{S}Mid1", "{S}Ring1", "{S}Pinky1"};

std::vector<family> families() {
  std::vector<family> f;
  // CMU's own ASF names (amc2bvh and most CMU conversions that keep them).
  f.push_back({"cmu_asf",
               {"l", "r"},
               "root",
               "",
               {"lowerback", "upperback", "thorax"},
               {"lowerneck", "upperneck"},
               "head",
               "{S}clavicle",
               "{S}humerus",
               "{S}radius",
               "{S}wrist",
               {"{S}hand", "{S}thumb"},
               "{S}femur",
               "{S}tibia",
               "{S}foot",
               "{S}toes",
               "",
               "",
               "",
               "",
               role_convention::cmu_asf});
  // Poser / DAZ: three.js' example and CMU's "daz-friendly" conversion; DAZ's inline twist bones.
  f.push_back({"poser",
               {"l", "r"},
               "hip",
               "",
               {"abdomen", "chest"},
               {"neck"},
               "head",
               "{S}Collar",
               "{S}Shldr",
               "{S}ForeArm",
               "{S}Hand",
               {},
               "{S}Thigh",
               "{S}Shin",
               "{S}Foot",
               "{S}Toe",
               "",
               "",
               "",
               "",
               role_convention::poser_daz});
  f.push_back({"daz_genesis",
               {"l", "r"},
               "hip",
               "pelvis",
               {"abdomenLower", "abdomenUpper", "chestLower", "chestUpper"},
               {"neckLower", "neckUpper"},
               "head",
               "{S}Collar",
               "{S}ShldrBend",
               "{S}ForearmBend",
               "{S}Hand",
               k_fingers,
               "{S}ThighBend",
               "{S}Shin",
               "{S}Foot",
               "{S}Toe",
               "{S}ShldrTwist",
               "",
               "",
               "",
               role_convention::poser_daz});
  // iClone / Character Creator: twist and ShareBone siblings beside the real bones.
  f.push_back({"iclone",
               {"L", "R"},
               "CC_Base_Hip",
               "CC_Base_Pelvis",
               {"CC_Base_Waist", "CC_Base_Spine01", "CC_Base_Spine02"},
               {"CC_Base_NeckTwist01", "CC_Base_NeckTwist02"},
               "CC_Base_Head",
               "CC_Base_{S}_Clavicle",
               "CC_Base_{S}_Upperarm",
               "CC_Base_{S}_Forearm",
               "CC_Base_{S}_Hand",
               {"CC_Base_{S}_Thumb1", "CC_Base_{S}_Index1", "CC_Base_{S}_Mid1"},
               "CC_Base_{S}_Thigh",
               "CC_Base_{S}_Calf",
               "CC_Base_{S}_Foot",
               "CC_Base_{S}_ToeBase",
               "",
               "CC_Base_{S}_UpperarmTwist01",
               "CC_Base_{S}_ElbowShareBone",
               "CC_Base_{S}_ThighTwist01",
               role_convention::iclone});
  f.push_back({"deepmotion",
               {"l", "r"},
               "hips_JNT",
               "",
               {"spine_JNT", "spine1_JNT", "spine2_JNT"},
               {"neck_JNT"},
               "head_JNT",
               "{S}_shoulder_JNT",
               "{S}_arm_JNT",
               "{S}_forearm_JNT",
               "{S}_hand_JNT",
               {},
               "{S}_upleg_JNT",
               "{S}_leg_JNT",
               "{S}_foot_JNT",
               "{S}_toebase_JNT",
               "",
               "",
               "",
               "",
               role_convention::deepmotion});
  f.push_back({"unity",
               {"Left", "Right"},
               "Hips",
               "",
               {"Spine", "Chest", "UpperChest"},
               {"Neck"},
               "Head",
               "{S}Shoulder",
               "{S}UpperArm",
               "{S}LowerArm",
               "{S}Hand",
               {},
               "{S}UpperLeg",
               "{S}LowerLeg",
               "{S}Foot",
               "{S}Toes",
               "",
               "",
               "",
               "",
               role_convention::unity});
  f.push_back({"vrm",
               {"L", "R"},
               "J_Bip_C_Hips",
               "",
               {"J_Bip_C_Spine", "J_Bip_C_Chest", "J_Bip_C_UpperChest"},
               {"J_Bip_C_Neck"},
               "J_Bip_C_Head",
               "J_Bip_{S}_Shoulder",
               "J_Bip_{S}_UpperArm",
               "J_Bip_{S}_LowerArm",
               "J_Bip_{S}_Hand",
               {"J_Bip_{S}_Thumb1", "J_Bip_{S}_Index1"},
               "J_Bip_{S}_UpperLeg",
               "J_Bip_{S}_LowerLeg",
               "J_Bip_{S}_Foot",
               "J_Bip_{S}_ToeBase",
               "",
               "",
               "",
               "",
               role_convention::vrm});
  // MMD: Japanese names (UTF-8), the arm twist inline.
  f.push_back({"mmd",
               {"\xe5\xb7\xa6", "\xe5\x8f\xb3"},
               "\xe4\xb8\x8b\xe5\x8d\x8a\xe8\xba\xab",
               "",
               {"\xe4\xb8\x8a\xe5\x8d\x8a\xe8\xba\xab", "\xe4\xb8\x8a\xe5\x8d\x8a\xe8\xba\xab\x32"},
               {"\xe9\xa6\x96"},
               "\xe9\xa0\xad",
               "{S}\xe8\x82\xa9",
               "{S}\xe8\x85\x95",
               "{S}\xe3\x81\xb2\xe3\x81\x98",
               "{S}\xe6\x89\x8b\xe9\xa6\x96",
               {},
               "{S}\xe8\xb6\xb3",
               "{S}\xe3\x81\xb2\xe3\x81\x96",
               "{S}\xe8\xb6\xb3\xe9\xa6\x96",
               "{S}\xe3\x81\xa4\xe3\x81\xbe\xe5\x85\x88",
               "{S}\xe8\x85\x95\xe6\x8d\xa9",
               "",
               "",
               "",
               role_convention::mmd});
  // MMD's English names: "leg" is the thigh here (CMU's LeftLeg is the shin).
  f.push_back({"mmd_english",
               {"L", "R"},
               "lower body",
               "",
               {"upper body", "upper body2"},
               {"neck"},
               "head",
               "shoulder_{S}",
               "arm_{S}",
               "elbow_{S}",
               "wrist_{S}",
               {},
               "leg_{S}",
               "knee_{S}",
               "ankle_{S}",
               "toe_{S}",
               "",
               "",
               "",
               "",
               role_convention::mmd});
  // Rigify deform bones: the hips are "spine", the chest "spine.003".
  f.push_back({"rigify",
               {"L", "R"},
               "DEF-spine",
               "",
               {"DEF-spine.001", "DEF-spine.002", "DEF-spine.003"},
               {"DEF-spine.004", "DEF-spine.005"},
               "DEF-spine.006",
               "DEF-shoulder.{S}",
               "DEF-upper_arm.{S}",
               "DEF-forearm.{S}",
               "DEF-hand.{S}",
               {},
               "DEF-thigh.{S}",
               "DEF-shin.{S}",
               "DEF-foot.{S}",
               "DEF-toe.{S}",
               "",
               "",
               "",
               "",
               role_convention::rigify});
  // Mixamo with another prefix than "mixamorig:".
  f.push_back({"mixamo",
               {"Left", "Right"},
               "mixamorig1:Hips",
               "",
               {"mixamorig1:Spine", "mixamorig1:Spine1", "mixamorig1:Spine2"},
               {"mixamorig1:Neck"},
               "mixamorig1:Head",
               "mixamorig1:{S}Shoulder",
               "mixamorig1:{S}Arm",
               "mixamorig1:{S}ForeArm",
               "mixamorig1:{S}Hand",
               {"mixamorig1:{S}HandIndex1", "mixamorig1:{S}HandThumb1"},
               "mixamorig1:{S}UpLeg",
               "mixamorig1:{S}Leg",
               "mixamorig1:{S}Foot",
               "mixamorig1:{S}ToeBase",
               "",
               "",
               "",
               "",
               role_convention::mixamo});
  return f;
}

const role k_limb_roles[] = {role::left_shoulder, role::left_elbow,  role::left_wrist, role::left_hip,
                             role::left_knee,     role::left_ankle,  role::left_toe,   role::right_shoulder,
                             role::right_elbow,   role::right_wrist, role::right_hip,  role::right_knee,
                             role::right_ankle,   role::right_toe,   role::hips,       role::head};

void expect_family_roles(const family& f, const motion& m, const body_roles& r, bool by_name) {
  const std::string L = f.side.first, R = f.side.second;
  const std::map<role, std::string> want = {{role::left_shoulder, sided(f.upper_arm, L.c_str())},
                                            {role::left_elbow, sided(f.forearm, L.c_str())},
                                            {role::left_wrist, sided(f.hand, L.c_str())},
                                            {role::left_hip, sided(f.thigh, L.c_str())},
                                            {role::left_knee, sided(f.shin, L.c_str())},
                                            {role::left_ankle, sided(f.foot, L.c_str())},
                                            {role::left_toe, sided(f.toe, L.c_str())},
                                            {role::right_shoulder, sided(f.upper_arm, R.c_str())},
                                            {role::right_elbow, sided(f.forearm, R.c_str())},
                                            {role::right_wrist, sided(f.hand, R.c_str())},
                                            {role::right_hip, sided(f.thigh, R.c_str())},
                                            {role::right_knee, sided(f.shin, R.c_str())},
                                            {role::right_ankle, sided(f.foot, R.c_str())},
                                            {role::right_toe, sided(f.toe, R.c_str())},
                                            {role::head, f.head}};
  for (const auto& [x, name] : want) {
    EXPECT_EQ(at(m, r, x), name) << f.label << " " << role_name(x);
    if (by_name) {
      EXPECT_EQ(r.source_of(x), role_source::name_table) << f.label << " " << role_name(x);
    }
  }
  EXPECT_TRUE(r.has(role::hips)) << f.label;
  EXPECT_TRUE(r.has(role::chest)) << f.label;
  EXPECT_TRUE(r.has(role::neck)) << f.label;
  EXPECT_TRUE(r.has(role::left_toe_end) && r.has(role::right_toe_end)) << f.label;
}

TEST(body_families, name_tables_find_every_family) {
  for (const family& f : families()) {
    const motion m = build(f);
    const body_roles r = find_body_roles(m);
    EXPECT_EQ(r.convention, f.convention) << f.label << ": " << convention_name(r.convention);
    expect_family_roles(f, m, r, true);
    EXPECT_TRUE(r.humanoid) << f.label << ": " << r.structure_note;
    EXPECT_FALSE(r.sides_from_geometry) << f.label;
    for (role x : k_limb_roles) EXPECT_DOUBLE_EQ(r.confidence_of(x), 1.0) << f.label << " " << role_name(x);
  }
}

TEST(body_families, structure_alone_finds_the_same_roles) {
  for (const family& f : families()) {
    motion m = build(f);
    const body_roles named = find_body_roles(m);
    for (std::size_t i = 0; i < m.skeleton.num_points(); ++i)
      m.skeleton.names[i] = "bone" + std::to_string(i * 7 % 101);
    const body_roles r = find_body_roles(m);
    EXPECT_EQ(r.convention, role_convention::structure) << f.label;
    ASSERT_TRUE(r.humanoid) << f.label << ": " << r.structure_note;
    for (role x : k_limb_roles) {
      const bool upper_arm = x == role::left_shoulder || x == role::right_shoulder;
      if (upper_arm && !f.upper_arm_twist_inline.empty()) {
        // An inline twist bone without its name is a joint of the rest pose like any other: the
        // structure's shoulder is then the twist joint, on the upper arm below the named shoulder.
        const role elbow = x == role::left_shoulder ? role::left_elbow : role::right_elbow;
        EXPECT_EQ(m.skeleton.parents[static_cast<std::size_t>(r[x])], named[x]) << f.label;
        EXPECT_EQ(r[elbow], named[elbow]) << f.label;
        continue;
      }
      EXPECT_EQ(r[x], named[x]) << f.label << " " << role_name(x);
      EXPECT_EQ(r.source_of(x), role_source::structure) << f.label;
      EXPECT_GT(r.confidence_of(x), 0.5) << f.label << " " << role_name(x);
    }
  }
}

// A reflection through x = 0 of a whole motion: offsets and X positions negate, and so do the
// Y and Z rotation angles (M R M with M = diag(-1, 1, 1)). The names stay where they were.
void mirror_x(motion& m) {
  skeleton& s = m.skeleton;
  for (auto& o : s.offsets) o[0] = -o[0];
  for (std::size_t f = 0; f < m.num_frames; ++f) {
    auto row = m.frame(f);
    for (std::size_t c = 0; c < s.num_channels(); ++c) {
      const channel ch = s.channels[c];
      if (ch == channel::x_position || ch == channel::y_rotation || ch == channel::z_rotation)
        row[c] = -row[c];
    }
  }
}

TEST(body_families, mirrored_skeleton_takes_its_sides_from_the_body) {
  for (const family& f : families()) {
    motion m = build(f);
    const body_roles before = find_body_roles(m);
    mirror_x(m);
    const body_roles r = find_body_roles(m);
    EXPECT_TRUE(r.sides_from_geometry) << f.label << ": " << r.structure_note;
    EXPECT_EQ(r[role::left_elbow], before[role::right_elbow]) << f.label;
    EXPECT_EQ(r[role::left_ankle], before[role::right_ankle]) << f.label;
    EXPECT_EQ(r[role::right_wrist], before[role::left_wrist]) << f.label;
  }
}

TEST(body_families, not_humanoid) {
  // A snake: one chain. And a quadruped-like star with four equal legs pointing down from a body
  // line is still not given arms from nowhere; the snake has no limb pairs at all.
  motion m;
  int p = m.skeleton.add_point("s0", -1, {0, 0, 0}, false,
                               {channel::x_position, channel::y_position, channel::z_position});
  for (int i = 1; i < 12; ++i)
    p = m.skeleton.add_point("s" + std::to_string(i), p, {0, 0, 10}, false, {channel::y_rotation});
  m.skeleton.add_point("s_End", p, {0, 0, 5}, true, {});
  m.num_frames = 1;
  m.frame_time_s = 0.1;
  m.values.assign(m.skeleton.num_channels(), 0.0);
  const body_roles r = find_body_roles(m);
  EXPECT_FALSE(r.humanoid);
  EXPECT_FALSE(r.structure_note.empty());
  EXPECT_FALSE(r.has(role::left_wrist));
  EXPECT_EQ(r.convention, role_convention::other);
  const role needed[] = {role::left_wrist};
  const auto st = require_roles(m.skeleton, r, needed);
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message.find("--joints"), std::string::npos);
}

// The shared takes with every name replaced by nonsense: the structure alone finds the roles the
// names found (the chest may be any spine joint between the pelvis and where the arms leave).
bool on_spine(const skeleton& s, int hips, int chest, int p) {
  bool below_chest = false;
  for (int x = chest; x >= 0; x = s.parents[static_cast<std::size_t>(x)]) below_chest = below_chest || x == p;
  bool above_hips = false;
  for (int x = p; x >= 0; x = s.parents[static_cast<std::size_t>(x)]) above_hips = above_hips || x == hips;
  return below_chest && above_hips;
}

const char* k_shared_takes[] = {"perfume/A_test.bvh", "cmu_dance/05_02.bvh", "cmu_dance/05_18.bvh",
                                "bandai_namco/dataset-1_dance-short_normal_001.bvh"};

TEST(body_families, renamed_shared_takes) {
  for (const char* rel : k_shared_takes) {
    DANCECUT_REQUIRE_SHARED(path, rel);
    auto read = read_bvh_file(path);
    ASSERT_TRUE(read) << read.error().describe();
    motion m = std::move(*read);
    const body_roles named = find_body_roles(m);
    EXPECT_TRUE(named.humanoid) << rel << ": " << named.structure_note;
    EXPECT_FALSE(named.sides_from_geometry) << rel << ": " << named.structure_note;
    for (std::size_t i = 0; i < m.skeleton.num_points(); ++i)
      m.skeleton.names[i] = "q" + std::to_string((i * 37 + 11) % 997);
    const body_roles r = find_body_roles(m);
    ASSERT_TRUE(r.humanoid) << rel << ": " << r.structure_note;
    EXPECT_EQ(r.convention, role_convention::structure) << rel;
    for (std::size_t k = 0; k < k_num_roles; ++k) {
      const auto x = static_cast<role>(k);
      if (x == role::chest) {
        EXPECT_TRUE(on_spine(m.skeleton, named[role::hips], r[role::chest], named[role::chest])) << rel;
        continue;
      }
      EXPECT_EQ(r[x], named[x]) << rel << " " << role_name(x);
    }
    // Mirrored as well: the left roles are the named right ones.
    mirror_x(m);
    const body_roles mr = find_body_roles(m);
    ASSERT_TRUE(mr.humanoid) << rel << ": " << mr.structure_note;
    for (auto [l, rr] :
         {std::pair{role::left_elbow, role::right_elbow}, std::pair{role::left_knee, role::right_knee},
          std::pair{role::left_toe, role::right_toe}, std::pair{role::left_shoulder, role::right_shoulder}}) {
      EXPECT_EQ(mr[l], named[rr]) << rel << " mirrored " << role_name(l);
      EXPECT_EQ(mr[rr], named[l]) << rel << " mirrored " << role_name(rr);
    }
  }
}

}  // namespace
}  // namespace dancecut
