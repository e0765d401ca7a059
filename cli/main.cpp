// dancecut: cut dance motion capture into choreography units.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "common.h"

namespace {

// A run reads a file into large buffers, frees them and allocates the analysis arrays. By default
// glibc serves every block over 128 KiB with its own mmap and returns it on free, so each new
// array faults in fresh zeroed pages: on a 10-minute take that was a quarter of `segment`'s time
// on a VM (docs/performance.md). Keeping blocks up to 32 MiB (glibc's largest mmap threshold) in
// the heap, and not trimming it, lets the analysis reuse the pages the reader already touched.
void tune_allocator() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dancecut::cli;
  tune_allocator();
  CLI::App app{"dancecut: cut dance motion capture into its choreography units (steps, turns and\n"
               "figures a few counts long), after Okada et al. 2015.",
               "dancecut"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_string());

  // One line per subcommand (cli/cmd_<name>.cpp).
  register_info(app);
  register_trim(app);
  register_segment(app);
  register_features(app);
  register_eval(app);
  register_synth(app);
  register_tempo(app);
  register_view(app);
  register_cut(app);
  register_plot(app);
  register_positions(app);

  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      app.exit(e);
      return k_exit_bad_input;
    }
  } catch (const command_failed& f) {
    std::cerr << "dancecut: error: " << f.err.describe() << "\n";
    return f.err.code == dancecut::error_code::internal ? k_exit_internal : k_exit_bad_input;
  } catch (const std::bad_alloc&) {
    std::cerr << "dancecut: error: out of memory\n";
    return k_exit_internal;
  } catch (const std::exception& e) {
    std::cerr << "dancecut: internal error: " << e.what() << "\n";
    return k_exit_internal;
  }
  return k_exit_ok;
}
