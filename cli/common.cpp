#include "common.h"

#include <iostream>

#include <unistd.h>

#include "dancecut/core/atomic_file.h"

namespace dancecut::cli {

bool stdout_is_terminal() { return ::isatty(STDOUT_FILENO) == 1; }

void write_output(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const auto body = [&](std::ostream& out) -> status {
    write(out);
    return ok_status();
  };
  if (path.empty() || path == "-") {
    check(write_to_stdout(body));
    return;
  }
  check(write_file_atomically(path, body));
}

const char* version_string() { return "0.1.0"; }

}  // namespace dancecut::cli
