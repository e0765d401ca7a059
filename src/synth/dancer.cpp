#include "dancecut/synth/dancer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <sstream>

#include "dancecut/core/format.h"
#include "dancecut/core/time.h"
#include "dancecut/synth/perfume_skeleton.h"

namespace dancecut {

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double k_pi = std::numbers::pi;
double rad(double deg) { return deg * k_pi / 180.0; }
double deg(double r) { return r * 180.0 / k_pi; }
double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}
double sin2(double s) {
  const double v = std::sin(k_pi * s);
  return v * v;
}

// ---- body constants (cm; from the Perfume offsets, see perfume_skeleton.cpp) ----
constexpr double k_stand_root_y_cm = 83.0;   // root height while dancing: knees slightly bent (Perfume ~83)
constexpr double k_step_height_cm = 12.0;    // ankle lift of a step
constexpr double k_step_forward_cm = 3.0;    // forward excursion of a stepping foot (returns to its spot)
// A jump is ballistic: in the air the body rises and falls at standard gravity, so its height is set
// by its flight time T (g T^2 / 8: 7.7 cm for 0.25 s, 4.9 cm for half a count at 150 BPM).
constexpr double k_gravity_cm_per_s2 = 980.665;  // standard gravity (CGPM 1901), in the skeleton's cm
// A jump is a hop in rhythm: in the air for half a count, at most this long (a 7.7 cm hop; half a
// count from 120 BPM up). Slower, a half-count flight would be a leap (22 cm at 70 BPM) whose
// rise and fall outweigh every other motion in the hips, and the motion's tempo is misread
// (3/2 of it on 9 of the tempo sweep's 16 dances at 70-100 BPM): the take-off comes later instead.
constexpr double k_max_flight_s = 0.25;
// In the air the knees lift the feet at least this high (a low hop tucks them), above the 0.15-leg
// cap of the landing rule (11 cm on this skeleton; features/foot_contact.h), so a foot at the top
// of its arc, still for a moment, is not read as landed. The hips drop by k_tuck_centre of the
// tuck so the centre of mass stays on its parabola: the legs' share of it (de Leva 1996: thigh
// 14.2 %, shank 4.3 %, foot 1.4 % of the mass, each leg) rises by about that fraction of the
// ankles' lift when the knees fold forward.
constexpr double k_jump_feet_cm = 12.0;
constexpr double k_tuck_centre = 0.15;
// The legs extend to throw the body up for this many flight times before take-off and bend to
// catch it for as long after landing: the push and the catch only ever accelerate the body
// upwards (4 g on average, 8 g at the moment of take-off and landing, for a speed of g T / 2), so
// the body leaves and meets the floor a sixth of the jump's height above its standing height
// (within the legs' reach) and never dips below it. A push that dips first (a counter-movement)
// put hip-height minima between the counts, and the motion's tempo was misread.
constexpr double k_jump_push_flights = 0.125;
constexpr double k_groove_cm = 1.5;          // the body dips on every count
constexpr double k_sway_cm = 1.5;            // weight shift left-right, period 2 counts
constexpr double k_blend_counts = 0.2;       // arm cross-fade half-width around a unit boundary
constexpr double k_min_ground_counts = 0.25; // a foot stays down at least this long between steps
// The wider vocabularies (docs/synth.md): sizes chosen as clearly visible in a dance video.
constexpr double k_crouch_cm = 16.0;           // a crouched unit's hips are this much lower (0.21 leg)
constexpr double k_hip_sway_cm = 6.0;          // hip sway isolation: extra left-right amplitude
constexpr double k_chest_twist_deg = 25.0;     // chest twist isolation: amplitude about the spine
constexpr double k_head_tilt_deg = 20.0;       // head tilt isolation: amplitude
constexpr double k_travel_cm_per_count = 12.0; // travel speed (0.075 body heights a count)
constexpr double k_turn_half_counts = 0.4;     // a quarter turn takes 0.8 count, centred on the unit start
constexpr double k_shift_half_counts = 0.3;    // level, travel and isolation changes: half-width of the blend

struct arm_state {
  Vector3d upper = Vector3d(0, -1, 0);  // upper-arm direction, body frame
  double flex_deg = 0.0;                 // elbow flexion (0 = straight; elbow angle = 180 - flex)
  Vector3d bend = Vector3d(0, 0.6, 0.8); // direction the forearm bends towards
};
struct arms_state {
  std::array<arm_state, 2> arm;  // 0 left, 1 right
};

// Direction of an arm of `side` (0 left = +X, 1 right = -X): elevation from straight down
// (0 down, 90 horizontal, 180 up) and azimuth from sideways (0) towards the front (90).
Vector3d arm_dir(int side, double elev_deg, double azim_deg) {
  const double sx = side == 0 ? 1.0 : -1.0;
  const double e = rad(elev_deg), a = rad(azim_deg);
  return Vector3d(sx * std::sin(e) * std::cos(a), -std::cos(e), std::sin(e) * std::sin(a));
}

const Vector3d k_bend_up_front(0.0, 0.6, 0.8);

arm_state make_arm(int side, double elev, double azim, double flex, Vector3d bend = k_bend_up_front) {
  arm_state a;
  a.upper = arm_dir(side, elev, azim);
  a.flex_deg = flex;
  a.bend = bend.normalized();
  return a;
}

arms_state neutral_arms() {
  arms_state s;
  for (int side = 0; side < 2; ++side) s.arm[static_cast<std::size_t>(side)] = make_arm(side, 8.0, 10.0, 12.0);
  return s;
}

// The arms of a pattern `v` counts after its unit started (periodic in v, defined for any v).
arms_state pattern_arms(arm_pattern p, int lead, double v) {
  arms_state s;
  const int other = 1 - lead;
  switch (p) {
    case arm_pattern::symmetric_pumps: {
      const double up = 0.5 - 0.5 * std::cos(2.0 * k_pi * v);  // 0 on the count, 1 on the "and"
      for (int side = 0; side < 2; ++side) {
        s.arm[static_cast<std::size_t>(side)] = make_arm(side, 35.0 + 55.0 * up, 70.0, 100.0 - 50.0 * up);
      }
      break;
    }
    case arm_pattern::arm_circles: {
      const double phi = k_pi * v;  // one circle per 2 counts
      for (int side = 0; side < 2; ++side) {
        s.arm[static_cast<std::size_t>(side)] =
            make_arm(side, 95.0 + 40.0 * std::sin(phi), 15.0 + 40.0 * std::cos(phi), 15.0);
      }
      break;
    }
    case arm_pattern::mirrored_waves: {
      const double w = std::sin(k_pi * v);
      s.arm[static_cast<std::size_t>(lead)] = make_arm(lead, 120.0 + 30.0 * w, 20.0, 15.0 + 15.0 * (0.5 + 0.5 * w));
      s.arm[static_cast<std::size_t>(other)] = make_arm(other, 60.0 - 20.0 * w, 40.0, 100.0 + 15.0 * (0.5 - 0.5 * w));
      break;
    }
    case arm_pattern::one_arm_points: {
      const double k = std::floor(v);
      const double frac = v - k;
      auto target = [](double count) {
        const bool even = std::fmod(std::fabs(count), 2.0) < 0.5;
        return even ? std::array<double, 2>{140.0, 30.0} : std::array<double, 2>{90.0, 80.0};
      };
      const auto a = target(k - 1.0), b = target(k);
      const double t = smoothstep(frac / 0.3);
      s.arm[static_cast<std::size_t>(lead)] = make_arm(lead, a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, 3.0);
      const double sx = other == 0 ? 1.0 : -1.0;
      s.arm[static_cast<std::size_t>(other)] = make_arm(other, 35.0, -20.0, 110.0, Vector3d(-sx, 0.2, 0.4));
      break;
    }
    case arm_pattern::claps: {
      const double open = 0.5 - 0.5 * std::cos(2.0 * k_pi * v);  // 0 on the count (hands meet), 1 on the "and"
      for (int side = 0; side < 2; ++side) {
        s.arm[static_cast<std::size_t>(side)] = make_arm(side, 75.0, 92.0 - 72.0 * open, 35.0 + 25.0 * open);
      }
      break;
    }
    case arm_pattern::held_v:
      for (int side = 0; side < 2; ++side) s.arm[static_cast<std::size_t>(side)] = make_arm(side, 150.0, 15.0, 5.0);
      break;
    case arm_pattern::diagonal_hold: {
      const double sx = other == 0 ? 1.0 : -1.0;
      s.arm[static_cast<std::size_t>(lead)] = make_arm(lead, 140.0, 10.0, 3.0);
      s.arm[static_cast<std::size_t>(other)] = make_arm(other, 30.0, 60.0, 95.0, Vector3d(-sx, 0.1, 0.6));
      break;
    }
    case arm_pattern::one_arm_wave: {
      const double w = std::sin(k_pi * v);  // one wave over 2 counts
      s.arm[static_cast<std::size_t>(lead)] = make_arm(lead, 150.0 + 15.0 * w, 10.0 + 35.0 * w, 15.0 + 10.0 * w);
      const double sx = other == 0 ? 1.0 : -1.0;
      s.arm[static_cast<std::size_t>(other)] = make_arm(other, 35.0, -20.0, 110.0, Vector3d(-sx, 0.2, 0.4));
      break;
    }
    case arm_pattern::arms_out_hold:
      for (int side = 0; side < 2; ++side)
        s.arm[static_cast<std::size_t>(side)] = make_arm(side, 90.0, 5.0, 5.0);
      break;
    case arm_pattern::forward_point_hold: {
      const double sx = other == 0 ? 1.0 : -1.0;
      s.arm[static_cast<std::size_t>(lead)] = make_arm(lead, 90.0, 85.0, 3.0);
      s.arm[static_cast<std::size_t>(other)] = make_arm(other, 35.0, -20.0, 110.0, Vector3d(-sx, 0.2, 0.4));
      break;
    }
    case arm_pattern::forward_point_sway: {
      const double w = std::sin(k_pi * v);  // one sway over 2 counts
      s.arm[static_cast<std::size_t>(lead)] = make_arm(lead, 90.0 + 20.0 * w, 85.0, 3.0);
      s.arm[static_cast<std::size_t>(other)] = make_arm(other, 15.0, 40.0, 60.0);
      break;
    }
  }
  return s;
}

arms_state blend(const arms_state& a, const arms_state& b, double w) {
  arms_state s;
  for (std::size_t i = 0; i < 2; ++i) {
    s.arm[i].upper = ((1.0 - w) * a.arm[i].upper + w * b.arm[i].upper).normalized();
    s.arm[i].flex_deg = (1.0 - w) * a.arm[i].flex_deg + w * b.arm[i].flex_deg;
    s.arm[i].bend = ((1.0 - w) * a.arm[i].bend + w * b.arm[i].bend).normalized();
  }
  return s;
}

Vector3d forearm_dir(const arm_state& a) {
  Vector3d n = a.bend - a.bend.dot(a.upper) * a.upper;
  if (n.norm() < 1e-6) n = Vector3d(0, 0, 1) - a.upper.z() * a.upper;
  n.normalize();
  const double t = rad(a.flex_deg);
  return (std::cos(t) * a.upper + std::sin(t) * n).normalized();
}

// BVH Euler angles (degrees) of channels "Yrotation Xrotation Zrotation": R = Ry(a) Rx(b) Rz(c).
std::array<double, 3> euler_yxz_deg(const Quaterniond& q) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  const double b = std::asin(std::clamp(-r(1, 2), -1.0, 1.0));
  const double a = std::atan2(r(0, 2), r(2, 2));
  const double c = std::atan2(r(1, 0), r(1, 1));
  return {deg(a), deg(b), deg(c)};
}

// A step or a jump: the foot (0 left, 1 right, 2 both) leaves at lift_u and lands at land_u
// (dancer counts), lifted by height_cm and swung forward by forward_cm at mid-air.
struct foot_event {
  int foot = 0;
  double lift_u = 0.0;
  double land_u = 0.0;
  double height_cm = k_step_height_cm;
  double forward_cm = k_step_forward_cm;
};

constexpr double k_kick_height_cm = 28.0;    // a kick lifts the ankle this high...
constexpr double k_kick_forward_cm = 30.0;   // ...and this far forward at its top
constexpr double k_quick_height_cm = 6.0;    // a half-count step is small
constexpr double k_quick_forward_cm = 1.5;

// The steps of one stepping unit: landings at first + offset + i * period for the unit's
// counts, alternating feet from the unit's lead foot (or the next foot when it has none).
void plan_steps(const synth_unit& u, std::array<double, 2>& last_land, int& next_foot, std::vector<foot_event>& ev) {
  double period = 1.0, offset = 0.0, air = 0.5, height = k_step_height_cm, fwd = k_step_forward_cm;
  switch (u.feet) {
    case foot_rhythm::every_other_count: period = 2.0, air = 0.75; break;
    case foot_rhythm::syncopated: offset = 0.5; break;
    case foot_rhythm::half_counts: period = 0.5, air = 0.3, height = k_quick_height_cm, fwd = k_quick_forward_cm; break;
    case foot_rhythm::kicks: air = 0.7, height = k_kick_height_cm, fwd = k_kick_forward_cm; break;
    default: break;
  }
  if (u.lead_foot >= 0) next_foot = u.lead_foot;
  const int end = u.first_count + u.num_counts;
  for (double land = u.first_count + offset; land < end - 1e-9; land += period) {
    const int f = next_foot;
    const double lift = std::max(land - air, last_land[static_cast<std::size_t>(f)] + k_min_ground_counts);
    ev.push_back({f, lift, land, height, fwd});
    last_land[static_cast<std::size_t>(f)] = land;
    next_foot = 1 - next_foot;
  }
}

std::vector<foot_event> plan_feet(const choreography& c, double beat_s) {
  const double air = std::min(0.5, k_max_flight_s / beat_s);  // a jump's flight, counts
  std::vector<foot_event> ev;
  std::array<double, 2> last_land = {-1e9, -1e9};
  int next_foot = 0;
  for (const synth_unit& u : c.units) {
    const int end = u.first_count + u.num_counts;
    switch (u.feet) {
      case foot_rhythm::jumps: {
        for (int k = u.first_count; k < end; k += 2) {
          const double land = k;
          const double lift =
              std::max(land - air, std::max(last_land[0], last_land[1]) + k_min_ground_counts);
          ev.push_back({2, lift, land, 0.0, 0.0});  // the feet rise with the body (ballistic_jump)
          last_land = {land, land};
        }
        break;
      }
      case foot_rhythm::hold: break;
      default: plan_steps(u, last_land, next_foot, ev); break;
    }
  }
  return ev;
}

// A jump in seconds: the legs push from push_s until take-off at lift_s; in the air until land_s
// the body follows a parabola at standard gravity; the legs catch it until settle_s. `base_*` are
// the body's height without the jump (stand, groove, crouch) at take-off and landing: in the air
// the groove and the crouch stop, since nothing but gravity moves the body there.
struct ballistic_jump {
  double push_s = 0.0, lift_s = 0.0, land_s = 0.0, settle_s = 0.0;
  double base_lift_cm = 0.0, base_land_cm = 0.0;
  double up_cm_per_s = 0.0, down_cm_per_s = 0.0;  // the push's speed at take-off, the catch's at landing

  bool airborne(double t) const { return t > lift_s && t < land_s; }
  double push_cm() const { return up_cm_per_s * (lift_s - push_s) / 3.0; }
  double catch_cm() const { return down_cm_per_s * (settle_s - land_s) / 3.0; }
  // How far the body is above the floor's reach: the parabola, 0 at take-off and landing.
  double flight_cm(double t) const {
    return airborne(t) ? 0.5 * k_gravity_cm_per_s2 * (t - lift_s) * (land_s - t) : 0.0;
  }
  // How much higher the feet are lifted by the knees (a sin^2 over the flight).
  double tuck_cm(double t) const {
    if (!airborne(t)) return 0.0;
    const double flight = land_s - lift_s;
    return std::max(0.0, k_jump_feet_cm - 0.125 * k_gravity_cm_per_s2 * flight * flight) *
           sin2((t - lift_s) / flight);
  }
  // The body's height above `base_cm`, its height without the jump at t. The push and the catch
  // are cubics from and to rest with no acceleration, v P s^3 / 3 (s from 0 to 1 over the push)
  // and its mirror, meeting the flight's speed at take-off and landing.
  double rise_cm(double t, double base_cm) const {
    if (t <= push_s || t >= settle_s) return 0.0;
    if (t < lift_s) {
      const double s = (t - push_s) / (lift_s - push_s);
      return push_cm() * s * s * s;
    }
    if (t <= land_s) {
      const double w = (t - lift_s) / (land_s - lift_s);
      return (1.0 - w) * (base_lift_cm + push_cm()) + w * (base_land_cm + catch_cm()) - base_cm +
             flight_cm(t);
    }
    const double s = 1.0 - (t - land_s) / (settle_s - land_s);
    return catch_cm() * s * s * s;
  }
};

// The jumps among the foot events (foot 2). `time_s` maps a dancer count to seconds, `base_cm` a
// time to the body's height without jumps. A push lasts k_jump_push_flights flight times, or less
// when the last landing is nearer; a catch as long, or until the next jump's push. The take-off
// and landing speeds are those of the parabola through the two ends, the base's own speed there
// subtracted (it goes on under the push and the catch).
template <class Clock, class Base>
std::vector<ballistic_jump> plan_jumps(const std::vector<foot_event>& events, const Clock& time_s,
                                       const Base& base_cm) {
  std::vector<ballistic_jump> jumps;
  double last_land_s = -1e9;
  const auto speed = [&](double t) { return (base_cm(t + 1e-3) - base_cm(t - 1e-3)) / 2e-3; };
  for (const foot_event& e : events) {
    if (e.foot == 2) {
      ballistic_jump j;
      j.lift_s = time_s(e.lift_u);
      j.land_s = time_s(e.land_u);
      const double flight = j.land_s - j.lift_s;
      j.push_s = j.lift_s - std::clamp(j.lift_s - last_land_s, 0.0, k_jump_push_flights * flight);
      j.settle_s = j.land_s + k_jump_push_flights * flight;
      if (!jumps.empty()) jumps.back().settle_s = std::min(jumps.back().settle_s, j.push_s);
      j.base_lift_cm = base_cm(j.lift_s);
      j.base_land_cm = base_cm(j.land_s);
      jumps.push_back(j);
    }
    last_land_s = std::max(last_land_s, time_s(e.land_u));
  }
  // Speeds: with a = P / 3T and b = D / 3T (push and catch durations P, D), the flight's mean
  // speed is (base_land + b v_down - base_lift - a v_up) / T; it leaves at that plus g T / 2 and
  // lands at that minus g T / 2. Two linear equations in v_up and v_down.
  for (ballistic_jump& j : jumps) {
    const double T = j.land_s - j.lift_s, a = (j.lift_s - j.push_s) / (3.0 * T),
                 b = (j.settle_s - j.land_s) / (3.0 * T);
    const double mean = (j.base_land_cm - j.base_lift_cm) / T, half = 0.5 * k_gravity_cm_per_s2 * T;
    // v_up (1 + a) - b v_down = mean + half - base'(lift)
    // a v_up - (1 + b) v_down = mean - half - base'(land)
    const double r1 = mean + half - speed(j.lift_s), r2 = mean - half - speed(j.land_s);
    const double det = -(1.0 + a) * (1.0 + b) + a * b;
    j.up_cm_per_s = (-(1.0 + b) * r1 + b * r2) / det;
    j.down_cm_per_s = ((1.0 + a) * r2 - a * r1) / det;  // a speed downwards
  }
  return jumps;
}

// The body's path through a dance: level, heading and travel per dancer count (each blended
// over a unit start), and where each foot is (planted where it landed, lifted between).
class body_path {
 public:
  body_path(const std::vector<synth_unit>& units, const std::vector<foot_event>& events, const std::array<Vector3d, 2>& home,
            double num_counts)
      : units_(units), home_(home), nc_(num_counts) {
    // Travel: the turned unit velocity integrated on a fine grid of counts.
    travel_.push_back(Vector3d::Zero());
    for (double u = k_u0; u < nc_ + 2.0; u += k_du) {
      const double um = u + 0.5 * k_du;
      Vector3d v(blend(um, k_shift_half_counts, [](const synth_unit& x) { return dir(x.travel).x(); }), 0.0,
                 blend(um, k_shift_half_counts, [](const synth_unit& x) { return dir(x.travel).z(); }));
      if (um < 0.0 || um > nc_) v.setZero();
      travel_.push_back(travel_.back() + Quaterniond(Eigen::AngleAxisd(heading_rad(um), Vector3d::UnitY())) * v * k_du);
    }
    for (const foot_event& e : events) {
      for (int f = 0; f < 2; ++f) {
        if (e.foot != f && e.foot != 2) continue;
        auto& list = steps_[static_cast<std::size_t>(f)];
        step st{e, list.empty() ? start_pos(f) : list.back().to, land_pos(f, e.land_u)};
        list.push_back(st);
      }
    }
  }
  double heading_rad(double u) const {
    return rad(90.0) * blend(u, k_turn_half_counts, [](const synth_unit& x) { return static_cast<double>(x.facing); });
  }
  double level(double u) const {
    return blend(u, k_shift_half_counts, [](const synth_unit& x) { return static_cast<double>(x.level); });
  }
  double iso_amount(double u, isolation which) const {
    return blend(u, k_shift_half_counts, [which](const synth_unit& x) { return x.iso == which ? 1.0 : 0.0; });
  }
  Vector3d travel_cm(double u) const {
    const double x = std::clamp((u - k_u0) / k_du, 0.0, static_cast<double>(travel_.size() - 1));
    const auto i = std::min(static_cast<std::size_t>(x), travel_.size() - 2);
    const double w = x - static_cast<double>(i);
    return (1.0 - w) * travel_[i] + w * travel_[i + 1];
  }
  // The ankle target of foot f (world, cm) at dancer count u; `turn` is the heading at u.
  Vector3d foot_cm(int f, double u, const Quaterniond& turn) const {
    const auto& list = steps_[static_cast<std::size_t>(f)];
    Vector3d p = start_pos(f);
    for (const step& st : list) {
      if (u <= st.e.lift_u) break;
      if (u >= st.e.land_u) {
        p = st.to;
        continue;
      }
      const double sp = (u - st.e.lift_u) / (st.e.land_u - st.e.lift_u);
      p = st.from + smoothstep(sp) * (st.to - st.from);
      p.y() += st.e.height_cm * sin2(sp);
      p += turn * Vector3d(0.0, 0.0, st.e.forward_cm * sin2(sp));
      break;
    }
    return p;
  }

 private:
  static constexpr double k_u0 = -2.0, k_du = 1.0 / 32.0;
  struct step {
    foot_event e;
    Vector3d from, to;
  };
  static Vector3d dir(travel_dir t) {
    switch (t) {
      case travel_dir::forward: return Vector3d(0, 0, k_travel_cm_per_count);
      case travel_dir::backward: return Vector3d(0, 0, -k_travel_cm_per_count);
      case travel_dir::left: return Vector3d(k_travel_cm_per_count, 0, 0);
      case travel_dir::right: return Vector3d(-k_travel_cm_per_count, 0, 0);
      case travel_dir::none: break;
    }
    return Vector3d::Zero();
  }
  // A unit's value at u, cross-faded over +-half counts around each unit start.
  template <class F>
  double blend(double u, double half, F value) const {
    if (units_.empty()) return 0.0;
    std::size_t i = 0;
    while (i + 1 < units_.size() && u >= units_[i + 1].first_count) ++i;
    for (std::size_t j : {i, i + 1}) {
      if (j == 0 || j >= units_.size()) continue;
      const double b = units_[j].first_count;
      if (std::fabs(u - b) < half) {
        const double w = smoothstep((u - b + half) / (2.0 * half));
        return (1.0 - w) * value(units_[j - 1]) + w * value(units_[j]);
      }
    }
    return value(units_[i]);
  }
  Vector3d start_pos(int f) const {
    return Quaterniond(Eigen::AngleAxisd(heading_rad(k_u0), Vector3d::UnitY())) * home_[static_cast<std::size_t>(f)];
  }
  Vector3d land_pos(int f, double u) const {
    return travel_cm(u) + Quaterniond(Eigen::AngleAxisd(heading_rad(u), Vector3d::UnitY())) * home_[static_cast<std::size_t>(f)];
  }
  const std::vector<synth_unit>& units_;
  std::array<Vector3d, 2> home_;
  double nc_;
  std::vector<Vector3d> travel_;
  std::array<std::vector<step>, 2> steps_;
};

struct skeleton_ids {
  int hips, l_shoulder, l_elbow, l_wrist, r_shoulder, r_elbow, r_wrist;
  int l_hip, l_knee, l_ankle, r_hip, r_knee, r_ankle;
  int chest, chest2, chest3, neck, head;
};

Vector3d offset_of(const skeleton& s, int p) {
  const auto& o = s.offsets[static_cast<std::size_t>(p)];
  return Vector3d(o[0], o[1], o[2]);
}

// Smooth band-limited noise: a sum of sinusoids between 0.3 and 3 Hz with random phases, of
// standard deviation `sigma`. A function of time, so the same at every frame rate.
struct smooth_noise {
  static constexpr int k_terms = 6;
  std::array<double, k_terms> freq_hz{}, phase{}, amp{};
  void init(synth_rng& rng, double sigma) {
    for (int i = 0; i < k_terms; ++i) {
      const std::size_t j = static_cast<std::size_t>(i);
      freq_hz[j] = 0.3 + 2.7 * rng.uniform();
      phase[j] = 2.0 * k_pi * rng.uniform();
      amp[j] = sigma * std::sqrt(2.0 / k_terms);
    }
  }
  double at(double t) const {
    double v = 0.0;
    for (std::size_t j = 0; j < k_terms; ++j) v += amp[j] * std::sin(2.0 * k_pi * freq_hz[j] * t + phase[j]);
    return v;
  }
};

std::string fmt(double v, int decimals = 3) { return format_fixed(v, decimals); }

std::string label(std::int64_t count) {
  return std::to_string(count / 8 + 1) + "." + std::to_string(count % 8 + 1);
}

// Fails when an option or the plan is out of range.
status check_render_inputs(const synth_options& o, const choreography& plan) {
  auto bad = [](std::string what, double v, std::string expected) {
    return make_error(error_code::value, what + " is " + fmt(v, 4) + "; expected " + expected);
  };
  if (!(o.bpm >= 40.0 && o.bpm <= 240.0)) return bad("bpm", o.bpm, "40..240");
  if (!(o.fps >= 10.0 && o.fps <= 480.0)) return bad("fps", o.fps, "10..480");
  const double beat_s = 60.0 / o.bpm;
  if (!(o.start_s >= beat_s && o.start_s <= 600.0)) {
    return bad("start_s", o.start_s, "at least one beat (" + fmt(beat_s) + " s) and at most 600 s, to leave a still lead-in");
  }
  if (!(o.jitter_deg >= 0.0 && o.jitter_deg <= 10.0)) return bad("jitter_deg", o.jitter_deg, "0..10");
  if (!(o.wobble_beats >= 0.0 && o.wobble_beats <= 0.25)) return bad("wobble_beats", o.wobble_beats, "0..0.25");
  if (!(o.behind_beat_s >= -0.2 && o.behind_beat_s <= 0.3)) return bad("behind_beat_s", o.behind_beat_s, "-0.2..0.3");
  int next = 0;
  for (const synth_unit& u : plan.units) {
    if (u.first_count != next || u.num_counts < 1)
      return make_error(error_code::value, "the plan's unit at count " + std::to_string(u.first_count) +
                                               " does not continue the one before (expected count " +
                                               std::to_string(next) + ", at least 1 count)");
    next += u.num_counts;
  }
  if (plan.units.empty() || next != plan.num_counts)
    return make_error(error_code::value, "the plan's units cover " + std::to_string(next) + " counts; expected " +
                                             std::to_string(plan.num_counts));
  return ok_status();
}

// The dancer's clock: dancer count x happens at music time start + x * beat + lag + wobble(x).
class dancer_clock {
 public:
  explicit dancer_clock(const synth_options& o) : o_(o), beat_s_(60.0 / o.bpm) {
    synth_rng rng(o.choreography.seed * 0x2545F4914F6CDD1Dull + 17);
    phase1_ = 2.0 * k_pi * rng.uniform();
    phase2_ = 2.0 * k_pi * rng.uniform();
  }
  double wobble_s(double x) const {
    return o_.wobble_beats * beat_s_ *
           (0.6 * std::sin(2.0 * k_pi * x / 13.0 + phase1_) + 0.4 * std::sin(2.0 * k_pi * x / 5.3 + phase2_));
  }
  double time_s(double x) const { return o_.start_s + x * beat_s_ + o_.behind_beat_s + wobble_s(x); }
  double count_at(double t) const {
    // Fixed point of x = (t - start - lag - wobble(x)) / beat: a contraction, |wobble'| <= 0.19 beat.
    double x = (t - o_.start_s - o_.behind_beat_s) / beat_s_;
    for (int i = 0; i < 30; ++i) x = (t - o_.start_s - o_.behind_beat_s - wobble_s(x)) / beat_s_;
    return x;
  }

 private:
  const synth_options& o_;
  double beat_s_;
  double phase1_ = 0.0, phase2_ = 0.0;
};

// The skeleton's joints and the constants the pose needs (bone lengths, rest directions, where
// the feet stand at home, the T-pose root height).
struct rig {
  skeleton_ids id{};
  std::array<int, 2> shoulder{}, elbow{}, wrist{}, hip{}, knee{}, ankle{};
  std::array<Vector3d, 2> hip_off, home;
  std::array<double, 2> thigh_len{}, shin_len{};
  std::array<Vector3d, 2> rest_thigh, rest_shin, rest_upper, rest_fore;
  double tpose_root_y = 0.0;
};

rig make_rig(const skeleton& s) {
  rig r;
  r.id =
      skeleton_ids{s.find("Hips"),          s.find("LeftShoulder"), s.find("LeftElbow"),  s.find("LeftWrist"),
                   s.find("RightShoulder"), s.find("RightElbow"),   s.find("RightWrist"), s.find("LeftHip"),
                   s.find("LeftKnee"),      s.find("LeftAnkle"),    s.find("RightHip"),   s.find("RightKnee"),
                   s.find("RightAnkle"),    s.find("Chest"),        s.find("Chest2"),     s.find("Chest3"),
                   s.find("Neck"),          s.find("Head")};
  const skeleton_ids& id = r.id;
  r.shoulder = {id.l_shoulder, id.r_shoulder};
  r.elbow = {id.l_elbow, id.r_elbow};
  r.wrist = {id.l_wrist, id.r_wrist};
  r.hip = {id.l_hip, id.r_hip};
  r.knee = {id.l_knee, id.r_knee};
  r.ankle = {id.l_ankle, id.r_ankle};
  const int l_toe = s.find("LeftToe");
  const Vector3d toe_off = offset_of(s, l_toe), toe_end_off = offset_of(s, l_toe + 1);
  const double ankle_floor_y = -(toe_off.y() + toe_end_off.y());  // flat foot: toe tip on y = 0
  for (std::size_t i = 0; i < 2; ++i) {
    r.hip_off[i] = offset_of(s, r.hip[i]);
    const Vector3d k_off = offset_of(s, r.knee[i]), a_off = offset_of(s, r.ankle[i]);
    r.thigh_len[i] = k_off.norm();
    r.shin_len[i] = a_off.norm();
    r.rest_thigh[i] = k_off.normalized();
    r.rest_shin[i] = a_off.normalized();
    r.rest_upper[i] = offset_of(s, r.elbow[i]).normalized();
    r.rest_fore[i] = offset_of(s, r.wrist[i]).normalized();
    r.home[i] = Vector3d(r.hip_off[i].x(), ankle_floor_y, r.hip_off[i].z() + k_off.z() + a_off.z());
  }
  r.tpose_root_y =
      ankle_floor_y - (r.hip_off[0].y() + offset_of(s, r.knee[0]).y() + offset_of(s, r.ankle[0]).y());
  return r;
}

// The arms at dancer count u: the unit's pattern, cross-faded over +-k_blend_counts around every
// boundary j (the start of unit j; j = units.size() is the end), from unit j-1 (neutral before
// the first) to unit j (neutral after the last).
arms_state arms_at(const std::vector<synth_unit>& units, double u, double nc) {
  auto unit_arms = [&](int i) {
    if (i < 0 || i >= static_cast<int>(units.size())) return neutral_arms();
    const synth_unit& un = units[static_cast<std::size_t>(i)];
    return pattern_arms(un.arms, un.lead_side, u - un.first_count);
  };
  int ui = -1;
  for (std::size_t i = 0; i < units.size(); ++i) {
    if (u >= units[i].first_count) ui = static_cast<int>(i);
  }
  if (u >= nc) ui = static_cast<int>(units.size());
  arms_state arms = unit_arms(ui);
  for (std::size_t j = 0; j <= units.size(); ++j) {
    const double b = j < units.size() ? units[j].first_count : nc;
    if (std::fabs(u - b) < k_blend_counts) {
      const double w = smoothstep((u - b + k_blend_counts) / (2.0 * k_blend_counts));
      arms = blend(unit_arms(static_cast<int>(j) - 1), unit_arms(static_cast<int>(j)), w);
      break;
    }
  }
  return arms;
}

// Where the root (hips) and the two ankles are at dancer count u, in the body's own frame.
struct body_frame {
  double heading = 0.0;
  Quaterniond turn = Quaterniond::Identity();
  Vector3d travel = Vector3d::Zero(), root = Vector3d::Zero();
  std::array<Vector3d, 2> foot = {Vector3d::Zero(), Vector3d::Zero()};
};

// The body's height (cm) at dancer count u without jumps: standing, the groove on every count,
// a crouch.
double base_height_cm(const body_path& path, double u, double env) {
  return k_stand_root_y_cm - k_groove_cm * (0.5 + 0.5 * std::cos(2.0 * k_pi * u)) * env -
         k_crouch_cm * path.level(u) * env;
}

// The dance envelope at dancer count u: 0 in the still lead-in and after the end, 1 while dancing.
double envelope(double u, double nc) {
  return smoothstep((u + 0.5) / 0.5) * (1.0 - smoothstep((u - nc) / 0.5));
}

body_frame body_at(const body_path& path, const std::vector<ballistic_jump>& jumps, double u, double t,
                   double env) {
  body_frame b;
  b.heading = path.heading_rad(u);
  b.turn = Quaterniond(Eigen::AngleAxisd(b.heading, Vector3d::UnitY()));
  b.travel = path.travel_cm(u);
  const double sway = k_sway_cm + k_hip_sway_cm * path.iso_amount(u, isolation::hip_sway);
  b.root = Vector3d(sway * std::sin(k_pi * u) * env, base_height_cm(path, u, env), 0.0);
  double feet_up = 0.0;
  const double base = b.root.y();
  for (const ballistic_jump& j : jumps) {
    b.root.y() += j.rise_cm(t, base) - k_tuck_centre * j.tuck_cm(t);
    feet_up += j.flight_cm(t) + j.tuck_cm(t);
  }
  for (std::size_t i = 0; i < 2; ++i) {
    b.foot[i] = path.foot_cm(static_cast<int>(i), u, b.turn);
    b.foot[i].y() += feet_up;
  }
  for (std::size_t i = 0; i < 2; ++i) b.foot[i] = b.turn.conjugate() * (b.foot[i] - b.travel);
  return b;
}

// Writes one frame's channels: the root, the isolations, the arms and the legs (two-bone IK).
void pose_frame(const skeleton& s, const rig& r, const body_path& path, const arms_state& arms,
                const body_frame& b, double u, double env, std::span<double> row) {
  // Root channels: position (the travel plus the turned sway), heading.
  const Vector3d root_world = b.travel + b.turn * b.root;
  row[0] = root_world.x();
  row[1] = root_world.y();
  row[2] = root_world.z();
  row[3] = deg(b.heading);
  auto set_rot = [&](int point, const Quaterniond& q) {
    const auto e = euler_yxz_deg(q);
    const std::size_t c = s.channel_begin[static_cast<std::size_t>(point)];
    row[c] = e[0];
    row[c + 1] = e[1];
    row[c + 2] = e[2];
  };
  // Isolations: the chest twists about the spine (spread over three joints), the head tilts.
  const double twist =
      rad(k_chest_twist_deg) * path.iso_amount(u, isolation::chest_twist) * std::sin(k_pi * u) * env;
  const double tilt =
      rad(k_head_tilt_deg) * path.iso_amount(u, isolation::head_tilt) * std::sin(k_pi * u) * env;
  if (twist != 0.0)
    for (int p : {r.id.chest, r.id.chest2, r.id.chest3})
      set_rot(p, Quaterniond(Eigen::AngleAxisd(twist / 3.0, Vector3d::UnitY())));
  if (tilt != 0.0) set_rot(r.id.neck, Quaterniond(Eigen::AngleAxisd(tilt, Vector3d::UnitZ())));
  for (std::size_t i = 0; i < 2; ++i) {
    // Arm: shoulder turns the upper arm, elbow the forearm (parents have no rotation).
    const Quaterniond q_sh = Quaterniond::FromTwoVectors(r.rest_upper[i], arms.arm[i].upper);
    const Vector3d fore_local = q_sh.conjugate() * forearm_dir(arms.arm[i]);
    const Quaterniond q_el = Quaterniond::FromTwoVectors(r.rest_fore[i], fore_local);
    set_rot(r.shoulder[i], q_sh);
    set_rot(r.elbow[i], q_el);
    // Leg: two-bone IK in the plane of hip->ankle and the forward axis (knees bend forward).
    const Vector3d h = b.root + r.hip_off[i];
    Vector3d to_ankle = b.foot[i] - h;
    const double l1 = r.thigh_len[i], l2 = r.shin_len[i];
    const double dist = std::clamp(to_ankle.norm(), std::fabs(l1 - l2) + 1e-3, (l1 + l2) * 0.99999);
    const Vector3d dir = to_ankle.normalized();
    Vector3d fwd = Vector3d(0, 0, 1) - dir.z() * dir;
    fwd.normalize();
    const double cos_a = std::clamp((l1 * l1 + dist * dist - l2 * l2) / (2.0 * l1 * dist), -1.0, 1.0);
    const double sin_a = std::sqrt(1.0 - cos_a * cos_a);
    const Vector3d thigh = cos_a * dir + sin_a * fwd;
    const Vector3d knee_pos = h + l1 * thigh;
    const Vector3d shin = (h + dist * dir - knee_pos).normalized();
    const Quaterniond q_hip = Quaterniond::FromTwoVectors(r.rest_thigh[i], thigh);
    const Quaterniond q_knee = Quaterniond::FromTwoVectors(r.rest_shin[i], q_hip.conjugate() * shin);
    set_rot(r.hip[i], q_hip);
    set_rot(r.knee[i], q_knee);
    set_rot(r.ankle[i], (q_hip * q_knee).conjugate());  // the foot stays flat
  }
}

}  // namespace

result<synth_dance> synthesize_dance(const synth_options& o) {
  result<choreography> plan = plan_choreography(o.choreography);
  if (!plan) return std::move(plan).take_error();
  return render_dance(o, std::move(*plan));
}

result<synth_dance> render_dance(const synth_options& o, choreography plan) {
  if (auto st = check_render_inputs(o, plan); !st) return st.error();
  const double beat_s = 60.0 / o.bpm;
  synth_dance d;
  d.plan = std::move(plan);
  const int n_counts = d.plan.num_counts;
  for (int k = 0; k <= n_counts; ++k) d.count_times_s.push_back(o.start_s + k * beat_s);
  d.boundary_counts = d.plan.boundary_counts();
  for (std::int64_t b : d.boundary_counts) d.boundary_times_s.push_back(d.count_times_s[static_cast<std::size_t>(b)]);

  const dancer_clock clock(o);
  motion& m = d.dance;
  m.skeleton = perfume_like_skeleton();
  const skeleton& s = m.skeleton;
  const rig r = make_rig(s);

  const std::vector<foot_event> events = plan_feet(d.plan, beat_s);
  for (const foot_event& e : events) {
    for (int f = 0; f < 2; ++f) {
      if (e.foot == f || e.foot == 2) d.landing_times_s[f].push_back(clock.time_s(e.land_u));
    }
  }

  // Jitter generators, one per rotation channel.
  const std::size_t n_ch = s.num_channels();
  std::vector<smooth_noise> jitter(n_ch);
  {
    synth_rng jrng(o.choreography.seed * 0x9E3779B97F4A7C15ull + 99);
    for (auto& j : jitter) j.init(jrng, o.jitter_deg);
  }

  m.frame_time_s = 1.0 / o.fps;
  const double end_s = o.start_s + (n_counts + 0.5) * beat_s;
  m.num_frames = static_cast<std::size_t>(frame_at(end_s, m.frame_time_s, rounding::floor)) + 1;
  m.values.assign(m.num_frames * n_ch, 0.0);
  m.source = "synth:seed=" + std::to_string(o.choreography.seed);

  const std::vector<synth_unit>& units = d.plan.units;
  const body_path path(units, events, r.home, static_cast<double>(n_counts));
  const double nc = static_cast<double>(n_counts);
  const std::vector<ballistic_jump> jumps = plan_jumps(
      events, [&clock](double u) { return clock.time_s(u); },
      [&](double t) {
        const double u = clock.count_at(t);
        return base_height_cm(path, u, envelope(u, nc));
      });
  for (std::size_t f = 0; f < m.num_frames; ++f) {
    std::span<double> row = m.frame(f);
    const double t = time_at(static_cast<std::int64_t>(f), m.frame_time_s);
    if (f == 0 && o.t_pose) {
      row[1] = r.tpose_root_y;  // all rotations zero: the T-pose
      continue;
    }
    const double u = clock.count_at(t);
    const double env = envelope(u, nc);
    pose_frame(s, r, path, arms_at(units, u, nc), body_at(path, jumps, u, t, env), u, env, row);
    if (o.jitter_deg > 0.0) {
      for (std::size_t c = 0; c < n_ch; ++c) {
        if (is_rotation(s.channels[c])) row[c] += jitter[c].at(t);
      }
    }
  }
  return d;
}

std::string truth_text(const synth_dance& d, const synth_options& o) {
  std::ostringstream out;
  out << "# dancecut synthetic dance truth (docs/formats/truth.md): one boundary count per line\n";
  out << "# bpm " << fmt(o.bpm, 3) << ", count 0 at " << fmt(o.start_s, 3) << " s, fps " << fmt(o.fps, 3)
      << ", seed " << o.choreography.seed << ", phrases " << o.choreography.num_phrases << ", moves "
      << move_family_name(o.choreography.family) << "\n";
  out << "# noise: jitter " << fmt(o.jitter_deg, 2) << " deg, wobble " << fmt(o.wobble_beats, 3)
      << " beats, behind the beat " << fmt(o.behind_beat_s, 3) << " s\n";
  out << "# count  label  time_s  cues (the unit starting here)\n";
  for (std::size_t i = 0; i < d.boundary_counts.size(); ++i) {
    const std::int64_t c = d.boundary_counts[i];
    out << c << "  # " << label(c) << "  " << fmt(d.boundary_times_s[i]) << " s";
    if (i < d.plan.units.size()) {
      const synth_unit& u = d.plan.units[i];
      out << "  " << u.num_counts << " counts, arms " << arm_pattern_name(u.arms)
          << (is_symmetric(u.arms) ? "" : (u.lead_side == 0 ? " (left)" : " (right)")) << ", feet "
          << foot_rhythm_name(u.feet);
      if (o.choreography.family != move_family::classic) {
        if (u.feet != foot_rhythm::hold && u.feet != foot_rhythm::jumps) out << " (" << (u.lead_foot == 1 ? "right" : "left") << " lead)";
        out << ", " << (u.level ? "crouched" : "standing")
            << ", facing " << 90 * u.facing << " deg, travel " << travel_name(u.travel) << ", isolation "
            << isolation_name(u.iso);
      }
      if (i > 0) {
        std::string cues;
        if (c % 8 == 0) cues += " phrase";
        if (u.symmetry_switch) cues += " symmetry_switch";
        if (u.rhythm_change) cues += " rhythm_change";
        out << "; cues:" << (cues.empty() ? " none" : cues) << "; changes: " << change_names(u.changes);
      }
    } else {
      out << "  end";
    }
    out << "\n";
  }
  return out.str();
}

std::string truth_times_text(const synth_dance& d) {
  std::ostringstream out;
  out << "# dancecut synthetic dance truth as times (music time of each boundary count)\n";
  for (std::size_t i = 0; i < d.boundary_counts.size(); ++i) {
    out << fmt(d.boundary_times_s[i], 6) << "s  # count " << d.boundary_counts[i] << "\n";
  }
  return out.str();
}

std::string beats_text(const synth_dance& d) {
  std::ostringstream out;
  out << "# count times (s) of the synthetic dance's music, count 0 first\n";
  for (double t : d.count_times_s) out << fmt(t, 6) << "\n";
  return out.str();
}

}  // namespace dancecut
