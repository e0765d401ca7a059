#include "dancecut/synth/choreography.h"

#include <array>
#include <cmath>
#include <numbers>

namespace dancecut {

std::string_view arm_pattern_name(arm_pattern p) {
  switch (p) {
    case arm_pattern::symmetric_pumps: return "symmetric_pumps";
    case arm_pattern::arm_circles: return "arm_circles";
    case arm_pattern::mirrored_waves: return "mirrored_waves";
    case arm_pattern::one_arm_points: return "one_arm_points";
  }
  return "?";
}

std::string_view foot_rhythm_name(foot_rhythm r) {
  switch (r) {
    case foot_rhythm::every_count: return "every_count";
    case foot_rhythm::every_other_count: return "every_other_count";
    case foot_rhythm::hold: return "hold";
    case foot_rhythm::jumps: return "jumps";
  }
  return "?";
}

bool is_symmetric(arm_pattern p) { return p == arm_pattern::symmetric_pumps || p == arm_pattern::arm_circles; }

int landing_period_counts(foot_rhythm r) {
  switch (r) {
    case foot_rhythm::every_count: return 1;
    case foot_rhythm::every_other_count: return 2;
    case foot_rhythm::jumps: return 2;
    case foot_rhythm::hold: return 0;
  }
  return 0;
}

std::vector<std::int64_t> choreography::boundary_counts() const {
  std::vector<std::int64_t> b;
  for (const synth_unit& u : units) b.push_back(u.first_count);
  b.push_back(num_counts);
  return b;
}

std::uint64_t synth_rng::next_u64() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double synth_rng::uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

int synth_rng::below(int n) { return static_cast<int>(uniform() * static_cast<double>(n)) % n; }

double synth_rng::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

namespace {

constexpr std::array<arm_pattern, 4> k_arms = {arm_pattern::symmetric_pumps, arm_pattern::arm_circles,
                                               arm_pattern::mirrored_waves, arm_pattern::one_arm_points};
constexpr std::array<foot_rhythm, 4> k_feet = {foot_rhythm::every_count, foot_rhythm::every_other_count,
                                               foot_rhythm::hold, foot_rhythm::jumps};

// The ways to cut an 8-count phrase into units of 2, 4 and 8, with their weights (a whole-phrase
// move is less common than halves; four 2-count moves in a row the least).
struct partition {
  std::vector<int> lengths;
  double weight;
};
const std::vector<partition>& partitions() {
  static const std::vector<partition> p = {
      {{8}, 0.15},      {{4, 4}, 0.30},      {{4, 2, 2}, 0.15},
      {{2, 2, 4}, 0.15}, {{2, 4, 2}, 0.15}, {{2, 2, 2, 2}, 0.10},
  };
  return p;
}

const partition& pick_partition(synth_rng& rng) {
  double x = rng.uniform();
  for (const partition& p : partitions()) {
    if (x < p.weight) return p;
    x -= p.weight;
  }
  return partitions().back();
}

}  // namespace

result<choreography> plan_choreography(const choreography_options& o) {
  if (o.num_phrases < 1 || o.num_phrases > 10000) {
    return make_error(error_code::value, "num_phrases is " + std::to_string(o.num_phrases) + "; expected 1..10000");
  }
  auto bad_prob = [](double p) { return !(p >= 0.0 && p <= 1.0); };
  if (bad_prob(o.symmetry_switch_probability) || bad_prob(o.rhythm_change_probability)) {
    return make_error(error_code::value, "a cue probability is outside [0, 1]; expected 0..1");
  }
  synth_rng rng(o.seed ^ 0xC0FFEEull);
  choreography c;
  c.num_counts = o.num_phrases * 8;
  int count = 0;
  for (int ph = 0; ph < o.num_phrases; ++ph) {
    const partition& part = pick_partition(rng);
    for (std::size_t i = 0; i < part.lengths.size(); ++i) {
      synth_unit u;
      u.first_count = count;
      u.num_counts = part.lengths[i];
      const synth_unit* prev = c.units.empty() ? nullptr : &c.units.back();
      const bool inside_phrase = i > 0;
      if (prev == nullptr || !inside_phrase) {
        // A phrase start: anything goes (rule 1 makes it a boundary anyway).
        u.arms = k_arms[static_cast<std::size_t>(rng.below(4))];
        u.feet = k_feet[static_cast<std::size_t>(rng.below(4))];
      } else {
        // Inside a phrase: a new move. The arm pattern always changes; its symmetry switches with
        // the given probability. The feet change their landing period with the given probability.
        const bool sym_prev = is_symmetric(prev->arms);
        const bool switch_sym = rng.uniform() < o.symmetry_switch_probability;
        const bool want_sym = switch_sym ? !sym_prev : sym_prev;
        std::vector<arm_pattern> choices;
        for (arm_pattern a : k_arms) {
          if (a != prev->arms && is_symmetric(a) == want_sym) choices.push_back(a);
        }
        u.arms = choices[static_cast<std::size_t>(rng.below(static_cast<int>(choices.size())))];
        const bool change_feet = rng.uniform() < o.rhythm_change_probability;
        if (change_feet) {
          std::vector<foot_rhythm> feet;
          for (foot_rhythm f : k_feet) {
            if (landing_period_counts(f) != landing_period_counts(prev->feet)) feet.push_back(f);
          }
          u.feet = feet[static_cast<std::size_t>(rng.below(static_cast<int>(feet.size())))];
        } else {
          u.feet = prev->feet;
        }
      }
      // Lead side of an asymmetric move: kept from an asymmetric unit before it, so the elbows
      // never pass through equal angles between two asymmetric moves.
      if (prev != nullptr && !is_symmetric(prev->arms) && !is_symmetric(u.arms)) {
        u.lead_side = prev->lead_side;
      } else {
        u.lead_side = rng.below(2);
      }
      if (prev != nullptr) {
        u.symmetry_switch = is_symmetric(prev->arms) != is_symmetric(u.arms);
        u.rhythm_change = landing_period_counts(prev->feet) != landing_period_counts(u.feet);
      }
      c.units.push_back(u);
      count += u.num_counts;
    }
  }
  return c;
}

}  // namespace dancecut
