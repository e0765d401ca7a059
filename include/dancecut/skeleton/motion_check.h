// Headers and channels that lie: a frame rate that does not fit the motion, and position
// channels that do not mean what the hierarchy says.
//
// A BVH header states the frame time and every joint's OFFSET; neither is checked by the format.
// Some conversions declare 120 fps for 60 fps motion (CMU's salsa takes in the cgspeed
// conversion: the body then moves twice as fast as it did), and some exporters write position
// channels on every joint, holding either the joint's OFFSET again (Bandai Namco, UCY, some
// Mixamo exports) or its world position. docs/conventions.md ("Headers and channels") gives the
// rules, the thresholds and their sources.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

struct frame_rate_options {
  // Fast speed of a dancing foot: the 95th percentile over the take of the faster foot's speed,
  // in body heights per second. Above this the header's rate is suspicious. The shared takes
  // measure 0.53-4.07 BH/s at their true rates (4.07: CMU 05_06's cartwheel) and 1.00-7.86 at
  // twice them (docs/conventions.md, "Frame rate"); 4.5 BH/s (7.4 m/s for a 1.65 m dancer, the
  // pace of a fast runner's body, over 5 % of the dance) is the fastest true take with a 10 %
  // margin: no take at its true rate warns.
  double max_foot_p95_bh_per_s = 4.5;
  // Speeds and accelerations are measured over this window (seconds), so capture noise at 120 fps
  // does not count.
  double window_s = 0.05;
  // How fast the body's centre of mass falls: the 99th percentile over the take of its downward
  // acceleration (a second difference over +-window_s), in g. Nothing pulls a body down but
  // gravity, so a centre falling much faster than 1 g means time runs too fast, however slow the
  // feet are. The centre is estimated from the role points with de Leva's (1996) segment masses,
  // so a take at its true rate reads over 1 g in a leap or a cartwheel: the shared takes measure
  // 0.14-1.49 g at their true rates and 0.41-4.51 at twice them, the synthetic dancer (whose jumps
  // are ballistic) 0.3-1.3 g at its own (docs/conventions.md, "Frame rate"); 1.8 g lies between
  // the fastest true take (1.49) and the slowest doubled one it catches (2.22).
  double max_centre_fall_g = 1.8;
  // Metres per body height when the file's unit is not known (a 1.7 m dancer): the acceleration
  // in g needs metres. A unit measure_body could guess (cm, m, inch, CMU's: it guesses only for a
  // 1.2-2.2 m body) is used instead.
  double assumed_height_m = 1.7;
};

struct frame_rate_check {
  bool measured = false;           // false without feet, a height or enough frames
  double foot_p95_bh_per_s = 0.0;  // see frame_rate_options
  double hips_p95_bh_per_s = 0.0;  // the same statistic for the hips (reported, not judged)
  double limit_bh_per_s = 0.0;
  double centre_fall_p99_g = 0.0;  // see frame_rate_options::max_centre_fall_g
  double fall_limit_g = 0.0;
  bool suspicious = false;  // the feet or the fall over its limit
  double likely_fps = 0.0;  // when suspicious: the common rate at which the speeds are typical
  std::string message;      // one line for stderr / info; empty when measured and fine
};

// Measures the body's speeds and how fast its centre falls at the header's rate (needs the hips,
// both ankles and a height > 0).
frame_rate_check check_frame_rate(const motion& m, const body_roles& roles, const body_measures& body,
                                  const frame_rate_options& options = {});

// Replaces the header's frame time: `fps` frames per second (> 0 and finite, else a value error).
status override_frame_rate(motion& m, double fps);

// What the position channels of non-root joints hold.
enum class position_channels : std::uint8_t {
  offset_copy,  // the joint's OFFSET again, every frame (within 1 % of the bone): rest lengths kept
  animated,     // a translation that moves (a root below a static root, stretching bones)
  world,        // the joint's world position: ignored, the OFFSET is used (rest lengths kept)
};
std::string_view position_channels_name(position_channels k);

struct channel_report {
  struct joint {
    int point = -1;
    position_channels kind = position_channels::animated;
    double deviation = 0.0;  // median |channels - OFFSET|, file units
  };
  std::vector<joint> position_joints;  // non-root joints with position channels
  std::size_t offset_copies = 0, animated = 0, world = 0;
  bool rotation_only_root = false;       // a root with rotation channels and no position channel
  std::size_t leaf_joints = 0;           // joints with no child (no End Site): their point ends the chain
  std::vector<std::string> assumptions;  // one sentence per assumption the analysis makes
};

// Inspects the channels over up to 64 frames spread over the take. `height` (file units, > 0)
// scales the world-position test; pass measure_body's height.
channel_report inspect_channels(const motion& m, double height);

// Sets the position channels of the joints `report` found holding world positions to their
// OFFSET, so forward kinematics keeps the rest lengths. Returns how many joints were changed.
std::size_t pin_world_position_channels(motion& m, const channel_report& report);

// What every front end does to a motion it has just read, before analysing it (the CLI's read
// path and the Python package both call this, so both analyse the same numbers): with
// `pin_world_positions`, position channels holding world coordinates are pinned to their OFFSET
// (inspect_channels, pin_world_position_channels); with `check_rate` (leave it off when the user
// gave the frame rate), the header's rate is checked against the body's speeds (check_frame_rate).
// Returns one sentence per finding, for stderr and the outputs' warnings; empty when all is well.
std::vector<std::string> prepare_for_analysis(motion& m, bool pin_world_positions = true,
                                              bool check_rate = true);

}  // namespace dancecut
