#include "dancecut/skeleton/skeleton.h"

#include <cassert>

namespace dancecut {

std::string_view channel_name(channel c) {
  switch (c) {
    case channel::x_position: return "Xposition";
    case channel::y_position: return "Yposition";
    case channel::z_position: return "Zposition";
    case channel::x_rotation: return "Xrotation";
    case channel::y_rotation: return "Yrotation";
    case channel::z_rotation: return "Zrotation";
  }
  return "?";
}

std::size_t skeleton::num_joints() const {
  std::size_t n = 0;
  for (auto e : end_site) n += e ? 0u : 1u;
  return n;
}

int skeleton::find(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

int skeleton::depth(std::size_t i) const {
  int d = 0;
  for (int p = parents[i]; p >= 0; p = parents[static_cast<std::size_t>(p)]) ++d;
  return d;
}

int skeleton::add_point(std::string name, int parent, std::array<double, 3> offset, bool is_end_site,
                        const std::vector<channel>& point_channels) {
  assert(parent < static_cast<int>(parents.size()));
  assert(point_channels.size() <= 6);
  names.push_back(std::move(name));
  parents.push_back(parent);
  offsets.push_back(offset);
  end_site.push_back(is_end_site ? 1 : 0);
  channel_begin.push_back(static_cast<std::uint32_t>(channels.size()));
  channel_count.push_back(static_cast<std::uint8_t>(point_channels.size()));
  channels.insert(channels.end(), point_channels.begin(), point_channels.end());
  return static_cast<int>(parents.size() - 1);
}

}  // namespace dancecut
