// A small CMU-named test dancer, built as BVH text so the tests go through the project's reader.
#pragma once

#include <cmath>
#include <cstddef>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "dancecut/bvh/reader.h"

namespace dancecut::testing {

struct test_motion_spec {
  std::string root_rotation = "Zrotation Xrotation Yrotation";  // the root's rotation channels
  std::size_t frames = 60;
  double frame_time_s = 1.0 / 30.0;
  bool tpose_first = false;   // frame 0 all zero rotations, then the dance
  bool smooth = true;         // angles vary slowly (for continuity checks) instead of at random
  unsigned seed = 1;
};

// BVH text: Hips (6 channels, root) with legs, spine, head and arms (ZXY joints), in cm.
inline std::string test_bvh_text(const test_motion_spec& spec) {
  std::ostringstream o;
  int root_rotations = 0;
  {
    std::istringstream words(spec.root_rotation);
    for (std::string w; words >> w;) ++root_rotations;
  }
  o << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 90 0\n  CHANNELS " << 3 + root_rotations
    << " Xposition Yposition Zposition " << spec.root_rotation << "\n";
  const auto joint = [&](const char* name, double x, double y, double z, bool end, const char* indent) {
    o << indent << "JOINT " << name << "\n" << indent << "{\n" << indent << "  OFFSET " << x << " " << y << " " << z
      << "\n" << indent << "  CHANNELS 3 Zrotation Xrotation Yrotation\n";
    if (end) o << indent << "  End Site\n" << indent << "  {\n" << indent << "    OFFSET 0 -5 8\n" << indent << "  }\n";
  };
  for (const char* side : {"Left", "Right"}) {
    const double sx = side[0] == 'L' ? 9.0 : -9.0;
    joint((std::string(side) + "UpLeg").c_str(), sx, -5, 0, false, "  ");
    joint((std::string(side) + "Leg").c_str(), 0, -40, 0, false, "    ");
    joint((std::string(side) + "Foot").c_str(), 0, -40, 0, false, "      ");
    joint((std::string(side) + "ToeBase").c_str(), 0, -5, 12, true, "        ");
    o << "        }\n      }\n    }\n  }\n";
  }
  joint("Spine", 0, 10, 0, false, "  ");
  joint("Neck", 0, 45, 0, false, "    ");
  joint("Head", 0, 10, 0, true, "      ");
  o << "      }\n";
  for (const char* side : {"Left", "Right"}) {
    const double sx = side[0] == 'L' ? 18.0 : -18.0;
    joint((std::string(side) + "Arm").c_str(), sx, 40, 0, false, "    ");
    joint((std::string(side) + "ForeArm").c_str(), sx > 0 ? 28 : -28, 0, 0, false, "      ");
    joint((std::string(side) + "Hand").c_str(), sx > 0 ? 25 : -25, 0, 0, true, "        ");
    o << "        }\n      }\n    }\n";
  }
  o << "    }\n  }\n}\n";
  const int joints = 1 + 8 + 3 + 6;
  const int root_channels = 3 + root_rotations;
  const int channels = root_channels + 3 * (joints - 1);
  o << "MOTION\nFrames: " << spec.frames << "\nFrame Time: " << spec.frame_time_s << "\n";
  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double phase[64];
  for (double& p : phase) p = u(rng) * 3.0;
  for (std::size_t f = 0; f < spec.frames; ++f) {
    const double t = static_cast<double>(f) * spec.frame_time_s;
    for (int c = 0; c < channels; ++c) {
      double v = 0.0;
      if (spec.tpose_first && f == 0) {
        v = 0.0;
      } else if (c < 3) {
        v = c == 1 ? 3.0 * std::sin(2.0 * t) : 80.0 * std::sin(0.3 * t + phase[c]) + 35.0 * c;
      } else if (c < root_channels) {
        v = spec.smooth ? 170.0 * std::sin(0.4 * t + phase[c]) : u(rng) * 180.0;
      } else {
        v = spec.smooth ? 40.0 * std::sin(3.0 * t + phase[c % 64]) : u(rng) * 60.0;
      }
      o << (c ? " " : "") << v;
    }
    o << "\n";
  }
  return o.str();
}

inline dancecut::motion test_motion(const test_motion_spec& spec) {
  auto m = dancecut::parse_bvh(test_bvh_text(spec), "test.bvh");
  if (!m) throw std::runtime_error(m.error().describe());
  return std::move(*m);
}

}  // namespace dancecut::testing
