#include "motion_input.h"

namespace dancecut::cli {

void add_motion_input_options(CLI::App& cmd, motion_read_options& o) {
  cmd.add_option("--animation", o.animation,
                 "FBX/glTF/Collada: the animation to read, by name or 0-based index (default the first; "
                 "`dancecut info` lists them)");
  cmd.add_option("--fps", o.fps,
                 "FBX/glTF/Collada: sample the animation at this rate, 1 to 1000 frames per second "
                 "(default 0: its key rate)")
      ->default_val(0.0);
  cmd.add_option("--model", o.model,
                 "VMD: the PMX model the motion is made for (its bones and rest positions)");
}

}  // namespace dancecut::cli
