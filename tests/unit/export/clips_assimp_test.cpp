// An outside check of the clips: every clip `write_clips` writes is loaded with assimp (Open Asset
// Import Library, BSD-3-Clause; Debian's libassimp-dev, linked into this test only) and the poses
// assimp computes from it (its node hierarchy and animation keys) are compared with our forward
// kinematics of the same clip. On a synthetic dancer always; on the CMU take (a ZYX root order,
// rerooted) when the shared data is present.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "dancecut/bvh/reader.h"
#include "dancecut/export/clips.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/synth/dancer.h"
#include "segmented_dance.h"
#include "test_support.h"

#ifdef DANCECUT_HAVE_ASSIMP
#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#endif

namespace dancecut {
namespace {

namespace fs = std::filesystem;

#ifdef DANCECUT_HAVE_ASSIMP

// World transforms of every animated node at `frame`, from assimp's keys (position and rotation
// key `frame` of each channel, the node's own transform for unanimated nodes).
void world_transforms(const aiNode* node, const aiMatrix4x4& parent, const std::map<std::string, const aiNodeAnim*>& channels,
                      unsigned frame, std::map<std::string, aiMatrix4x4>& out) {
  aiMatrix4x4 local = node->mTransformation;
  const auto it = channels.find(node->mName.C_Str());
  if (it != channels.end()) {
    const aiNodeAnim* c = it->second;
    const unsigned pk = std::min(frame, c->mNumPositionKeys - 1);
    const unsigned rk = std::min(frame, c->mNumRotationKeys - 1);
    aiMatrix4x4 t;
    aiMatrix4x4::Translation(c->mPositionKeys[pk].mValue, t);
    local = t * aiMatrix4x4(c->mRotationKeys[rk].mValue.GetMatrix());
  }
  const aiMatrix4x4 world = parent * local;
  out[node->mName.C_Str()] = world;
  for (unsigned i = 0; i < node->mNumChildren; ++i) world_transforms(node->mChildren[i], world, channels, frame, out);
}

// Loads `path` with assimp and checks it against our reading of the same file. Returns the largest
// joint position difference found (file units).
double check_with_assimp(const fs::path& path) {
  auto ours = read_bvh_file(path);
  EXPECT_TRUE(ours) << path;
  if (!ours) return INFINITY;
  const aiScene* scene = aiImportFile(path.string().c_str(), aiProcess_ValidateDataStructure);
  EXPECT_NE(scene, nullptr) << path << ": assimp refused it: " << aiGetErrorString();
  if (scene == nullptr) return INFINITY;
  EXPECT_EQ(scene->mNumAnimations, 1u) << path;
  const aiAnimation* anim = scene->mAnimations[0];
  std::size_t joints = 0;
  for (std::uint8_t e : ours->skeleton.end_site) joints += e ? 0 : 1;
  EXPECT_EQ(anim->mNumChannels, joints) << path;
  EXPECT_NEAR(anim->mDuration, static_cast<double>(ours->num_frames - 1), 1e-9) << path;
  EXPECT_NEAR(anim->mTicksPerSecond, 1.0 / ours->frame_time_s, 1e-3 / ours->frame_time_s) << path;
  std::map<std::string, const aiNodeAnim*> channels;
  for (unsigned i = 0; i < anim->mNumChannels; ++i) {
    const aiNodeAnim* c = anim->mChannels[i];
    EXPECT_EQ(c->mNumRotationKeys, ours->num_frames) << path << " " << c->mNodeName.C_Str();
    channels[c->mNodeName.C_Str()] = c;
  }
  auto fk = forward_kinematics(*ours, fk_options{0, ours->num_frames, false});
  EXPECT_TRUE(fk);
  double worst = 0.0;
  for (std::size_t f : {std::size_t{0}, ours->num_frames / 2, ours->num_frames - 1}) {
    std::map<std::string, aiMatrix4x4> world;
    world_transforms(scene->mRootNode, aiMatrix4x4(), channels, static_cast<unsigned>(f), world);
    for (std::size_t p = 0; p < ours->skeleton.num_points(); ++p) {
      if (ours->skeleton.end_site[p]) continue;
      const auto w = world.find(ours->skeleton.names[p]);
      EXPECT_NE(w, world.end()) << path << ": assimp has no node " << ours->skeleton.names[p];
      if (w == world.end()) continue;
      const Eigen::Vector3d q = fk->position(f, p);
      const aiMatrix4x4& m = w->second;
      const double d = std::hypot(static_cast<double>(m.a4) - q.x(), static_cast<double>(m.b4) - q.y(),
                                  static_cast<double>(m.c4) - q.z());
      worst = std::max(worst, d);
    }
  }
  aiReleaseImport(scene);
  return worst;
}

struct temp_dir {
  fs::path path;
  explicit temp_dir(const std::string& tag) {
    path = fs::temp_directory_path() / ("dancecut_assimp_" + std::to_string(::getpid()) + "_" + tag);
    fs::remove_all(path);
  }
  ~temp_dir() { fs::remove_all(path); }
};

void cut_and_check(const motion& m, const count_grid& grid, const segmentation& seg, const clip_options& o,
                   const std::string& tag, double tolerance) {
  temp_dir dir(tag);
  auto clips = write_clips(dir.path, m, grid, seg, o, clip_source_info{});
  ASSERT_TRUE(clips) << clips.error().message;
  ASSERT_FALSE(clips->empty());
  double largest = 0.0;
  for (const clip& c : *clips) {
    const double worst = check_with_assimp(dir.path / c.file_name);
    EXPECT_LT(worst, tolerance) << tag << " " << c.file_name << ": assimp's poses differ from ours by " << worst;
    largest = std::max(largest, worst);
  }
  std::printf("  %s: %zu clips, largest joint position difference assimp vs ours %.2e file units\n", tag.c_str(),
              clips->size(), largest);
}

TEST(clips_assimp, synthetic_clips_load_in_assimp_with_our_poses) {
  synth_options so;
  so.choreography.num_phrases = 2;
  so.choreography.seed = 9;
  const testing::segmented_dance d = testing::segmented_synth_dance(so);
  // assimp keeps floats: 0.01 cm allows for their rounding along a chain of joints.
  cut_and_check(d.m, d.grid, d.seg, clip_options{}, "plain", 1e-2);
  clip_options all;
  all.pad_frames = 4;
  all.reroot = true;
  all.include_reference_pose = true;
  cut_and_check(d.m, d.grid, d.seg, all, "rerooted", 1e-2);
}

TEST(clips_assimp, cmu_clips_rerooted_load_in_assimp_with_our_poses) {
  DANCECUT_REQUIRE_SHARED(path, "cmu_dance/05_02.bvh");
  auto m = read_bvh_file(path);
  ASSERT_TRUE(m);
  auto f = extract_features(*m);
  ASSERT_TRUE(f);
  // CMU 05_02 at 120 fps; a fixed grid (the estimator is not under test here).
  auto grid = count_grid::from_tempo(120.0, 1.0, m->frame_time_s, m->num_frames);
  ASSERT_TRUE(grid);
  segment_options so;
  so.which = method::tempo;
  auto seg = segment(*f, *grid, so);
  ASSERT_TRUE(seg);
  clip_options o;
  o.reroot = true;
  cut_and_check(*m, *grid, *seg, o, "cmu", 1e-2);   // CMU units (about 5.6 cm each)
}

#else

TEST(clips_assimp, skipped_without_assimp) {
  GTEST_SKIP() << "assimp (libassimp-dev) was not found when cmake ran; the outside check of the clips is skipped";
}

#endif

}  // namespace
}  // namespace dancecut
