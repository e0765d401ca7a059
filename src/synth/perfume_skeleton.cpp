#include "dancecut/synth/perfume_skeleton.h"

#include <string>
#include <vector>

namespace dancecut {

skeleton perfume_like_skeleton() {
  // Offsets (cm) as in the HIERARCHY of perfume/aachan.bvh (identical in all six Perfume takes).
  const std::vector<channel> root_ch = {channel::x_position, channel::y_position, channel::z_position,
                                        channel::y_rotation, channel::x_rotation, channel::z_rotation};
  const std::vector<channel> ch = {channel::y_rotation, channel::x_rotation, channel::z_rotation};
  const std::vector<channel> none;
  skeleton s;
  const int hips = s.add_point("Hips", -1, {0.0, 0.0, 0.0}, false, root_ch);
  const int chest = s.add_point("Chest", hips, {0.0, 10.678932, 0.006280}, false, ch);
  const int chest2 = s.add_point("Chest2", chest, {0.0, 10.491159, -0.011408}, false, ch);
  const int chest3 = s.add_point("Chest3", chest2, {0.0, 9.479342, 0.0}, false, ch);
  const int chest4 = s.add_point("Chest4", chest3, {0.0, 9.479342, 0.0}, false, ch);
  const int neck = s.add_point("Neck", chest4, {0.0, 13.535332, 0.0}, false, ch);
  const int head = s.add_point("Head", neck, {0.0, 8.819083, -0.027129}, false, ch);
  s.add_point("Head_End", head, {0.0, 16.966594, -0.014170}, true, none);
  for (int side = 0; side < 2; ++side) {
    const double sx = side == 0 ? -1.0 : 1.0;  // Right first, as in the file
    const std::string name = side == 0 ? "Right" : "Left";
    const int collar = s.add_point(name + "Collar", chest4, {sx * 3.012546, 7.545150, 0.0}, false, ch);
    const int shoulder = s.add_point(name + "Shoulder", collar, {sx * 13.683099, 0.0, 0.0}, false, ch);
    const int elbow = s.add_point(name + "Elbow", shoulder, {sx * 26.359998, 0.0, 0.0}, false, ch);
    const int wrist = s.add_point(name + "Wrist", elbow, {sx * 21.746691, 0.0, 0.008601}, false, ch);
    s.add_point(name + "Wrist_End", wrist, {sx * 16.348058, 0.0, 0.0}, true, none);
  }
  for (int side = 0; side < 2; ++side) {
    const double sx = side == 0 ? -1.0 : 1.0;
    const std::string name = side == 0 ? "Right" : "Left";
    const int hip = s.add_point(name + "Hip", hips, {sx * 8.622479, -0.030774, -0.003140}, false, ch);
    const int knee = s.add_point(name + "Knee", hip, {0.0, -37.209160, -0.002630}, false, ch);
    const int ankle = s.add_point(name + "Ankle", knee, {0.0, -37.343279, -0.058479}, false, ch);
    const int toe = s.add_point(name + "Toe", ankle, {0.0, -8.903465, 15.088070}, false, ch);
    s.add_point(name + "Toe_End", toe, {0.0, -1.471739, 6.884388}, true, none);
  }
  return s;
}

}  // namespace dancecut
