#include "dancecut/core/error.h"

namespace dancecut {

std::string error::describe() const {
  std::string s;
  if (!file.empty()) {
    s += file;
    if (line > 0) {
      s += ':' + std::to_string(line);
      if (column > 0) s += ':' + std::to_string(column);
    }
    s += ": ";
  }
  s += message;
  return s;
}

error make_error(error_code code, std::string message) {
  error e;
  e.code = code;
  e.message = std::move(message);
  return e;
}

error with_file(error e, std::string file) {
  if (e.file.empty()) e.file = std::move(file);
  return e;
}

}  // namespace dancecut
