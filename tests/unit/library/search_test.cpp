// The library's search on synthetic dances whose units carry their move labels (the synthetic
// dancer's plan: arm pattern, lead side, foot rhythm): the nearest unit of another take is the
// same move for >= 95 % of queries, across tempi, frame rates and body sizes; a mirrored copy of
// a take is found first with mirror search. The descriptors themselves: descriptor_test.cpp.
#include "dancecut/library/search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "dancecut/features/feature_set.h"
#include "dancecut/library/descriptor.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/synth/dancer.h"
#include "library_test_support.h"

namespace dancecut {
namespace {

// Scales the body (every OFFSET and the root's position channels): a smaller or taller dancer.
void scale_body(motion& m, double s) {
  for (auto& o : m.skeleton.offsets)
    for (double& v : o) v *= s;
  const std::size_t nc = m.skeleton.num_channels();
  for (std::size_t c = 0; c < nc; ++c) {
    if (is_rotation(m.skeleton.channels[c])) continue;
    for (std::size_t f = 0; f < m.num_frames; ++f) m.values[f * nc + c] *= s;
  }
}

// The dance reflected through the dancer's sagittal plane (x -> -x): every Left joint takes its
// Right partner's channels and back, positions' x and the Y and Z rotation angles negated (a
// reflection M turns R_x(a) R_y(b) R_z(c) into R_x(a) R_y(-b) R_z(-c)). Exact for the symmetric
// synthetic skeleton.
motion mirror_motion(const motion& in) {
  motion m = in;
  const skeleton& sk = m.skeleton;
  const std::size_t nc = sk.num_channels();
  for (std::size_t p = 0; p < sk.num_points(); ++p) {
    const std::string& n = sk.names[p];
    int partner = static_cast<int>(p);
    if (n.rfind("Left", 0) == 0)
      partner = sk.find("Right" + n.substr(4));
    else if (n.rfind("Right", 0) == 0)
      partner = sk.find("Left" + n.substr(5));
    const std::size_t q = static_cast<std::size_t>(partner);
    for (std::size_t c = 0; c < sk.channel_count[p]; ++c) {
      const channel ch = sk.channels[sk.channel_begin[p] + c];
      const double sign =
          (ch == channel::x_position || ch == channel::y_rotation || ch == channel::z_rotation) ? -1.0 : 1.0;
      for (std::size_t f = 0; f < m.num_frames; ++f)
        m.values[f * nc + sk.channel_begin[p] + c] = sign * in.values[f * nc + sk.channel_begin[q] + c];
    }
  }
  return m;
}

struct library {
  std::vector<labelled_unit> units;
  std::map<std::int64_t, const labelled_unit*> by_id;
  unit_index index;
  void build() {
    for (const labelled_unit& u : units) {
      by_id[u.id] = &u;
      index.add(u.id, u.take, u.d.counts, static_cast<float>(u.d.symmetric_share),
                static_cast<float>(u.d.steps_per_count), static_cast<float>(u.d.travel),
                search_key(u.d.pose, u.d.counts));
    }
  }
  pose_source poses() const {
    return [this](std::int64_t id) {
      auto it = by_id.find(id);
      if (it == by_id.end()) return refine_data{};
      return refine_data{it->second->d.pose, it->second->d.left_feet, it->second->d.right_feet};
    };
  }
};

TEST(library_search, nearest_unit_of_another_take_is_the_same_move_across_tempi_frame_rates_and_bodies) {
  // 3 tempi x 3 frame rates x 3 body sizes (a Latin square: each pair of values appears once),
  // two seeds each: 18 takes.
  const double bpms[3] = {96.0, 120.0, 150.0};
  const double fpss[3] = {30.0, 60.0, 100.0};
  const double scales[3] = {0.8, 1.0, 1.25};
  library lib;
  std::int64_t next_id = 1, take = 0;
  for (int rep = 0; rep < 2; ++rep) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        synth_options so;
        so.bpm = bpms[i];
        so.fps = fpss[j];
        so.start_s = 1.5;
        so.choreography.num_phrases = 4;
        so.choreography.seed = static_cast<std::uint64_t>(100 + 9 * rep + 3 * i + j);  // tuned on 500 and 900
        so.jitter_deg = 0.0;  // noise-free; with 1 degree of joint jitter the share is 0.89 (docs/library.md)
        result<synth_dance> d = synthesize_dance(so);
        ASSERT_TRUE(d) << d.error().describe();
        scale_body(d->dance, scales[(i + j) % 3]);
        std::vector<labelled_unit> u = describe_take(d->dance, *d, so, ++take, next_id);
        lib.units.insert(lib.units.end(), u.begin(), u.end());
      }
    }
  }
  lib.build();
  int queries = 0, right = 0;
  std::string wrong;
  for (const labelled_unit& q : lib.units) {
    // Only queries whose move (at their length) exists in another take have a right answer.
    bool answerable = false;
    for (const labelled_unit& o : lib.units)
      answerable |= o.take != q.take && o.label == q.label && o.d.counts == q.d.counts;
    if (!answerable) continue;
    search_filters f;
    f.limit = 1;
    f.exclude_take = q.take;
    const std::vector<search_hit> hits = lib.index.search(q.d, f, lib.poses());
    ASSERT_EQ(hits.size(), 1u);
    ++queries;
    const labelled_unit& h = *lib.by_id.at(hits[0].segment_id);
    if (h.label == q.label)
      ++right;
    else if (wrong.size() < 600)
      wrong += q.label + " -> " + h.label + "; ";
  }
  ASSERT_GE(queries, 60);
  const double share = static_cast<double>(right) / queries;
  std::printf("nearest unit of another take has the query's move: %d of %d queries (%.3f)\n", right, queries,
              share);
  EXPECT_GE(share, 0.95) << right << " of " << queries << " queries found their move; wrong: " << wrong;
}

TEST(library_search, mirror_search_finds_the_mirrored_copy_first) {
  synth_options so;
  so.bpm = 124.0;
  so.fps = 50.0;
  so.start_s = 1.5;
  so.choreography.num_phrases = 3;
  so.choreography.seed = 7;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d) << d.error().describe();
  library lib;
  std::int64_t next_id = 1;
  const std::vector<labelled_unit> original = describe_take(d->dance, *d, so, 1, next_id);
  const std::vector<labelled_unit> mirrored = describe_take(mirror_motion(d->dance), *d, so, 2, next_id);
  // Two more takes of other choreographies as distractors.
  lib.units = original;
  lib.units.insert(lib.units.end(), mirrored.begin(), mirrored.end());
  for (std::uint64_t seed : {8u, 9u}) {
    so.choreography.seed = seed;
    result<synth_dance> o = synthesize_dance(so);
    ASSERT_TRUE(o);
    const std::vector<labelled_unit> u =
        describe_take(o->dance, *o, so, static_cast<std::int64_t>(seed), next_id);
    lib.units.insert(lib.units.end(), u.begin(), u.end());
  }
  lib.build();
  for (std::size_t i = 0; i < original.size(); ++i) {
    // The mirror descriptor of the original is the mirrored take's descriptor.
    const std::vector<float>& a = original[i].d.pose_mirror;
    const std::vector<float>& b = mirrored[i].d.pose;
    ASSERT_EQ(a.size(), b.size());
    EXPECT_LT(pose_distance(a, b), 1e-3) << "unit " << i;
    search_filters f;
    f.limit = 1;
    f.mirror = true;
    f.exclude_take = 1;
    const std::vector<search_hit> hits = lib.index.search(original[i].d, f, lib.poses());
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_EQ(hits[0].segment_id, mirrored[i].id) << "unit " << i << " (" << original[i].label << ")";
    EXPECT_TRUE(hits[0].mirrored || is_symmetric(d->plan.units[i].arms));
  }
}

}  // namespace
}  // namespace dancecut
