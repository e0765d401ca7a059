// Tests of the join transitions' length choice (include/dancecut/compose/compose.h, step 4 of
// docs/compose.md): each join's transition is judged as it will be danced (the toes held by the
// foot lock) against the lower of the units' own jerk around the join and their mean over the
// dance, which is what the seam ratio (quality/dance_quality.h) compares the joins with.
#include <gtest/gtest.h>

#include "dancecut/compose/compose.h"
#include "dancecut/quality/dance_quality.h"
#include "synthetic_takes.h"

namespace dancecut {
namespace {

// Eight short dances (32 counts at 110 and 128 BPM, seeds 1-4) from the six-take library of the
// floors test (seeds 11-16, 100-135 BPM): judged against the units' jerk next to each join and
// without the lock, the choice left these dances at seam ratio 1.09 on average and up to 1.31
// (docs/compose.md, "Seams on real takes"); judged as the score judges them, 1.01 and 1.24. The
// bounds hold the mean near seam_jerk_target (1) and every dance near the floor of 1.2.
TEST(compose_seams, short_dances_keep_their_joins_near_the_units_mean_jerk) {
  std::vector<compose_take> takes;
  for (std::uint64_t i = 0; i < 6; ++i)
    takes.push_back(testing::synthetic_compose_take(11 + i, 100.0 + 7.0 * static_cast<double>(i), 4));
  double seam = 0.0;
  int n = 0;
  for (double bpm : {110.0, 128.0}) {
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
      compose_options o;
      o.bpm = bpm;
      o.counts = 32;
      o.start_s = 1.0;
      o.seed = seed;
      result<std::vector<composed_dance>> r = compose_dances(takes, o);
      ASSERT_TRUE(r) << r.error().describe();
      const composed_dance& d = r->front();
      result<dance_quality> q = score_dance(d.dance, d.count_times_s, d.join_times_s);
      ASSERT_TRUE(q) << q.error().describe();
      EXPECT_GT(q->joins, 4u);
      EXPECT_LE(q->seam_jerk_ratio, 1.3) << bpm << " BPM, seed " << seed;
      seam += q->seam_jerk_ratio;
      ++n;
    }
  }
  EXPECT_LE(seam / n, 1.05) << seam / n;
}

}  // namespace
}  // namespace dancecut
