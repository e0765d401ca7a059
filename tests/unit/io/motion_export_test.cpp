// Writing a motion through assimp's exporter (motion_export.h): a range of a synthetic dance
// written as glTF binary reads back (read_motion) at the same joint positions within float
// rounding, with the range's frame count and rate; BVH is refused (it has its own writer), so
// are FBX and Collada (assimp cannot read back what it writes in them) and bad ranges, and an
// unwritable path leaves no file behind.
#include "dancecut/io/motion_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/synth/dancer.h"
#include "io_test_support.h"

namespace dancecut {
namespace {

namespace fs = std::filesystem;

const motion& dance() { return testing::short_synthetic_dance(); }

TEST(write_motion_assimp, a_range_reads_back_at_the_same_joint_positions) {
  const motion& src = dance();
  testing::temp_dir dir("export_gltf");
  const fs::path file = dir.path / "clip.glb";
  const frame_range range{10, 50};
  const status w = write_motion_assimp(file, src, range, motion_format::gltf);
  ASSERT_TRUE(w) << w.error().describe();
  auto back = read_motion(file);
  ASSERT_TRUE(back) << back.error().describe();
  EXPECT_EQ(back->num_frames, range.end - range.begin);
  EXPECT_NEAR(back->fps(), src.fps(), 1e-6 * src.fps());
  auto a = forward_kinematics(src, fk_options{range.begin, range.end - range.begin, false});
  auto b = forward_kinematics(*back, fk_options{0, back->num_frames, false});
  ASSERT_TRUE(a && b);
  double worst = 0.0;
  for (std::size_t f = 0; f < back->num_frames; ++f) {
    for (std::size_t p = 0; p < src.skeleton.num_points(); ++p) {
      const int q = back->skeleton.find(src.skeleton.names[p]);
      ASSERT_GE(q, 0) << src.skeleton.names[p];
      worst = std::max(worst, (a->position(f, p) - b->position(f, static_cast<std::size_t>(q))).norm());
    }
  }
  EXPECT_LT(worst, 1e-4 * 170.0);
  // Nothing but the file itself is left in the folder (written atomically).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}), 1);
}

TEST(write_motion_assimp, refuses_other_formats_bad_ranges_and_unwritable_paths) {
  const motion& src = dance();
  testing::temp_dir dir("export_bad");
  for (const motion_format f : {motion_format::bvh, motion_format::fbx, motion_format::collada}) {
    const status s = write_motion_assimp(dir.path / "a.out", src, {0, 10}, f);
    ASSERT_FALSE(s) << motion_format_name(f);
    EXPECT_EQ(s.error().code, error_code::usage);
  }
  const status fbx = write_motion_assimp(dir.path / "a.fbx", src, {0, 10}, motion_format::fbx);
  EXPECT_NE(fbx.error().message.find("glTF"), std::string::npos) << fbx.error().describe();
  for (const frame_range r : {frame_range{10, 10}, frame_range{20, 10}, frame_range{0, src.num_frames + 1}}) {
    const status s = write_motion_assimp(dir.path / "a.glb", src, r, motion_format::gltf);
    ASSERT_FALSE(s) << r.begin << ".." << r.end;
    EXPECT_EQ(s.error().code, error_code::range);
  }
  const status io =
      write_motion_assimp(dir.path / "no_such_folder" / "a.glb", src, {0, 10}, motion_format::gltf);
  ASSERT_FALSE(io);
  EXPECT_EQ(io.error().code, error_code::io);
  EXPECT_TRUE(fs::is_empty(dir.path));
}

}  // namespace
}  // namespace dancecut
