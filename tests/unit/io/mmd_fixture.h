// The MMD test fixture: a 13-bone PMX model (with an IK bone) and a VMD motion on it, made by our
// own writers (no model or motion of unclear licence). tests/unit/data/mmd/ holds them as files for
// the CLI tests; mmd.committed_fixture_is_what_our_writers_write checks them.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "dancecut/io/mmd.h"

namespace dancecut::testing {

// センター at the origin, a spine up, a left arm out along +X, a left leg down; tips as leaves.
inline std::vector<pmx_bone> model() {
  auto bone = [](std::string n, int parent, double x, double y, double z) {
    pmx_bone b;
    b.name = std::move(n);
    b.parent = parent;
    b.position = {x, y, z};
    return b;
  };
  std::vector<pmx_bone> b = {
      bone("センター", -1, 0, 8, 0),   bone("上半身", 0, 0, 10, 0.2),  bone("首", 1, 0, 15, 0.3),
      bone("頭", 2, 0, 16, 0.2),       bone("左腕", 1, 1.5, 14, 0.5),  bone("左ひじ", 4, 4, 12.5, 0.6),
      bone("左手首", 5, 6.5, 11, 0.4), bone("下半身", 0, 0, 9.5, 0),   bone("左足", 7, 1, 9, 0),
      bone("左ひざ", 8, 1.1, 5, -0.3), bone("左足首", 9, 1.2, 1, 0.2), bone("左つま先", 10, 1.2, 0, -1.5),
  };
  b[1].english_name = "upper body";
  // An IK bone, kept and keyed but not evaluated (documented).
  pmx_bone ik = bone("左足ＩＫ", 0, 1.2, 1, 0.2);
  ik.flags = 0x0020;
  ik.ik_target = 10;
  ik.ik_links = {9, 8};
  b.push_back(ik);
  return b;
}

inline vmd_key key(const std::string& bone, std::uint32_t frame, Eigen::Vector3f t, Eigen::Quaternionf q,
                   const std::array<std::uint8_t, 64>& curve = vmd_linear_interpolation()) {
  vmd_key k;
  k.bone = bone;
  k.frame = frame;
  k.translation = {t.x(), t.y(), t.z()};
  q.normalize();
  k.rotation = {q.x(), q.y(), q.z(), q.w()};
  k.interpolation = curve;
  return k;
}

inline Eigen::Quaternionf turn(float deg, Eigen::Vector3f axis) {
  return Eigen::Quaternionf(Eigen::AngleAxisf(deg * static_cast<float>(M_PI / 180.0), axis.normalized()));
}

// A curve with the given control points on every axis.
inline std::array<std::uint8_t, 64> curve(std::uint8_t x1, std::uint8_t y1, std::uint8_t x2,
                                          std::uint8_t y2) {
  std::array<std::uint8_t, 64> b{};
  for (std::size_t a = 0; a < 4; ++a) {
    b[a] = x1;
    b[a + 4] = y1;
    b[a + 8] = x2;
    b[a + 12] = y2;
  }
  return b;
}

inline vmd_motion dance() {
  vmd_motion v;
  v.model_name = "テストモデル";
  v.keys = {
      key("センター", 0, {0, 0, 0}, Eigen::Quaternionf::Identity()),
      key("センター", 30, {1, -0.5f, 2}, turn(40, {0, 1, 0}), curve(127, 0, 127, 30)),
      key("上半身", 0, {0, 0, 0}, turn(10, {1, 0, 0})),
      key("上半身", 20, {0, 0, 0}, turn(-25, {1, 0.3f, 0})),
      key("左腕", 10, {0, 0, 0}, turn(-30, {0, 0, 1})),
      key("左ひじ", 0, {0, 0, 0}, Eigen::Quaternionf::Identity()),
      key("左ひじ", 30, {0, 0, 0}, turn(90, {0, 1, 0.2f}), curve(64, 0, 64, 127)),
      key("左ひざ", 15, {0, 0, 0}, turn(45, {1, 0, 0})),
      key("左足ＩＫ", 30, {0, 2, 1}, Eigen::Quaternionf::Identity()),
      key("NotInModel", 5, {0, 0, 0}, Eigen::Quaternionf::Identity()),
  };
  return v;
}

}  // namespace dancecut::testing
