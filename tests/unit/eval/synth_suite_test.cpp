// The synthetic suites (synth_suite.h): each seed's dance gets the documented tempo, frame rate
// and start; a suite's score pools its dances, its misses and extras name seed and count, and
// "all" by kind counts every inner unit start.
#include "dancecut/eval/synth_suite.h"

#include <gtest/gtest.h>

#include <string>

#include "dancecut/segment/segmentation.h"

namespace dancecut {
namespace {

TEST(suite_dance_options, tempo_rate_and_start_follow_the_seed) {
  synth_suite s;
  s.family = move_family::wide_b;
  s.num_phrases = 3;
  s.jitter_deg = 1.0;
  for (std::uint64_t seed : {1u, 2u, 3u, 17u}) {
    const synth_options o = suite_dance_options(s, seed);
    EXPECT_DOUBLE_EQ(o.bpm, 95.0 + static_cast<double>((seed * 37) % 56)) << seed;
    const double fps[] = {30.0, 40.0, 60.0};
    EXPECT_DOUBLE_EQ(o.fps, fps[seed % 3]) << seed;
    EXPECT_DOUBLE_EQ(o.start_s, 1.5);
    EXPECT_EQ(o.choreography.seed, seed);
    EXPECT_EQ(o.choreography.family, move_family::wide_b);
    EXPECT_EQ(o.choreography.num_phrases, 3);
    EXPECT_DOUBLE_EQ(o.jitter_deg, 1.0);
  }
}

TEST(score_synth_suite, pools_the_dances_and_names_misses_and_extras) {
  synth_suite s;
  s.name = "tiny";
  s.family = move_family::wide;
  s.seeds = {5, 6};
  s.num_phrases = 3;
  result<suite_score> r = score_synth_suite(s, segment_options{});
  ASSERT_TRUE(r) << r.error().describe();
  ASSERT_FALSE(r->by_kind.empty());
  const kind_recall& all = r->by_kind[0];
  EXPECT_EQ(all.kind, "all");
  EXPECT_GT(all.truth, 0u);
  EXPECT_LE(all.hits, all.hits_pm1);
  EXPECT_EQ(r->misses.size(), all.truth - all.hits);  // one line per missed inner start
  for (const std::string& m : r->misses) EXPECT_EQ(m.rfind("seed ", 0), 0u) << m;
  EXPECT_EQ(r->extras.size(), r->exact.num_estimated - r->exact.hits);
  EXPECT_LE(r->exact.hits, r->pm1.hits);
  // One suite of two seeds pools the two one-seed suites.
  std::size_t truth = 0, hits = 0;
  for (std::uint64_t seed : s.seeds) {
    synth_suite one = s;
    one.seeds = {seed};
    result<suite_score> o = score_synth_suite(one, segment_options{});
    ASSERT_TRUE(o);
    truth += o->exact.num_reference;
    hits += o->exact.hits;
  }
  EXPECT_EQ(r->exact.num_reference, truth);
  EXPECT_EQ(r->exact.hits, hits);
  // A bad option is refused.
  segment_options bad;
  bad.min_gap_counts = 0;
  EXPECT_FALSE(score_synth_suite(s, bad));
}

}  // namespace
}  // namespace dancecut
