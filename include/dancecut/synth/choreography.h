// A synthetic choreography: 8-count phrases cut into units of 2, 4 or 8 counts, each unit a move
// with its own arm pattern and foot rhythm (docs/synth.md).
//
// The units differ in the cues Okada et al. 2015 found dancers cut at: the arms switch between
// left-right symmetric and asymmetric moves (their rule 2), and the feet change rhythm (rule 3:
// inside a unit the landings keep an even interval). Every phrase start (count k, k mod 8 = 0) is
// a unit boundary (their rule 1). Deterministic from a seed.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"

namespace dancecut {

// What the arms do during a unit.
enum class arm_pattern {
  symmetric_pumps,  // both arms pump up on the "and", down on the count, mirror images (symmetric)
  arm_circles,      // both arms circle, nearly straight, over 2 counts, mirror images (symmetric)
  mirrored_waves,   // the arms wave in opposite phase, one high and straight, one low and bent (asymmetric)
  one_arm_points,   // one straight arm points up / forward on alternate counts, the other hand on the hip
                    // (asymmetric)
  // The held-out move family (choreography_options::family = wide_b) only:
  claps,          // both hands meet in front of the chest on every count, open on the "and" (symmetric)
  held_v,         // both arms held straight up in a V: a held pose (symmetric)
  diagonal_hold,  // one arm held up on the diagonal, the other bent across the waist: a held pose
                  // (asymmetric)
  one_arm_wave,   // one straight arm waves overhead over 2 counts, the other hand on the hip (asymmetric)
  // The tuning move family (wide) only, its own held poses (not wide_b's V and diagonal):
  arms_out_hold,  // both arms held straight out to the sides at shoulder height, a T: a held pose (symmetric)
  forward_point_hold,  // one straight arm held pointing forward at shoulder height, the other hand on the
                       // hip: a held pose (asymmetric)
  // One straight arm pointing forward, swaying slowly up and down about shoulder height over 2
  // counts, the other arm hanging with its forearm forward (asymmetric): a moving figure whose
  // wrists stay near the held forward point's, the tuning family's close pair (issue 12; wide_b's
  // held diagonal and one-arm wave are as close, docs/synth.md).
  forward_point_sway,
};
// What the feet do during a unit.
enum class foot_rhythm {
  every_count,        // alternate feet land on every count (lift on the "and" before)
  every_other_count,  // alternate feet land on every other count
  hold,               // both feet stay down (the body still grooves)
  jumps,              // both feet leave on the "and" and land together on every other count
  // Wider vocabularies (choreography_options::family wide / wide_b) only:
  syncopated,         // alternate feet land on every "and" (half a count after the count)
  half_counts,        // alternate feet land on every half count (small quick steps)
  kicks,              // alternate feet land on every count after a kick forward on the "and" before
};

// What changes at a unit start (a bit set in synth_unit::changes and the truth file's
// "changes:" label; docs/synth.md). `figure` is a new arm figure of the same symmetry,
// `symmetry` a new one of the other symmetry; `feet` a new foot rhythm or a new leading foot.
enum change_kind : std::uint32_t {
  change_figure = 1u << 0,
  change_symmetry = 1u << 1,
  change_feet = 1u << 2,
  change_level = 1u << 3,
  change_direction = 1u << 4,
  change_travel = 1u << 5,
  change_isolation = 1u << 6,
};
inline constexpr std::size_t k_num_change_kinds = 7;
// "figure", "symmetry", "feet", "level", "direction", "travel", "isolation" (bit order).
std::string_view change_kind_name(std::uint32_t single_bit);
// The names of the bits set in `changes`, comma-separated ("feet,level"); "none" when 0.
std::string change_names(std::uint32_t changes);

// A movement of part of the body over the unit, while the limbs repeat their figure.
enum class isolation {
  none,
  hip_sway,     // the hips sway left-right over 2 counts (the feet stay)
  chest_twist,  // the chest twists left-right over 2 counts (the arms follow it)
  head_tilt,    // the head tilts left-right over 2 counts
};
std::string_view isolation_name(isolation i);

// Where the dancer travels during a unit, in the direction she faces.
enum class travel_dir { none, forward, backward, left, right };
std::string_view travel_name(travel_dir t);

// The move vocabulary a choreography is planned from.
enum class move_family {
  classic,  // the first dancer: at a unit start inside a phrase the arm figure always changes, the
            // symmetry and the feet with their probabilities; no level, turn, travel or isolation
  wide,     // at a unit start inside a phrase exactly one kind changes (figure, symmetry, feet,
            // level, direction, travel, isolation, drawn evenly); arms pumps / circles / held T /
            // waves / points / held forward point, feet every count / every other / hold / jumps /
            // syncopated; the tuning family
  wide_b,   // the same plan with other moves, held out from tuning: arms claps / held V /
            // diagonal hold / one-arm wave, feet every count / half counts / kicks / hold / jumps,
            // isolations hip sway / head tilt, travel left / right / backward
};
std::string_view move_family_name(move_family f);
std::optional<move_family> move_family_from_name(std::string_view name);

std::string_view arm_pattern_name(arm_pattern p);
std::string_view foot_rhythm_name(foot_rhythm r);
// True for the patterns whose elbow angles are left-right equal.
bool is_symmetric(arm_pattern p);
// Landing period in counts: 1, 2, or 0 for hold (half_counts: 1 too, every foot lands once a
// count; syncopated: 1, on the "and").
int landing_period_counts(foot_rhythm r);

// One unit of the choreography.
struct synth_unit {
  int first_count = 0;  // 0-based count where the unit starts (a truth boundary)
  int num_counts = 8;   // 2, 4 or 8
  arm_pattern arms = arm_pattern::symmetric_pumps;
  int lead_side = 0;    // asymmetric patterns: 0 = the left arm leads, 1 = the right arm
  foot_rhythm feet = foot_rhythm::every_count;
  bool symmetry_switch = false;  // elbow symmetry differs from the unit before
  bool rhythm_change = false;    // landing period differs from the unit before
  // Wider vocabularies (classic leaves these at their defaults but for lead_foot = -1):
  int lead_foot = -1;            // foot of the unit's first landing (0 left, 1 right); -1: whichever is next
  int level = 0;                 // 0 standing, 1 crouched (hips lower by synth's crouch depth)
  int facing = 0;                // heading in quarter turns from the first unit's (positive: to the left)
  travel_dir travel = travel_dir::none;
  isolation iso = isolation::none;
  std::uint32_t changes = 0;     // change_kind bits: what differs from the unit before (0 for the first)
};

// What differs between two consecutive units (change_kind bits).
std::uint32_t unit_changes(const synth_unit& before, const synth_unit& after);

struct choreography_options {
  int num_phrases = 4;                        // 8-count phrases
  std::uint64_t seed = 1;
  double symmetry_switch_probability = 0.7;   // at a boundary inside a phrase: the arms switch symmetry
  double rhythm_change_probability = 1.0;     // at a boundary inside a phrase: the feet change period
  move_family family = move_family::classic;  // classic: the two probabilities above apply
};

struct choreography {
  int num_counts = 0;             // num_phrases * 8; the dance ends on count num_counts
  std::vector<synth_unit> units;  // in order, covering counts [0, num_counts)

  // Unit boundaries as counts: every unit start, plus num_counts (the end), increasing.
  std::vector<std::int64_t> boundary_counts() const;
};

// Plans a choreography. Fails with error_code::value when num_phrases is not in 1..10000 or a
// probability is outside [0, 1].
result<choreography> plan_choreography(const choreography_options& options);

// A small deterministic generator (SplitMix64, Steele et al. 2014): the same seed gives the same
// numbers on every platform and standard library, unlike std:: distributions.
class synth_rng {
 public:
  explicit synth_rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next_u64();
  // Uniform in [0, 1).
  double uniform();
  // Uniform integer in [0, n).
  int below(int n);
  // Standard normal (Box-Muller).
  double normal();

 private:
  std::uint64_t state_;
};

}  // namespace dancecut
