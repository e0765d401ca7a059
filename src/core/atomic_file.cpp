#include "dancecut/core/atomic_file.h"

#include <atomic>
#include <fstream>
#include <random>
#include <system_error>

#include <unistd.h>

namespace dancecut {

namespace {
std::filesystem::path temp_path_for(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  std::random_device rd;
  auto name = path.filename().string();
  name = "." + name + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
         std::to_string(rd() % 100000u);
  return path.parent_path() / name;
}

error io_error(const std::filesystem::path& path, std::string message) {
  error e = make_error(error_code::io, std::move(message));
  e.file = path.string();
  return e;
}
}  // namespace

status write_file_atomically(const std::filesystem::path& path,
                             const std::function<status(std::ostream& out)>& write) {
  const auto tmp = temp_path_for(path);
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      return io_error(path, "cannot create the output file (does its folder exist and is it writable?)");
    }
    status st = write(out);
    if (!st) {
      out.close();
      std::filesystem::remove(tmp, ec);
      error e = std::move(st).take_error();
      if (e.file.empty()) e.file = path.string();
      return e;
    }
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp, ec);
      return io_error(path, "write failed (disk full?)");
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return io_error(path, "cannot move the finished output into place: " + ec.message());
  }
  return ok_status();
}

status write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  return write_file_atomically(path, [&](std::ostream& out) -> status {
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    return ok_status();
  });
}

}  // namespace dancecut
