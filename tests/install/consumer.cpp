// Reads a BVH given on the command line with the installed library and prints its frame count:
// proves the installed headers compile on their own and the exported target links.
#include <cstdio>

#include "dancecut/bvh/reader.h"
#include "dancecut/skeleton/forward_kinematics.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer FILE.bvh\n");
    return 2;
  }
  auto m = dancecut::read_bvh_file(argv[1]);
  if (!m) {
    std::fprintf(stderr, "%s\n", m.error().describe().c_str());
    return 2;
  }
  std::printf("%zu\n", m->num_frames);
  return 0;
}
