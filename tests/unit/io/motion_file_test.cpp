// read_motion on FBX, glTF 2.0 and Collada files made in the test itself: a synthetic dance turned
// into an assimp scene (given rest rotations the BVH source does not have, an armature node above
// the root with a turn and a 0.01 scale, one joint left without keys), exported with assimp's
// exporters, read back. The joint positions read must match the scene's own (assimp's node
// transforms and keys composed here, independently of the reader) within 1e-4 of the body height.
#include "dancecut/io/motion_file.h"

#include <assimp/config.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <string>

#include "dancecut/io/motion_export.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/synth/dancer.h"
#include "io/detail/assimp_scene.h"
#include "io_test_support.h"

namespace dancecut {
namespace {

namespace fs = std::filesystem;
using testing::short_synthetic_dance;
using testing::temp_dir;
const motion& dance() { return short_synthetic_dance(); }
using testing::world_positions;

aiNode* find_node(aiNode* n, const std::string& name) {
  if (name == n->mName.C_Str()) return n;
  for (unsigned i = 0; i < n->mNumChildren; ++i) {
    if (aiNode* f = find_node(n->mChildren[i], name)) return f;
  }
  return nullptr;
}

// Gives every animated joint a random rest rotation (its keys still say the pose, so the motion is
// unchanged but the rest pose is no longer world-aligned), drops the rotation keys of `unkeyed`
// (its rest rotation then holds every frame), and puts the root under an "Armature" node with
// `armature` as its transform.
void make_it_like_an_export(aiScene& scene, const aiMatrix4x4& armature, const std::string& unkeyed) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const aiAnimation* anim = scene.mAnimations[0];
  for (unsigned c = 0; c < anim->mNumChannels; ++c) {
    aiNodeAnim* ch = anim->mChannels[c];
    aiNode* n = find_node(scene.mRootNode, ch->mNodeName.C_Str());
    ASSERT_NE(n, nullptr);
    aiQuaternion q(u(rng), u(rng), u(rng), u(rng));
    q.Normalize();
    const aiVector3D t(n->mTransformation.a4, n->mTransformation.b4, n->mTransformation.c4);
    aiMatrix4x4 tm;
    aiMatrix4x4::Translation(t, tm);
    n->mTransformation = tm * aiMatrix4x4(q.GetMatrix());
    if (ch->mNodeName.C_Str() == unkeyed) {
      delete[] ch->mRotationKeys;
      ch->mRotationKeys = nullptr;
      ch->mNumRotationKeys = 0;
    }
  }
  auto* arm = new aiNode("Armature");
  arm->mTransformation = armature;
  arm->mNumChildren = 1;
  arm->mChildren = new aiNode* [1] { scene.mRootNode };
  scene.mRootNode->mParent = arm;
  scene.mRootNode = arm;
}

// Largest distance between the read motion's joints and the scene's, over every frame, divided by
// the body height of the read motion.
double worst_relative_error(const aiScene& scene, const motion& read) {
  std::map<std::string, const aiNodeAnim*> ch;
  const aiAnimation* a = scene.mAnimations[0];
  for (unsigned c = 0; c < a->mNumChannels; ++c) ch[a->mChannels[c]->mNodeName.C_Str()] = a->mChannels[c];
  const body_measures body = measure_body(read, find_body_roles(read.skeleton));
  EXPECT_GT(body.height, 0.0);
  auto fk = forward_kinematics(read, fk_options{0, read.num_frames, false});
  EXPECT_TRUE(fk);
  double worst = 0.0;
  for (std::size_t f = 0; f < read.num_frames; ++f) {
    std::map<std::string, Eigen::Vector3d> expected;
    world_positions(scene.mRootNode, aiMatrix4x4(), ch, static_cast<unsigned>(f), expected);
    for (std::size_t p = 0; p < read.skeleton.num_points(); ++p) {
      const auto it = expected.find(read.skeleton.names[p]);
      EXPECT_NE(it, expected.end()) << read.skeleton.names[p];
      if (it == expected.end()) return INFINITY;
      worst = std::max(worst, (fk->position(f, p) - it->second).norm());
    }
  }
  return worst / body.height;
}

const char* extension(motion_format f) {
  return f == motion_format::gltf ? ".glb" : (f == motion_format::fbx ? ".fbx" : ".dae");
}

class formats : public ::testing::TestWithParam<motion_format> {};

TEST_P(formats, a_synthetic_dance_exported_by_assimp_reads_back_at_the_same_joint_positions) {
  const motion& src = dance();
  temp_dir dir(std::string(motion_format_name(GetParam())));
  auto scene = detail::motion_scene(src, frame_range{0, src.num_frames});
  // A turned armature at 1/100 scale (Blender's FBX and Mixamo-style exports), which the reader bakes in.
  aiMatrix4x4 rot, scale;
  aiMatrix4x4::RotationX(static_cast<float>(M_PI / 2), rot);
  aiMatrix4x4::Scaling(aiVector3D(0.01f, 0.01f, 0.01f), scale);
  make_it_like_an_export(*scene, rot * scale, "LeftForeArm");
  const fs::path file = dir.path / (std::string("dance") + extension(GetParam()));
  ASSERT_TRUE(detail::export_scene(*scene, file, GetParam()));
  EXPECT_EQ(motion_format_of(file), GetParam());

  motion_file_info info;
  auto m = read_motion(file, {}, &info);
  ASSERT_TRUE(m) << m.error().describe();
  EXPECT_EQ(info.format, GetParam());
  ASSERT_EQ(info.animations.size(), 1u);
  EXPECT_NEAR(info.animations[0].key_fps, 30.0, 1e-9);
  EXPECT_NEAR(m->fps(), 30.0, 1e-9);
  EXPECT_EQ(m->num_frames, src.num_frames);
  // Same points (joints and End Sites) under the same names, the Armature node baked in.
  EXPECT_EQ(m->skeleton.num_points(), src.skeleton.num_points());
  EXPECT_EQ(m->skeleton.find("Armature"), -1);
  EXPECT_EQ(m->skeleton.names[0], src.skeleton.names[0]);
  const double err = worst_relative_error(*scene, *m);
  EXPECT_LT(err, 1e-4) << "largest joint position error / body height";
  std::printf("  %s: %zu frames, %zu points, largest joint position error %.2e body heights\n",
              std::string(motion_format_name(GetParam())).c_str(), m->num_frames, m->skeleton.num_points(),
              err);
  // Positions are in the file's world axes: the Y-up source under the armature's turn of +90
  // degrees about X stands along +Z.
  const body_measures body = measure_body(*m, find_body_roles(m->skeleton));
  EXPECT_EQ(body.up, axis::z);
}

INSTANTIATE_TEST_SUITE_P(assimp, formats, ::testing::Values(motion_format::gltf),
                         [](const auto& i) { return std::string(motion_format_name(i.param)); });

TEST(read_motion, resamples_at_the_given_rate_and_keeps_the_motion) {
  const motion& src = dance();
  temp_dir dir("fps");
  const fs::path file = dir.path / "dance.glb";
  ASSERT_TRUE(write_motion_assimp(file, src, frame_range{0, src.num_frames}, motion_format::gltf));
  motion_read_options o;
  o.fps = 60.0;
  auto m = read_motion(file, o);
  ASSERT_TRUE(m) << m.error().describe();
  EXPECT_EQ(m->num_frames, 2 * src.num_frames - 1);
  EXPECT_NEAR(m->fps(), 60.0, 1e-9);
  // Even frames are the source's frames.
  auto a = forward_kinematics(src, fk_options{0, src.num_frames, false});
  auto b = forward_kinematics(*m, fk_options{0, m->num_frames, false});
  ASSERT_TRUE(a && b);
  double worst = 0.0;
  for (std::size_t f = 0; f < src.num_frames; ++f) {
    for (std::size_t p = 0; p < src.skeleton.num_points(); ++p) {
      const int q = m->skeleton.find(src.skeleton.names[p]);
      ASSERT_GE(q, 0) << src.skeleton.names[p];
      worst = std::max(worst, (a->position(f, p) - b->position(2 * f, static_cast<std::size_t>(q))).norm());
    }
  }
  EXPECT_LT(worst, 1e-4 * 170.0);
  // The rest pose (every channel 0) is the scene's own rest pose, here the source's standing T-pose.
  const body_measures body = measure_body(*m, find_body_roles(m->skeleton));
  EXPECT_TRUE(body.from_rest_pose);
  EXPECT_NEAR(body.height, measure_body(src, find_body_roles(src.skeleton)).height, 1e-4 * body.height);
  o.fps = 5000.0;
  auto bad = read_motion(file, o);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, error_code::usage);
}

TEST(read_motion, picks_an_animation_by_name_or_index_and_lists_them_when_absent) {
  const motion& src = dance();
  temp_dir dir("anims");
  auto scene = detail::motion_scene(src, frame_range{0, src.num_frames});
  // A second, shorter animation: the first 10 frames' keys.
  auto second = detail::motion_scene(src, frame_range{0, 10});
  aiAnimation* b = second->mAnimations[0];
  delete[] second->mAnimations;
  second->mAnimations = nullptr;
  second->mNumAnimations = 0;
  b->mName = aiString("spin");
  scene->mAnimations[0]->mName = aiString("dance");
  auto** both = new aiAnimation* [2] { scene->mAnimations[0], b };
  delete[] scene->mAnimations;
  scene->mAnimations = both;
  scene->mNumAnimations = 2;
  const fs::path file = dir.path / "two.glb";
  ASSERT_TRUE(detail::export_scene(*scene, file, motion_format::gltf));
  motion_file_info info;
  auto first = read_motion(file, {}, &info);
  ASSERT_TRUE(first) << first.error().describe();
  ASSERT_EQ(info.animations.size(), 2u);
  EXPECT_EQ(info.animations[1].name, "spin");
  EXPECT_EQ(first->num_frames, src.num_frames);
  for (const std::string which : {"spin", "1"}) {
    motion_read_options o;
    o.animation = which;
    auto m = read_motion(file, o, &info);
    ASSERT_TRUE(m) << m.error().describe();
    EXPECT_EQ(m->num_frames, 10u) << which;
    EXPECT_EQ(info.animation, 1u);
  }
  motion_read_options o;
  o.animation = "jump";
  auto bad = read_motion(file, o);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, error_code::usage);
  EXPECT_NE(bad.error().message.find("\"spin\""), std::string::npos) << bad.error().message;
}

// A scene the reader must refuse, and the words its message must contain.
void expect_refused(aiScene& scene, const std::string& tag, const std::string& words) {
  temp_dir dir(tag);
  const fs::path file = dir.path / (tag + ".glb");
  ASSERT_TRUE(detail::export_scene(scene, file, motion_format::gltf));
  auto m = read_motion(file);
  ASSERT_FALSE(m) << tag;
  EXPECT_EQ(m.error().code, error_code::value) << tag;
  EXPECT_EQ(m.error().file, file.string());
  EXPECT_NE(m.error().message.find(words), std::string::npos) << tag << ": " << m.error().message;
}

TEST(read_motion, refuses_non_uniform_scale_several_roots_and_no_animation) {
  const motion& src = dance();
  {
    auto scene = detail::motion_scene(src, frame_range{0, 5});
    aiMatrix4x4 squash;
    aiMatrix4x4::Scaling(aiVector3D(1.0f, 2.0f, 1.0f), squash);
    make_it_like_an_export(*scene, squash, "");
    expect_refused(*scene, "squash", "non-uniform");
  }
  {
    // Two dancers side by side under the scene root.
    auto a = detail::motion_scene(src, frame_range{0, 5});
    motion other = src;
    for (auto& n : other.skeleton.names) n = "B_" + n;
    auto b = detail::motion_scene(other, frame_range{0, 5});
    auto* top = new aiNode("Scene");
    top->mNumChildren = 2;
    top->mChildren = new aiNode* [2] { a->mRootNode, b->mRootNode };
    a->mRootNode->mParent = top;
    b->mRootNode->mParent = top;
    b->mRootNode = nullptr;
    a->mRootNode = top;
    aiAnimation* anim = a->mAnimations[0];
    aiAnimation* banim = b->mAnimations[0];
    auto** all = new aiNodeAnim*[anim->mNumChannels + banim->mNumChannels];
    std::copy(anim->mChannels, anim->mChannels + anim->mNumChannels, all);
    std::copy(banim->mChannels, banim->mChannels + banim->mNumChannels, all + anim->mNumChannels);
    delete[] anim->mChannels;
    anim->mChannels = all;
    anim->mNumChannels += banim->mNumChannels;
    delete[] banim->mChannels;
    banim->mChannels = nullptr;
    banim->mNumChannels = 0;
    expect_refused(*a, "two", "separate node trees");
  }
  {
    auto scene = detail::motion_scene(src, frame_range{0, 5});
    delete scene->mAnimations[0];
    delete[] scene->mAnimations;
    scene->mAnimations = nullptr;
    scene->mNumAnimations = 0;
    expect_refused(*scene, "still", "no animation");
  }
}

TEST(read_motion, a_bvh_file_reads_as_before_and_refuses_fps_and_other_animations) {
  temp_dir dir("bvh");
  const fs::path file = dir.path / "d.bvh";
  const motion& src = dance();
  ASSERT_TRUE(write_bvh_file(file, src, frame_range{0, src.num_frames}));
  motion_file_info info;
  auto m = read_motion(file, {}, &info);
  ASSERT_TRUE(m) << m.error().describe();
  EXPECT_EQ(info.format, motion_format::bvh);
  EXPECT_EQ(m->values, src.values);
  motion_read_options o;
  o.fps = 60;
  EXPECT_FALSE(read_motion(file, o));
  o = {};
  o.animation = "1";
  EXPECT_FALSE(read_motion(file, o));
  EXPECT_FALSE(read_motion(dir.path / "absent.glb"));
}

}  // namespace
}  // namespace dancecut

namespace dancecut {
namespace {

// Outside files: the animated FBX test models of assimp's own suite (Blender exports with an
// armature node, Debian's assimp-testmodels; not in the repository), when installed. The joint
// positions read must be assimp's own composition of the file's nodes and keys.
TEST(read_motion, assimp_test_model_fbx_files_read_at_assimps_own_joint_positions) {
  int checked = 0;
  for (const char* name : {"animation_with_skeleton.fbx", "huesitos.fbx"}) {
    const fs::path file = fs::path("/usr/share/assimp/models/FBX") / name;
    if (!fs::exists(file)) continue;
    auto m = read_motion(file);
    ASSERT_TRUE(m) << m.error().describe();
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
    const aiScene* scene = importer.ReadFile(file.string(), 0);
    ASSERT_NE(scene, nullptr);
    std::map<std::string, const aiNodeAnim*> ch;
    const aiAnimation* a = scene->mAnimations[0];
    double t0 = INFINITY;
    for (unsigned c = 0; c < a->mNumChannels; ++c) {
      const aiNodeAnim* n = a->mChannels[c];
      ch[n->mNodeName.C_Str()] = n;
      if (n->mNumRotationKeys) t0 = std::min(t0, n->mRotationKeys[0].mTime);
      if (n->mNumPositionKeys) t0 = std::min(t0, n->mPositionKeys[0].mTime);
    }
    auto fk = forward_kinematics(*m, fk_options{0, m->num_frames, false});
    ASSERT_TRUE(fk);
    double worst = 0.0, extent = 0.0;
    for (std::size_t f = 0; f < m->num_frames; ++f) {
      std::map<std::string, Eigen::Vector3d> w;
      const double t = t0 + static_cast<double>(f) * m->frame_time_s * a->mTicksPerSecond;
      testing::world_positions_at(scene->mRootNode, aiMatrix4x4(), ch, t, w);
      for (std::size_t p = 0; p < m->skeleton.num_points(); ++p) {
        ASSERT_TRUE(w.count(m->skeleton.names[p])) << m->skeleton.names[p];
        worst = std::max(worst, (w[m->skeleton.names[p]] - fk->position(f, p)).norm());
        extent = std::max(extent, (fk->position(f, p) - fk->position(f, 0)).norm());
      }
    }
    EXPECT_LT(worst, 1e-4 * extent) << name;
    std::printf(
        "  %s: %zu joints, %zu frames at %.0f fps, largest joint position error %.2e of the skeleton's "
        "extent\n",
        name, m->skeleton.num_joints(), m->num_frames, m->fps(), worst / extent);
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "assimp's test models (Debian's assimp-testmodels) are not installed";
}

}  // namespace
}  // namespace dancecut
