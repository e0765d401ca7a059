// The dance figure of `dancecut plot`: the signals the segmentation rules see and the boundaries
// they produced, stacked on the music's counts, so a dancer can judge a cut at a glance.
//
// Panels, top to bottom (time on x, shared by all):
//   1. elbow angles, left and right (deg), with the symmetric stretches (cleaned state) shaded;
//   2. toe speed per foot (leg lengths/s) with the landing threshold, contacts as bands along the
//      bottom and landings as markers;
//   3. toe height per foot above the floor (leg lengths) with the lift threshold, contacts and
//      landings likewise;
//   4. Weight Effort (rad/s): raw and smoothed, with its local minima;
//   5. the boundaries: one bar per boundary split into one colour per cue that made it (bottom
//      half of the panel), its count label ("3.5") above it, over the segments (alternately shaded).
// Across every panel: the count grid (a thin line per count, a darker one per phrase start,
// labelled "1.1", "2.1", ... above each row) and a thin line per boundary in its main cue's colour.
//
// Rows hold whole phrases and all rows share one scale (see docs/plot.md).
#pragma once

#include <cstdint>
#include <string>

#include "dancecut/core/error.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/plot/figure.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"

namespace dancecut {

// Layout choices of the dance figure (pixels; defaults justified in docs/plot.md).
struct dance_plot_options {
  double width_px = 1600.0;  // image width: fits a laptop screen at 100 %
  // Narrowest width of one count: rows hold as many whole phrases as fit at this width or wider.
  // 24 px keeps count lines 24 px apart, three times a landing marker's width.
  double min_count_px = 24.0;
  // Without a count grid: seconds per row.
  double row_s_without_grid = 30.0;
  std::string title;  // empty: the source file's name
};

// The colour of a cue (the cue bits of segment/segmentation.h): tempo black, symmetry reddish
// purple, landing bluish green, effort sky blue, novelty vermillion, rhythm dark yellow.
color cue_color(std::uint32_t single_cue);
// The cue a boundary line is drawn in: tempo when present (a phrase start is one whatever else
// agrees), else the lowest cue bit set.
std::uint32_t main_cue(std::uint32_t cues);

// Builds the figure. `grid` and `seg` may be null (then no count grid / no boundaries are drawn).
// Fails with error_code::usage when the features are empty, or when the grid's frame time or
// frame count differ from the features' (both values said).
result<figure> dance_figure(const feature_set& features, const count_grid* grid, const segmentation* seg,
                            const dance_plot_options& options = {});

}  // namespace dancecut
