// The descriptors of choreography units (descriptor.h): the pose does not depend on where the
// dancer stands or faces; the mirror swaps the sides and negates x, exactly, and is its own
// inverse; the search key samples the trajectory at fixed fractions of the unit; a missing point
// is refused.
#include "dancecut/library/descriptor.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "dancecut/features/feature_set.h"
#include "dancecut/library/search.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/synth/dancer.h"
#include "library_test_support.h"

namespace dancecut {
namespace {

TEST(unit_descriptor, pose_does_not_depend_on_place_or_facing) {
  synth_options so;
  so.choreography.num_phrases = 2;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d);
  motion moved = d->dance;
  // Hips channels: X Y Z position, then Y X Z rotation. Move 3 m along x and turn 90 degrees.
  const std::size_t nc = moved.skeleton.num_channels();
  for (std::size_t f = 0; f < moved.num_frames; ++f) {
    double* v = &moved.values[f * nc];
    const double x = v[0], z = v[2];
    v[0] = z + 300.0;
    v[2] = -x;
    v[3] += 90.0;
  }
  std::int64_t id = 1;
  const std::vector<labelled_unit> a = describe_take(d->dance, *d, so, 1, id);
  const std::vector<labelled_unit> b = describe_take(moved, *d, so, 2, id);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT(pose_distance(a[i].d.pose, b[i].d.pose), 1e-3);
    EXPECT_NEAR(a[i].d.travel, b[i].d.travel, 1e-6);
    EXPECT_NEAR(a[i].d.symmetric_share, b[i].d.symmetric_share, 1e-9);
    EXPECT_EQ(a[i].d.left_feet, b[i].d.left_feet);
    EXPECT_EQ(a[i].d.left_feet.size(), static_cast<std::size_t>(2 * a[i].d.counts));
    EXPECT_EQ(a[i].d.first.pose.size(), k_pose_floats);
    EXPECT_EQ(a[i].d.pose.size(),
              static_cast<std::size_t>(a[i].d.counts * k_samples_per_count) * k_pose_floats);
  }
}

TEST(unit_descriptor, mirror_swaps_the_sides_negates_x_and_is_its_own_inverse) {
  // Two samples, every value distinct: point p, axis c of sample k holds 100 k + 10 p + c.
  std::vector<float> pose(2 * k_pose_floats);
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t p = 0; p < k_descriptor_points.size(); ++p)
      for (std::size_t c = 0; c < 3; ++c)
        pose[k * k_pose_floats + p * 3 + c] = static_cast<float>(100 * k + 10 * p + c + 1);
  const std::vector<float> m = mirror_pose(pose);
  ASSERT_EQ(m.size(), pose.size());
  for (std::size_t k = 0; k < 2; ++k) {
    for (std::size_t p = 0; p < k_descriptor_points.size(); ++p) {
      const std::size_t q = p < 5 ? p + 5 : p - 5;  // the other side's point
      EXPECT_EQ(m[k * k_pose_floats + p * 3 + 0], -pose[k * k_pose_floats + q * 3 + 0]);
      EXPECT_EQ(m[k * k_pose_floats + p * 3 + 1], pose[k * k_pose_floats + q * 3 + 1]);
      EXPECT_EQ(m[k * k_pose_floats + p * 3 + 2], pose[k * k_pose_floats + q * 3 + 2]);
    }
  }
  EXPECT_EQ(mirror_pose(m), pose);
  // The partner of each left point is its right point in the same order.
  for (std::size_t p = 0; p < 5; ++p) {
    EXPECT_EQ(role_name(k_descriptor_points[p]).substr(5), role_name(k_descriptor_points[p + 5]).substr(6));
  }
}

TEST(unit_descriptor, search_key_samples_fixed_fractions_of_the_unit) {
  // A 2-count trajectory (8 samples) whose every value in sample k is k: the key's sample i lies
  // at (i + 0.5) / 8 of the unit, sample position (i + 0.5) / 8 * 8 = i + 0.5, clamped to 7.
  const int counts = 2;
  std::vector<float> pose(static_cast<std::size_t>(counts * k_samples_per_count) * k_pose_floats);
  for (std::size_t i = 0; i < pose.size(); ++i) pose[i] = static_cast<float>(i / k_pose_floats);
  const std::vector<float> key = search_key(pose, counts);
  ASSERT_EQ(key.size(), k_key_floats);
  for (int i = 0; i < k_key_samples; ++i) {
    const float want = std::min(static_cast<float>(i) + 0.5f, 7.0f);
    for (std::size_t j = 0; j < k_key_points.size() * 3; ++j)
      EXPECT_FLOAT_EQ(key[static_cast<std::size_t>(i) * k_key_points.size() * 3 + j], want) << i;
  }
  // Which points: the key holds the wrists and toes only (a pose moving only the elbows has a
  // constant key).
  std::vector<float> elbows(pose.size(), 1.0f);
  for (std::size_t k = 0; k < pose.size() / k_pose_floats; ++k) {
    elbows[k * k_pose_floats + 0] = static_cast<float>(k);
    elbows[k * k_pose_floats + 15] = static_cast<float>(k);
  }
  for (float v : search_key(elbows, counts)) EXPECT_EQ(v, 1.0f);
  // An empty trajectory or no counts: a zero key of the same length.
  EXPECT_EQ(search_key({}, 2), std::vector<float>(k_key_floats, 0.0f));
  EXPECT_EQ(search_key(pose, 0), std::vector<float>(k_key_floats, 0.0f));
}

TEST(unit_descriptor, mirror_fields_and_lengths_agree_with_the_pose) {
  synth_options so;
  so.choreography.num_phrases = 1;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d);
  std::int64_t id = 1;
  const std::vector<labelled_unit> units = describe_take(d->dance, *d, so, 1, id);
  ASSERT_FALSE(units.empty());
  for (const labelled_unit& u : units) {
    EXPECT_EQ(u.d.pose_mirror, mirror_pose(u.d.pose));
    EXPECT_EQ(u.d.first.velocity.size(), k_pose_floats);
    EXPECT_EQ(u.d.last.pose.size(), k_pose_floats);
    EXPECT_NEAR(u.d.bpm, so.bpm, 0.5);
    EXPECT_GE(u.d.symmetric_share, 0.0);
    EXPECT_LE(u.d.symmetric_share, 1.0);
    EXPECT_NEAR(u.d.steps_per_count, static_cast<double>(u.d.landings) / u.d.counts, 1e-9);
  }
}

TEST(unit_descriptor, a_missing_descriptor_point_is_refused) {
  synth_options so;
  so.choreography.num_phrases = 1;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d);
  body_roles roles = find_body_roles(d->dance.skeleton);
  result<feature_set> f = extract_features(d->dance, {}, &roles);
  ASSERT_TRUE(f);
  result<count_grid> g =
      count_grid::from_tempo(so.bpm, so.start_s, d->dance.frame_time_s, d->dance.num_frames);
  ASSERT_TRUE(g);
  roles.point[static_cast<std::size_t>(role::left_toe)] = -1;
  result<unit_descriptor> u = describe_span(d->dance, roles, *f, *g, 0, 4);
  ASSERT_FALSE(u);
  EXPECT_EQ(u.error().code, error_code::missing) << u.error().describe();
}

}  // namespace
}  // namespace dancecut
