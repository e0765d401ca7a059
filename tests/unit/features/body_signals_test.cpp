// The whole body's per-frame signals (body_signals.h) on a wide synthetic dance: crouched units'
// hips sit lower than standing units' (the synthetic crouch is 0.21 leg), a unit a quarter turn
// further left turns the heading 90 degrees, the frames before the analysis are NaN, and the signals
// computed on their own equal the ones extract_features reads from its pass.
// (The heading runs clockwise seen from above: its header said the opposite.)
#include "dancecut/features/body_signals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dancecut/features/feature_set.h"
#include "dancecut/synth/dancer.h"

namespace dancecut {
namespace {

// Mean of v over the middle half of each unit matching `keep`, frames from the dance's counts.
template <class Keep>
double unit_mean(const std::vector<double>& v, const synth_dance& d, double fps, Keep keep) {
  double sum = 0.0;
  int n = 0;
  for (const synth_unit& u : d.plan.units) {
    if (!keep(u)) continue;
    const double t0 = d.count_times_s[static_cast<std::size_t>(u.first_count)];
    const double t1 = d.count_times_s[static_cast<std::size_t>(u.first_count + u.num_counts)];
    for (auto f = static_cast<std::size_t>((t0 + 0.25 * (t1 - t0)) * fps);
         f < static_cast<std::size_t>((t0 + 0.75 * (t1 - t0)) * fps) && f < v.size(); ++f) {
      if (std::isnan(v[f])) continue;
      sum += v[f];
      ++n;
    }
  }
  return n ? sum / n : std::nan("");
}

TEST(extract_body_signals, level_and_facing_follow_the_dance) {
  synth_options so;
  so.choreography.num_phrases = 16;
  so.choreography.seed = 4;
  so.choreography.family = move_family::wide;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d) << d.error().message;
  const body_roles roles = find_body_roles(d->dance.skeleton);
  result<feature_set> f = extract_features(d->dance, {}, &roles);
  ASSERT_TRUE(f);
  const body_signals b = extract_body_signals(d->dance, roles, *f);
  ASSERT_EQ(b.hip_height_leg.size(), d->dance.num_frames);
  ASSERT_GT(f->first_frame, 0u);
  EXPECT_TRUE(std::isnan(b.hip_height_leg[0]));
  const double fps = d->dance.fps();
  const double standing =
      unit_mean(b.hip_height_leg, *d, fps, [](const synth_unit& u) { return u.level == 0; });
  const double crouched =
      unit_mean(b.hip_height_leg, *d, fps, [](const synth_unit& u) { return u.level == 1; });
  ASSERT_FALSE(std::isnan(crouched)) << "seed 4 should crouch somewhere";
  EXPECT_NEAR(standing - crouched, 0.21, 0.05);
  // Facing, clockwise seen from above: each quarter turn to the left (synth_unit::facing + 1)
  // takes 90 degrees off.
  int turns = 0;
  for (int q = -2; q <= 2; ++q) {
    if (q == 0) continue;
    const double base = unit_mean(b.heading_deg, *d, fps, [](const synth_unit& u) { return u.facing == 0; });
    const double turned =
        unit_mean(b.heading_deg, *d, fps, [q](const synth_unit& u) { return u.facing == q; });
    if (std::isnan(turned)) continue;
    ++turns;
    EXPECT_NEAR(turned - base, -90.0 * q, 15.0) << q << " quarter turns";
  }
  EXPECT_GT(turns, 0) << "seed 4 should turn somewhere";
  // The same numbers extract_features keeps from its own pass.
  ASSERT_EQ(f->body_motion.hip_height_leg.size(), b.hip_height_leg.size());
  for (std::size_t i = f->first_frame; i < b.hip_height_leg.size(); i += 7) {
    EXPECT_NEAR(f->body_motion.hip_height_leg[i], b.hip_height_leg[i], 1e-12) << i;
    EXPECT_NEAR(f->body_motion.chest_twist_deg[i], b.chest_twist_deg[i], 1e-9) << i;
  }
}

}  // namespace
}  // namespace dancecut
