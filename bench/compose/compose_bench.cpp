// compose_bench: the composer's quality and speed (docs/compose.md, "Measured").
//
//   compose_bench quality LIB_SEED0 COMPOSE_SEED0 [BLEND_BEATS [VELOCITY_WEIGHT_S2]]
//     A library of 6 synthetic takes (library seeds LIB_SEED0..+5, 100-135 BPM, 4 phrases, 60 fps,
//     units from the dancer's plan) and 4 target songs (104, 116, 124, 132 BPM, 8 phrases each,
//     count 0 at 1 s). For each song and 3 compose seeds (COMPOSE_SEED0..+2): the naive baseline
//     (random units of the right length, hard cuts, no alignment, no retiming) and compose, side by
//     side, scored with the same code (quality/dance_quality.h); the source takes scored on their own
//     counts with their own unit starts as joins. Prints one row per kind: the means.
//     CONTINUATION_COST, RHYTHM_WEIGHT, FOOT_RELEASE_BEATS, BLEND_MAX_BEATS, ACCENT_BLEND_MAX_BEATS,
//     SEAM_JERK_TARGET, MOTION_BEAT_SHIFT_BEATS, MOTION_BEAT_MAX_SLOWDOWN, SWING_SLOWDOWN_SHARE,
//     FOOT_HOLD_MAX_SPEED, CONTACT_EASE_BEATS, KEEP_SLIDE_SPEED (0 / 1), SAME_MOVEMENT_HEIGHT,
//     CLOSING_HOLD_S, LEAD_IN_BEATS, HOLD_CONTACT_EDGES and TAKEOFF_ON_LIFT (0 / 1) in the environment
//     override those options; SCORE_TAKEOFF_ON_LIFT=0 scores (and reads every tool's contacts) with the
//     segmentation's contact rules, the measure before session 10 (in profile too); SONG_BPMS
//     (comma-separated) and COUNTS the songs; PRINT_DANCES=1 prints every dance's scores and units,
//     SLIDE_SPLIT=1 every dance's toe slide by the planted frame's distance from its contact's nearer end
//     (frames 0..5+), CONTACTS=1 the contacts of the sources and the dances by the stretch of the unit they
//     start in (contacts near a join apart), SLOTS=1 every slot's toe slide distance against its unit's in
//     its take (and, where it slid over 0.02 leg more, its frames over 0.05 leg/s). Also prints the toe slide
//     of the dances' units as danced in their takes (over the source frames the slots use): the dance's units
//     may slide more or less than the takes as a whole.
//   compose_bench phase FILE BPM START [JOINS_FILE]
//     Where a dance's kinematic beats and toe landings fall against a grid of BPM from START s
//     (per tenth of a beat), split into those within half a beat of a join (JOINS_FILE: one time
//     per line, e.g. the plan's join_times_s) and the others; EDGE's PFC split the same way.
//     PRINT_BEATS=1 lists the kinematic beats.
//   compose_bench profile LIB_SEED0 COMPOSE_SEED0 [BLEND_BEATS]
//     Frame by frame around the joins of the quality run's composed dances and around the source
//     takes' own unit starts: the mean joint jerk and the planted toes' horizontal speed.
//   compose_bench toespeeds FILE
//     Percentiles of the planted toe's horizontal speed (leg/s) over the frames with one toe planted.
//   compose_bench landings FILE
//     The toe landings of a motion file (the contact rules'), one frame per line, both feet.
//   compose_bench slides FILE
//     A motion file's toe slide by the planted frame's distance from its contact's nearer end (as
//     SLIDE_SPLIT=1 prints it for the quality run's dances).
//   compose_bench score FILE BPM START [JOINS_FILE]
//     One line: the file's Beat Align, PFC, toe slide and seam ratio against a grid of BPM from
//     START s (as `dancecut score --bpm --start --joins`), SCORE_TAKEOFF_ON_LIFT=0 for the measure
//     before session 10.
//   compose_bench toeslide FILE [FROM TO]
//     The toe slide's sum over planted frames (leg/s) and the planted frames over frames [FROM, TO)
//     (the score's contacts and kernel), to sum a dance's units as danced from its plan.
//   compose_bench speed [UNITS...]
//     The time to compose a 3-minute dance (120 BPM, 360 counts) from libraries of UNITS units
//     (default 250 500 1000 2000): analysis of the takes (forward kinematics, join descriptors), the
//     search and the rendering, one core, median of 3.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "compose/synthetic_takes.h"
#include "dancecut/compose/compose.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/io/motion_file.h"
#include "dancecut/quality/dance_quality.h"
#include "dancecut/skeleton/forward_kinematics.h"

using namespace dancecut;

namespace {

struct row {
  double bas = 0, bas_music = 0, pfc = 0, slide = 0, seam = 0, jerk_at = 0, jerk_inside = 0, seam_max = 0;
  int n = 0;
  void add(const dance_quality& q) {
    bas += q.beat_align_score;
    bas_music += q.beat_align_score_music;
    pfc += q.physical_foot_contact;
    slide += q.toe_slide_leg_per_s;
    seam += q.seam_jerk_ratio;
    seam_max = std::max(seam_max, q.seam_jerk_ratio);
    jerk_at += q.jerk_at_joins_height_per_s3;
    jerk_inside += q.jerk_elsewhere_height_per_s3;
    ++n;
  }
  void print(const char* name) const {
    const double k = n > 0 ? 1.0 / n : 0.0;
    std::printf("| %-28s | %2d | %.3f | %.3f | %.2e | %.5f | %.2f | %.2f | %.0f | %.0f |\n", name, n, bas * k,
                bas_music * k, pfc * k, slide * k, seam * k, seam_max, jerk_at * k, jerk_inside * k);
  }
};

// The score's contact rules: a planted toe rising over the lift height takes off (the default),
// or with SCORE_TAKEOFF_ON_LIFT=0 the segmentation's rules (the measure before session 10).
bool score_takeoff_on_lift() {
  const char* c = std::getenv("SCORE_TAKEOFF_ON_LIFT");
  return !c || std::strtod(c, nullptr) != 0.0;
}

// The features the bench reads the toes' contacts with: the score's.
feature_options bench_features() { return scored_feature_options(score_takeoff_on_lift()); }

dance_quality score_or_die(const motion& m, std::span<const double> beats, std::span<const double> joins) {
  quality_options qo;
  qo.takeoff_on_lift = score_takeoff_on_lift();
  result<dance_quality> q = score_dance(m, beats, joins, qo);
  if (!q) {
    std::fprintf(stderr, "score: %s\n", q.error().describe().c_str());
    std::exit(1);
  }
  return *q;
}

// The benchmark's library: 6 synthetic takes from library seed `lib_seed`, 100-135 BPM, 4 phrases.
std::vector<compose_take> bench_library(std::uint64_t lib_seed) {
  std::vector<compose_take> takes;
  for (std::uint64_t i = 0; i < 6; ++i)
    takes.push_back(testing::synthetic_compose_take(lib_seed + i, 100.0 + 7.0 * static_cast<double>(i), 4));
  return takes;
}

// A take's own unit starts after its first (the joins its own dance has).
std::vector<double> own_unit_starts(const compose_take& t) {
  std::vector<double> own;
  for (const segment_span& s : t.segments)
    if (s.start_count > 0) own.push_back(t.grid.time_s(s.start_count));
  return own;
}

// One target song of the quality run (64 counts at `bpm` from 1 s), with the options the
// environment overrides.
compose_options song_options(double bpm, std::uint64_t seed, double blend) {
  compose_options o;
  o.bpm = bpm;
  o.counts = std::getenv("COUNTS") ? std::strtoull(std::getenv("COUNTS"), nullptr, 10) : 64;
  o.start_s = 1.0;
  o.seed = seed;
  o.blend_beats = blend;
  if (const char* c = std::getenv("CONTINUATION_COST")) o.continuation_cost = std::strtod(c, nullptr);
  if (const char* c = std::getenv("RHYTHM_WEIGHT")) o.rhythm_weight = std::strtod(c, nullptr);
  if (const char* c = std::getenv("FOOT_RELEASE_BEATS")) o.foot_release_beats = std::strtod(c, nullptr);
  if (const char* c = std::getenv("CONTACT_EASE_BEATS")) o.contact_ease_beats = std::strtod(c, nullptr);
  if (const char* c = std::getenv("KEEP_SLIDE_SPEED")) o.keep_slide_speed = std::strtod(c, nullptr) != 0.0;
  if (const char* c = std::getenv("BLEND_MAX_BEATS")) o.blend_max_beats = std::strtod(c, nullptr);
  if (const char* c = std::getenv("SEAM_JERK_TARGET")) o.seam_jerk_target = std::strtod(c, nullptr);
  if (const char* c = std::getenv("MOTION_BEAT_SHIFT_BEATS"))
    o.motion_beat_shift_beats = std::strtod(c, nullptr);
  if (const char* c = std::getenv("MOTION_BEAT_MAX_SLOWDOWN"))
    o.motion_beat_max_slowdown = std::strtod(c, nullptr);
  if (const char* c = std::getenv("SWING_SLOWDOWN_SHARE")) o.swing_slowdown_share = std::strtod(c, nullptr);
  if (const char* c = std::getenv("FOOT_HOLD_MAX_SPEED")) o.foot_hold_max_speed = std::strtod(c, nullptr);
  if (const char* c = std::getenv("HOLD_CONTACT_EDGES"))
    o.hold_contact_edges = std::strtod(c, nullptr) != 0.0;
  if (const char* c = std::getenv("TAKEOFF_ON_LIFT")) o.takeoff_on_lift = std::strtod(c, nullptr) != 0.0;
  if (const char* c = std::getenv("SAME_MOVEMENT_HEIGHT")) o.same_movement_height = std::strtod(c, nullptr);
  if (const char* c = std::getenv("CLOSING_HOLD_S")) o.closing_hold_s = std::strtod(c, nullptr);
  if (const char* c = std::getenv("LEAD_IN_BEATS")) o.lead_in_beats = std::strtod(c, nullptr);
  if (const char* c = std::getenv("ACCENT_BLEND_MAX_BEATS"))
    o.accent_blend_max_beats = std::strtod(c, nullptr);
  return o;
}

// Per contact of a dance (the scorer's contact rules): its planted frames, the toe's horizontal
// speed summed over them (leg/s) and the stretch of the unit it starts in (target beat over the
// unit's source beat; 1 for a source take), summed into bins of stretch: what the toe slide is
// made of (slide = summed speed / planted frames).
struct contact_split {
  // Stretch < 0.85, < 0.95, < 1.05, < 1.15, < 1.25, >= 1.25, and contacts with an edge within a beat of a
  // join.
  static constexpr int k_bins = 7;
  double speed[k_bins] = {}, edge[k_bins] = {}, lift[k_bins] = {}, frames[k_bins] = {}, contacts[k_bins] = {};
  static int bin(double r) {
    return r < 0.85 ? 0 : r < 0.95 ? 1 : r < 1.05 ? 2 : r < 1.15 ? 3 : r < 1.25 ? 4 : 5;
  }
  // `stretch_at(frame)`: the stretch of the unit playing at that frame.
  template <typename F>
  void add(const motion& m, F stretch_at, std::span<const double> joins = {}, double beat = 0.0) {
    const body_roles roles = find_body_roles(m.skeleton);
    result<feature_set> f = extract_features(m, bench_features(), &roles);
    result<poses> p = forward_kinematics(m, fk_options{0, static_cast<std::size_t>(-1), false});
    if (!f || !p) std::exit(1);
    const double rate = m.fps();
    const int up = f->body.up == axis::z ? 2 : f->body.up == axis::x ? 0 : 1;
    for (int side = 0; side < 2; ++side) {
      const foot_signals& fs = side ? f->right_foot : f->left_foot;
      const auto toe = static_cast<std::size_t>(roles[side ? role::right_toe : role::left_toe]);
      const std::size_t lo_frame = f->first_frame + 1, nf = fs.contact.size();
      const std::vector<double> toe_speed = floor_speeds(*p, toe, up, rate, f->body.leg_length);
      for (std::size_t i = lo_frame; i + 1 < nf;) {
        if (!fs.contact[i]) {
          ++i;
          continue;
        }
        std::size_t j = i;
        double sum = 0.0, ends = 0.0, lifts = 0.0;
        while (j + 1 < nf && fs.contact[j]) {
          const double s = toe_speed[j];
          sum += s;
          if (j == i || j + 1 == nf || !fs.contact[j + 1]) ends += s;
          if (j != i && (j + 1 == nf || !fs.contact[j + 1])) lifts += s;
          ++j;
        }
        bool near = false;
        for (double jt : joins)
          for (std::size_t e : {i, j - 1})
            near = near || std::fabs(static_cast<double>(e) / rate - jt) < beat;
        const int b = near ? k_bins - 1 : bin(stretch_at(i));
        speed[b] += sum;
        edge[b] += ends;
        lift[b] += lifts;
        frames[b] += static_cast<double>(j - i);
        contacts[b] += 1;
        i = j;
      }
    }
  }
  void print(const char* name) const {
    static const char* label[k_bins] = {"<0.85",     "0.85-0.95", "0.95-1.05", "1.05-1.15",
                                        "1.15-1.25", ">=1.25",    "near join"};
    double s = 0, fr = 0;
    for (int b = 0; b < k_bins; ++b) s += speed[b], fr += frames[b];
    std::printf(
        "%s: slide %.5f; by stretch: contacts, frames per contact, edge speed per contact (of it the lift), "
        "slide\n",
        name, s / std::max(1.0, fr));
    for (int b = 0; b < k_bins; ++b)
      if (contacts[b] > 0)
        std::printf("  %-9s %5.0f %6.1f %.4f (%.4f) %.5f\n", label[b], contacts[b], frames[b] / contacts[b],
                    edge[b] / contacts[b], lift[b] / contacts[b], speed[b] / frames[b]);
  }
};

// Per frame of a motion, the planted toes' horizontal speed summed (leg/s) and how many toes are
// planted (the scorer's contact rules), for the toe slide of frame ranges.
struct frame_slide {
  std::vector<double> speed;
  std::vector<int> planted;
  explicit frame_slide(const motion& m) {
    const body_roles roles = find_body_roles(m.skeleton);
    result<feature_set> f = extract_features(m, bench_features(), &roles);
    result<poses> p = forward_kinematics(m, fk_options{0, static_cast<std::size_t>(-1), false});
    if (!f || !p) std::exit(1);
    speed.assign(m.num_frames, 0.0);
    planted.assign(m.num_frames, 0);
    const int up = f->body.up == axis::z ? 2 : f->body.up == axis::x ? 0 : 1;
    for (int side = 0; side < 2; ++side) {
      const foot_signals& fs = side ? f->right_foot : f->left_foot;
      const auto toe = static_cast<std::size_t>(roles[side ? role::right_toe : role::left_toe]);
      const std::vector<double> v = floor_speeds(*p, toe, up, m.fps(), f->body.leg_length);
      for (std::size_t i = f->first_frame + 1; i + 1 < m.num_frames; ++i) {
        if (!fs.contact[i]) continue;
        speed[i] += v[i];
        planted[i] += 1;
      }
    }
  }
};

// Where a motion's toe slide comes from: the planted frames' mean horizontal toe speed (leg/s)
// by the frames to the contact's nearer end (0: its first or last frame, ..., 5 and more), with
// how many frames each; printed on one line.
void print_slide_split(const motion& m) {
  const body_roles roles = find_body_roles(m.skeleton);
  result<feature_set> f = extract_features(m, bench_features(), &roles);
  result<poses> p = forward_kinematics(m, fk_options{0, static_cast<std::size_t>(-1), false});
  if (!f || !p) std::exit(1);
  const double rate = m.fps();
  double by_end[6] = {}, n_end[6] = {};
  for (int side = 0; side < 2; ++side) {
    const foot_signals& fs = side ? f->right_foot : f->left_foot;
    const auto toe = static_cast<std::size_t>(roles[side ? role::right_toe : role::left_toe]);
    const std::size_t nf = fs.contact.size();
    const int up = f->body.up == axis::z ? 2 : f->body.up == axis::x ? 0 : 1;
    const std::vector<double> speed = floor_speeds(*p, toe, up, rate, f->body.leg_length);
    for (std::size_t i = std::max<std::size_t>(1, f->first_frame + 1); i + 1 < nf; ++i) {
      if (!fs.contact[i]) continue;
      std::size_t to_end = 0, from_start = 0;
      while (i + to_end < nf && fs.contact[i + to_end]) ++to_end;
      while (from_start < i && fs.contact[i - from_start]) ++from_start;
      const std::size_t k = std::min<std::size_t>(std::min(to_end, from_start) - 1, 5);
      by_end[k] += speed[i];
      n_end[k] += 1;
    }
  }
  for (int k = 0; k < 6; ++k) std::printf(" %.5f(%.0f)", by_end[k] / std::max(1.0, n_end[k]), n_end[k]);
  std::printf("\n");
}

int quality(std::uint64_t lib_seed, std::uint64_t compose_seed, double blend, double velocity_weight) {
  const std::vector<compose_take> takes = bench_library(lib_seed);
  row sources, naive, composed;
  contact_split source_contacts, composed_contacts;
  std::vector<frame_slide> source_slide;
  for (const compose_take& t : takes) source_slide.emplace_back(t.dance);
  double own_speed = 0.0, own_planted = 0.0;  // the dances' units as danced in their takes
  std::size_t natural_joins = 0, all_joins = 0;
  for (const compose_take& t : takes) {
    sources.add(score_or_die(t.dance, t.grid.times_s(), own_unit_starts(t)));
    if (std::getenv("CONTACTS")) source_contacts.add(t.dance, [](std::size_t) { return 1.0; });
    if (std::getenv("PRINT_DANCES"))
      std::printf("  source %s: toe slide %.5f\n", t.name.c_str(),
                  score_or_die(t.dance, t.grid.times_s(), own_unit_starts(t)).toe_slide_leg_per_s);
  }
  std::vector<double> songs = {104.0, 116.0, 124.0, 132.0};
  if (const char* c = std::getenv("SONG_BPMS")) {
    songs.clear();
    for (char* e = const_cast<char*>(c); *e;) {
      songs.push_back(std::strtod(e, &e));
      while (*e == ',') ++e;
    }
  }
  for (double bpm : songs) {
    for (std::uint64_t s = compose_seed; s < compose_seed + 3; ++s) {
      compose_options o = song_options(bpm, s, blend);
      if (velocity_weight >= 0.0) o.velocity_weight = velocity_weight;
      result<composed_dance> n = compose_naive(takes, o);
      result<std::vector<composed_dance>> c = compose_dances(takes, o);
      if (!n || !c) {
        std::fprintf(stderr, "compose: %s\n", (!n ? n.error() : c.error()).describe().c_str());
        return 1;
      }
      naive.add(score_or_die(n->dance, n->count_times_s, n->join_times_s));
      const composed_dance& d = c->front();
      composed.add(score_or_die(d.dance, d.count_times_s, d.join_times_s));
      const frame_slide here(d.dance);
      for (const compose_slot& sl : d.slots) {
        if (!std::getenv("SLOTS")) break;
        double own = 0.0, got = 0.0;
        for (auto f = sl.source_first_frame; f < sl.source_end_frame; ++f)
          own += source_slide[sl.take].speed[static_cast<std::size_t>(f)];
        for (auto f = sl.target_first_frame; f < sl.target_end_frame; ++f)
          got += here.speed[static_cast<std::size_t>(f)];
        std::printf(
            "  slot %.0f/%llu %zu.%zu%s at %zu: stretch %.2f, slide distance own %.4f got %.4f (excess "
            "%+.4f)\n",
            bpm, static_cast<unsigned long long>(s), sl.take, sl.segment, sl.mirrored ? "m" : "",
            sl.target_first_count, (60.0 / bpm) / takes[sl.take].grid.beat_s(sl.source_first_count),
            own / 60.0, got / 60.0, (got - own) / 60.0);
        if ((got - own) / 60.0 > 0.02)
          for (auto f = sl.target_first_frame; f < sl.target_end_frame; ++f)
            if (here.speed[static_cast<std::size_t>(f)] > 0.05)
              std::printf("    frame %lld (count %.2f): %.3f leg/s, %d toes planted\n",
                          static_cast<long long>(f), (static_cast<double>(f) / 60.0 - 1.0) * bpm / 60.0,
                          here.speed[static_cast<std::size_t>(f)], here.planted[static_cast<std::size_t>(f)]);
      }
      for (const compose_slot& sl : d.slots) {
        const frame_slide& fs = source_slide[sl.take];  // (a mirrored unit slides as its source)
        for (auto f = sl.source_first_frame; f < sl.source_end_frame; ++f) {
          own_speed += fs.speed[static_cast<std::size_t>(f)];
          own_planted += fs.planted[static_cast<std::size_t>(f)];
        }
      }
      if (std::getenv("CONTACTS"))
        composed_contacts.add(
            d.dance,
            [&](std::size_t f) {
              for (const compose_slot& sl : d.slots)
                if (static_cast<std::int64_t>(f) < sl.target_end_frame)
                  return (60.0 / bpm) / takes[sl.take].grid.beat_s(sl.source_first_count);
              return 1.0;
            },
            d.join_times_s, 60.0 / bpm);
      if (std::getenv("SLIDE_SPLIT")) {
        std::printf("  %.0f BPM seed %llu slide by frames from the contact's nearer end (0..5+): ", bpm,
                    static_cast<unsigned long long>(s));
        print_slide_split(d.dance);
      }
      if (std::getenv("PRINT_DANCES")) {
        const dance_quality q = score_or_die(d.dance, d.count_times_s, d.join_times_s);
        std::printf("  %.0f BPM seed %llu: beat align %.3f, toe slide %.5f, seam %.2f, units", bpm,
                    static_cast<unsigned long long>(s), q.beat_align_score, q.toe_slide_leg_per_s,
                    q.seam_jerk_ratio);
        for (const compose_slot& sl : d.slots)
          std::printf(" %zu.%zu%s", sl.take, sl.segment, sl.mirrored ? "m" : "");
        std::printf("\n");
      }
      // The joins that are no join: the next unit is the one that followed in its take.
      for (std::size_t i = 1; i < d.slots.size(); ++i) {
        const compose_slot &a = d.slots[i - 1], &b = d.slots[i];
        const bool natural = a.take == b.take && a.mirrored == b.mirrored &&
                             b.source_first_count == a.source_first_count + a.num_counts;
        natural_joins += natural ? 1 : 0;
        ++all_joins;
      }
    }
  }
  std::printf("library seeds %llu-%llu, compose seeds %llu-%llu, blend %.2f beats\n",
              static_cast<unsigned long long>(lib_seed), static_cast<unsigned long long>(lib_seed + 5),
              static_cast<unsigned long long>(compose_seed),
              static_cast<unsigned long long>(compose_seed + 2), blend);
  std::printf(
      "| dance | n | Beat Align (kinematic) | Beat Align (music) | PFC leg^2/s^2 | toe slide leg/s | seam "
      "ratio | largest seam ratio | jerk at joins height/s^3 | jerk inside |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  sources.print("source takes (own counts)");
  naive.print("naive baseline");
  composed.print("dancecut compose");
  if (std::getenv("CONTACTS")) {
    source_contacts.print("sources");
    composed_contacts.print("compose");
  }
  std::printf("toe slide of the dances' units as danced in their takes: %.5f leg/s\n",
              own_speed / std::max(1.0, own_planted));
  std::printf("%zu of %zu joins of compose continue the unit's own take\n", natural_joins, all_joins);
  return 0;
}

// Per frame offset from the joins (-span..span frames): the mean joint jerk (body heights / s^3)
// and the mean horizontal speed of the planted toes (leg lengths / s), summed into `jerk`,
// `slide` with their counts.
struct join_profile {
  int span = 0;
  std::vector<double> jerk, slide, feet;
  std::vector<int> n_jerk, n_slide;
  explicit join_profile(int s)
      : span(s),
        jerk(2 * s + 1, 0.0),
        slide(2 * s + 1, 0.0),
        feet(2 * s + 1, 0.0),
        n_jerk(2 * s + 1, 0),
        n_slide(2 * s + 1, 0) {}
  void add(const motion& m, std::span<const double> joins_s) {
    result<poses> p = forward_kinematics(m, fk_options{0, static_cast<std::size_t>(-1), false});
    const body_roles roles = find_body_roles(m.skeleton);
    result<feature_set> f = extract_features(m, bench_features(), &roles);
    if (!p || !f) std::exit(1);
    const double rate = m.fps();
    const double r3 = std::pow(rate, 3.0) / f->body.height;
    const int up = f->body.up == axis::x ? 0 : f->body.up == axis::z ? 2 : 1;
    const std::size_t toe[2] = {static_cast<std::size_t>(roles[role::left_toe]),
                                static_cast<std::size_t>(roles[role::right_toe])};
    const foot_signals* contact[2] = {&f->left_foot, &f->right_foot};
    const role toe_role[2] = {role::left_toe, role::right_toe};
    const std::vector<double> toe_speed[2] = {floor_speeds(*p, toe[0], up, rate, f->body.leg_length),
                                              floor_speeds(*p, toe[1], up, rate, f->body.leg_length)};
    for (double t : joins_s) {
      const auto j = static_cast<std::int64_t>(std::llround(t / m.frame_time_s));
      for (int k = -span; k <= span; ++k) {
        const std::int64_t fr = j + k;
        if (fr < 2 || fr + 2 >= static_cast<std::int64_t>(p->num_frames)) continue;
        const auto i = static_cast<std::size_t>(fr);
        const auto slot = static_cast<std::size_t>(k + span);
        double sum = 0.0;
        std::size_t np = 0;
        for (std::size_t q = 0; q < m.skeleton.num_points(); ++q) {
          if (m.skeleton.end_site[q]) continue;
          const Eigen::Vector3d d = p->position(i + 2, q) - 2.0 * p->position(i + 1, q) +
                                    2.0 * p->position(i - 1, q) - p->position(i - 2, q);
          sum += 0.5 * d.norm() * r3;
          ++np;
        }
        jerk[slot] += sum / static_cast<double>(np);
        n_jerk[slot] += 1;
        // EDGE's foot term: the product of the two feet's horizontal speeds (each the slower of
        // its ankle and toe), leg^2/s^2.
        double product = 1.0;
        for (int side = 0; side < 2; ++side) {
          double slowest = 1e300;
          for (role r : {side == 0 ? role::left_ankle : role::right_ankle, toe_role[side]}) {
            const auto q = static_cast<std::size_t>(roles[r]);
            Eigen::Vector3d v = (p->position(i + 1, q) - p->position(i, q)) * rate;
            v[up] = 0.0;
            slowest = std::min(slowest, v.norm() / f->body.leg_length);
          }
          product *= slowest;
        }
        feet[slot] += product;
        for (int side = 0; side < 2; ++side) {
          if (!contact[side]->contact[i]) continue;
          slide[slot] += toe_speed[side][i];
          n_slide[slot] += 1;
        }
      }
    }
  }
  double mean_jerk(int k) const {
    const auto s = static_cast<std::size_t>(k + span);
    return jerk[s] / std::max(1, n_jerk[s]);
  }
  double mean_feet(int k) const {
    const auto s = static_cast<std::size_t>(k + span);
    return feet[s] / std::max(1, n_jerk[s]);
  }
  double mean_slide(int k) const {
    const auto s = static_cast<std::size_t>(k + span);
    return slide[s] / std::max(1, n_slide[s]);
  }
};

// The profiles of the quality run's dances (library LIB_SEED0..+5, 4 songs, 3 compose seeds).
int profile(std::uint64_t lib_seed, std::uint64_t compose_seed, double blend) {
  const std::vector<compose_take> takes = bench_library(lib_seed);
  constexpr int k_span = 48;
  join_profile src(k_span), comp(k_span);
  for (const compose_take& t : takes) src.add(t.dance, own_unit_starts(t));
  for (double bpm : {104.0, 116.0, 124.0, 132.0}) {
    for (std::uint64_t s = compose_seed; s < compose_seed + 3; ++s) {
      const compose_options o = song_options(bpm, s, blend);
      result<std::vector<composed_dance>> c = compose_dances(takes, o);
      if (!c) return 1;
      comp.add(c->front().dance, c->front().join_times_s);
    }
  }
  std::printf(
      "| frame from join | sources: jerk at their unit starts | toe slide | planted toes | compose: jerk at "
      "its joins "
      "| toe slide | planted toes | both feet's speed product |\n|---|---|---|---|---|---|---|---|\n");
  for (int k = -k_span; k <= k_span; ++k) {
    const auto i = static_cast<std::size_t>(k + k_span);
    std::printf("| %d | %.1f | %.4f | %d | %.1f | %.4f | %d | %.2e |\n", k, src.mean_jerk(k),
                src.mean_slide(k), src.n_slide[i], comp.mean_jerk(k), comp.mean_slide(k), comp.n_slide[i],
                comp.mean_feet(k));
  }
  return 0;
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int speed(std::vector<std::size_t> sizes) {
  if (sizes.empty()) sizes = {250, 500, 1000, 2000};
  std::printf("| units | takes | compose 3 min (360 counts), s |\n|---|---|---|\n");
  for (std::size_t want : sizes) {
    std::vector<compose_take> takes;
    std::size_t units = 0;
    for (std::uint64_t seed = 1; units < want; ++seed) {
      takes.push_back(testing::synthetic_compose_take(seed, 100.0 + static_cast<double>(seed % 8) * 5.0, 8));
      units += takes.back().segments.size();
    }
    // Trim the last take's segments to hit the size exactly.
    takes.back().segments.resize(takes.back().segments.size() - (units - want));
    compose_options o;
    o.bpm = 120.0;
    o.counts = 360;
    o.start_s = 1.0;
    std::vector<double> times;
    for (int r = 0; r < 3; ++r) {
      const double t0 = now_s();
      result<std::vector<composed_dance>> c = compose_dances(takes, o);
      times.push_back(now_s() - t0);
      if (!c) {
        std::fprintf(stderr, "compose: %s\n", c.error().describe().c_str());
        return 1;
      }
    }
    std::sort(times.begin(), times.end());
    std::printf("| %zu | %zu | %.2f |\n", want, takes.size(), times[1]);
    std::fflush(stdout);
  }
  return 0;
}

// The kinematic beats of a dance file and where they fall against a grid of `bpm` from `start_s`:
// per tenth of a beat, how many; their mean signed phase (beats, nearest count); the Beat Align
// Score. With `joins_file`, the same split into beats near (within half a beat of) a join and
// the others.
int phase(const char* path, double bpm, double start_s, const char* joins_file) {
  result<motion> m = read_motion(path);
  if (!m) {
    std::fprintf(stderr, "%s: %s\n", path, m.error().describe().c_str());
    return 1;
  }
  const double beat = 60.0 / bpm;
  std::vector<double> grid;
  for (double t = start_s; t < m->duration_s(); t += beat) grid.push_back(t);
  std::vector<double> joins;
  if (joins_file) {
    if (FILE* f = std::fopen(joins_file, "r")) {
      double t = 0;
      while (std::fscanf(f, "%lf", &t) == 1) joins.push_back(t);
      std::fclose(f);
    }
  }
  const dance_quality q = score_or_die(*m, grid, {});
  if (std::getenv("PRINT_BEATS")) {
    for (double k : q.kinematic_beats_s) std::printf("%.3f(%+.2f) ", k, (k - start_s) / beat);
    std::printf("\n");
  }
  int hist[2][10] = {};
  double sum[2] = {0, 0}, ba[2] = {0, 0};
  int n[2] = {0, 0};
  for (double k : q.kinematic_beats_s) {
    if (k < start_s - 0.25 * beat) continue;
    const double x = (k - start_s) / beat;
    const double d = x - std::round(x);
    bool near = false;
    for (double j : joins) near = near || std::fabs(k - j) < 0.5 * beat;
    const int g = near ? 1 : 0;
    hist[g][static_cast<int>(std::floor((d + 0.5) * 10.0)) % 10] += 1;
    sum[g] += d;
    ba[g] += std::exp(-(d * beat) * (d * beat) / (2 * 0.05 * 0.05));
    ++n[g];
  }
  for (int g = 0; g < 2; ++g) {
    if (n[g] == 0) continue;
    std::printf("%s: %d beats, mean phase %+.3f beat, beat align %.3f, per tenth from -0.5:",
                g ? "near joins" : "away", n[g], sum[g] / n[g], ba[g] / n[g]);
    for (int i = 0; i < 10; ++i) std::printf(" %d", hist[g][i]);
    std::printf("\n");
  }
  std::printf("beat align (all kinematic beats) %.3f\n", q.beat_align_score);
  {
    const body_roles roles = find_body_roles(m->skeleton);
    result<feature_set> f = extract_features(*m, bench_features(), &roles);
    if (!f) return 1;
    int lh[2][10] = {};
    int nl[2] = {0, 0};
    double lsum[2] = {0, 0};
    for (const foot_signals* fs : {&f->left_foot, &f->right_foot})
      for (std::size_t l : fs->landings) {
        const double t = static_cast<double>(l) * m->frame_time_s;
        if (t < start_s - 0.25 * beat) continue;
        const double x = (t - start_s) / beat, d = x - std::round(x);
        bool near = false;
        for (double j : joins) near = near || std::fabs(t - j) < 0.5 * beat;
        const int g = near ? 1 : 0;
        lh[g][static_cast<int>(std::floor((d + 0.5) * 10.0)) % 10] += 1;
        lsum[g] += d;
        ++nl[g];
      }
    // EDGE's PFC terms (dance_quality.cpp's) split by frames within half a beat of a join.
    {
      result<poses> p =
          forward_kinematics(*m, fk_options{f->first_frame, static_cast<std::size_t>(-1), false});
      if (!p) return 1;
      const double rate = m->fps(), leg = f->body.leg_length;
      const int up = f->body.up == axis::z ? 2 : f->body.up == axis::x ? 0 : 1;
      const auto hips = static_cast<std::size_t>(roles[role::hips]);
      const std::size_t fp[2][2] = {{static_cast<std::size_t>(roles[role::left_ankle]),
                                     static_cast<std::size_t>(roles[role::left_toe])},
                                    {static_cast<std::size_t>(roles[role::right_ankle]),
                                     static_cast<std::size_t>(roles[role::right_toe])}};
      const std::size_t nf = p->num_frames;
      std::vector<double> ra(nf, 0.0), ft(nf, 0.0);
      double mx = 0.0;
      for (std::size_t i = 1; i + 1 < nf; ++i) {
        Eigen::Vector3d a =
            (p->position(i + 1, hips) - 2.0 * p->position(i, hips) + p->position(i - 1, hips)) * rate * rate;
        a[up] = std::max(a[up], 0.0);
        ra[i] = a.norm();
        mx = std::max(mx, ra[i]);
        double prod = 1.0;
        for (const auto& foot : fp) {
          double lo = 1e300;
          for (std::size_t j : foot) {
            Eigen::Vector3d v = (p->position(i + 1, j) - p->position(i, j)) * rate / leg;
            v[up] = 0.0;
            lo = std::min(lo, v.norm());
          }
          prod *= lo;
        }
        ft[i] = prod;
      }
      double sum_g[2] = {0, 0};
      int n_g[2] = {0, 0};
      for (std::size_t i = 1; i + 1 < nf; ++i) {
        const double t = static_cast<double>(i + f->first_frame) * m->frame_time_s;
        bool near = false;
        for (double j : joins) near = near || std::fabs(t - j) < 0.5 * beat;
        sum_g[near ? 1 : 0] += ra[i] / mx * ft[i];
        n_g[near ? 1 : 0] += 1;
      }
      std::printf("PFC %.4f: away %.4f over %d frames, near joins %.4f over %d; max root acceleration %.0f\n",
                  (sum_g[0] + sum_g[1]) / static_cast<double>(nf - 2), sum_g[0] / std::max(1, n_g[0]), n_g[0],
                  sum_g[1] / std::max(1, n_g[1]), n_g[1], mx);
    }
    for (int g = 0; g < 2; ++g) {
      std::printf("toe landings %s: %d, mean phase %+.3f, per tenth from -0.5:", g ? "near joins" : "away",
                  nl[g], nl[g] ? lsum[g] / nl[g] : 0.0);
      for (int i = 0; i < 10; ++i) std::printf(" %d", lh[g][i]);
      std::printf("\n");
    }
  }
  return 0;
}

// Percentiles of the planted toes' horizontal speed (leg/s) in a motion file.
int toe_speeds(const char* path) {
  result<motion> m = read_motion(path);
  if (!m) return 1;
  const frame_slide fs(*m);
  std::vector<double> v;
  for (std::size_t i = 0; i < fs.speed.size(); ++i)
    if (fs.planted[i] == 1) v.push_back(fs.speed[i]);
  if (v.empty()) {
    std::printf("no frame with one toe planted\n");
    return 1;
  }
  std::sort(v.begin(), v.end());
  for (double q : {0.1, 0.25, 0.5, 0.75, 0.9, 0.95})
    std::printf("p%.0f %.4f ", q * 100, v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))]);
  std::printf("(%zu frames with one toe planted)\n", v.size());
  return 0;
}

// The toe landings of a motion file (the contact rules'), one frame per line, both feet.
int landings(const char* path) {
  result<motion> m = read_motion(path);
  if (!m) return 1;
  const body_roles roles = find_body_roles(m->skeleton);
  result<feature_set> f = extract_features(*m, bench_features(), &roles);
  if (!f) return 1;
  for (const foot_signals* fs : {&f->left_foot, &f->right_foot})
    for (std::size_t l : fs->landings) std::printf("%zu\n", l);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "quality" && argc >= 4)
    return quality(std::strtoull(argv[2], nullptr, 10), std::strtoull(argv[3], nullptr, 10),
                   argc > 4 ? std::strtod(argv[4], nullptr) : compose_options{}.blend_beats,
                   argc > 5 ? std::strtod(argv[5], nullptr) : -1.0);
  if (mode == "profile" && argc >= 4)
    return profile(std::strtoull(argv[2], nullptr, 10), std::strtoull(argv[3], nullptr, 10),
                   argc > 4 ? std::strtod(argv[4], nullptr) : compose_options{}.blend_beats);
  if (mode == "phase" && argc >= 5)
    return phase(argv[2], std::strtod(argv[3], nullptr), std::strtod(argv[4], nullptr),
                 argc > 5 ? argv[5] : nullptr);
  if (mode == "toespeeds" && argc >= 3) return toe_speeds(argv[2]);
  if (mode == "landings" && argc >= 3) return landings(argv[2]);
  if (mode == "slides" && argc >= 3) {
    result<motion> m = read_motion(argv[2]);
    if (!m) return 1;
    std::printf("toe slide by frames from the contact's nearer end (0..5+):");
    print_slide_split(*m);
    return 0;
  }
  if (mode == "score" && argc >= 5) {
    // One line: Beat Align, PFC, toe slide, seam ratio against a grid of BPM from START s
    // (JOINS_FILE: one join time per line), the score's contacts as SCORE_TAKEOFF_ON_LIFT says.
    result<motion> m = read_motion(argv[2]);
    if (!m) return 1;
    const double bpm = std::strtod(argv[3], nullptr), start_s = std::strtod(argv[4], nullptr);
    std::vector<double> grid, joins;
    for (double t = start_s; t <= m->duration_s(); t += 60.0 / bpm) grid.push_back(t);
    if (argc > 5) {
      if (FILE* f = std::fopen(argv[5], "r")) {
        double t = 0;
        while (std::fscanf(f, "%lf", &t) == 1) joins.push_back(t);
        std::fclose(f);
      }
    }
    const dance_quality q = score_or_die(*m, grid, joins);
    std::printf("beat_align %.3f pfc %.4f toe_slide %.4f seam %.2f\n", q.beat_align_score, q.physical_foot_contact,
                q.toe_slide_leg_per_s, q.seam_jerk_ratio);
    return 0;
  }
  if (mode == "toeslide" && argc >= 3) {
    // The toe slide's sum (leg/s summed over planted frames) and planted frames over frames
    // [FROM, TO) of a file (default all): the score's kernel and contacts, so slides over a
    // dance's units as danced in their takes can be summed from a plan's source_frames.
    result<motion> m = read_motion(argv[2]);
    if (!m) return 1;
    const body_roles roles = find_body_roles(m->skeleton);
    result<feature_set> f = extract_features(*m, bench_features(), &roles);
    result<poses> p = forward_kinematics(*m, fk_options{0, static_cast<std::size_t>(-1), false});
    if (!f || !p) return 1;
    const std::size_t from = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 0;
    const std::size_t to = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : m->num_frames;
    const int up = f->body.up == axis::z ? 2 : f->body.up == axis::x ? 0 : 1;
    double sum = 0.0;
    std::size_t planted = 0;
    for (int side = 0; side < 2; ++side) {
      const foot_signals& fs = side ? f->right_foot : f->left_foot;
      const auto toe = static_cast<std::size_t>(roles[side ? role::right_toe : role::left_toe]);
      const std::vector<double> speed = floor_speeds(*p, toe, up, m->fps(), f->body.leg_length);
      for (std::size_t i = std::max<std::size_t>({from, f->first_frame + 1, 1});
           i + 1 < std::min(to + 1, m->num_frames); ++i) {
        if (i >= to || !fs.contact[i]) continue;
        sum += speed[i];
        ++planted;
      }
    }
    std::printf("%.6f %zu\n", sum, planted);
    return 0;
  }
  if (mode == "speed") {
    std::vector<std::size_t> sizes;
    for (int i = 2; i < argc; ++i) sizes.push_back(std::strtoull(argv[i], nullptr, 10));
    return speed(sizes);
  }
  std::fprintf(stderr,
               "usage: compose_bench quality LIB_SEED0 COMPOSE_SEED0 [BLEND_BEATS [VELOCITY_WEIGHT_S2]] | "
               "compose_bench profile LIB_SEED0 COMPOSE_SEED0 [BLEND_BEATS] | compose_bench phase FILE BPM "
               "START [JOINS] | "
               "compose_bench speed [UNITS...]\n");
  return 2;
}
