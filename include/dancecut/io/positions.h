// Joint positions out, for research: every point's world position (forward kinematics, file
// units) every frame, as a NumPy .npy array or CSV (docs/formats/positions.md).
#pragma once

#include <ostream>
#include <string>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// The bytes of a .npy file (NumPy format 1.0: magic, header dict padded to 64 bytes, then the data)
// holding `p.positions` as a C-order array of shape (frames, points, 3), little-endian float64
// ('<f8'), or float32 ('<f4') when `float32`.
std::string positions_npy(const poses& p, bool float32);

// The JSON written beside a .npy (format "dancecut-points", version 1): the source, the frame time
// and rate, the first frame's number (`frame_base`: 0, or 1 for tools that count from 1), the
// shape, and per point its name, parent index (-1 for a root) and whether it is an End Site.
std::string positions_points_json(const motion& m, const poses& p, int frame_base);

// CSV: a header "frame,time_s,<point>_x,<point>_y,<point>_z,..." (every point in skeleton order),
// then one row per frame: its number (from `frame_base`), its time (s, frame 0 at 0 s) and the
// coordinates, each in its shortest round-trip form.
void write_positions_csv(std::ostream& out, const motion& m, const poses& p, int frame_base);

}  // namespace dancecut
