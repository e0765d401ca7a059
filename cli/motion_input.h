// The options of every command that reads a motion file: --animation NAME|INDEX and --fps
// (dancecut/io/motion_file.h; docs/cli.md).
#pragma once

#include <CLI/CLI.hpp>

#include "dancecut/io/motion_file.h"

namespace dancecut::cli {

void add_motion_input_options(CLI::App& cmd, motion_read_options& o);

}  // namespace dancecut::cli
