// Composing a new dance from cut units, on a target's counts (docs/compose.md).
//
// The units are segments of captured takes on their own count grids (segment/segmentation.h).
// Graph-based synthesis from captured units, as in Kovar et al. 2002 (motion graphs), Kim et al.
// 2003 (rhythmic motion synthesis on motion beats), Shiratori et al. 2006 (dancing to music) and
// ChoreoMaster (Chen et al. 2021), on dancecut's units and counts:
//
//   1. Every 8-count phrase of the target is tiled by units whose lengths in counts add up to 8;
//      every unit's left-right mirror image (compose/mirror.h) is a candidate too (`mirror`).
//   2. A beam search over counts picks the units: the cost of each join is the distance between
//      the pose and velocity at the end of one unit and at the start of the next (joint positions
//      in the root's heading frame, body heights; velocities after retiming to the target tempo,
//      weighed by `velocity_weight`, 0 by default),
//      plus a variety cost (the same unit twice in a row is never allowed; each reuse within the
//      dance costs `variety`; with `variety_both_sides` a unit and its mirror image are one unit). A seeded jitter of the costs makes `seed` choose among near-equal
//      dances, repeatably. Where the song repeats a phrase (`repeat_of`, from
//      compose/song_phrases.h) the phrase repeats the earlier phrase's units.
//   3. Each unit is retimed count by count: the source time of a target time is the same fraction
//      of the same count interval, so the unit's accents land on the target's counts; frames are
//      resampled with quaternion slerp of every local rotation (never Euler interpolation) and
//      linear root positions.
//   4. Joins: the unit is turned about the up axis and moved on the floor so it starts facing
//      where the previous unit ended and with its planted foot (or its hips, when no foot is
//      planted at both sides of the join) where the previous one left it. Around the join, the
//      frames from half a transition before to half after are replaced by minimum-jerk quintics
//      (Flash and Hogan 1985) of every local rotation and root channel that meet the outgoing
//      unit's and the incoming unit's value, velocity and acceleration at the ends (C2), passing
//      on the count through the units' own state there where that is smooth enough (their
//      accent). Each join takes the shortest transition from `blend_beats` to `blend_max_beats`
//      whose jerk is at most `seam_jerk_target` times the units' own around it. A toe planted
//      across the transition is held on the floor by two-bone IK of its leg (Holden 2017) until
//      its unit lifts it (or slides it: `foot_hold_max_speed`), then handed back over
//      `foot_release_beats`; a toe landing at the transition's end is held where the dance's
//      contact rules see it land (`hold_contact_edges`); elsewhere the feet are the units' own,
//      their travel eased into and out of every contact over `contact_ease_beats`.
// Units from takes whose skeleton differs from the first take's are left out (retargeting is not
// done), and the plan says so.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// A take the composer may draw units from: its motion, count grid and segments.
struct compose_take {
  std::string name;                    // for the plan (a path)
  motion dance;
  count_grid grid;
  std::vector<segment_span> segments;  // units; those longer than a phrase are not used
  std::vector<std::int64_t>
      library_ids;  // per segment, its id in a unit library (compose --db); may be empty
};

struct compose_options {
  double bpm = 120.0;          // target tempo, 30..300 BPM
  std::size_t counts = 32;     // target length in counts, a multiple of 8 (1..100000 phrases)
  double start_s = 1.0;        // time of count 0 in the output, seconds (0..60); a lead-in before it (lead_in_beats)
  double fps = 0.0;            // output frame rate; 0 = the first take's (1..480)
  std::uint64_t seed = 1;      // the same seed gives the same dance
  double variety = 0.5;        // cost added per earlier use of the same unit in the dance (join-cost units, >= 0)
  // Off by default: a unit and its mirror image are one unit to the variety cost (one id, as
  // excluding a segment excludes both). On, the Perfume dances stop looping one figure on both
  // sides, but their count 0 / tempo read back fails more often (docs/compose.md, "Both sides
  // are one unit").
  bool variety_both_sides = false;
  // Cost of a join into the unit that followed in the same take (join-cost units, >= 0): such a
  // join costs nothing otherwise, and on real takes the cheapest dance replays a take. 0.05 (12
  // times the median join of the synthetic library; 0.02-0.5 all remove every continuation there,
  // docs/compose.md); 0 lets a dance replay its sources.
  double continuation_cost = 0.05;
  // Cost per count of a unit's own motion off its counts, in median joins of the library (the
  // median of its join-cost matrix): a placed unit costs rhythm_weight x median join x its counts
  // x (1 - the Beat Align Score of its motion beats on its own counts, the scorer's kernel) (>= 0;
  // 0: the search ignores rhythm). 0.01, the default: a fifth of the seeded jitter (`jitter`, per
  // join) per count, so it decides among dances the joins find near-equal (docs/compose.md, "A
  // rhythm term": on the tuning libraries 1, 21, 51 Beat Align 0.18-0.22 -> 0.36-0.41 and seams
  // lower, the Perfume dances' within 0.015; 0.5 raises Beat Align everywhere measured but lifts
  // the Bandai take's seams over 1.2).
  double rhythm_weight = 0.01;
  // Two units of one length dance one movement, and are never placed one after the other, when
  // their body-frame poses at their counts differ by at most this, RMS over the points and all
  // their counts, in body heights (0..1; 0, the default: every unit its own; pairwise, not
  // chained). On a library of performers dancing one choreography the same counts by another
  // dancer are otherwise free to follow each other: the Perfume trio's same counts differ by
  // 0.045-0.10 (quartiles), other counts by at least 0.09 in 99 pairs of 100. Off by default: it
  // lowers the synthetic libraries' Beat Align (mean over 12 libraries 0.223 -> 0.175 at 0.08),
  // whose dancer's figures differ mostly in the arms (docs/compose.md, "One movement, many units").
  double same_movement_height = 0.0;
  // A take's closing pose: its latest hold (the body's points within closing_hold_height body
  // heights of their place, their mean distance relative to the root, for the dance start's 1 s)
  // that reaches into the last closing_hold_search_share (0..1) of its frames and lasts
  // closing_hold_s seconds (0 = off; else at least 1 s). Units ending more than half a beat
  // into it are left out: the dancer is done (a closing pose, a walk off the stage), and such
  // units join each other at no cost, so the search strings them together. A shorter hold the
  // dance goes on after is a freeze of the choreography. 2.5 s: the Perfume trio's closing holds
  // last 2.97-3.5 s (from 62.2-62.7 s of 70.5, a walk-off after); the synthetic dancer's freezes
  // in compose_bench's libraries are shorter (none is left out there; one wide take of 24 tried
  // has a longer one in its last quarter and loses 4 units). 0.03: the dance start's still displacement (rhythm.h)
  // (docs/compose.md, "The dance's start and end").
  double closing_hold_s = 2.5;
  double closing_hold_height = 0.03;
  double closing_hold_search_share = 0.25;
  // Before count 0 the dance plays up to this many beats (0..8) of its first unit's own lead into
  // its first count (from its source, at its first count interval's rate), from the earliest
  // frame in that span, at least a quarter beat before the count, where both its toes are
  // planted; its pose there is held before. Dancers move into count 0 (the Perfume dancers leave
  // their still lead-in 0.5-0.6 beat before it), they do not start still on it: a dance that
  // does has its count 0 read a beat late when its beats are tracked a little early; one that
  // moves a whole beat before has it read a beat early (docs/compose.md, "The dance's start and
  // end").
  double lead_in_beats = 0.5;
  double jitter = 0.05;        // seeded random share added to each join cost, 0..1 (0 = pure minimum cost)
  std::size_t beam = 64;       // states kept per count position, 1..100000
  // The shortest join transition, beats (0..2), centred on the join (docs/compose.md: on the
  // tuning library, transitions of 0.5 beat alone left seam ratios up to 1.67; 0.5 to 0.875
  // beat by jerk, 0.84 on average and 1.01 at most, toe slide 0.00035 leg/s against the
  // sources' 0.00041; 1 beat alone slid the toes 0.00093 leg/s).
  double blend_beats = 0.5;
  // The longest transition, beats (0..2; below blend_beats every transition is blend_beats): a
  // join's transition is the shortest of blend_beats, blend_beats + 1/8, ... up to this whose
  // mean joint jerk is at most seam_jerk_target times the units' own (see there), first
  // through the units' own state on the count, then halfway to it, then not (docs/compose.md).
  double blend_max_beats = 0.875;
  // The longest transition through the units' own state on the count (beats, 0..2; 0: the same
  // as blend_max_beats). Longer keeps the dancers' accents on the counts of real takes at the
  // cost of rougher joins on the synthetic library (docs/compose.md: 1.5 beats gave Beat Align
  // 0.340 / 0.398 on the Perfume takes against 0.294 / 0.369, and seam ratio 1.11 against 0.84
  // on the tuning library); not the default, which was chosen on the tuning library.
  double accent_blend_max_beats = 0.0;
  // Motion beats (beats of the unit's own count grid, 0..0.5; 0: the grid alone): retiming maps
  // each count of a unit onto the target's count not at its grid time but at the unit's own
  // kinematic beat (a local minimum of its mean joint speed, quality/dance_quality.h) nearest
  // that count when one lies within this much of it, so the unit's accents land on the target's
  // beats even where the dancer hit them early or late (Kim, Park and Shin 2003: motion beats
  // time-warped onto the music's beats). 3/8 beat (session 9, docs/compose.md "Motion beats up to
  // 3/8 beat"): Beat Align on the tuning libraries 0.188 / 0.201 / 0.129 -> 0.223 / 0.223 / 0.181
  // against 1/4 beat, on the Perfume takes 0.352 / 0.372 -> 0.380 / 0.405 at 110 / 124 BPM (the
  // sources' mean 0.377) with every dance's seam ratio within 1.2; 1/2 beat lowered both.
  double motion_beat_shift_beats = 0.375;
  // A motion beat is not used when it makes a count interval more than this share longer than
  // the grid's (0..1): slowed down, a toe lifts and lands slower than the dancer's and the
  // contact rules (features/foot_contact.h) hold it planted while it moves (docs/compose.md:
  // without the bound one dance of the test library slid 2.8 times as much). The interval into a
  // moved count is checked; one out of a moved count into a count left on its grid is not (it
  // may be up to motion_beat_shift_beats longer).
  double motion_beat_max_slowdown = 0.1;
  // A count interval retimed slower than its unit's: the frames where a toe is off the floor take
  // this share of the slow-down of the frames with both toes planted (0..1; 1: every frame
  // alike). Below 1 the steps keep more of the dancer's speed and the toes slide less by the
  // contact rules (docs/compose.md: at 0.3 held-out toe slide 0.00051 against 0.00056 leg/s, but
  // on the Perfume takes two more dances' count 0 read 0.27 beat off); not the default.
  double swing_slowdown_share = 1.0;
  // Where the dance's own contact rules find a toe planted that its unit had in the air (a lift
  // or landing retimed slower), hold the toe there (the foot lock) (docs/compose.md, "Feet").
  bool hold_contact_edges = true;
  // The contact rules compose reads the takes' and the dance's toes with take a planted toe off
  // once it rises over the lift height (quality_options::takeoff_on_lift: the rules the toe slide
  // is scored by; docs/compose.md, "Take-off on lift": with the score's new rules, 80 BPM on the
  // tuning libraries 1 / 21 / 51 0.00047 / 0.00092 / 0.00067 -> 0.00014 / 0.00034 / 0.00046 leg/s,
  // the sources' 0.00042 / 0.00056 / 0.00067). false: the segmentation's rules.
  bool takeoff_on_lift = true;
  // Beats (0..2; 0 off) over which a toe's travel eases into and out of every contact the
  // dance's own contact rules see, after the foot locks: drawn onto its place over up to this
  // long in the air before a landing, leaving from it over up to this long after a lift (its
  // horizontal speed 0 at the contact's edge). The toe slide of composed dances was in the
  // contacts' first and last frames, whose speed carries the travel in the air next to them
  // (docs/compose.md, "Contact edges eased, ...": alone, toe slide on the tuning libraries 1 / 21
  // / 51 0.00018 / 0.00048 / 0.00062 -> 0.00006 / 0.00009 / 0.00024 leg/s, Beat Align and seams
  // unchanged; 0.125-0.5 beat alike; 0.25 as foot_release_beats).
  double contact_ease_beats = 0.25;
  // A unit played faster than its take slides its planted toes faster too (its dancer's slides,
  // pivots and capture jitter): where a toe is planted in its unit and no lock holds it, it slides
  // at most at its take's speed, its step on the floor divided by the retiming's speed-up, the
  // leg reaching it (docs/compose.md, "Contact edges eased, ...": Perfume at 140 BPM from 130,
  // toe slide 0.304 -> 0.284 leg/s). No threshold; false gives the units' own slides, sped up.
  bool keep_slide_speed = true;
  // Jerk of a transition, its toes held as the foot lock will hold them, over the units' own: the
  // lower of their jerk within a beat of it and their mean over the dance, which the seam ratio
  // compares the joins with (ratio, 0.001..1000): 1, a join as smooth as the units it joins
  // (docs/compose.md, "Seams on real takes").
  double seam_jerk_target = 1.0;
  // A toe held through a transition is handed back to its unit over this many beats (0..2): a
  // sixteenth note (on the tuning library 0.125 to 1 beat gave the same toe slide; its feet are
  // solved on the floor, so the hand-back has little to move).
  double foot_release_beats = 0.25;
  // A toe held through a transition stays held after it while its unit keeps it planted and its
  // own toe (in its take) moves slower than this on the floor (leg lengths per second, >= 0; 0:
  // handed back right after the transition), so the hand-back happens in the air when the unit
  // lifts the toe, and on the floor only where the dancer's own toe slides or pivots. 0.1: above
  // the Perfume takes' planted toes' median speed (0.060-0.073 leg/s: the capture's jitter), below
  // their upper quartile (0.13-0.21); the synthetic dancer's planted toes do not move (docs/compose.md,
  // "Feet through the transitions").
  double foot_hold_max_speed = 0.1;
  double velocity_weight = 0.0;      // weight of the velocity term of the join cost (s^2: velocities are body
                                     // heights per second, poses body heights). 0: the transition matches
                                     // velocities, and any weight > 0 let the velocity term (median 1.4
                                     // (height/s)^2 against 0.004 height^2 for poses) choose worse seams
                                     // (docs/compose.md: seam ratio 0.84 at 0, 1.17-1.21 at 0.0002-1)
  std::vector<std::size_t> exclude;  // unit ids (compose_unit_id) never used
  std::size_t alternatives = 1;      // how many different dances to return, best first (1..100)
  // Per 8-count phrase: -1, or an earlier phrase whose unit sequence this one repeats (where the
  // song repeats a phrase: compose/song_phrases.h); empty = no repeats. Repeats cost no variety.
  std::vector<int> repeat_of;
  double repeat_min_correlation =
      0.0;             // the song_phrases threshold that found repeat_of, for the plan (0: given)
  bool mirror = true;  // also offer every unit's left-right mirror image (compose/mirror.h) as a unit

  // Fails (error_code::value) naming the field when a value is out of its range.
  status validate() const;
};

// One placed unit.
struct compose_slot {
  std::size_t take = 0;            // index into the takes
  std::size_t segment = 0;         // index into that take's segments
  std::size_t unit_id = 0;         // compose_unit_id(take, segment)
  std::size_t target_first_count = 0;
  std::size_t num_counts = 0;
  std::size_t source_first_count = 0;
  std::int64_t source_first_frame = 0, source_end_frame = 0;
  std::int64_t target_first_frame = 0, target_end_frame = 0;
  double join_cost = 0.0;          // of the join into this unit (0 for the first)
  bool mirrored = false;           // the unit's left-right mirror image is danced
  int repeats_phrase = -1;         // the phrase whose units this phrase repeats (options.repeat_of), or -1
  std::string foot_lock;           // "left", "right", "both" or "": the foot planted on both sides of the
                                   // join, on which the unit is placed
};

struct composed_dance {
  motion dance;                        // on the first take's skeleton
  std::vector<compose_slot> slots;     // in order
  std::vector<double> count_times_s;   // the target's counts, count 0..counts
  std::vector<double> join_times_s;    // the start time of every unit after the first
  double total_cost = 0.0;             // join costs + variety costs
  std::vector<std::string> notes;      // what was left out and why
  compose_options options;
};

// Unit ids: take index and segment index packed (take << 20 | segment). A unit and its mirror
// image share the id (the slot's `mirrored` tells them apart; excluding an id excludes both).
std::size_t compose_unit_id(std::size_t take, std::size_t segment);

// Composes `options.alternatives` dances (best first, each with a different unit sequence). Fails
// with error_code::value for bad options, error_code::missing when the takes hold no usable unit
// (none of at most 8 counts on the first take's skeleton, or all excluded) or no tiling of a phrase
// exists with the units' lengths.
result<std::vector<composed_dance>> compose_dances(std::span<const compose_take> takes, const compose_options& options);

// The naive baseline: random units of lengths that tile each phrase (seeded), hard cuts (no
// alignment, no blend), no retiming (each unit plays at its own tempo, cut or padded to the target
// count interval length), for side-by-side scoring.
result<composed_dance> compose_naive(std::span<const compose_take> takes, const compose_options& options);

// The plan as JSON (docs/formats/compose-plan.md): every slot, the totals, every parameter.
std::string composed_plan_json(const composed_dance& d, std::span<const compose_take> takes, int indent = 2);

}  // namespace dancecut
