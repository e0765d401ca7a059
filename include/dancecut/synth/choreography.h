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
  one_arm_points,   // one straight arm points up / forward on alternate counts, the other hand on the hip (asymmetric)
};
// What the feet do during a unit.
enum class foot_rhythm {
  every_count,        // alternate feet land on every count (lift on the "and" before)
  every_other_count,  // alternate feet land on every other count
  hold,               // both feet stay down (the body still grooves)
  jumps,              // both feet leave on the "and" and land together on every other count
};

std::string_view arm_pattern_name(arm_pattern p);
std::string_view foot_rhythm_name(foot_rhythm r);
// True for the patterns whose elbow angles are left-right equal.
bool is_symmetric(arm_pattern p);
// Landing period in counts: 1, 2, or 0 for hold.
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
};

struct choreography_options {
  int num_phrases = 4;                        // 8-count phrases
  std::uint64_t seed = 1;
  double symmetry_switch_probability = 0.7;   // at a boundary inside a phrase: the arms switch symmetry
  double rhythm_change_probability = 1.0;     // at a boundary inside a phrase: the feet change period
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
