// Choreography segmentation on the music's counts: the method of Okada et al. 2015, the baselines
// it was compared with, and dancecut's own method. This is the API the CLI, plots, the viewer and
// the clip exporter build on:
//
//   auto features = extract_features(motion);                       // features/feature_set.h
//   auto grid = count_grid::from_tempo(130, 2.8, motion.frame_time_s, motion.num_frames);
//   auto result = segment(*features, *grid, segment_options{});     // method::dancecut
//   for (const boundary& b : result->boundaries) ... b.count, b.frame, b.time_s, b.cues, b.score
//   for (const segment_span& s : result->segments) ... s.start_count, s.end_count
//
// Methods (docs/segmentation.md has the details and the evaluation):
//   tempo              rule 1: every phrase start (8th count).
//   symmetry           rules 1 + 2: plus arm symmetry switches within beta of a count.
//   landing            rule 1 plus every landing moved onto a count (after Masurelle et al. 2013).
//   okada2015          rules 1 + 2 + 3: symmetry candidates minus the counts of even-rhythm landings.
//   shiratori          Weight Effort minima moved to the nearest count (Shiratori et al. 2006).
//   shiratori+landing  the same minus the counts of even-rhythm landings.
//   dancecut           okada2015's cues plus arm and foot novelty scores per count (the movement of
//                      the count before vs the count after), the arm shape and foot pattern over
//                      2-count pose trajectories (features/pose_trajectory.h, after Foote 2000),
//                      optional body cues (segment/body_cues.h), adjacent boundaries resolved by
//                      score (the paper's own suggestion), rule 1 kept.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/body_cues.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/rules.h"

namespace dancecut {

enum class method { tempo, symmetry, landing, okada2015, shiratori, shiratori_landing, dancecut };

// "tempo", "symmetry", "landing", "okada2015", "shiratori", "shiratori+landing", "dancecut".
std::string_view method_name(method m);
// Parses a method name (also accepts "shiratori_landing"); empty if unknown.
std::optional<method> method_from_name(std::string_view name);
// Every method, in the order above.
std::span<const method> all_methods();

// Why a count is a boundary: a bit set.
enum cue : std::uint32_t {
  cue_tempo = 1u << 0,          // rule 1: a phrase start
  cue_symmetry = 1u << 1,       // rule 2: an arm symmetry switch near this count
  cue_landing = 1u << 2,        // a foot landing moved onto this count
  cue_effort = 1u << 3,         // a Weight Effort minimum nearest this count
  cue_novelty = 1u << 4,        // dancecut: the movement before and after this count differs
  cue_rhythm = 1u << 5,         // dancecut: the foot rhythm changes at this count
  cue_level = 1u << 6,          // dancecut: the hips' height changes (segment/body_cues.h)
  cue_turn = 1u << 7,           // dancecut: the facing direction changes
  cue_travel = 1u << 8,         // dancecut: the travel across the floor starts, stops or turns
  cue_isolation = 1u << 9,      // dancecut: a hip sway, chest twist or head tilt starts or stops
  cue_footwork = 1u << 10,      // dancecut: kicks, syncopation, half counts or the leading foot change
  cue_arm_shape = 1u << 11,     // dancecut: the arms' trajectory over the counts changes shape
  cue_foot_pattern = 1u << 12,  // dancecut: the feet's pattern over the counts changes
};
// Names of the cues set in `cues`, in bit order: "tempo", "symmetry", "landing", "effort",
// "novelty", "rhythm", "level", "turn", "travel", "isolation", "footwork", "arm_shape",
// "foot_pattern".
std::vector<std::string_view> cue_names(std::uint32_t cues);

// Every parameter of the segmentation, with its unit (docs/segmentation.md justifies the defaults).
struct segment_options {
  method which = method::dancecut;
  // Okada et al.'s beta: candidates within this many beats of a count move onto it.
  double beta_beats = 0.25;
  // Landings of the two feet closer than this are one event (a jump's two feet).
  double landing_merge_beats = 0.125;
  // Two landing intervals are equal ("even rhythm") when they differ by at most this: half of
  // the smallest rhythmic difference dancers make (an eighth note, half a beat).
  double even_tolerance_beats = 0.25;

  // dancecut method only.
  int novelty_window_counts = 1;        // counts compared on either side of a count
  double novelty_weight = 1.0;          // weight of the arm novelty (robust z-score) in the score
  // The foot novelty's weight: 0 (was 0.75) and the rhythm's 0 (was 0.5) since the landing pattern
  // (below) measures the feet's rhythm: they added extras, no feet hit, on the tuning suites
  // (docs/evaluation.md "The landing pattern: the defaults of 2026-12-24 evening").
  double foot_novelty_weight = 0.0;     // weight of the foot novelty (robust z-score) in the score
  double symmetry_weight = 1.0;         // weight of a surviving symmetry switch
  double rhythm_weight = 0.0;           // weight of a change of foot rhythm (rule 3's uneven landing)
  double effort_weight = 0.25;          // weight of a Weight Effort minimum at the count
  // Subtracted when the count is an even-rhythm landing: 0.5 (was 1), chosen with the landing pattern.
  double even_penalty = 0.5;
  // Subtracted on the 2nd, 4th, 6th and 8th count of a phrase, score units. 1.5 (was 0.75): chosen
  // on the Perfume trio's counts 1-59 (take agreement 0.41 -> 0.59; 1.5-2.5 give the same),
  // reported on counts 60-119 (0.35 -> 0.46) and the held-out synthetic suites (equal or better);
  // docs/evaluation.md "Agreement across takes".
  double odd_count_penalty = 1.5;
  // A count becomes a boundary when its score reaches this, score units. 2 (was 1.5), with the
  // body and pose cues on: chosen on the synthetic tuning suites under the cap of 32 boundaries on
  // the Perfume takes' counts 1-111 (docs/evaluation.md "The defaults of 2026-12-18").
  double score_threshold = 2.0;
  int min_gap_counts = 2;               // boundaries closer than this keep the stronger one
  // Body cues (segment/body_cues.h, docs/segmentation.md 4): each cue's change from the counts
  // before a count to the counts after it, divided by its step; a change of one step scores
  // body_cue_weight (enough for a boundary alone), under body_dead_zone steps nothing. Steps are
  // about half the smallest change a dancer makes on purpose (docs/segmentation.md justifies each).
  int body_window_counts = 2;             // counts compared on either side (one 2-count figure)
  double level_step_leg = 0.1;            // hip height, leg lengths (a crouch lowers it 0.2)
  double turn_step_deg = 45.0;            // facing, degrees (half a quarter turn)
  double travel_step_body_per_count = 0.035;  // floor displacement, body heights per count
  double sway_step_leg = 0.05;            // hip sway peak-to-peak, leg lengths
  double twist_step_deg = 15.0;           // chest twist peak-to-peak, degrees
  double tilt_step_deg = 10.0;            // head tilt peak-to-peak, degrees
  double kick_step_leg = 0.25;            // highest toe in a count, leg lengths
  double foot_rhythm_step_leg_per_s = 3.0;  // toe speed's rhythm components (1/2, 1, 2 a count), leg lengths/s
  // Score of a level, turn, travel or isolation change of one step, score units (0 = off). 2.5
  // (was 0): on by default since the persistence and texture rules below hold them on the Perfume
  // takes; chosen with score_threshold (docs/evaluation.md "The defaults of 2026-12-18").
  double body_cue_weight = 2.5;
  double body_dead_zone = 0.5;            // change ratios under this score nothing
  // Score of the footwork kind (kicks, the foot rhythm's Fourier components) changing by one step:
  // 0 (off) by default: it adds nothing on the tuning suites (the same tables with and without)
  // and fires on the Perfume dancers' natural variation (docs/evaluation.md).
  double footwork_weight = 0.0;
  // How much of a body cue's change must be held (0..1): 0 takes the change of the window means;
  // 1 takes only how far every count after the count lies beyond every count before it (a state
  // held before and another held after; a drift or a wandering value across the count gives
  // less). 1: the synthetic changes are held (tune F1 up), the Perfume dancers' turns and sways
  // mostly drift (their boundaries 40-41 -> 33-35 on counts 1-111 at the old threshold).
  double body_persistence = 1.0;
  double body_cue_cap = 2.0;              // one cue scores at most this many times the weight
  // A cue the dance changes all the time is its texture, not a unit boundary: a kind whose median
  // change ratio over the dance's counts (of the window means, whatever the persistence) reaches
  // body_dead_zone has its ratios divided by this times that median (0: off). Synthetic medians
  // stay under 0.2 (never rescaled); the Perfume dancers' travel median is 2.1-2.6, isolation
  // 0.70-0.75. 6: chosen in the sweep (docs/evaluation.md) as the value that kept the Perfume
  // takes under the cap; with the final defaults 4 scores one more tuning hit and puts one take
  // on the cap.
  double body_texture_factor = 6.0;
  // ...but only when the kind's changes mostly drift: the median over the counts of its held
  // change ratio (body_persistence's, in steps) reaches this (0: off, any kind over the dead zone
  // is texture). The synthetic dancer's changes are held and sharp: where it changes one kind so
  // often that the mean-change median reaches the dead zone (10 kind-dances of 216 tuning seeds
  // with 1 degree of jitter, travel and isolation), its held median is 0.00-0.14, and the texture
  // rule cut those changes; the Perfume dancers' travel and isolation, the kinds their texture
  // rescales, hold 0.19-0.49. 0.15: tuning F1 sum 5.713 -> 5.759 (travel and isolation), the Perfume takes as
  // they were (0.17-0.18 score one tuning hit more, 0.20 puts a take over the cap;
  // docs/evaluation.md "The texture only where changes drift").
  double body_texture_held_min = 0.15;
  // Score of a leading-foot switch (the same foot lands twice in a row after alternating feet),
  // score units: 1.5 (was 2.5 like the other cues, tune wide noisy F1 0.954 -> 0.961), chosen with
  // the landing pattern, which finds most new leading feet on every count too.
  double lead_switch_weight = 1.5;
  // The longest interval between the same foot's two landings that is a leading-foot switch, counts:
  // 2.25 (was 1.25) takes a new lead on every other count too, but only under the rule of
  // lead_switch_short_counts (tune wide noisy 2 feet hits more; the Perfume takes keep under the
  // cap of 32 boundaries, one on it; docs/evaluation.md "Feet and held poses").
  double lead_switch_max_counts = 2.25;
  // Up to this interval (counts) any same-foot repeat after alternating feet is a switch (a step on
  // every count or on every "and"); over it, only a repeat whose interval equals the alternation's
  // before it within lead_switch_interval_tolerance_counts (counts: 0.5, the landing detector puts
  // landings up to 0.46 count late with 1 degree of jitter; docs/segmentation.md 4).
  double lead_switch_short_counts = 1.25;
  double lead_switch_interval_tolerance_counts = 0.5;
  // A count with a leading-foot switch takes no even_penalty (its landings keep their interval but
  // the feet no longer alternate).
  bool lead_switch_cancels_even = true;
  // Pose trajectories on the count phase (features/pose_trajectory.h; docs/segmentation.md 4):
  // the change of the arm shape and of the foot pattern from the counts before a count to the
  // counts after it, divided by a step (about half the smallest change of figure / of step
  // pattern on the tuning suites, and 2-4x the same measure inside a unit), scored like the body
  // cues (dead zone body_dead_zone, cap body_cue_cap) with their own weights.
  int pose_window_counts = 2;           // counts in one trajectory (one 2-count figure)
  int pose_samples_per_count = 8;       // samples on the count phase
  // Where a count's foot samples start, counts from the count (a step lifts up to 3/4 count
  // before it lands on the count; from the count itself the change showed up to 2 counts early).
  double foot_phase_offset_counts = -0.5;
  double arm_shape_step_leg = 0.4;      // wrists' RMS trajectory distance, leg lengths
  double foot_pattern_step_leg = 0.08;  // toe heights' RMS trajectory distance, leg lengths
  // The highest toe over 2 counts against the 2 counts before, leg lengths (a hold against
  // stepping): 0.08, between the tuning suites' hold changes (0.09-0.16, p10-p90) and the counts
  // inside a unit (p90 0.03). Scored with the foot pattern (the larger ratio).
  double foot_lift_step_leg = 0.08;
  // A wrist's path over 2 counts against the 2 counts before, leg lengths per count (a held pose
  // against a moving arm): 0.8, twice the largest inside a unit on the tuning suites (0.39).
  // Scored with the arm shape (the larger ratio).
  double arm_motion_step_leg_per_count = 0.8;
  // Score of a change of one step, score units: 2.5 (was 1.25), enough for a boundary alone, like
  // the body cues; chosen with score_threshold (docs/evaluation.md "The defaults of 2026-12-18").
  double arm_shape_weight = 2.5;
  double foot_pattern_weight = 1.5;  // 1.5 (was 2.5), chosen with the landing pattern
  // A dance whose arms (or feet) change shape on most counts: the step becomes this times the
  // pose_texture_percentile-th percentile of the dance's changes when that is larger (0: off).
  // The 25th percentile separates real from synthetic dance better than the median: the Perfume
  // dancers' arm changes are 0.50-0.52 leg lengths at p25 (0.65-0.68 at p50), the synthetic
  // dancer's at most 0.26 (0.63 at p50); so the Perfume arm step is about 2.3 leg lengths and a
  // synthetic one 0.4-1.2. 4.5 / 25 (were 2.25 / 50): chosen with score_threshold; 4.25 since
  // the landing pattern (fewer Perfume boundaries, 28-29, left room under the cap of 32; tuning
  // figure hits 198 -> 202 of 211; docs/evaluation.md "The landing pattern").
  double pose_texture_factor = 4.25;
  double pose_texture_percentile = 25.0;  // percent of the counts
  // The arm shape's texture applies only to a dance whose percentile above reaches this, leg
  // lengths (0: always, as until 2026-12-24 night). The Perfume dancers' arms change 0.50-0.52 at
  // p25; the synthetic wide dances' at most 0.31 (tuning suites, heavy noise), where the texture
  // step (up to 1.3) hid the closest new figures (0.35-0.44 leg lengths: a held pose against a
  // slow figure near it) and added no precision the floor step lacked. 0.35: every tuning wide
  // dance keeps the floor step, every Perfume take its texture (docs/evaluation.md "The closest
  // figures"). The foot pattern keeps the texture always.
  double arm_shape_texture_onset_leg = 0.35;
  // The same rule for the highest toe's change (foot_lift_step_leg), with its own percentile: the
  // Perfume dancers' toes change their highest lift on most counts (p75 0.13-0.15 leg lengths),
  // the synthetic dancer's only at a hold (p75 at most 0.02 with heavy noise). 6 x p75: the
  // synthetic step stays 0.08, the Perfume one 0.75-0.9 (3 x p75 put a second take on the cap).
  double foot_lift_texture_factor = 6.0;
  double foot_lift_texture_percentile = 75.0;  // percent of the counts
  // How the boundaries are picked among the counts over score_threshold: false takes the highest
  // score first and drops every count within min_gap_counts of a kept one; true takes the set,
  // every two at least min_gap_counts apart, with the largest sum of (score - score_threshold) (a
  // dynamic programme: an odd count between two changes no longer hides both).
  bool select_by_sum = false;
  // The wrists' path change takes the arms' texture percentile (pose_texture_percentile) with this
  // factor: 12 keeps the Perfume takes' boundaries as they were (their wrist paths change 0.17-0.20
  // leg lengths a count at p25; 4.5 and 8 put them over the cap).
  double arm_motion_texture_factor = 12.0;
  // The landing pattern (body_cues.h): each foot's landings over the 2 counts after a count
  // (from a quarter count before it) against the 2 counts before, matched within
  // landing_pattern_tolerance_counts; the landings left unmatched, divided by the step. Its
  // landings come from the landing detector run again with thresholds of its own (steadier under
  // jitter than the features' default, bench/segment/landing_check.sh, docs/features.md):
  //   a landing needs the toe under landing_pattern_speed_leg_per_s (1.0, the features' 0.5: the
  //   planted toe of the synthetic dancer moves at 0.37 leg lengths/s at the median with 1 degree
  //   of jitter, 0.57 with 1.5) and within landing_pattern_height_leg of the floor (0.045, the
  //   features' 0.15: a planted toe's height p99 is 0.048 with jitter, a toe 0.05-0.2 count before
  //   it lands p10 0.04); a take-off, acceleration over landing_pattern_takeoff_accel_leg_per_s2
  //   (4, the features' 8: the middle of the plateau 3-6 on the tuning suites); and a toe in the
  //   air that comes within landing_pattern_touchdown_height_leg of the floor has landed whatever
  //   its speed (0.02: the synthetic toe slides on for up to half a count after a jump lands;
  //   the median landing 0.013 / 0.005 beat early noisy / heavy, none missed noisy; 0.01 a
  //   landing 0.13 beat late at p95 heavy, 0.03 0.02-0.03 beat early at the median).
  double landing_pattern_weight = 2.5;             // score units of a change of one step (0: off)
  double landing_pattern_step_landings = 1.0;      // landings left unmatched
  double landing_pattern_tolerance_counts = 0.25;  // half the shortest landing interval (half counts)
  double landing_pattern_speed_leg_per_s = 1.0;
  double landing_pattern_height_leg = 0.045;
  double landing_pattern_takeoff_accel_leg_per_s2 = 4.0;
  double landing_pattern_touchdown_height_leg = 0.02;
  // Its texture: the step becomes this times the median change over the even inner counts when
  // that is larger (0: off).
  double landing_pattern_texture_factor = 8.0;
  double landing_pattern_texture_percentile = 50.0;  // percent of the even inner counts

  // ok, or error_code::value naming the first field out of its range (segment() checks it too).
  status validate() const;
};

// The defaults with the one cue they leave off, the footwork (footwork_weight = body_cue_weight):
// it changes nothing on the synthetic suites and adds boundaries on the Perfume takes (2-3 more
// on counts 1-111; docs/evaluation.md).
segment_options every_cue_options();

// One boundary: a count of the grid where a segment starts.
struct boundary {
  std::size_t count = 0;   // 0-based count index
  std::int64_t frame = 0;  // its frame (count_grid::frame)
  double time_s = 0.0;     // its time (count_grid::time_s)
  std::uint32_t cues = 0;  // bit set of `cue`
  double score = 0.0;      // method-specific strength; rule 1 boundaries and the fixed-rule
                           // methods score 1 per cue; dancecut its combined score
};

// One segment: from a boundary to the next (the last ends at the last count).
struct segment_span {
  std::size_t start_count = 0, end_count = 0;
  std::int64_t start_frame = 0, end_frame = 0;
  double start_s = 0.0, end_s = 0.0;
  std::uint32_t cues = 0;  // cues of the boundary that starts it (0 when count 0 is no boundary)
};

struct segmentation {
  method which = method::dancecut;
  segment_options options;
  std::vector<boundary> boundaries;      // sorted by count
  std::vector<segment_span> segments;    // cover counts [0, last count]
  // Diagnostics (also written to JSON).
  std::vector<std::size_t> symmetry_candidates;  // counts from rule 2 before removal
  std::vector<std::size_t> removed_counts;       // candidates removed as inside a segment
  std::vector<landing> landings;                 // rule 3's landings of both feet
  std::vector<double> count_scores;              // dancecut: score per count (empty otherwise)
  std::vector<std::uint32_t> count_cues;         // dancecut: the cues seen at each count, boundary or not
  body_cue_values body;                          // dancecut: the body cues per count (empty otherwise)
};

// Segments the features on the grid with options.which. Fails with error_code::value when an
// option is out of range, error_code::usage when the grid and the features disagree (frame time
// or frame count) or the grid has fewer than 2 counts.
result<segmentation> segment(const feature_set& features, const count_grid& grid, const segment_options& options);

// Builds the segments covering [count 0, last count] from sorted boundaries.
std::vector<segment_span> segments_from_boundaries(std::span<const boundary> boundaries, const count_grid& grid);

}  // namespace dancecut
