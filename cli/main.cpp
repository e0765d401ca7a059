// dancecut: cut dance motion capture into choreography units.
#include <algorithm>
#include <exception>
#include <string>
#include <vector>
#include <iostream>

#include <CLI/CLI.hpp>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "common.h"
#include "options.h"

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

  add_global_options(app);  // --fps (cli/common.cpp)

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
  register_score(app);
  register_compose(app);
  register_library_commands(app);
  register_positions(app);

  // The first word that is not an option names the subcommand; CLI11 would call an unknown one
  // "A subcommand is required" (issue 10, item 14): name the word and the closest command.
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (std::find(std::begin(k_global_value_options), std::end(k_global_value_options), word) !=
        std::end(k_global_value_options)) {  // the app-wide options with a value (cli/common.cpp
                                             // add_global_options)
      ++i;
      continue;
    }
    if (word.empty() || word[0] == '-') continue;
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), word) != names.end()) break;
    const std::string near = closest_word(word, names);
    std::cerr << "dancecut: error: unknown command '" << word << "'"
              << (near.empty() ? "" : "; did you mean '" + near + "'?") << "\n"
              << "the commands are:";
    for (const std::string& n : names) std::cerr << " " << n;
    std::cerr << " (dancecut --help)\n";
    return k_exit_bad_input;
  }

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
    // What a command printed on standard output without write_output (summaries, info) is checked
    // here: a full disk or a closed reader is a failure, not a silent exit 0.
    if (!(std::cout << std::flush)) {
      std::cerr << "dancecut: error: cannot write to standard output (is the disk full, or did the reader "
                   "close it?)\n";
      return k_exit_internal;
    }
  } catch (const command_failed& f) {
    std::cerr << "dancecut: error: " << f.err.describe() << "\n";
    return f.err.code == dancecut::error_code::internal || f.err.code == dancecut::error_code::runtime
               ? k_exit_internal
               : k_exit_bad_input;
  } catch (const std::bad_alloc&) {
    std::cerr << "dancecut: error: out of memory\n";
    return k_exit_internal;
  } catch (const std::exception& e) {
    std::cerr << "dancecut: internal error: " << e.what() << "\n";
    return k_exit_internal;
  }
  return k_exit_ok;
}
