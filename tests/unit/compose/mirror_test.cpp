// Tests of the left-right mirror image of a dance (include/dancecut/compose/mirror.h) and of
// mirrored units in compose: the mirror's world positions are the source's reflected, with left and
// right exchanged, and a composed slot marked mirrored dances exactly that.
#include "dancecut/compose/mirror.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dancecut/compose/compose.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "synthetic_takes.h"

namespace dancecut {
namespace {

TEST(mirror, left_and_right_exchange_and_positions_reflect) {
  const motion m = testing::synthetic_compose_take(4, 120.0, 2).dance;
  const body_roles roles = find_body_roles(m.skeleton);
  result<mirror_map> map = find_mirror_map(m.skeleton, roles);
  ASSERT_TRUE(map) << map.error().describe();
  EXPECT_EQ(map->partner[static_cast<std::size_t>(roles[role::left_knee])], roles[role::right_knee]);
  EXPECT_EQ(map->partner[static_cast<std::size_t>(roles[role::right_wrist])], roles[role::left_wrist]);
  EXPECT_EQ(map->partner[static_cast<std::size_t>(roles[role::hips])], roles[role::hips]);
  const motion mirrored = mirror_motion(m, *map);
  ASSERT_EQ(mirrored.num_frames, m.num_frames);
  result<poses> a = forward_kinematics(m), b = forward_kinematics(mirrored);
  ASSERT_TRUE(a && b);
  double worst = 0.0, moved = 0.0;
  for (std::size_t f = 0; f < m.num_frames; f += 7) {
    for (std::size_t p = 0; p < m.skeleton.num_points(); ++p) {
      Eigen::Vector3d want = a->position(f, p);
      want[map->lateral_axis] = -want[map->lateral_axis];
      const auto q = static_cast<std::size_t>(map->partner[p]);
      worst = std::max(worst, (b->position(f, q) - want).norm());
      moved = std::max(moved, (b->position(f, q) - a->position(f, q)).norm());
    }
  }
  EXPECT_LT(worst, 1e-6);  // file units (cm): exact up to the Euler round trip
  EXPECT_GT(moved, 5.0);   // and the mirror is not the dance itself
}

TEST(mirror, refuses_an_asymmetric_skeleton) {
  motion m = testing::synthetic_compose_take(4, 120.0, 2).dance;
  const body_roles roles = find_body_roles(m.skeleton);
  const auto knee = static_cast<std::size_t>(roles[role::left_knee]);
  m.skeleton.offsets[knee][1] *= 1.5;  // a left thigh half as long again as the right
  result<mirror_map> map = find_mirror_map(m.skeleton, roles);
  ASSERT_FALSE(map);
  EXPECT_NE(map.error().message.find("mirror image"), std::string::npos) << map.error().message;
}

// A take with one 8-count unit cannot fill two phrases alone (the same unit twice in a row is
// never allowed); its mirror image can take the second, and what is danced there is the mirror.
TEST(mirror, compose_uses_the_mirror_image_and_marks_it) {
  compose_take t = testing::synthetic_compose_take(6, 120.0, 2);
  t.segments.clear();
  segment_span s;
  s.start_count = 0;
  s.end_count = 8;
  t.segments.push_back(s);
  std::vector<compose_take> takes{t};
  compose_options o;
  o.bpm = 120.0;
  o.counts = 16;
  o.start_s = 1.0;
  o.motion_beat_shift_beats = 0.0;  // frames then map one to one (below)
  o.contact_ease_beats = 0.0;       // the legs as the units have them near every contact (below)
  o.mirror = false;
  EXPECT_FALSE(compose_dances(takes, o));
  o.mirror = true;
  result<std::vector<composed_dance>> r = compose_dances(takes, o);
  ASSERT_TRUE(r) << r.error().describe();
  const composed_dance& d = r->front();
  ASSERT_EQ(d.slots.size(), 2u);
  EXPECT_NE(d.slots[0].mirrored, d.slots[1].mirrored);
  // Outside the transitions (half of the longest, blend_max_beats, on each side of a join), each
  // joint's local rotation (below the root) is the source's partner's, reflected: target and
  // source share tempo and frame rate, so frames map one to one.
  const body_roles roles = find_body_roles(t.dance.skeleton);
  const mirror_map map = *find_mirror_map(t.dance.skeleton, roles);
  const compose_slot& m = d.slots[0].mirrored ? d.slots[0] : d.slots[1];
  Eigen::Matrix3d reflect = Eigen::Matrix3d::Identity();
  reflect(map.lateral_axis, map.lateral_axis) = -1.0;
  double worst = 0.0;
  std::size_t checked = 0;
  const auto count_frame =
      static_cast<std::int64_t>(std::llround(d.count_times_s[m.target_first_count] * 60.0));
  const auto half_transition = static_cast<std::int64_t>(std::ceil(o.blend_max_beats / 2.0 * 30.0));
  for (std::int64_t f = count_frame + 30; f < m.target_end_frame - half_transition - 5; f += 5) {
    const std::int64_t src = m.source_first_frame + (f - count_frame);
    for (std::size_t p = 1; p < t.dance.skeleton.num_points(); ++p) {
      if (t.dance.skeleton.channel_count[p] == 0) continue;
      const auto q = static_cast<std::size_t>(map.partner[p]);
      const Eigen::Matrix3d want =
          reflect *
          local_rotation(t.dance.skeleton, t.dance.frame(static_cast<std::size_t>(src)), p)
              .toRotationMatrix() *
          reflect;
      const Eigen::Matrix3d got =
          local_rotation(d.dance.skeleton, d.dance.frame(static_cast<std::size_t>(f)), q).toRotationMatrix();
      worst = std::max(worst, (got - want).norm());
      ++checked;
    }
  }
  EXPECT_GT(checked, 100u);
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace dancecut
