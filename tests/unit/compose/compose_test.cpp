// Tests of dance composition (include/dancecut/compose/compose.h) on a library of synthetic takes
// whose units are known (the synthetic dancer's plan), at several tempi.
#include "dancecut/compose/compose.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "dancecut/bvh/reader.h"
#include "dancecut/bvh/writer.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/quality/dance_quality.h"
#include "synthetic_takes.h"

namespace dancecut {
namespace {

const std::vector<compose_take>& library() {
  static const std::vector<compose_take> takes = [] {
    std::vector<compose_take> v;
    v.push_back(testing::synthetic_compose_take(11, 110.0));
    v.push_back(testing::synthetic_compose_take(12, 120.0));
    v.push_back(testing::synthetic_compose_take(13, 135.0));
    return v;
  }();
  return takes;
}

compose_options four_phrases(std::uint64_t seed = 1) {
  compose_options o;
  o.bpm = 125.0;
  o.counts = 32;
  o.start_s = 1.0;
  o.seed = seed;
  return o;
}

TEST(compose, four_phrases_read_back_last_the_song_and_tile_phrases) {
  result<std::vector<composed_dance>> r = compose_dances(library(), four_phrases());
  ASSERT_TRUE(r) << r.error().describe();
  ASSERT_EQ(r->size(), 1u);
  const composed_dance& d = r->front();
  std::ostringstream bvh;
  ASSERT_TRUE(write_bvh(bvh, d.dance));
  result<motion> back = parse_bvh(bvh.str(), "composed.bvh");
  ASSERT_TRUE(back) << back.error().describe();
  EXPECT_EQ(back->num_frames, d.dance.num_frames);
  const double beat = 60.0 / 125.0;
  EXPECT_NEAR(back->duration_s(), 1.0 + 32 * beat + 0.5 * beat, 2.0 / 60.0);
  std::size_t next = 0;
  for (const compose_slot& s : d.slots) {
    EXPECT_EQ(s.target_first_count, next);
    EXPECT_EQ(s.target_first_count / 8, (s.target_first_count + s.num_counts - 1) / 8) << "a unit crosses a phrase";
    // The plan's unit start is on its count's frame.
    EXPECT_EQ(s.target_first_frame == 0 ? 0 : s.target_first_frame,
              s.target_first_count == 0 ? 0 : static_cast<std::int64_t>(std::llround(d.count_times_s[s.target_first_count] * 60.0)));
    next += s.num_counts;
  }
  EXPECT_EQ(next, 32u);
  // Never the same unit twice in a row (a unit then its mirror image is "the other side": allowed).
  for (std::size_t i = 1; i < d.slots.size(); ++i)
    EXPECT_FALSE(d.slots[i].unit_id == d.slots[i - 1].unit_id &&
                 d.slots[i].mirrored == d.slots[i - 1].mirrored);
}

// variety_both_sides: a unit and its mirror image are one unit (one id) to the variety cost: danced
// on both sides it is danced twice. Counted apart, the dances alternated a unit and its mirror image (the Perfume
// dances: the same four counts on both sides, six times in a row). The library has far more units
// than a 64-count dance needs, so no id is danced twice.
TEST(compose, with_variety_both_sides_a_unit_and_its_mirror_image_are_one_unit) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    compose_options o = four_phrases(seed);
    o.counts = 64;
    o.variety_both_sides = true;
    result<std::vector<composed_dance>> r = compose_dances(library(), o);
    ASSERT_TRUE(r) << r.error().describe();
    std::set<std::size_t> ids;
    std::size_t mirrored = 0;
    for (const compose_slot& s : r->front().slots) {
      EXPECT_TRUE(ids.insert(s.unit_id).second) << "seed " << seed << ": unit " << s.unit_id << " danced twice";
      mirrored += s.mirrored ? 1 : 0;
    }
    EXPECT_GT(mirrored, 0u) << "mirror images are still candidates";
  }
}

TEST(compose, same_seed_same_dance_and_alternatives_differ) {
  compose_options o = four_phrases(5);
  o.alternatives = 3;
  result<std::vector<composed_dance>> a = compose_dances(library(), o);
  result<std::vector<composed_dance>> b = compose_dances(library(), o);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->size(), 3u);
  EXPECT_EQ(a->front().dance.values, b->front().dance.values);
  std::set<std::vector<std::size_t>> sequences;
  for (const composed_dance& d : *a) {
    std::vector<std::size_t> seq;
    for (const compose_slot& s : d.slots) seq.push_back(s.unit_id);
    sequences.insert(seq);
  }
  EXPECT_EQ(sequences.size(), 3u);
  EXPECT_LE((*a)[0].total_cost, (*a)[1].total_cost);
}

TEST(compose, excluded_units_never_appear) {
  compose_options o = four_phrases(2);
  result<std::vector<composed_dance>> first = compose_dances(library(), o);
  ASSERT_TRUE(first);
  for (const compose_slot& s : first->front().slots) o.exclude.push_back(s.unit_id);
  result<std::vector<composed_dance>> second = compose_dances(library(), o);
  ASSERT_TRUE(second) << second.error().describe();
  const std::set<std::size_t> excluded(o.exclude.begin(), o.exclude.end());
  for (const compose_slot& s : second->front().slots) EXPECT_EQ(excluded.count(s.unit_id), 0u) << s.unit_id;
}

// The scores of a composed dance on its target's counts, its joins as the seam ratio's.
result<dance_quality> score_composed(const composed_dance& d) {
  return score_dance(d.dance, d.count_times_s, d.join_times_s);
}

// The scores of takes on their own counts, their own unit starts as joins: the mean seam ratio
// and toe slide.
struct source_scores {
  double seam = 0.0, slide = 0.0;
};
source_scores score_sources(const std::vector<compose_take>& takes) {
  source_scores out;
  for (const compose_take& t : takes) {
    std::vector<double> own;
    for (const segment_span& s : t.segments)
      if (s.start_count > 0) own.push_back(t.grid.time_s(s.start_count));
    result<dance_quality> qs = score_dance(t.dance, t.grid.times_s(), own);
    EXPECT_TRUE(qs);
    if (!qs) continue;
    out.slide += qs->toe_slide_leg_per_s / static_cast<double>(takes.size());
    out.seam += qs->seam_jerk_ratio / static_cast<double>(takes.size());
  }
  return out;
}

// The floors on a library of six synthetic takes (100-135 BPM; not the benchmark's tuning
// or held-out seeds), four dances (110 and 128 BPM, two seeds each): seams (the joints' jerk
// within 0.15 s of the joins over their jerk inside the units) at most 1.2 on average and no
// dance above 1.5, toe slide while planted near the sources'. The synthetic dancer changes its
// figure at every unit start with a cross-fade, so its own unit changes are rougher (2.5-3.0):
// the joins must be smoother than the sources' own cuts, and far smoother than hard cuts of
// random units. Toe slide is held to the 10 % over the sources' (on this library 1 %
// under; 21 % over before session 9 held the toes through the transitions until their units
// lift them and stopped dragging landing toes along the floor: what remains is the units' own
// slides where a toe lands or lifts, in whichever units a dance uses; docs/compose.md).
TEST(compose, seams_and_feet_meet_the_floors_and_beat_the_naive_baseline) {
  std::vector<compose_take> takes;
  for (std::uint64_t i = 0; i < 6; ++i)
    takes.push_back(testing::synthetic_compose_take(11 + i, 100.0 + 7.0 * static_cast<double>(i), 4));
  const source_scores sources = score_sources(takes);
  double seam = 0.0, slide = 0.0, naive_seam = 0.0;
  int n = 0;
  for (double bpm : {110.0, 128.0}) {
    for (std::uint64_t seed : {1u, 2u}) {
      compose_options o = four_phrases(seed);
      o.bpm = bpm;
      result<std::vector<composed_dance>> r = compose_dances(takes, o);
      result<composed_dance> naive = compose_naive(takes, o);
      ASSERT_TRUE(r && naive);
      const composed_dance& d = r->front();
      result<dance_quality> q = score_composed(d);
      result<dance_quality> qn = score_dance(naive->dance, naive->count_times_s, naive->join_times_s);
      ASSERT_TRUE(q && qn);
      EXPECT_GT(q->joins, 4u);
      EXPECT_LE(q->seam_jerk_ratio, 1.5) << bpm << " BPM, seed " << seed;
      EXPECT_LT(q->seam_jerk_ratio, 0.6 * sources.seam) << bpm << " BPM, seed " << seed;
      seam += q->seam_jerk_ratio;
      slide += q->toe_slide_leg_per_s;
      naive_seam += qn->seam_jerk_ratio;
      ++n;
    }
  }
  EXPECT_LT(seam, 0.2 * naive_seam);
  EXPECT_LE(slide / n, 1.1 * sources.slide) << slide / n << " against the sources' " << sources.slide;
  EXPECT_LE(seam / n, 1.2) << seam / n;
}

// The floors are not met without the transitions and the foot lock: hard cuts of the same units
// (blend 0: no transition, no lock) are rough, and their feet slide more.
TEST(compose, hard_cuts_of_the_same_units_miss_the_seam_floor) {
  compose_options o = four_phrases(3);
  o.blend_beats = 0.0;
  o.blend_max_beats = 0.0;
  result<std::vector<composed_dance>> r = compose_dances(library(), o);
  ASSERT_TRUE(r);
  const composed_dance& d = r->front();
  result<dance_quality> q = score_composed(d);
  o.blend_beats = compose_options{}.blend_beats;
  o.blend_max_beats = compose_options{}.blend_max_beats;
  result<std::vector<composed_dance>> smooth = compose_dances(library(), o);
  ASSERT_TRUE(smooth);
  result<dance_quality> qs = score_composed(smooth->front());
  ASSERT_TRUE(q && qs);
  EXPECT_GT(q->seam_jerk_ratio, 1.2);
  EXPECT_GT(q->seam_jerk_ratio, 2.0 * qs->seam_jerk_ratio);
  EXPECT_GT(q->toe_slide_leg_per_s, qs->toe_slide_leg_per_s);
}

// The unit that followed in the same take joins its predecessor at no join cost; the
// continuation cost keeps the dance from replaying its sources.
TEST(compose, the_continuation_cost_keeps_the_dance_from_replaying_a_take) {
  const auto continuations = [](const composed_dance& d) {
    std::size_t n = 0;
    for (std::size_t i = 1; i < d.slots.size(); ++i) {
      const compose_slot &a = d.slots[i - 1], &b = d.slots[i];
      if (a.take == b.take && a.mirrored == b.mirrored &&
          b.source_first_count == a.source_first_count + a.num_counts)
        ++n;
    }
    return n;
  };
  compose_options o = four_phrases(4);
  o.counts = 64;
  result<std::vector<composed_dance>> with = compose_dances(library(), o);
  o.continuation_cost = 0.0;
  result<std::vector<composed_dance>> without = compose_dances(library(), o);
  ASSERT_TRUE(with && without);
  EXPECT_EQ(continuations(with->front()), 0u);
  EXPECT_GT(continuations(without->front()), 2u);
}

// The rhythm term: charged for each unit's own motion beats off its counts, the search picks
// units that stop on their counts, and the dance's Beat Align rises (against its own counts, the
// scorer's), its joins no rougher than the floor's.
TEST(compose, the_rhythm_term_raises_the_dances_beat_align) {
  std::vector<compose_take> takes;
  for (std::uint64_t i = 0; i < 6; ++i)
    takes.push_back(testing::synthetic_compose_take(11 + i, 100.0 + 7.0 * static_cast<double>(i), 4));
  double off = 0.0, on = 0.0;
  for (double bpm : {110.0, 128.0}) {
    for (std::uint64_t seed : {1u, 2u}) {
      compose_options o = four_phrases(seed);
      o.bpm = bpm;
      o.rhythm_weight = 0.0;
      result<std::vector<composed_dance>> without = compose_dances(takes, o);
      o.rhythm_weight = 0.5;
      result<std::vector<composed_dance>> with = compose_dances(takes, o);
      ASSERT_TRUE(with && without);
      const composed_dance &a = without->front(), &b = with->front();
      result<dance_quality> qa = score_composed(a);
      result<dance_quality> qb = score_composed(b);
      ASSERT_TRUE(qa && qb);
      EXPECT_LE(qb->seam_jerk_ratio, 1.5) << bpm << " BPM, seed " << seed;
      off += qa->beat_align_score;
      on += qb->beat_align_score;
    }
  }
  EXPECT_GT(on, 2.0 * off) << on / 4 << " against " << off / 4;
}

TEST(compose, refuses_bad_options_and_empty_libraries) {
  compose_options o = four_phrases();
  o.counts = 12;
  result<std::vector<composed_dance>> r = compose_dances(library(), o);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("counts"), std::string::npos);
  o = four_phrases();
  o.bpm = std::nan("");
  EXPECT_FALSE(compose_dances(library(), o));
  EXPECT_FALSE(compose_dances({}, four_phrases()));
  // The transitions' and the retiming's options name themselves when out of range.
  const auto refused = [](auto spoil, const char* name) {
    compose_options bad = four_phrases();
    spoil(bad);
    result<std::vector<composed_dance>> e = compose_dances(library(), bad);
    ASSERT_FALSE(e) << name;
    EXPECT_NE(e.error().message.find(name), std::string::npos) << e.error().message;
  };
  refused([](compose_options& b) { b.blend_max_beats = 2.5; }, "blend_max_beats");
  refused([](compose_options& b) { b.accent_blend_max_beats = -1.0; }, "accent_blend_max_beats");
  refused([](compose_options& b) { b.seam_jerk_target = 0.0; }, "seam_jerk_target");
  refused([](compose_options& b) { b.foot_release_beats = std::nan(""); }, "foot_release_beats");
  refused([](compose_options& b) { b.motion_beat_shift_beats = 0.6; }, "motion_beat_shift_beats");
  refused([](compose_options& b) { b.motion_beat_max_slowdown = -0.1; }, "motion_beat_max_slowdown");
  refused([](compose_options& b) { b.swing_slowdown_share = 1.5; }, "swing_slowdown_share");
  refused([](compose_options& b) { b.foot_hold_max_speed = -0.1; }, "foot_hold_max_speed");
  refused([](compose_options& b) { b.contact_ease_beats = -0.25; }, "contact_ease_beats");
  refused([](compose_options& b) { b.same_movement_height = -0.01; }, "same_movement_height");
  refused([](compose_options& b) { b.rhythm_weight = -0.1; }, "rhythm_weight");
  refused([](compose_options& b) { b.closing_hold_s = 0.5; }, "closing_hold_s");  // under the 1 s hold window
  refused([](compose_options& b) { b.closing_hold_height = std::nan(""); }, "closing_hold_height");
  refused([](compose_options& b) { b.closing_hold_search_share = 1.5; }, "closing_hold_search_share");
  refused([](compose_options& b) { b.lead_in_beats = 0.1; }, "lead_in_beats");  // under a quarter beat
}

// A take whose dancer stops for good 60 % of the way through (every frame after held at that
// frame's pose, a closing pose of several seconds) offers no unit that ends in the hold, and the
// plan's notes say so; with the rule off the held units are offered (and composed).
TEST(compose, a_takes_closing_hold_gives_no_units) {
  compose_take t = testing::synthetic_compose_take(21, 120.0, 4);
  const std::size_t n = t.dance.num_frames, nc = t.dance.skeleton.num_channels();
  const std::size_t from = n * 6 / 10;
  for (std::size_t f = from + 1; f < n; ++f)
    std::copy_n(t.dance.values.begin() + static_cast<std::ptrdiff_t>(from * nc), nc,
                t.dance.values.begin() + static_cast<std::ptrdiff_t>(f * nc));
  const double hold_s = static_cast<double>(from) * t.dance.frame_time_s;
  const std::vector<compose_take> takes{t};
  compose_options o = four_phrases();
  o.counts = 64;
  o.alternatives = 8;
  result<std::vector<composed_dance>> r = compose_dances(takes, o);
  ASSERT_TRUE(r);
  bool noted = false;
  for (const std::string& note : r->front().notes) noted = noted || note.find("holds still") != std::string::npos;
  EXPECT_TRUE(noted);
  const double half_beat = 0.5 * 60.0 / 120.0;
  for (const composed_dance& d : *r)
    for (const compose_slot& s : d.slots)
      EXPECT_LE(t.grid.time_s(s.source_first_count + s.num_counts), hold_s + half_beat + 1e-9)
          << "a unit ending in the hold, counts " << s.source_first_count << "+" << s.num_counts;
  o.closing_hold_s = 0.0;
  result<std::vector<composed_dance>> all = compose_dances(takes, o);
  ASSERT_TRUE(all);
  bool held_used = false;
  for (const composed_dance& d : *all)
    for (const compose_slot& s : d.slots)
      held_used = held_used || t.grid.time_s(s.source_first_count + s.num_counts) > hold_s + half_beat;
  EXPECT_TRUE(held_used) << "with the rule off the held units are composed";
}

// Before count 0 the dance moves into its first count (from a frame of its take with both toes
// down) when the lead-in is on, and holds its first pose when it is off.
TEST(compose, the_dance_moves_into_count_0_with_the_lead_in) {
  const auto moving_before_count_0 = [](double lead_in) {
    compose_options o = four_phrases();
    o.lead_in_beats = lead_in;
    result<std::vector<composed_dance>> r = compose_dances(library(), o);
    EXPECT_TRUE(r);
    if (!r) return std::size_t{0};
    const motion& m = r->front().dance;
    const std::size_t nc = m.skeleton.num_channels();
    const auto count0 = static_cast<std::size_t>(std::llround(o.start_s / m.frame_time_s));
    std::size_t moving = 0;
    for (std::size_t f = 1; f < count0; ++f)
      for (std::size_t c = 0; c < nc; ++c)
        if (std::abs(m.values[f * nc + c] - m.values[(f - 1) * nc + c]) > 1e-9) {
          ++moving;
          break;
        }
    return moving;
  };
  EXPECT_EQ(moving_before_count_0(0.0), 0u);
  // Half a beat at 125 BPM and 60 fps is 14 frames; a quarter beat (the latest start) 7.
  EXPECT_GE(moving_before_count_0(0.5), 6u);
}

// Two copies of one take are two units for every figure: with same_movement_height on, a unit is
// never followed by its copy's twin (the same movement); off, the variety rule allows it.
TEST(compose, one_movement_is_never_placed_twice_in_a_row) {
  compose_take a = testing::synthetic_compose_take(31, 120.0, 4);
  compose_take b = a;
  b.name = a.name + "_copy";
  const std::vector<compose_take> takes{a, b};
  const auto twins_in_a_row = [&](double h) {
    compose_options o = four_phrases();
    o.counts = 64;
    o.alternatives = 4;
    o.same_movement_height = h;
    o.mirror = false;
    result<std::vector<composed_dance>> r = compose_dances(takes, o);
    EXPECT_TRUE(r);
    std::size_t twins = 0;
    if (!r) return twins;
    for (const composed_dance& d : *r)
      for (std::size_t i = 1; i < d.slots.size(); ++i)
        twins += d.slots[i].source_first_count == d.slots[i - 1].source_first_count &&
                         d.slots[i].num_counts == d.slots[i - 1].num_counts
                     ? 1
                     : 0;
    return twins;
  };
  EXPECT_EQ(twins_in_a_row(0.02), 0u);
  EXPECT_GT(twins_in_a_row(0.0), 0u) << "without the rule the copies follow each other (their join costs nothing)";
}

// Retimed onto their motion beats, the units' kinematic beats (the Beat Align Score's) that lie
// within 3/8 beat of a count land on the target's counts. The synthetic dancer stops on
// its counts (or half-way between); with count grids set 0.15 beat late, as a hand-set grid may
// be, the grid alone puts those stops 0.15 beat before the target's counts, the motion beats put
// them back on: at least 1.5 times as many of the dance's kinematic beats within 0.05 beat of a
// count (the two dances' shares summed: 0.36 against 0.06 with motion beats within 3/8 beat;
// within 1/4 beat 0.11 with the dancer's ballistic jumps, 0.13 with its earlier sin^2 ones; the
// others are the dancer's half-beat stops, its flights and the transitions').
TEST(compose, motion_beats_land_on_the_target_counts) {
  std::vector<compose_take> late = library();
  for (compose_take& t : late) {
    const double beat = t.grid.beat_s(0);
    t.grid = *count_grid::from_tempo(60.0 / beat, t.grid.time_s(0) + 0.15 * beat, t.dance.frame_time_s,
                                     t.dance.num_frames);
  }
  const auto on_counts = [](const composed_dance& d) {
    result<dance_quality> q = score_dance(d.dance, d.count_times_s);
    EXPECT_TRUE(q);
    if (!q) return 0.0;
    const double beat = 60.0 / d.options.bpm;
    std::size_t near = 0, all = 0;
    for (double t : q->kinematic_beats_s) {
      if (t < d.count_times_s.front()) continue;
      const double x = (t - d.count_times_s.front()) / beat;
      near += std::fabs(x - std::round(x)) <= 0.05 ? 1 : 0;
      ++all;
    }
    return all ? static_cast<double>(near) / static_cast<double>(all) : 0.0;
  };
  double with = 0.0, without = 0.0;
  for (std::uint64_t seed : {1u, 2u}) {
    compose_options o = four_phrases(seed);
    o.bpm = 112.0;
    o.counts = 64;
    result<std::vector<composed_dance>> a = compose_dances(late, o);
    o.motion_beat_shift_beats = 0.0;
    result<std::vector<composed_dance>> b = compose_dances(late, o);
    ASSERT_TRUE(a && b);
    with += on_counts(a->front());
    without += on_counts(b->front());
  }
  EXPECT_GT(with, 1.5 * without) << with << " against " << without;
}

// The test library (units of 110-135 BPM) slowed to 100 BPM, 8 phrases, composed with the
// defaults and with `change` applied to them: the same units, as long a dance; the two scores
// (the defaults' first).
template <class Change>
std::pair<dance_quality, dance_quality> slowed_dances(Change change) {
  compose_options o = four_phrases(2);
  o.bpm = 100.0;
  o.counts = 64;
  result<std::vector<composed_dance>> base = compose_dances(library(), o);
  change(o);
  result<std::vector<composed_dance>> changed = compose_dances(library(), o);
  EXPECT_TRUE(base && changed);
  if (!base || !changed) return {};
  const composed_dance &a = base->front(), &b = changed->front();
  EXPECT_EQ(a.slots.size(), b.slots.size());
  for (std::size_t i = 0; i < std::min(a.slots.size(), b.slots.size()); ++i)
    EXPECT_EQ(a.slots[i].unit_id, b.slots[i].unit_id);
  EXPECT_EQ(a.dance.num_frames, b.dance.num_frames);
  result<dance_quality> qa = score_composed(a);
  result<dance_quality> qb = score_composed(b);
  EXPECT_TRUE(qa && qb);
  if (!qa || !qb) return {};
  return {*qa, *qb};
}

// The mean speed of the toes over the frames where they are off the floor (the dance's own
// contact rules), leg lengths per second.
double swing_speed(const composed_dance& d) {
  result<feature_set> f = extract_features(d.dance, feature_options{});
  EXPECT_TRUE(f);
  if (!f) return 0.0;
  double sum = 0.0;
  std::size_t n = 0;
  for (const foot_signals* fs : {&f->left_foot, &f->right_foot})
    for (std::size_t i = f->first_frame; i < fs->contact.size(); ++i)
      if (!fs->contact[i] && std::isfinite(fs->speed_leg_per_s[i])) {
        sum += fs->speed_leg_per_s[i];
        ++n;
      }
  return n ? sum / static_cast<double>(n) : 0.0;
}

// Slowed down with the slow-down put into the stance (`swing_slowdown_share` 0.3), the steps keep
// more of their own speed: the toes move faster while off the floor than slowed alike, and the
// seams stay within the floor (1.06 against 0.96 leg/s here). It no longer slides the toes less
// on this dance (0.00048 against 0.00021 leg/s since session 9's feet through the transitions;
// on the benchmark's libraries 1-6 to 81-86 it does, docs/compose.md).
TEST(compose, slowing_the_stance_rather_than_the_steps_keeps_the_steps_speed) {
  compose_options o = four_phrases(2);
  o.bpm = 100.0;
  o.counts = 64;
  result<std::vector<composed_dance>> alike = compose_dances(library(), o);
  o.swing_slowdown_share = 0.3;
  result<std::vector<composed_dance>> stance = compose_dances(library(), o);
  ASSERT_TRUE(alike && stance);
  EXPECT_GT(swing_speed(stance->front()), swing_speed(alike->front()))
      << swing_speed(stance->front()) << " against " << swing_speed(alike->front());
  result<dance_quality> q = score_composed(stance->front());
  ASSERT_TRUE(q);
  EXPECT_GT(q->joins, 4u);
  EXPECT_LE(q->seam_jerk_ratio, 1.2);
}

// A toe planted across a transition is held until its unit lifts it (its own toe standing
// still): handed back to its unit on the floor right after the transition instead
// (`foot_hold_max_speed` 0, the hand-back of sessions 7-8), the toes slide more while planted
// (0.00039 against 0.00021 leg/s here before the contacts' ease of session 10).
TEST(compose, toes_held_until_their_units_lift_them_slide_less) {
  const auto [held, handed_back] = slowed_dances([](compose_options& o) { o.foot_hold_max_speed = 0.0; });
  EXPECT_LT(held.toe_slide_leg_per_s, handed_back.toe_slide_leg_per_s)
      << held.toe_slide_leg_per_s << " against " << handed_back.toe_slide_leg_per_s;
  EXPECT_LE(held.seam_jerk_ratio, 1.2);
}

// Slowed down, a toe lifts and lands slower than the dancer's and the contact rules hold it
// planted while it already moves: held there (the default), the toes slide less while planted.
// The hold also places a toe that lands at the end of a transition (drawn onto its place in the
// air, held from where the contact rules see it land), so without it the toes slide five times
// as much here (0.00106 against 0.00021 leg/s before the contacts' ease of session 10; before
// session 9, 1 % more).
TEST(compose, toes_held_where_the_contact_rules_plant_them_slide_less) {
  const auto [held, free] = slowed_dances([](compose_options& o) { o.hold_contact_edges = false; });
  EXPECT_LT(held.toe_slide_leg_per_s, free.toe_slide_leg_per_s)
      << held.toe_slide_leg_per_s << " against " << free.toe_slide_leg_per_s;
  EXPECT_GT(held.joins, 4u);
  EXPECT_LE(held.seam_jerk_ratio, 1.2);
}

// The mean horizontal speed of the toes in the first and last frame of every contact the dance's
// own contact rules see (the toe slide's kernel), leg lengths per second.
double contact_edge_speed(const composed_dance& d) {
  const body_roles roles = find_body_roles(d.dance.skeleton);
  result<feature_set> f = extract_features(d.dance, feature_options{}, &roles);
  result<poses> p = forward_kinematics(d.dance, fk_options{0, static_cast<std::size_t>(-1), false});
  EXPECT_TRUE(f && p);
  if (!f || !p) return 0.0;
  const int up = f->body.up == axis::z ? 2 : f->body.up == axis::x ? 0 : 1;
  double sum = 0.0;
  std::size_t n = 0;
  for (int side = 0; side < 2; ++side) {
    const std::vector<std::uint8_t>& c = side == 0 ? f->left_foot.contact : f->right_foot.contact;
    const std::vector<double> v =
        floor_speeds(*p, static_cast<std::size_t>(roles[side == 0 ? role::left_toe : role::right_toe]), up,
                     d.dance.fps(), f->body.leg_length);
    for (std::size_t i = f->first_frame + 1; i + 1 < c.size(); ++i)
      if (c[i] && (!c[i - 1] || !c[i + 1])) {
        sum += v[i];
        ++n;
      }
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

// The toe slide of composed dances is in the contacts' first and last frames, whose speed (a
// central difference) carries the toe's travel in the air next to them: eased into and out of
// each contact (`contact_ease_beats`, the default) the toes arrive and leave at rest, and those
// frames, and the toe slide as a whole, slide far less than without (0 beats) on the same units,
// the seams within the floor (at 100 / 140 BPM: edges 0.0026 / 0.0003 against 0.017 / 0.008 leg/s,
// toe slide 0.000046 / 0.000039 against 0.00021 / 0.00016).
TEST(compose, toes_eased_into_and_out_of_their_contacts_slide_less) {
  for (double bpm : {100.0, 140.0}) {
    compose_options o = four_phrases(2);
    o.bpm = bpm;
    o.counts = 64;
    result<std::vector<composed_dance>> eased = compose_dances(library(), o);
    o.contact_ease_beats = 0.0;
    result<std::vector<composed_dance>> sharp = compose_dances(library(), o);
    ASSERT_TRUE(eased && sharp);
    ASSERT_EQ(eased->front().slots.size(), sharp->front().slots.size());
    const double edge_eased = contact_edge_speed(eased->front()),
                 edge_sharp = contact_edge_speed(sharp->front());
    EXPECT_LT(edge_eased, 0.5 * edge_sharp) << bpm << " BPM: " << edge_eased << " against " << edge_sharp;
    const composed_dance &a = eased->front(), &b = sharp->front();
    result<dance_quality> qa = score_composed(a);
    result<dance_quality> qb = score_composed(b);
    ASSERT_TRUE(qa && qb);
    EXPECT_LT(qa->toe_slide_leg_per_s, 0.75 * qb->toe_slide_leg_per_s)
        << bpm << " BPM: " << qa->toe_slide_leg_per_s << " against " << qb->toe_slide_leg_per_s;
    EXPECT_LE(qa->seam_jerk_ratio, 1.2);
    EXPECT_NEAR(qa->beat_align_score, qb->beat_align_score, 0.05);
  }
}

// A unit played faster than its take would slide its planted toes faster too: where a toe is
// planted in its unit and no lock holds it, it slides at its take's speed. Takes whose dancer
// drifts along the floor at 3 cm/s (the toes slide while planted), composed 35 % faster: the toes
// slide no faster than in the takes, and without the rule (`keep_slide_speed` false) faster
// (0.0136 against 0.0164 leg/s; the takes 0.040, whose toes no transition holds).
TEST(compose, sped_up_units_slide_their_toes_at_their_takes_speed) {
  std::vector<compose_take> takes;
  for (std::uint64_t i = 0; i < 3; ++i) {
    compose_take t = testing::synthetic_compose_take(41 + i, 100.0, 4);
    const skeleton& sk = t.dance.skeleton;
    std::size_t x = sk.num_channels();
    for (std::size_t c = sk.channel_begin[0]; c < sk.channel_begin[0] + sk.channel_count[0]; ++c)
      if (sk.channels[c] == channel::x_position) x = c;
    EXPECT_LT(x, sk.num_channels());
    for (std::size_t f = 0; f < t.dance.num_frames; ++f)
      t.dance.values[f * sk.num_channels() + x] += 3.0 * static_cast<double>(f) * t.dance.frame_time_s;
    takes.push_back(std::move(t));
  }
  const source_scores sources = score_sources(takes);
  compose_options o = four_phrases(1);
  o.bpm = 135.0;
  result<std::vector<composed_dance>> kept = compose_dances(takes, o);
  o.keep_slide_speed = false;
  result<std::vector<composed_dance>> sped = compose_dances(takes, o);
  ASSERT_TRUE(kept && sped);
  const composed_dance &a = kept->front(), &b = sped->front();
  result<dance_quality> qa = score_composed(a);
  result<dance_quality> qb = score_composed(b);
  ASSERT_TRUE(qa && qb);
  EXPECT_LE(qa->toe_slide_leg_per_s, sources.slide)
      << qa->toe_slide_leg_per_s << " against " << sources.slide;
  EXPECT_LT(qa->toe_slide_leg_per_s, 0.9 * qb->toe_slide_leg_per_s)
      << qa->toe_slide_leg_per_s << " against " << qb->toe_slide_leg_per_s;
  EXPECT_LE(qa->seam_jerk_ratio, 1.2);
}

// A song far slower than the library (80 BPM from takes of 100-135 BPM: units slowed 1.4-1.7
// times). With the segmentation's contact rules, in compose and in the score, a slowed step's
// take-off is dropped and the whole step, the toe in the air, reads as planted and slides; with the
// score's rules (`takeoff_on_lift`, the default in both), applied to the takes and the dance alike,
// the dance's toes slide no more than the takes' own (docs/compose.md, "Take-off on lift"; measured:
// 0.00018 against the takes' 0.00043 leg/s; with the old rules 0.0049 against the same 0.00043).
TEST(compose, a_slow_song_slides_no_more_than_its_takes_with_the_lift_rule) {
  const std::vector<compose_take>& takes = library();
  const source_scores sources = score_sources(takes);
  compose_options o = four_phrases(1);
  o.bpm = 80.0;
  o.counts = 64;
  result<std::vector<composed_dance>> lifted = compose_dances(takes, o);
  o.takeoff_on_lift = false;
  result<std::vector<composed_dance>> paper = compose_dances(takes, o);
  ASSERT_TRUE(lifted && paper);
  result<dance_quality> q = score_composed(lifted->front());
  quality_options old_rules;
  old_rules.takeoff_on_lift = false;
  const composed_dance& p = paper->front();
  result<dance_quality> q_old = score_dance(p.dance, p.count_times_s, p.join_times_s, old_rules);
  double sources_old = 0.0;
  for (const compose_take& t : takes) {
    result<dance_quality> qs = score_dance(t.dance, t.grid.times_s(), {}, old_rules);
    ASSERT_TRUE(qs);
    sources_old += qs->toe_slide_leg_per_s / static_cast<double>(takes.size());
  }
  ASSERT_TRUE(q && q_old);
  EXPECT_LE(q->toe_slide_leg_per_s, 1.1 * sources.slide)
      << q->toe_slide_leg_per_s << " against " << sources.slide;
  EXPECT_GT(q_old->toe_slide_leg_per_s, 2.0 * sources_old)
      << q_old->toe_slide_leg_per_s << " against " << sources_old;
  EXPECT_LE(q->seam_jerk_ratio, 1.2);
}

}  // namespace
}  // namespace dancecut
