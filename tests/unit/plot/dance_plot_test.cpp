// The dance figure on a synthetic dancer (no shared data needed): the boundaries are drawn in
// their cues' colours at their times, the count grid carries the phrase labels, long dances are
// split into rows of whole phrases at one scale, and bad inputs are refused.
#include "dancecut/plot/dance_plot.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/synth/dancer.h"
#include "plot_test_support.h"
#include "segmented_dance.h"

namespace dancecut {
namespace {

using plot_testing::decode_png;
using plot_testing::png_size;

using analysed = testing::segmented_dance;

analysed analyse(int phrases, method which, std::uint64_t seed = 3) {
  synth_options so;
  so.bpm = 120.0;
  so.start_s = 2.0;
  so.choreography.num_phrases = phrases;
  so.choreography.seed = seed;
  return testing::segmented_synth_dance(so, which);
}

TEST(dance_plot, boundaries_are_drawn_in_their_cue_colours_at_their_times) {
  const analysed a = analyse(3, method::okada2015);
  ASSERT_GE(a.seg.boundaries.size(), 3u);
  const auto fig = dance_figure(a.f, &a.grid, &a.seg);
  ASSERT_TRUE(fig) << fig.error().message;
  const auto lay = layout_figure(*fig);
  ASSERT_TRUE(lay);
  const auto bytes = render_figure(*fig, image_format::png);
  ASSERT_TRUE(bytes);
  const auto size = png_size(*bytes);
  ASSERT_TRUE(size);
  EXPECT_EQ(size->first, static_cast<std::uint32_t>(std::lround(lay->width_px)));
  EXPECT_EQ(size->second, static_cast<std::uint32_t>(std::lround(lay->height_px)));
  const auto img = decode_png(*bytes);
  ASSERT_TRUE(img.ok());

  // The boundaries panel is the last: per boundary, one bar band per cue, in the cue's colour.
  const std::size_t bp = fig->panels.size() - 1;
  const panel& bars = fig->panels[bp];
  std::set<int> boundary_columns;
  std::size_t labelled = 0;
  for (const boundary& b : a.seg.boundaries) {
    const auto& rc = lay->rows[lay->row_of(b.time_s)].panels[bp];
    const int col = lay->column_of(b.time_s);
    boundary_columns.insert(col);
    std::uint32_t drawn_cues = 0;
    std::size_t bands = 0;
    for (const vertical_line& v : bars.vlines) {
      if (v.time_s != b.time_s) continue;
      ++bands;
      for (std::uint32_t c : {cue_tempo, cue_symmetry, cue_landing, cue_effort, cue_novelty, cue_rhythm}) {
        if (v.stroke == cue_color(c)) drawn_cues |= c;
      }
      const int y = static_cast<int>(rc.y + rc.height * (1.0 - 0.5 * (v.band_bottom + v.band_top)));
      const color found = img.at(col, y);
      EXPECT_TRUE(img.near(col, y, v.stroke, 0.03))
          << "count " << b.count << " (" << b.time_s << " s): no bar of its cue colour at x " << col << " y " << y
          << " (found " << found.r << " " << found.g << " " << found.b << ", want " << v.stroke.r << " " << v.stroke.g
          << " " << v.stroke.b << ")";
    }
    EXPECT_EQ(drawn_cues, b.cues) << "count " << b.count;
    EXPECT_EQ(bands, static_cast<std::size_t>(std::popcount(b.cues))) << "count " << b.count;
    for (const text_note& n : bars.notes) labelled += (n.time_s == b.time_s && n.text == a.grid.label(b.count)) ? 1 : 0;
  }
  EXPECT_EQ(labelled, a.seg.boundaries.size()) << "every boundary carries its count label";
  // Between boundaries, the same scan line holds no cue colour.
  const auto& rc0 = lay->rows[0].panels[bp];
  const int y_mid = static_cast<int>(rc0.y + rc0.height * (1.0 - 0.25));
  int stray = 0;
  for (int x = static_cast<int>(rc0.x) + 1; x < static_cast<int>(rc0.x + rc0.width) - 1; ++x) {
    bool near_boundary = false;
    for (int c : boundary_columns) near_boundary = near_boundary || std::abs(x - c) <= 3;
    if (near_boundary) continue;
    for (std::uint32_t c : {cue_tempo, cue_symmetry, cue_landing}) {
      if (img.near(x, y_mid, cue_color(c), 0.03)) ++stray;
    }
  }
  EXPECT_EQ(stray, 0) << "cue-coloured pixels away from every boundary";
}

TEST(dance_plot, count_grid_labels_every_phrase_and_the_legend_names_the_cues_seen) {
  const analysed a = analyse(3, method::okada2015);
  const auto fig = dance_figure(a.f, &a.grid, &a.seg);
  ASSERT_TRUE(fig);
  std::vector<std::string> phrases, counts;
  for (const vertical_line& v : fig->grid) {
    if (v.bold_label) phrases.push_back(v.label);
    else counts.push_back(v.label);
  }
  EXPECT_EQ(phrases, (std::vector<std::string>{"1.1", "2.1", "3.1", "4.1"}));
  // 14 s on 1490 px: a count is about 50 px wide, so every count is numbered within its phrase.
  ASSERT_EQ(counts.size(), 21u);
  for (std::size_t i = 0; i < counts.size(); ++i) EXPECT_EQ(counts[i], std::to_string(2 + i % 7)) << i;
  EXPECT_EQ(fig->grid.size(), a.grid.size());
  std::uint32_t seen = 0;
  for (const boundary& b : a.seg.boundaries) seen |= b.cues;
  for (std::uint32_t c : {cue_tempo, cue_symmetry, cue_landing, cue_effort, cue_novelty, cue_rhythm}) {
    const bool in_legend = std::any_of(fig->legend.begin(), fig->legend.end(),
                                       [&](const legend_entry& e) { return e.c == cue_color(c); });
    EXPECT_EQ(in_legend, (seen & c) != 0) << "cue bit " << c;
  }
  // Panels: elbows, toe speed, toe height, Weight Effort, boundaries.
  ASSERT_EQ(fig->panels.size(), 5u);
  EXPECT_FALSE(fig->panels[0].spans.empty()) << "no symmetric stretch shaded";
  EXPECT_FALSE(fig->panels[1].markers.empty()) << "no landing marked";
}

TEST(dance_plot, a_long_dance_is_split_into_rows_of_whole_phrases_at_one_scale) {
  const analysed a = analyse(14, method::tempo);  // 56 counts at 120 BPM: 28 s of dance
  dance_plot_options o;
  o.width_px = 1200.0;
  const auto fig = dance_figure(a.f, &a.grid, &a.seg, o);
  ASSERT_TRUE(fig);
  const auto lay = layout_figure(*fig);
  ASSERT_TRUE(lay);
  ASSERT_GE(lay->rows.size(), 2u);
  const double beat_s = 0.5;
  EXPECT_GE(lay->px_per_s * beat_s, o.min_count_px - 1e-9) << "a count is narrower than min_count_px";
  for (std::size_t r = 1; r < lay->rows.size(); ++r) {
    const std::size_t k = a.grid.nearest_count(lay->rows[r].begin_s);
    EXPECT_NEAR(a.grid.time_s(k), lay->rows[r].begin_s, 1e-9) << "row " << r << " does not start on a count";
    EXPECT_TRUE(a.grid.is_phrase_start(k)) << "row " << r << " starts on count " << a.grid.label(k);
  }
  // At about 24 px a count, only phrase starts are labelled.
  for (const vertical_line& v : fig->grid) {
    EXPECT_EQ(v.label.empty(), !v.bold_label) << v.time_s;
  }
  const auto bytes = render_figure(*fig, image_format::png);
  ASSERT_TRUE(bytes);
  const auto size = png_size(*bytes);
  ASSERT_TRUE(size);
  EXPECT_EQ(size->first, 1200u);
}

TEST(dance_plot, without_grid_or_segments_still_draws_the_features) {
  const analysed a = analyse(2, method::tempo);
  const auto fig = dance_figure(a.f, nullptr, nullptr);
  ASSERT_TRUE(fig) << fig.error().message;
  EXPECT_EQ(fig->panels.size(), 4u);
  EXPECT_TRUE(fig->grid.empty());
  EXPECT_TRUE(fig->highlights.empty());
  EXPECT_TRUE(render_figure(*fig, image_format::svg));
}

TEST(dance_plot, refuses_a_grid_of_another_motion_saying_both) {
  const analysed a = analyse(2, method::tempo);
  auto other = count_grid::from_tempo(120.0, 2.0, a.m.frame_time_s, a.m.num_frames + 40);
  ASSERT_TRUE(other);
  const auto fig = dance_figure(a.f, &*other, nullptr);
  ASSERT_FALSE(fig);
  EXPECT_EQ(fig.error().code, error_code::usage);
  EXPECT_NE(fig.error().message.find(std::to_string(a.m.num_frames + 40)), std::string::npos) << fig.error().message;
  EXPECT_NE(fig.error().message.find(std::to_string(a.m.num_frames)), std::string::npos) << fig.error().message;
  feature_set empty;
  EXPECT_FALSE(dance_figure(empty, nullptr, nullptr));
}

TEST(dance_plot, cue_colours_are_distinct_and_main_cue_prefers_tempo) {
  std::set<std::uint32_t> seen;
  for (std::uint32_t c : {cue_tempo, cue_symmetry, cue_landing, cue_effort, cue_novelty, cue_rhythm}) {
    const color k = cue_color(c);
    seen.insert(static_cast<std::uint32_t>(std::lround(k.r * 255)) << 16 |
                static_cast<std::uint32_t>(std::lround(k.g * 255)) << 8 | static_cast<std::uint32_t>(std::lround(k.b * 255)));
  }
  EXPECT_EQ(seen.size(), 6u);
  EXPECT_EQ(main_cue(cue_landing | cue_tempo), cue_tempo);
  EXPECT_EQ(main_cue(cue_landing | cue_symmetry), cue_symmetry);
  EXPECT_EQ(main_cue(0), 0u);
}

}  // namespace
}  // namespace dancecut
