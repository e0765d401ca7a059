// A synthetic dance cut by one method: the input of the tests of what comes after segmentation
// (clips, the viewer, plots). One place for synth -> features -> count grid -> segment.
#pragma once

#include <stdexcept>
#include <string>

#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/synth/dancer.h"

namespace dancecut::testing {

struct segmented_dance {
  motion m;
  feature_set f;
  count_grid grid;  // so.bpm from so.start_s, 8-count phrases
  segmentation seg;
};

// Throws std::runtime_error naming the failed step (GoogleTest reports it as the test's failure)
// rather than handing a test a half-built dance.
inline segmented_dance segmented_synth_dance(const synth_options& so, method which = method::dancecut) {
  const auto fail = [](const std::string& step, const error& e) {
    throw std::runtime_error("segmented_synth_dance: " + step + " failed: " + e.describe());
  };
  result<synth_dance> d = synthesize_dance(so);
  if (!d) fail("synthesize_dance", d.error());
  segmented_dance out;
  out.m = std::move(d->dance);
  result<feature_set> f = extract_features(out.m);
  if (!f) fail("extract_features", f.error());
  out.f = std::move(*f);
  result<count_grid> g = count_grid::from_tempo(so.bpm, so.start_s, out.m.frame_time_s, out.m.num_frames);
  if (!g) fail("count_grid::from_tempo", g.error());
  out.grid = std::move(*g);
  segment_options opt;
  opt.which = which;
  result<segmentation> s = segment(out.f, out.grid, opt);
  if (!s) fail("segment", s.error());
  out.seg = std::move(*s);
  return out;
}

}  // namespace dancecut::testing
