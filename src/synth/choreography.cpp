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
    case arm_pattern::claps: return "claps";
    case arm_pattern::held_v: return "held_v";
    case arm_pattern::diagonal_hold: return "diagonal_hold";
    case arm_pattern::one_arm_wave: return "one_arm_wave";
    case arm_pattern::arms_out_hold: return "arms_out_hold";
    case arm_pattern::forward_point_hold: return "forward_point_hold";
    case arm_pattern::forward_point_sway:
      return "forward_point_sway";
  }
  return "?";
}

std::string_view foot_rhythm_name(foot_rhythm r) {
  switch (r) {
    case foot_rhythm::every_count: return "every_count";
    case foot_rhythm::every_other_count: return "every_other_count";
    case foot_rhythm::hold: return "hold";
    case foot_rhythm::jumps: return "jumps";
    case foot_rhythm::syncopated: return "syncopated";
    case foot_rhythm::half_counts: return "half_counts";
    case foot_rhythm::kicks: return "kicks";
  }
  return "?";
}

std::string_view change_kind_name(std::uint32_t bit) {
  switch (bit) {
    case change_figure: return "figure";
    case change_symmetry: return "symmetry";
    case change_feet: return "feet";
    case change_level: return "level";
    case change_direction: return "direction";
    case change_travel: return "travel";
    case change_isolation: return "isolation";
    default: return "?";
  }
}

std::string change_names(std::uint32_t changes) {
  std::string out;
  for (std::size_t i = 0; i < k_num_change_kinds; ++i) {
    const std::uint32_t bit = 1u << i;
    if (!(changes & bit)) continue;
    if (!out.empty()) out += ",";
    out += change_kind_name(bit);
  }
  return out.empty() ? "none" : out;
}

std::string_view isolation_name(isolation i) {
  switch (i) {
    case isolation::none: return "none";
    case isolation::hip_sway: return "hip_sway";
    case isolation::chest_twist: return "chest_twist";
    case isolation::head_tilt: return "head_tilt";
  }
  return "?";
}

std::string_view travel_name(travel_dir t) {
  switch (t) {
    case travel_dir::none: return "none";
    case travel_dir::forward: return "forward";
    case travel_dir::backward: return "backward";
    case travel_dir::left: return "left";
    case travel_dir::right: return "right";
  }
  return "?";
}

std::string_view move_family_name(move_family f) {
  switch (f) {
    case move_family::classic: return "classic";
    case move_family::wide: return "wide";
    case move_family::wide_b: return "wide_b";
  }
  return "?";
}

std::optional<move_family> move_family_from_name(std::string_view name) {
  for (move_family f : {move_family::classic, move_family::wide, move_family::wide_b})
    if (move_family_name(f) == name) return f;
  return std::nullopt;
}

bool is_symmetric(arm_pattern p) {
  return p == arm_pattern::symmetric_pumps || p == arm_pattern::arm_circles || p == arm_pattern::claps ||
         p == arm_pattern::held_v || p == arm_pattern::arms_out_hold;
}

int landing_period_counts(foot_rhythm r) {
  switch (r) {
    case foot_rhythm::every_count:
    case foot_rhythm::syncopated:
    case foot_rhythm::half_counts:
    case foot_rhythm::kicks: return 1;
    case foot_rhythm::every_other_count: return 2;
    case foot_rhythm::jumps: return 2;
    case foot_rhythm::hold: return 0;
  }
  return 0;
}

std::uint32_t unit_changes(const synth_unit& a, const synth_unit& b) {
  std::uint32_t c = 0;
  if (is_symmetric(a.arms) != is_symmetric(b.arms)) c |= change_symmetry;
  else if (a.arms != b.arms || (!is_symmetric(a.arms) && a.lead_side != b.lead_side)) c |= change_figure;
  const bool stepping = b.feet != foot_rhythm::hold && b.feet != foot_rhythm::jumps;
  if (a.feet != b.feet || (stepping && a.lead_foot >= 0 && b.lead_foot >= 0 && a.lead_foot != b.lead_foot))
    c |= change_feet;
  if (a.level != b.level) c |= change_level;
  if (a.facing != b.facing) c |= change_direction;
  if (a.travel != b.travel) c |= change_travel;
  if (a.iso != b.iso) c |= change_isolation;
  return c;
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

// The moves of a wide family.
struct family_moves {
  std::vector<arm_pattern> sym_arms, asym_arms;
  std::vector<foot_rhythm> feet;
  std::vector<isolation> isos;
  std::vector<travel_dir> travels;
};

family_moves moves_of(move_family f) {
  if (f == move_family::wide_b) {
    return {{arm_pattern::claps, arm_pattern::held_v},
            {arm_pattern::diagonal_hold, arm_pattern::one_arm_wave},
            {foot_rhythm::every_count, foot_rhythm::half_counts, foot_rhythm::kicks, foot_rhythm::hold,
             foot_rhythm::jumps},
            {isolation::hip_sway, isolation::head_tilt},
            {travel_dir::left, travel_dir::right, travel_dir::backward}};
  }
  // The tuning family has held poses of its own (a T, one arm pointing forward), so a held pose
  // against a moving figure is in the data the method is tuned on (issue 12 section 2); wide_b's
  // held V and diagonal stay held out.
  return {{arm_pattern::symmetric_pumps, arm_pattern::arm_circles, arm_pattern::arms_out_hold},
          {arm_pattern::mirrored_waves, arm_pattern::one_arm_points, arm_pattern::forward_point_hold,
           arm_pattern::forward_point_sway},
          {foot_rhythm::every_count, foot_rhythm::every_other_count, foot_rhythm::hold, foot_rhythm::jumps,
           foot_rhythm::syncopated},
          {isolation::hip_sway, isolation::chest_twist},
          {travel_dir::forward, travel_dir::left, travel_dir::right}};
}

template <class T>
T pick(synth_rng& rng, const std::vector<T>& v) {
  return v[static_cast<std::size_t>(rng.below(static_cast<int>(v.size())))];
}

template <class T>
std::vector<T> without(const std::vector<T>& v, T x) {
  std::vector<T> out;
  for (T y : v)
    if (y != x) out.push_back(y);
  return out;
}

// Feet that can go with travel: every rhythm but hold.
bool can_travel(foot_rhythm f) { return f != foot_rhythm::hold; }
bool has_lead_foot(foot_rhythm f) { return f != foot_rhythm::hold && f != foot_rhythm::jumps; }

// A phrase start: every part drawn afresh (rule 1 makes it a boundary anyway).
synth_unit fresh_unit(synth_rng& rng, const family_moves& mv, const synth_unit* prev) {
  synth_unit u;
  std::vector<arm_pattern> arms = mv.sym_arms;
  arms.insert(arms.end(), mv.asym_arms.begin(), mv.asym_arms.end());
  u.arms = pick(rng, arms);
  u.lead_side = rng.below(2);
  u.feet = pick(rng, mv.feet);
  u.lead_foot = rng.below(2);
  u.level = rng.uniform() < 0.25 ? 1 : 0;
  u.facing = (prev ? prev->facing : 0) + (rng.uniform() < 0.25 ? (rng.below(2) == 0 ? 1 : -1) : 0);
  u.travel = can_travel(u.feet) && rng.uniform() < 0.25 ? pick(rng, mv.travels) : travel_dir::none;
  u.iso = rng.uniform() < 0.25 ? pick(rng, mv.isos) : isolation::none;
  return u;
}

// Inside a phrase: the unit before with exactly one kind of change, drawn evenly among the kinds
// that can change here (travel needs moving feet).
synth_unit changed_unit(synth_rng& rng, const family_moves& mv, const synth_unit& prev) {
  synth_unit u = prev;
  std::vector<std::uint32_t> kinds = {change_figure, change_symmetry, change_feet, change_level,
                                      change_direction, change_isolation};
  if (can_travel(prev.feet)) kinds.push_back(change_travel);
  switch (pick(rng, kinds)) {
    case change_figure: {
      const auto& same = is_symmetric(prev.arms) ? mv.sym_arms : mv.asym_arms;
      u.arms = pick(rng, without(same, prev.arms));
      break;
    }
    case change_symmetry: u.arms = pick(rng, is_symmetric(prev.arms) ? mv.asym_arms : mv.sym_arms); break;
    case change_feet: {
      std::vector<foot_rhythm> feet = without(mv.feet, prev.feet);
      if (prev.travel != travel_dir::none) feet = without(feet, foot_rhythm::hold);
      // A new leading foot on the same rhythm is a change of the feet too (a "ball change").
      const bool switch_lead = has_lead_foot(prev.feet) && rng.uniform() < 0.2;
      if (switch_lead) u.lead_foot = 1 - prev.lead_foot;
      else u.feet = pick(rng, feet);
      break;
    }
    case change_level: u.level = 1 - prev.level; break;
    case change_direction: u.facing = prev.facing + (rng.below(2) == 0 ? 1 : -1); break;
    case change_travel: {
      std::vector<travel_dir> t = without(mv.travels, prev.travel);
      if (prev.travel != travel_dir::none) t.push_back(travel_dir::none);
      u.travel = pick(rng, t);
      break;
    }
    case change_isolation: {
      std::vector<isolation> i = without(mv.isos, prev.iso);
      if (prev.iso != isolation::none) i.push_back(isolation::none);
      u.iso = pick(rng, i);
      break;
    }
    default: break;
  }
  return u;
}

// Appends u as the next unit (from `count`, `length` counts), with what changed from the unit
// before it, and moves `count` on.
void append_unit(choreography& c, synth_unit u, int length, int& count) {
  u.first_count = count;
  u.num_counts = length;
  if (!c.units.empty()) {
    const synth_unit& prev = c.units.back();
    u.symmetry_switch = is_symmetric(prev.arms) != is_symmetric(u.arms);
    u.rhythm_change = landing_period_counts(prev.feet) != landing_period_counts(u.feet);
    u.changes = unit_changes(prev, u);
  }
  c.units.push_back(u);
  count += length;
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
  if (o.family != move_family::classic) {
    const family_moves mv = moves_of(o.family);
    for (int ph = 0; ph < o.num_phrases; ++ph) {
      const partition& part = pick_partition(rng);
      for (std::size_t i = 0; i < part.lengths.size(); ++i) {
        const synth_unit* prev = c.units.empty() ? nullptr : &c.units.back();
        append_unit(c, (prev == nullptr || i == 0) ? fresh_unit(rng, mv, prev) : changed_unit(rng, mv, *prev),
                    part.lengths[i], count);
      }
    }
    return c;
  }
  for (int ph = 0; ph < o.num_phrases; ++ph) {
    const partition& part = pick_partition(rng);
    for (std::size_t i = 0; i < part.lengths.size(); ++i) {
      synth_unit u;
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
      append_unit(c, u, part.lengths[i], count);
    }
  }
  return c;
}

}  // namespace dancecut
