// The count grid: counts from a tempo or a beat list, labels, snapping, beat files.
#include <cmath>

#include <gtest/gtest.h>

#include "dancecut/core/time.h"
#include "dancecut/segment/count_grid.h"

namespace dancecut {
namespace {

TEST(count_grid, from_tempo_places_counts_on_frames) {
  // Perfume-like: 2820 frames at 40 fps, 130 BPM from 2.8 s.
  auto g = count_grid::from_tempo(130.0, 2.8, 0.025, 2820);
  ASSERT_TRUE(g) << g.error().describe();
  EXPECT_EQ(g->time_s(0), 2.8);
  EXPECT_EQ(g->frame(0), 112);  // 2.8 / 0.025 exactly, whatever the float quotient
  EXPECT_NEAR(g->time_s(8), 2.8 + 8 * 60.0 / 130.0, 1e-12);
  EXPECT_EQ(g->frame(8), frame_at(2.8 + 8 * 60.0 / 130.0, 0.025));
  // Counts run while inside the motion (70.475 s): (70.475 - 2.8) / (60 / 130) = 146.6 -> 147 counts.
  EXPECT_EQ(g->size(), 147u);
  EXPECT_LE(g->time_s(g->size() - 1), 70.475);
  EXPECT_NEAR(g->bpm(), 130.0, 1e-9);
  EXPECT_NEAR(g->beat_s(0), 60.0 / 130.0, 1e-12);
}

TEST(count_grid, labels_and_phrase_starts) {
  auto g = count_grid::from_tempo(120.0, 0.0, 0.01, 3001);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->label(0), "1.1");
  EXPECT_EQ(g->label(7), "1.8");
  EXPECT_EQ(g->label(8), "2.1");
  EXPECT_EQ(g->label(20), "3.5");
  EXPECT_TRUE(g->is_phrase_start(16));
  EXPECT_FALSE(g->is_phrase_start(12));
  auto g4 = count_grid::from_tempo(120.0, 0.0, 0.01, 3001, 4, 2);
  ASSERT_TRUE(g4);
  EXPECT_EQ(g4->label(0), "0.3");
  EXPECT_EQ(g4->label(2), "1.1");
  EXPECT_TRUE(g4->is_phrase_start(6));
  EXPECT_FALSE(g4->is_phrase_start(4));
}

TEST(count_grid, snap_within_a_quarter_beat) {
  auto g = count_grid::from_tempo(120.0, 1.0, 0.025, 400);  // beat 0.5 s
  ASSERT_TRUE(g);
  EXPECT_EQ(g->snap(1.6, 0.25), 1);    // 0.1 s after count 1 (1.5 s)
  EXPECT_EQ(g->snap(1.625, 0.25), 1);  // exactly a quarter beat
  EXPECT_EQ(g->snap(1.7, 0.25), -1);   // the "and" between counts
  EXPECT_EQ(g->snap(0.9, 0.25), 0);
  EXPECT_EQ(g->snap(0.5, 0.25), -1);   // before the dance
  EXPECT_EQ(g->snap_frame(64, 0.25), 1);  // 1.6 s
  EXPECT_EQ(g->nearest_count(1.75), 2u);  // ties go to the later count
}

TEST(count_grid, rejects_bad_tempo) {
  EXPECT_FALSE(count_grid::from_tempo(0.0, 1.0, 0.025, 100));
  EXPECT_FALSE(count_grid::from_tempo(-5.0, 1.0, 0.025, 100));
  EXPECT_FALSE(count_grid::from_tempo(std::nan(""), 1.0, 0.025, 100));
  EXPECT_FALSE(count_grid::from_tempo(120.0, -1.0, 0.025, 100));
  auto late = count_grid::from_tempo(120.0, 10.0, 0.025, 100);
  ASSERT_FALSE(late);
  EXPECT_EQ(late.error().code, error_code::range);
  EXPECT_FALSE(count_grid::from_tempo(120.0, 1.0, 0.025, 100, 0));
}

// A time as a fractional count, on beats of uneven length: the share of the interval it lies in,
// the ends extended. (Measured from the nearest count by that count's next interval, a time just
// before a count read less than one just after the interval's middle: phases of sorted landings
// went back on grids of uneven beats; review.)
TEST(count_grid, count_at_is_the_share_of_the_interval_and_increases) {
  auto g = count_grid::from_beats({0.5, 1.0, 1.4, 1.8}, 0.025, 121);
  ASSERT_TRUE(g) << g.error().describe();
  EXPECT_NEAR(g->count_at(0.75), 0.5, 1e-12);
  EXPECT_NEAR(g->count_at(1.2), 1.5, 1e-12);
  EXPECT_NEAR(g->count_at(1.0), 1.0, 1e-12);
  EXPECT_NEAR(g->count_at(0.25), -0.5, 1e-12);  // before the first count: its interval extended
  EXPECT_NEAR(g->count_at(2.0), 3.5, 1e-12);    // after the last: the last interval extended
  double last = -1e9;
  for (double t = 0.3; t < 2.0; t += 0.01) {
    EXPECT_GT(g->count_at(t), last) << t;
    last = g->count_at(t);
  }
}

TEST(count_grid, from_beats_keeps_beats_inside_and_follows_a_drift) {
  auto g = count_grid::from_beats({-0.5, 0.5, 1.0, 1.6, 2.3, 50.0}, 0.025, 121);  // motion ends at 3 s
  ASSERT_TRUE(g) << g.error().describe();
  EXPECT_EQ(g->size(), 4u);
  EXPECT_EQ(g->time_s(0), 0.5);
  EXPECT_NEAR(g->beat_s(1), 0.6, 1e-12);
  EXPECT_NEAR(g->beat_s(3), 0.7, 1e-12);  // the last count uses the interval before it
  EXPECT_EQ(g->frame(2), 64);
  auto bad = count_grid::from_beats({1.0, 0.9}, 0.025, 121);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, error_code::value);
  EXPECT_FALSE(count_grid::from_beats({1.0}, 0.025, 121));
}

TEST(beat_list, plain_and_audacity_forms) {
  auto plain = parse_beat_list("# beats\n0.5\n1.0\r\n\n1.5\n", "b.txt");
  ASSERT_TRUE(plain) << plain.error().describe();
  EXPECT_EQ(*plain, (std::vector<double>{0.5, 1.0, 1.5}));
  auto aud = parse_beat_list("0.500000\t0.500000\t1\n1.000000\t1.000000\t2\n", "labels.txt");
  ASSERT_TRUE(aud) << aud.error().describe();
  EXPECT_EQ(*aud, (std::vector<double>{0.5, 1.0}));
}

TEST(beat_list, errors_say_where_and_what) {
  auto bad = parse_beat_list("0.5\nabc\n", "b.txt");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, error_code::syntax);
  EXPECT_EQ(bad.error().line, 2);
  EXPECT_NE(bad.error().describe().find("b.txt:2"), std::string::npos) << bad.error().describe();
  auto dec = parse_beat_list("1.0\n0.5\n", "b.txt");
  ASSERT_FALSE(dec);
  EXPECT_EQ(dec.error().code, error_code::value);
  EXPECT_FALSE(parse_beat_list("\n# nothing\n", "b.txt"));
  auto missing = read_beat_file("/nonexistent/beats.txt");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, error_code::io);
}

}  // namespace
}  // namespace dancecut
