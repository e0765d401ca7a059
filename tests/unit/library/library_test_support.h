// Test support for the library's tests: a synthetic dance's true units (the plan's), described
// and labelled with their move (arm pattern, lead side, foot rhythm).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "dancecut/features/feature_set.h"
#include "dancecut/library/descriptor.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/synth/dancer.h"

namespace dancecut {

struct labelled_unit {
  std::int64_t id = 0, take = 0;
  std::string label;
  unit_descriptor d;
};

inline std::string move_label(const synth_unit& u) {
  std::string l = std::string(arm_pattern_name(u.arms));
  if (!is_symmetric(u.arms)) l += u.lead_side == 0 ? "/left" : "/right";
  return l + "+" + std::string(foot_rhythm_name(u.feet));
}

// Describes the dance's true units (the plan's), so every unit has one known label.
inline std::vector<labelled_unit> describe_take(const motion& m, const synth_dance& d,
                                                const synth_options& so, std::int64_t take,
                                                std::int64_t& next_id) {
  const body_roles roles = find_body_roles(m.skeleton);
  result<feature_set> f = extract_features(m, {}, &roles);
  EXPECT_TRUE(f) << f.error().describe();
  result<count_grid> g = count_grid::from_tempo(so.bpm, so.start_s, m.frame_time_s, m.num_frames);
  EXPECT_TRUE(g) << g.error().describe();
  segmentation s;
  std::vector<boundary> b;
  for (const synth_unit& u : d.plan.units) {
    boundary x;
    x.count = static_cast<std::size_t>(u.first_count);
    x.frame = g->frame(x.count);
    x.time_s = g->time_s(x.count);
    b.push_back(x);
  }
  s.boundaries = b;
  s.segments = segments_from_boundaries(b, *g);
  result<std::vector<unit_descriptor>> units = describe_units(m, roles, *f, *g, s);
  EXPECT_TRUE(units) << units.error().describe();
  std::vector<labelled_unit> out;
  for (std::size_t i = 0; i < units->size() && i < d.plan.units.size(); ++i) {
    out.push_back({next_id++, take, move_label(d.plan.units[i]), std::move((*units)[i])});
    EXPECT_EQ(out.back().d.counts, d.plan.units[i].num_counts);
  }
  return out;
}

}  // namespace dancecut
