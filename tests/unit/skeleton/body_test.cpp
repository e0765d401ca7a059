// Body roles per naming convention, --joints mappings, body measures and the reference pose.
#include "dancecut/skeleton/body.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dancecut/bvh/reader.h"
#include "test_support.h"

namespace dancecut {
namespace {

motion load(const std::filesystem::path& p) {
  auto r = read_bvh_file(p);
  EXPECT_TRUE(r) << r.error().describe();
  return r ? std::move(*r) : motion{};
}

std::string role_joint(const motion& m, const body_roles& roles, role r) {
  return roles.has(r) ? m.skeleton.names[static_cast<std::size_t>(roles[r])] : std::string("<missing>");
}

struct role_expectation {
  role r;
  const char* joint;
};

void expect_roles(const motion& m, const body_roles& roles, const std::vector<role_expectation>& want) {
  for (const auto& w : want) EXPECT_EQ(role_joint(m, roles, w.r), w.joint) << role_name(w.r);
}

std::array<role, k_num_roles> all_roles() {
  std::array<role, k_num_roles> a{};
  for (std::size_t i = 0; i < k_num_roles; ++i) a[i] = static_cast<role>(i);
  return a;
}

TEST(body_roles, role_names_round_trip) {
  for (role r : all_roles()) {
    auto back = role_from_name(role_name(r));
    ASSERT_TRUE(back.has_value()) << role_name(r);
    EXPECT_EQ(*back, r);
  }
  EXPECT_FALSE(role_from_name("left_elbows").has_value());
  EXPECT_EQ(role_name(role::right_toe_end), "right_toe_end");
}

TEST(body_roles, perfume_names) {
  const motion m = load(testing::test_data("perfume_like.bvh"));
  const body_roles roles = find_body_roles(m.skeleton);
  EXPECT_EQ(roles.convention, role_convention::perfume);
  expect_roles(m, roles,
               {{role::hips, "Hips"},
                {role::chest, "Chest"},
                {role::neck, "Neck"},
                {role::head, "Head"},
                {role::left_shoulder, "LeftShoulder"},
                {role::left_elbow, "LeftElbow"},
                {role::left_wrist, "LeftWrist"},
                {role::left_hip, "LeftHip"},
                {role::left_knee, "LeftKnee"},
                {role::left_ankle, "LeftAnkle"},
                {role::left_toe, "LeftToe"},
                {role::left_toe_end, "LeftToe_End"},
                {role::right_shoulder, "RightShoulder"},
                {role::right_elbow, "RightElbow"},
                {role::right_toe, "RightToe"},
                {role::right_toe_end, "RightToe_End"}});
  EXPECT_TRUE(require_roles(m.skeleton, roles, all_roles()));
}

TEST(body_roles, cmu_names) {
  // CMU / cgspeed: LeftShoulder is the clavicle; the upper arm is LeftArm.
  const motion m = load(testing::test_data("cmu_like.bvh"));
  const body_roles roles = find_body_roles(m.skeleton);
  EXPECT_EQ(roles.convention, role_convention::cmu);
  expect_roles(m, roles,
               {{role::hips, "Hips"},
                {role::head, "Head"},
                {role::neck, "Neck"},
                {role::left_shoulder, "LeftArm"},
                {role::left_elbow, "LeftForeArm"},
                {role::left_wrist, "LeftHand"},
                {role::left_hip, "LeftUpLeg"},
                {role::left_knee, "LeftLeg"},
                {role::left_ankle, "LeftFoot"},
                {role::left_toe, "LeftToeBase"},
                {role::left_toe_end, "LeftToeBase_End"},
                {role::right_shoulder, "RightArm"},
                {role::right_elbow, "RightForeArm"},
                {role::right_knee, "RightLeg"},
                {role::right_toe, "RightToeBase"}});
  EXPECT_TRUE(roles.has(role::chest));
  EXPECT_TRUE(require_roles(m.skeleton, roles, all_roles()));
}

TEST(body_roles, bandai_namco_names) {
  const motion m = load(testing::test_data("bandai_namco_like.bvh"));
  const body_roles roles = find_body_roles(m.skeleton);
  EXPECT_EQ(roles.convention, role_convention::bandai_namco);
  expect_roles(m, roles,
               {{role::hips, "Hips"},
                {role::chest, "Chest"},
                {role::neck, "Neck"},
                {role::head, "Head"},
                {role::left_shoulder, "UpperArm_L"},
                {role::left_elbow, "LowerArm_L"},
                {role::left_wrist, "Hand_L"},
                {role::left_hip, "UpperLeg_L"},
                {role::left_knee, "LowerLeg_L"},
                {role::left_ankle, "Foot_L"},
                {role::left_toe, "Toes_L"},
                {role::left_toe_end, "Toes_L_End"},
                {role::right_shoulder, "UpperArm_R"},
                {role::right_wrist, "Hand_R"},
                {role::right_ankle, "Foot_R"},
                {role::right_toe, "Toes_R"}});
  EXPECT_TRUE(require_roles(m.skeleton, roles, all_roles()));
}

TEST(body_roles, mixamo_names) {
  const motion m = load(testing::test_data("mixamo_like.bvh"));
  const body_roles roles = find_body_roles(m.skeleton);
  EXPECT_EQ(roles.convention, role_convention::mixamo);
  expect_roles(m, roles,
               {{role::hips, "mixamorig:Hips"},
                {role::head, "mixamorig:Head"},
                {role::neck, "mixamorig:Neck"},
                {role::left_shoulder, "mixamorig:LeftArm"},
                {role::left_elbow, "mixamorig:LeftForeArm"},
                {role::left_wrist, "mixamorig:LeftHand"},
                {role::left_hip, "mixamorig:LeftUpLeg"},
                {role::left_knee, "mixamorig:LeftLeg"},
                {role::left_ankle, "mixamorig:LeftFoot"},
                {role::left_toe, "mixamorig:LeftToeBase"},
                {role::left_toe_end, "mixamorig:LeftToe_End"},
                {role::right_elbow, "mixamorig:RightForeArm"},
                {role::right_toe, "mixamorig:RightToeBase"}});
  EXPECT_TRUE(require_roles(m.skeleton, roles, all_roles()));
}

TEST(body_roles, shared_files) {
  struct c {
    const char* path;
    const char* convention;
    const char* left_elbow;
    const char* right_toe;
  };
  const c cases[] = {
      {"perfume/A_test.bvh", "perfume", "LeftElbow", "RightToe"},
      {"perfume/nocchi.bvh", "perfume", "LeftElbow", "RightToe"},
      {"cmu_dance/05_02.bvh", "cmu", "LeftForeArm", "RightToeBase"},
      {"cmu_dance/05_18.bvh", "cmu", "LeftForeArm", "RightToeBase"},
      {"bandai_namco/dataset-1_dance-short_normal_001.bvh", "bandai_namco", "LowerArm_L", "Toes_R"}};
  for (const auto& k : cases) {
    const auto p = testing::shared_data(k.path);
    if (p.empty()) GTEST_SKIP() << "shared data " << k.path << " absent under " DANCECUT_SHARED_DATA_DIR;
    const motion m = load(p);
    const body_roles roles = find_body_roles(m.skeleton);
    EXPECT_EQ(convention_name(roles.convention), k.convention) << k.path;
    EXPECT_EQ(role_joint(m, roles, role::left_elbow), k.left_elbow) << k.path;
    EXPECT_EQ(role_joint(m, roles, role::right_toe), k.right_toe) << k.path;
    const auto st = require_roles(m.skeleton, roles, all_roles());
    EXPECT_TRUE(st) << k.path << ": " << (st ? "" : st.error().message);
  }
}

class mapping_file : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("dancecut_body_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& name, const std::string& content) {
    const auto p = dir_ / name;
    std::ofstream(p) << content;
    return p;
  }
  std::filesystem::path dir_;
};

TEST_F(mapping_file, maps_unknown_names) {
  const motion m = load(testing::test_data("custom_zup_inch.bvh"));
  // No name table knows these names: the structure finds the body (Z up, facing -Y, left at +X).
  const body_roles found = find_body_roles(m.skeleton);
  EXPECT_EQ(found.convention, role_convention::structure);
  EXPECT_TRUE(found.humanoid) << found.structure_note;
  expect_roles(m, found,
               {{role::left_elbow, "L_Lower"},
                {role::right_toe, "R_Ball"},
                {role::hips, "Pelvis_Bone"},
                {role::left_wrist, "L_Palm"},
                {role::right_knee, "R_Shin_Bone"},
                {role::head, "Skull"}});
  EXPECT_EQ(found.source_of(role::left_elbow), role_source::structure);
  // Without the roles, require_roles says which are missing, lists the joints and the way out.
  body_roles none = found;
  none.point.fill(-1);
  const role needed[] = {role::left_elbow, role::right_toe};
  auto st = require_roles(m.skeleton, none, needed);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().code, error_code::missing);
  EXPECT_NE(st.error().message.find("left_elbow, right_toe"), std::string::npos) << st.error().message;
  EXPECT_NE(st.error().message.find("L_Lower"), std::string::npos) << "lists the joints found";
  EXPECT_NE(st.error().message.find("--joints"), std::string::npos) << "says how to map them";

  const auto file =
      write("joints.json", R"({"hips": "Pelvis_Bone", "chest": "Torso_Bone", "neck": "Collar_Bone",
      "head": "Skull", "left_shoulder": "L_Upper", "left_elbow": "L_Lower", "left_wrist": "L_Palm",
      "right_shoulder": "R_Upper", "right_elbow": "R_Lower", "right_wrist": "R_Palm",
      "left_hip": "L_Thigh_Bone", "left_knee": "L_Shin_Bone", "left_ankle": "L_Heel", "left_toe": "L_Ball",
      "right_hip": "R_Thigh_Bone", "right_knee": "R_Shin_Bone", "right_ankle": "R_Heel", "right_toe": "R_Ball"})");
  auto mapping = read_joint_mapping(file);
  ASSERT_TRUE(mapping) << mapping.error().describe();
  EXPECT_EQ(mapping->entries.size(), 18u);
  const body_roles roles = find_body_roles(m.skeleton, &*mapping);
  EXPECT_EQ(roles.convention, role_convention::mapping);
  EXPECT_EQ(roles.source_of(role::left_elbow), role_source::mapping);
  expect_roles(m, roles,
               {{role::left_elbow, "L_Lower"},
                {role::right_toe, "R_Ball"},
                {role::hips, "Pelvis_Bone"},
                {role::left_toe_end, "L_Ball_End"},
                {role::right_toe_end, "R_Ball_End"}});
  EXPECT_TRUE(require_roles(m.skeleton, roles, all_roles()));
}

TEST_F(mapping_file, mapping_wins_over_names) {
  const motion m = load(testing::test_data("perfume_like.bvh"));
  auto mapping =
      read_joint_mapping(write("m.json", R"({"left_elbow": "LeftWrist", "left_toe_end": "LeftAnkle"})"));
  ASSERT_TRUE(mapping);
  const body_roles roles = find_body_roles(m.skeleton, &*mapping);
  EXPECT_EQ(role_joint(m, roles, role::left_elbow), "LeftWrist");
  EXPECT_EQ(role_joint(m, roles, role::left_toe_end), "LeftAnkle");
  EXPECT_EQ(role_joint(m, roles, role::right_elbow), "RightElbow");  // the rest still by name
}

TEST_F(mapping_file, bad_mapping_files) {
  auto e = read_joint_mapping(dir_ / "absent.json");
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().code, error_code::io);
  EXPECT_EQ(e.error().file, (dir_ / "absent.json").string());
  e = read_joint_mapping(write("bad.json", "{\"left_elbow\": "));
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().code, error_code::syntax);
  EXPECT_NE(e.error().message.find("JSON"), std::string::npos);
  e = read_joint_mapping(write("array.json", "[1, 2]"));
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("object"), std::string::npos);
  e = read_joint_mapping(write("role.json", R"({"left_elbw": "X"})"));
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("left_elbw"), std::string::npos);
  EXPECT_NE(e.error().message.find("left_elbow"), std::string::npos) << "lists the known roles";
  e = read_joint_mapping(write("num.json", R"({"left_elbow": 3})"));
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("string"), std::string::npos);
}

TEST(body_measures, height_leg_length_units_and_up_axis) {
  struct c {
    const char* file;
    double height;
    double leg;
    const char* unit;
    axis up;
  };
  // Heights by hand from each fixture's offsets: head-top End Site above the lowest toe.
  const c cases[] = {
      {"perfume_like.bvh", 160.0, 82.0, "cm", axis::y},       // 20+25+10+15 up, 42+40+8 down
      {"bandai_namco_like.bvh", 164.0, 81.0, "cm", axis::y},  // floor at 0, head top at 164
      {"mixamo_like.bvh", 1.75, 0.83, "m", axis::y},          // metres
      {"cmu_like.bvh", 26.75, 0.0, "cmu", axis::y},           // CMU's 1/0.45 inch units
  };
  for (const auto& k : cases) {
    const motion m = load(testing::test_data(k.file));
    const body_roles roles = find_body_roles(m.skeleton);
    const body_measures b = measure_body(m.skeleton, roles);
    EXPECT_NEAR(b.height, k.height, 1e-9) << k.file;
    const body_measures bm = measure_body(m, roles);
    EXPECT_TRUE(bm.from_rest_pose) << k.file;
    EXPECT_EQ(bm.height, b.height) << k.file;
    if (k.leg > 0) {
      EXPECT_NEAR(b.leg_length, k.leg, 1e-9) << k.file;
    }
    EXPECT_EQ(b.unit_guess, k.unit) << k.file;
    EXPECT_EQ(b.up, k.up) << k.file;
    EXPECT_GT(b.height * b.unit_to_m, 1.4) << k.file;
    EXPECT_LT(b.height * b.unit_to_m, 2.0) << k.file;
  }
}

TEST(body_measures, z_up_in_inches) {
  const motion m = load(testing::test_data("custom_zup_inch.bvh"));
  joint_mapping mapping;
  mapping.entries = {{role::head, "Skull"},
                     {role::left_toe, "L_Ball"},
                     {role::left_hip, "L_Thigh_Bone"},
                     {role::left_knee, "L_Shin_Bone"},
                     {role::left_ankle, "L_Heel"}};
  const body_measures b = measure_body(m.skeleton, find_body_roles(m.skeleton, &mapping));
  EXPECT_EQ(b.up, axis::z);
  EXPECT_NEAR(b.height, 66.5, 1e-9);  // 8+9+4+8 above the pelvis, 2+16.5+16+3 below
  EXPECT_EQ(b.unit_guess, "inch");
  EXPECT_NEAR(b.leg_length, 32.5, 1e-9);  // one side only: 16.5 + 16
  // Without any role the longest of the Y and Z extents is up.
  const body_measures b2 = measure_body(m.skeleton, find_body_roles(m.skeleton));
  EXPECT_EQ(b2.up, axis::z);
}

TEST(body_measures, unknown_unit) {
  auto r = parse_bvh(
      "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n End Site\n {\n  OFFSET 0 7 0\n }\n}\nMOTION\nFrames: 0\nFrame "
      "Time: 1\n");
  ASSERT_TRUE(r);
  const body_measures b = measure_body(r->skeleton, find_body_roles(r->skeleton));
  EXPECT_EQ(b.unit_guess, "unknown");
  EXPECT_EQ(b.unit_to_m, 0.0);
  EXPECT_NEAR(b.height, 7.0, 1e-12);
}

TEST(body_measures, shared_files) {
  struct c {
    const char* path;
    const char* unit;
    double min_m, max_m;
    bool rest;
  };
  // Bandai Namco's rest pose is no body shape (bones along local X), so it is measured on the
  // motion; its head End Site has a zero offset, so the height is to the head joint.
  const c cases[] = {{"perfume/A_test.bvh", "cm", 1.5, 1.8, true},
                     {"cmu_dance/05_02.bvh", "cmu", 1.3, 2.0, true},
                     {"bandai_namco/dataset-1_dance-short_normal_001.bvh", "cm", 1.2, 2.0, false}};
  for (const auto& k : cases) {
    const auto p = testing::shared_data(k.path);
    if (p.empty()) GTEST_SKIP() << "shared data " << k.path << " absent under " DANCECUT_SHARED_DATA_DIR;
    const motion m = load(p);
    const body_measures b = measure_body(m, find_body_roles(m.skeleton));
    EXPECT_EQ(b.from_rest_pose, k.rest) << k.path;
    EXPECT_EQ(b.up, axis::y) << k.path;
    EXPECT_EQ(b.unit_guess, k.unit) << k.path;
    EXPECT_GT(b.height * b.unit_to_m, k.min_m) << k.path;
    EXPECT_LT(b.height * b.unit_to_m, k.max_m) << k.path;
    EXPECT_GT(b.leg_length, 0.35 * b.height) << k.path;
    EXPECT_LT(b.leg_length, 0.6 * b.height) << k.path;
  }
}

TEST(reference_pose, detected_when_frame_zero_is_a_bind_pose) {
  const motion m = load(testing::test_data("perfume_like.bvh"));
  const reference_pose ref = detect_reference_pose(m);
  EXPECT_TRUE(ref.present) << ref.reason;
  EXPECT_EQ(ref.frame, 0u);
  EXPECT_FALSE(ref.reason.empty());
}

TEST(reference_pose, not_detected_in_continuous_motion) {
  motion m = load(testing::test_data("perfume_like.bvh"));
  // Drop frame 0: the rest is a smooth wave with no reference pose.
  const std::size_t nch = m.skeleton.num_channels();
  m.values.erase(m.values.begin(), m.values.begin() + static_cast<std::ptrdiff_t>(nch));
  m.num_frames -= 1;
  const reference_pose ref = detect_reference_pose(m);
  EXPECT_FALSE(ref.present) << ref.reason;
  // A held pose (every frame alike) is not a reference pose either.
  motion still = m;
  for (std::size_t f = 1; f < still.num_frames; ++f) {
    std::copy(still.values.begin(), still.values.begin() + static_cast<std::ptrdiff_t>(nch),
              still.values.begin() + static_cast<std::ptrdiff_t>(f * nch));
  }
  EXPECT_FALSE(detect_reference_pose(still).present);
  // Too short to tell.
  motion two = m;
  two.num_frames = 2;
  two.values.resize(2 * nch);
  EXPECT_FALSE(detect_reference_pose(two).present);
}

TEST(reference_pose, non_zero_pose_that_jumps) {
  // Frame 0 a pose far from the motion that follows, not all zeros.
  motion m = load(testing::test_data("perfume_like.bvh"));
  const std::size_t nch = m.skeleton.num_channels();
  for (std::size_t c = 6; c < nch; ++c) m.values[c] = 35.0;
  const reference_pose ref = detect_reference_pose(m);
  EXPECT_TRUE(ref.present) << ref.reason;
}

TEST(reference_pose, shared_files) {
  for (const char* rel : {"perfume/A_test.bvh", "perfume/aachan.bvh", "perfume/kashiyuka.bvh"}) {
    const auto p = testing::shared_data(rel);
    if (p.empty()) GTEST_SKIP() << "shared data " << rel << " absent under " DANCECUT_SHARED_DATA_DIR;
    const reference_pose ref = detect_reference_pose(load(p));
    EXPECT_TRUE(ref.present) << rel << ": " << ref.reason;
  }
  // The cgspeed CMU conversions start with a T-pose frame too (root held, limbs at the ASF rest).
  for (const char* rel :
       {"cmu_dance/05_02.bvh", "cmu_dance/05_06.bvh", "cmu_dance/05_12.bvh", "cmu_dance/05_18.bvh"}) {
    const auto p = testing::shared_data(rel);
    if (p.empty()) GTEST_SKIP() << "shared data " << rel << " absent";
    const reference_pose ref = detect_reference_pose(load(p));
    EXPECT_TRUE(ref.present) << rel << ": " << ref.reason;
  }
  // The Bandai Namco take starts in motion.
  const auto bn = testing::shared_data("bandai_namco/dataset-1_dance-short_normal_001.bvh");
  if (bn.empty()) GTEST_SKIP() << "shared data bandai_namco absent";
  const reference_pose ref = detect_reference_pose(load(bn));
  EXPECT_FALSE(ref.present) << ref.reason;
}

}  // namespace
}  // namespace dancecut
