// dancecut: cut dance motion capture into choreography units.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "common.h"

int main(int argc, char** argv) {
  using namespace dancecut::cli;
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
