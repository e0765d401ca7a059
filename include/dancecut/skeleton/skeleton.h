// The skeleton of a motion: joints and End Sites as flat arrays in depth-first order.
//
// Every parent comes before its children (parents[i] < i), so a hierarchy pass is one forward
// loop with no recursion. End Sites are kept as points without channels, named after their
// parent ("LeftToe" -> "LeftToe_End"), so the Perfume files have 28 points: 23 joints + 5 End
// Sites. A file may hold several ROOTs; each has parent -1.
//
// The BVH text already lists joints in depth-first order, so the reader builds this form directly
// instead of going through a pointer tree (see docs/design.md).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dancecut {

// One BVH channel. Positions are in file units, rotations in degrees, as the file stores them.
enum class channel : std::uint8_t { x_position, y_position, z_position, x_rotation, y_rotation, z_rotation };

// "Xposition", "Zrotation", ... as written in BVH files.
std::string_view channel_name(channel c);
constexpr bool is_rotation(channel c) { return c >= channel::x_rotation; }
// 0 for X, 1 for Y, 2 for Z.
constexpr int channel_axis(channel c) { return static_cast<int>(c) % 3; }

struct skeleton {
  std::vector<std::string> names;                // per point; End Sites are "<parent>_End"
  std::vector<int> parents;                      // per point; -1 for a root
  std::vector<std::array<double, 3>> offsets;    // per point, file units, relative to the parent
  std::vector<std::uint8_t> end_site;            // per point: 1 for an End Site
  std::vector<std::uint32_t> channel_begin;      // per point: index of its first channel in a frame
  std::vector<std::uint8_t> channel_count;       // per point: 0..6
  std::vector<channel> channels;                 // every channel of a frame, in file order

  // Number of points (joints and End Sites).
  std::size_t num_points() const { return parents.size(); }
  // Number of joints that are not End Sites.
  std::size_t num_joints() const;
  // Number of values in one frame.
  std::size_t num_channels() const { return channels.size(); }
  // Index of the point named `name` (exact match), or -1.
  int find(std::string_view name) const;
  // Depth of point i (a root is 0).
  int depth(std::size_t i) const;
  // Appends a point and returns its index. `parent` must be -1 or an earlier point.
  int add_point(std::string name, int parent, std::array<double, 3> offset, bool is_end_site,
                const std::vector<channel>& point_channels);
};

}  // namespace dancecut
