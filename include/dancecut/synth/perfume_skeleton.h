// A skeleton laid out like the Perfume Global Site Project takes (the data Okada et al. 2015 used).
//
// Same 23 joints and 5 End Sites in the same depth-first order, the same joint names, the same
// channel layout (root: Xposition Yposition Zposition Yrotation Xrotation Zrotation; every other
// joint: Yrotation Xrotation Zrotation) and bone offsets read off the HIERARCHY of
// ../shared/data/perfume/aachan.bvh (centimetres, Y up, the dancer faces +Z, arms along +-X in the
// rest pose). Built in code: no Perfume file is copied or needed.
#pragma once

#include "dancecut/skeleton/skeleton.h"

namespace dancecut {

// The Perfume-like skeleton: 28 points (23 joints + 5 End Sites), 72 channels.
skeleton perfume_like_skeleton();

}  // namespace dancecut
