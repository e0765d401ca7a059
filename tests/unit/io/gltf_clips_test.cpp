// `cut --format gltf`: every clip written as glTF 2.0 binary is read back by assimp (its own node
// transforms and keys composed here) and by read_motion, and both give the source frames' joint
// positions within 1e-4 of the body height.
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "dancecut/export/clips.h"
#include "dancecut/io/motion_file.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "io_test_support.h"
#include "segmented_dance.h"

namespace dancecut {
namespace {

void check_clips(const clip_options& o, const std::string& tag) {
  synth_options so;
  so.choreography.num_phrases = 2;
  so.choreography.seed = 5;
  const testing::segmented_dance d = testing::segmented_synth_dance(so);
  testing::temp_dir dir("gltf_" + tag);
  auto clips = write_clips(dir.path, d.m, d.grid, d.seg, o, clip_source_info{});
  ASSERT_TRUE(clips) << clips.error().describe();
  ASSERT_GT(clips->size(), 1u);
  const double height = measure_body(d.m, find_body_roles(d.m.skeleton)).height;
  ASSERT_GT(height, 0.0);
  double worst_assimp = 0.0, worst_ours = 0.0;
  for (const clip& c : *clips) {
    ASSERT_EQ(c.file_name.substr(c.file_name.size() - 4), ".glb");
    const auto path = dir.path / c.file_name;
    // What was written, as our BVH clip would hold it (rerooting included).
    clip copy = c;
    auto expected = extract_clip(d.m, copy, o);
    ASSERT_TRUE(expected);
    auto fk = forward_kinematics(*expected, fk_options{0, expected->num_frames, false});
    ASSERT_TRUE(fk);

    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.string(), 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    ASSERT_EQ(scene->mNumAnimations, 1u);
    const aiAnimation* anim = scene->mAnimations[0];
    EXPECT_EQ(anim->mNumChannels, d.m.skeleton.num_joints());
    std::map<std::string, const aiNodeAnim*> ch;
    for (unsigned i = 0; i < anim->mNumChannels; ++i) {
      EXPECT_EQ(anim->mChannels[i]->mNumRotationKeys, c.num_frames);
      ch[anim->mChannels[i]->mNodeName.C_Str()] = anim->mChannels[i];
    }
    const double last_key_s =
        ch.begin()->second->mRotationKeys[c.num_frames - 1].mTime / anim->mTicksPerSecond;
    EXPECT_NEAR(last_key_s, expected->duration_s(), 1e-5) << c.file_name;

    auto ours = read_motion(path);
    ASSERT_TRUE(ours) << ours.error().describe();
    ASSERT_EQ(ours->num_frames, c.num_frames);
    EXPECT_NEAR(ours->frame_time_s, d.m.frame_time_s, 1e-9);
    ASSERT_EQ(ours->skeleton.num_points(), d.m.skeleton.num_points());
    auto back = forward_kinematics(*ours, fk_options{0, ours->num_frames, false});
    ASSERT_TRUE(back);
    for (std::size_t f = 0; f < c.num_frames; ++f) {
      std::map<std::string, Eigen::Vector3d> w;
      testing::world_positions(scene->mRootNode, aiMatrix4x4(), ch, static_cast<unsigned>(f), w);
      for (std::size_t p = 0; p < d.m.skeleton.num_points(); ++p) {
        const std::string& name = d.m.skeleton.names[p];
        ASSERT_TRUE(w.count(name)) << name;
        worst_assimp = std::max(worst_assimp, (w[name] - fk->position(f, p)).norm());
        const int q = ours->skeleton.find(name);
        ASSERT_GE(q, 0) << name;
        worst_ours = std::max(worst_ours,
                              (back->position(f, static_cast<std::size_t>(q)) - fk->position(f, p)).norm());
      }
    }
  }
  EXPECT_LT(worst_assimp / height, 1e-4);
  EXPECT_LT(worst_ours / height, 1e-4);
  std::printf(
      "  %s: %zu glTF clips; largest joint position error / body height: assimp %.2e, read_motion %.2e\n",
      tag.c_str(), clips->size(), worst_assimp / height, worst_ours / height);
}

TEST(gltf_clips, every_clip_reads_back_in_assimp_and_read_motion_at_the_source_positions) {
  clip_options o;
  o.format = motion_format::gltf;
  check_clips(o, "plain");
  o.pad_frames = 3;
  o.reroot = true;
  o.include_reference_pose = true;
  check_clips(o, "rerooted");
}

TEST(gltf_clips, fbx_and_collada_clips_are_refused) {
  synth_options so;
  so.choreography.num_phrases = 1;
  const testing::segmented_dance d = testing::segmented_synth_dance(so);
  for (motion_format f : {motion_format::fbx, motion_format::collada}) {
    clip_options o;
    o.format = f;
    auto p = plan_clips(d.m, d.grid, d.seg, o);
    ASSERT_FALSE(p);
    EXPECT_EQ(p.error().code, error_code::usage);
  }
}

}  // namespace
}  // namespace dancecut
