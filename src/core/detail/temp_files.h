// Internals of the atomic writer (core/atomic_file.h), shared with the clip exporter's staging
// folder (export/clips.cpp): temporary names, removal on SIGINT/SIGTERM/SIGHUP, and the clean-up
// of temporaries that a killed run left behind.
#pragma once

#include <signal.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "dancecut/core/error.h"

namespace dancecut::detail {

// ".NAME.tmp-dancecut-PID-N-RAND" in `folder`, NAME cut so the whole name fits NAME_MAX (255
// bytes) whatever the length of `name`.
std::filesystem::path temp_path_in(const std::filesystem::path& folder, std::string_view name);

// True when `file_name` has the form temp_path_in() gives (or the older ".NAME.tmp-PID-N-RAND").
bool is_temp_name(std::string_view file_name);

// Removes the temporaries of our naming in `folder` whose writer is gone: its process no longer
// exists and no process holds the lock the writer keeps on its temporary (flock, which the kernel
// releases when a process dies, even by SIGKILL). Folders of our naming are emptied and removed.
// Runs once per folder per process; errors are ignored (a stale file is only clutter).
void remove_stale_temps(const std::filesystem::path& folder);

// While alive, `path` is removed (as `what` says) if the
// process gets SIGINT, SIGTERM or SIGHUP; the signal then takes its default action, so the exit
// status still says which signal ended the run. Handlers are installed only for signals whose
// disposition is the default (a program's own handler, or SIG_IGN under nohup, is kept).
class remove_on_signal {
 public:
  enum class kind {
    file,             // unlink it
    folder_of_files,  // one of our temporary folders: unlink its files, then remove it
    empty_folder,     // a folder this run created: remove it if it is empty
  };
  remove_on_signal(const std::filesystem::path& path, kind what);
  ~remove_on_signal();
  remove_on_signal(const remove_on_signal&) = delete;
  remove_on_signal& operator=(const remove_on_signal&) = delete;
  // Stops watching (the file was renamed into place).
  void release();

 private:
  void* node_ = nullptr;
};

// Blocks SIGINT, SIGTERM and SIGHUP in this thread while alive, so a sequence of renames is not
// interrupted half-way; a signal that arrives meanwhile is delivered when it ends.
class signals_blocked {
 public:
  signals_blocked();
  ~signals_blocked();
  signals_blocked(const signals_blocked&) = delete;
  signals_blocked& operator=(const signals_blocked&) = delete;

 private:
  sigset_t saved_;
};

// Removes the files in `folder` and the folder (one level; for our temporary folders). Safe to
// call from a signal handler.
void remove_folder_of_files(const char* folder) noexcept;

// An io or runtime error for `path` from an errno value: full disk, quota and I/O errors are
// runtime failures (exit 1), the rest (no such folder, permission) the user's (exit 2).
error errno_error(const std::filesystem::path& path, std::string what, int err);

// Test hook: when DANCECUT_TEST_WRITE_PAUSE_S is set (seconds, 0 to 60), each write pauses that
// long after its temporary is complete and before it is renamed, so a test can interrupt it.
void pause_for_tests();

}  // namespace dancecut::detail
