// Forward kinematics against positions worked out by hand on tiny skeletons, and the Perfume T-pose.
#include "dancecut/skeleton/forward_kinematics.h"

#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dancecut/bvh/reader.h"
#include "test_support.h"

namespace dancecut {
namespace {

motion parse_or_die(const std::string& text) {
  auto r = parse_bvh(text, "fk");
  EXPECT_TRUE(r) << r.error().describe();
  return r ? std::move(*r) : motion{};
}

void expect_near(const Eigen::Vector3d& got, const Eigen::Vector3d& want, const std::string& what, double tol = 1e-9) {
  EXPECT_LT((got - want).norm(), tol) << what << ": got (" << got.transpose() << "), want (" << want.transpose() << ")";
}

// A root with one rotation-only joint at the origin, rotated by CHANNELS in `order`, and an End
// Site at offset (1, 2, 3) below it.
std::string one_joint(const std::string& order, const std::string& row) {
  return "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 3 " + order +
         "\n End Site\n {\n  OFFSET 1 2 3\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n" + row + "\n";
}

TEST(forward_kinematics, ninety_degrees_in_each_of_the_six_orders) {
  // Worked by hand. Rotations compose in file order, R = R1 * R2 * R3 on column vectors, so the
  // last channel listed acts first. With 90 degrees about each axis:
  //   Rx90 (x,y,z) = (x,-z,y)   Ry90 (x,y,z) = (z,y,-x)   Rz90 (x,y,z) = (-y,x,z)
  // and v = (1,2,3):
  //   XYZ: Rz -> (-2,1,3), Ry -> (3,1,2),  Rx -> (3,-2,1)
  //   XZY: Ry -> (3,2,-1), Rz -> (-2,3,-1), Rx -> (-2,1,3)
  //   YXZ: Rz -> (-2,1,3), Rx -> (-2,-3,1), Ry -> (1,-3,2)
  //   YZX: Rx -> (1,-3,2), Rz -> (3,1,2),  Ry -> (2,1,-3)
  //   ZXY: Ry -> (3,2,-1), Rx -> (3,1,2),  Rz -> (-1,3,2)
  //   ZYX: Rx -> (1,-3,2), Ry -> (2,-3,-1), Rz -> (3,2,-1)
  struct c {
    const char* order;
    Eigen::Vector3d want;
  };
  const c cases[] = {
      {"Xrotation Yrotation Zrotation", {3, -2, 1}}, {"Xrotation Zrotation Yrotation", {-2, 1, 3}},
      {"Yrotation Xrotation Zrotation", {1, -3, 2}}, {"Yrotation Zrotation Xrotation", {2, 1, -3}},
      {"Zrotation Xrotation Yrotation", {-1, 3, 2}}, {"Zrotation Yrotation Xrotation", {3, 2, -1}},
  };
  for (const auto& k : cases) {
    const motion m = parse_or_die(one_joint(k.order, "90 90 90"));
    auto p = forward_kinematics(m);
    ASSERT_TRUE(p) << p.error().describe();
    ASSERT_EQ(p->num_points, 2u);
    expect_near(p->position(0, 0), {0, 0, 0}, k.order);
    expect_near(p->position(0, 1), k.want, k.order);
  }
}

TEST(forward_kinematics, single_axis_rotations) {
  // 90 degrees about one axis at a time, the other two channels at 0; v = (1,2,3).
  const std::string order = "Zrotation Xrotation Yrotation";
  struct c {
    const char* row;
    Eigen::Vector3d want;
  };
  const c cases[] = {{"90 0 0", {-2, 1, 3}}, {"0 90 0", {1, -3, 2}}, {"0 0 90", {3, 2, -1}},
                     {"-90 0 0", {2, -1, 3}}, {"180 0 0", {-1, -2, 3}}, {"0 0 0", {1, 2, 3}}};
  for (const auto& k : cases) {
    const motion m = parse_or_die(one_joint(order, k.row));
    auto p = forward_kinematics(m);
    ASSERT_TRUE(p);
    expect_near(p->position(0, 1), k.want, k.row);
    // The world rotation of the joint maps the offset the same way.
    expect_near(p->rotation(0, 0) * Eigen::Vector3d(1, 2, 3), k.want, std::string("rotation ") + k.row);
  }
}

TEST(forward_kinematics, chain_of_three) {
  // R at (5,0,0) turned 90 about Z; A one unit along X, turned 90 about Z again; B one unit along
  // X with no channels; B's End Site one more unit along X. By hand:
  //   A = (5,0,0) + Rz90 (1,0,0) = (5,1,0);  A's world rotation is Rz180
  //   B = A + Rz180 (1,0,0) = (4,1,0);  B keeps A's rotation
  //   End = B + Rz180 (1,0,0) = (3,1,0)
  const motion m = parse_or_die(
      "HIERARCHY\nROOT R\n{\n OFFSET 5 0 0\n CHANNELS 1 Zrotation\n JOINT A\n {\n  OFFSET 1 0 0\n  CHANNELS 1 Zrotation\n"
      "  JOINT B\n  {\n   OFFSET 1 0 0\n   CHANNELS 0\n   End Site\n   {\n    OFFSET 1 0 0\n   }\n  }\n }\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.1\n90 90\n0 0\n");
  auto p = forward_kinematics(m);
  ASSERT_TRUE(p);
  ASSERT_EQ(p->num_points, 4u);
  expect_near(p->position(0, 0), {5, 0, 0}, "R");
  expect_near(p->position(0, 1), {5, 1, 0}, "A");
  expect_near(p->position(0, 2), {4, 1, 0}, "B");
  expect_near(p->position(0, 3), {3, 1, 0}, "End");
  // Frame 1: all zero, the summed offsets.
  expect_near(p->position(1, 3), {8, 0, 0}, "End at rest");
  EXPECT_NEAR(p->rotation(0, 2).angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()))),
              0.0, 1e-9);
}

TEST(forward_kinematics, position_channels) {
  // Root turned 90 about Z; child J with offset (0,1,0) and channels Xposition Yposition Zposition
  // Zrotation = 1 2 3 90. On a non-root joint the position channels are its translation and
  // replace the OFFSET, so its local translation is (1,2,3), and by hand:
  //   J = Rz90 (1,2,3) = (-2,1,3);  J's world rotation Rz180;  End = J + Rz180 (1,0,0) = (-3,1,3)
  // The root's own position channels (here in the order Zposition Xposition) add to its OFFSET
  // (0,5,0): frame 1 puts the root at (10,5,7).
  const motion m = parse_or_die(
      "HIERARCHY\nROOT R\n{\n OFFSET 0 5 0\n CHANNELS 3 Zposition Xposition Zrotation\n JOINT J\n {\n  OFFSET 0 1 0\n"
      "  CHANNELS 4 Xposition Yposition Zposition Zrotation\n  End Site\n  {\n   OFFSET 1 0 0\n  }\n }\n}\n"
      "MOTION\nFrames: 3\nFrame Time: 0.1\n0 0 90 1 2 3 90\n7 10 90 1 2 3 90\n0 0 0 0 1 0 0\n");
  auto p = forward_kinematics(m);
  ASSERT_TRUE(p);
  expect_near(p->position(0, 0), {0, 5, 0}, "root");
  expect_near(p->position(0, 1), {-2, 6, 3}, "J");
  expect_near(p->position(0, 2), {-3, 6, 3}, "End");
  expect_near(p->position(1, 0), {10, 5, 7}, "root moved");
  expect_near(p->position(1, 2), {7, 6, 10}, "End with root moved");
  // Channels equal to the OFFSET give the rest pose (as the Bandai Namco files write them).
  expect_near(p->position(2, 1), {0, 6, 0}, "J at rest");
  expect_near(p->position(2, 2), {1, 6, 0}, "End at rest");
}

TEST(forward_kinematics, only_some_position_channels) {
  // A joint with only Yposition keeps its OFFSET's X and Z.
  const motion m = parse_or_die(
      "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 0\n JOINT J\n {\n  OFFSET 4 1 2\n  CHANNELS 1 Yposition\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n-3\n");
  auto p = forward_kinematics(m);
  ASSERT_TRUE(p);
  expect_near(p->position(0, 1), {4, -3, 2}, "J");
}

TEST(forward_kinematics, ranges_and_options) {
  const motion m = parse_or_die(one_joint("Zrotation Xrotation Yrotation", "0 0 0"));
  motion many = m;
  many.num_frames = 10;
  many.values.assign(30, 0.0);
  for (std::size_t f = 0; f < 10; ++f) many.values[3 * f] = 10.0 * static_cast<double>(f);
  fk_options o;
  o.first_frame = 4;
  o.num_frames = 3;
  o.rotations = false;
  auto p = forward_kinematics(many, o);
  ASSERT_TRUE(p) << p.error().describe();
  EXPECT_EQ(p->first_frame, 4u);
  EXPECT_EQ(p->num_frames, 3u);
  EXPECT_TRUE(p->rotations.empty());
  auto all = forward_kinematics(many);
  ASSERT_TRUE(all);
  for (std::size_t f = 0; f < 3; ++f) expect_near(p->position(f, 1), all->position(f + 4, 1), "same frames");
  o.num_frames = 100;  // clamped
  auto tail = forward_kinematics(many, o);
  ASSERT_TRUE(tail);
  EXPECT_EQ(tail->num_frames, 6u);
  o.first_frame = 10;
  auto past = forward_kinematics(many, o);
  ASSERT_FALSE(past);
  EXPECT_EQ(past.error().code, error_code::range);
  // One frame into caller arrays gives the same as the whole pass.
  std::vector<Eigen::Vector3d> pos(2);
  std::vector<Eigen::Quaterniond> rot(2);
  forward_kinematics_frame(many.skeleton, many.frame(7), pos, rot);
  expect_near(pos[1], all->position(7, 1), "frame 7");
  const Eigen::Quaterniond local = local_rotation(many.skeleton, many.frame(7), 0);
  EXPECT_NEAR(local.angularDistance(all->rotation(7, 0)), 0.0, 1e-12);
}

TEST(forward_kinematics, long_ranges_split_over_threads_give_the_same_result) {
  // Over 2048 frames per core the pass runs on several threads; every frame must equal the
  // one-frame function's result bit for bit.
  motion m = parse_or_die(
      "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      " JOINT A\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Yrotation Zrotation Xrotation\n  End Site\n  {\n   OFFSET 1 0 0\n  }\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 0 0 0 0 0 0\n");
  const std::size_t n = 9000;
  m.num_frames = n;
  m.values.resize(n * 9);
  for (std::size_t i = 0; i < m.values.size(); ++i) m.values[i] = static_cast<double>((i * 7919) % 721) - 360.0;
  auto all = forward_kinematics(m);
  ASSERT_TRUE(all);
  std::vector<Eigen::Vector3d> pos(3);
  std::vector<Eigen::Quaterniond> rot(3);
  for (std::size_t f = 0; f < n; f += 13) {
    forward_kinematics_frame(m.skeleton, m.frame(f), pos, rot);
    for (std::size_t p = 0; p < 3; ++p) {
      ASSERT_EQ(all->position(f, p), pos[p]) << "frame " << f;
      ASSERT_EQ(all->rotation(f, p).coeffs(), rot[p].coeffs()) << "frame " << f;
    }
  }
}

TEST(forward_kinematics, partial_plan_poses_only_the_kept_points_and_every_local_rotation) {
  // Two branches off the root: keep the tip of one (and so its ancestors), not the other.
  motion m = parse_or_die(
      "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      " JOINT A\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Yrotation Zrotation Xrotation\n"
      "  JOINT A2\n  {\n   OFFSET 0 1 0\n   CHANNELS 3 Xrotation Yrotation Zrotation\n   End Site\n   {\n    OFFSET 1 0 0\n   }\n  }\n }\n"
      " JOINT B\n {\n  OFFSET 1 0 0\n  CHANNELS 4 Xposition Zrotation Yrotation Xrotation\n  End Site\n  {\n   OFFSET 0 0 1\n  }\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3 10 20 30 40 -50 60 -70 80 -90 5 100 -110 120\n");
  const skeleton& s = m.skeleton;
  ASSERT_EQ(s.num_points(), 6u);  // R, A, A2, A2_End, B, B_End
  const std::size_t tip = 3;
  const std::vector<std::uint8_t> keep = points_with_ancestors(s, std::vector<std::size_t>{tip});
  EXPECT_EQ(keep, (std::vector<std::uint8_t>{1, 1, 1, 1, 0, 0}));

  std::vector<Eigen::Vector3d> full_pos(6), pos(6, Eigen::Vector3d::Constant(-7.0));
  std::vector<Eigen::Quaterniond> full_rot(6), rot(6), locals(6);
  forward_kinematics_frame(s, m.frame(0), full_pos, full_rot);
  const fk_plan plan(s, keep, true);
  plan.run(m.frame(0), pos, rot, locals);
  for (std::size_t p = 0; p < 4; ++p) {
    EXPECT_EQ(pos[p], full_pos[p]) << "kept point " << p << ": the same arithmetic as the full pass";
    EXPECT_EQ(rot[p].coeffs(), full_rot[p].coeffs()) << p;
  }
  EXPECT_EQ(pos[4], Eigen::Vector3d::Constant(-7.0)) << "points not kept are left alone";
  for (std::size_t p = 0; p < 6; ++p) {
    EXPECT_NEAR(locals[p].angularDistance(local_rotation(s, m.frame(0), p)), 0.0, 1e-14) << "local " << p;
  }
  // B's local rotation is there although B is not posed; End Sites have the identity.
  EXPECT_GT(locals[4].angularDistance(Eigen::Quaterniond::Identity()), 0.1);
  EXPECT_EQ(locals[5].coeffs(), Eigen::Quaterniond::Identity().coeffs());
  // B's position channel replaces its OFFSET x (1 -> 5) in the full pass.
  EXPECT_NEAR((full_rot[0].conjugate() * (full_pos[4] - full_pos[0])).x(), 5.0, 1e-12);
}

TEST(forward_kinematics, skeletons_with_hundreds_of_channels) {
  // 120 joints in a chain (363 channels: past the per-frame sin/cos table kept on the stack). The
  // root turns 90 deg about Z and every joint 0 except the last, which turns 90 deg about Z too.
  std::string text = "HIERARCHY\nROOT J0\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  const int n = 120;
  for (int i = 1; i < n; ++i) text += "JOINT J" + std::to_string(i) + "\n{\n OFFSET 0 1 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n";
  text += "End Site\n{\n OFFSET 0 1 0\n}\n";
  for (int i = 0; i < n; ++i) text += "}\n";
  text += "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 90 0 0";
  for (int i = 1; i < n; ++i) text += i + 1 == n ? " 90 0 0" : " 0 0 0";
  text += "\n";
  const motion m = parse_or_die(text);
  ASSERT_EQ(m.skeleton.num_channels(), static_cast<std::size_t>(6 + 3 * (n - 1)));
  auto p = forward_kinematics(m);
  ASSERT_TRUE(p) << p.error().describe();
  // The chain runs along -X for n - 1 units (Y turned to -X by the root), then the End Site turns
  // once more: another unit along -Y.
  expect_near(p->position(0, static_cast<std::size_t>(n - 1)), Eigen::Vector3d(-(n - 1), 0, 0), "last joint");
  expect_near(p->position(0, static_cast<std::size_t>(n)), Eigen::Vector3d(-(n - 1), -1, 0), "End Site");
}

TEST(forward_kinematics, perfume_frame_zero_is_the_t_pose) {
  DANCECUT_REQUIRE_SHARED(path, "perfume/A_test.bvh");
  auto m = read_bvh_file(path);
  ASSERT_TRUE(m) << m.error().describe();
  const skeleton& s = m->skeleton;
  ASSERT_EQ(s.num_points(), 28u);
  auto p = forward_kinematics(*m, {0, 1, true});
  ASSERT_TRUE(p);
  // Frame 0 is a calibrated standing T-pose: the spine and neck carry small tilts (Hips -5.83,
  // Chest +11.12, Chest2 -5.29, Neck +12.67 degrees about X, about cancelling) and every other
  // rotation is 0, so every point sits within 6 cm of its summed offsets (plus the root position).
  std::vector<Eigen::Vector3d> rest(s.num_points());
  const auto root = m->frame(0);
  const Eigen::Vector3d root_pos(root[0], root[1], root[2]);
  double worst = 0.0;
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    const Eigen::Vector3d off(s.offsets[i][0], s.offsets[i][1], s.offsets[i][2]);
    rest[i] = s.parents[i] < 0 ? off + root_pos : rest[static_cast<std::size_t>(s.parents[i])] + off;
    worst = std::max(worst, (p->position(0, i) - rest[i]).norm());
    // Sideways (X) almost nothing moves: the tilts are about X; only the elbows' 0.58-degree
    // twist pulls the wrists in by 0.2 mm.
    EXPECT_NEAR(p->position(0, i).x(), rest[i].x(), 0.05) << s.names[i];
  }
  EXPECT_LT(worst, 6.0) << "cm";
  EXPECT_GT(worst, 1.0) << "the tilts are real: a T-pose that is the summed offsets exactly would be suspicious";
  auto at = [&](const char* name) {
    const int i = s.find(name);
    EXPECT_GE(i, 0) << name;
    return p->position(0, static_cast<std::size_t>(std::max(i, 0)));
  };
  // The arms are level (a T-pose) and the toes on the floor.
  EXPECT_NEAR(at("LeftWrist").y(), at("LeftShoulder").y(), 1e-6);
  EXPECT_NEAR(at("RightWrist_End").y(), at("RightCollar").y(), 1e-6);
  EXPECT_NEAR(at("LeftWrist").x(), -at("RightWrist").x(), 1e-6);
  EXPECT_NEAR(at("LeftToe").y(), 0.0, 0.01);
  EXPECT_NEAR(at("RightToe").y(), 0.0, 0.01);
  // Points from an independent FK (a matrix implementation in a few lines of Python, written for
  // this check): the head top and a toe tip.
  expect_near(at("Head_End"), {0.0, 162.01, 5.66}, "Head_End", 0.01);
  expect_near(at("LeftToe_End"), {8.62, -1.47, 17.09}, "LeftToe_End", 0.01);
  expect_near(at("RightElbow"), {-43.06, 130.89, -0.12}, "RightElbow", 0.01);
}

TEST(forward_kinematics, bandai_namco_stands_up) {
  // 6 channels on every joint, the position channels repeating the OFFSETs: the head must come out
  // at a person's height above the toes, not twice it.
  DANCECUT_REQUIRE_SHARED(path, "bandai_namco/dataset-1_dance-short_normal_001.bvh");
  auto m = read_bvh_file(path);
  ASSERT_TRUE(m) << m.error().describe();
  auto p = forward_kinematics(*m, {0, 1, false});
  ASSERT_TRUE(p);
  const auto head = p->position(0, static_cast<std::size_t>(m->skeleton.find("Head")));
  const auto toe = p->position(0, static_cast<std::size_t>(m->skeleton.find("Toes_L")));
  EXPECT_NEAR(head.y(), 139.3, 0.1);  // the independent FK's value
  EXPECT_NEAR(toe.y(), 4.8, 0.1);
}

}  // namespace
}  // namespace dancecut
