// Opening input files in one place (include/dancecut/core/input_file.h).
#include "dancecut/core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <utility>
#include <vector>

namespace dancecut {
namespace {

struct input_identity {
  dev_t device;
  ino_t inode;
  std::string name;
};

std::mutex g_inputs_mutex;
std::vector<input_identity>& inputs() {
  static std::vector<input_identity> v;
  return v;
}

void remember(const struct stat& st, const std::filesystem::path& path) {
  const std::lock_guard lock(g_inputs_mutex);
  for (const input_identity& i : inputs()) {
    if (i.device == st.st_dev && i.inode == st.st_ino) return;
  }
  inputs().push_back({st.st_dev, st.st_ino, path.string()});
}

error open_error(const std::filesystem::path& path, std::string message) {
  return with_file(make_error(error_code::io, std::move(message)), path.string());
}

std::string folder_message(std::string_view expected) {
  return "is a folder, not a file; expected " + std::string(expected);
}

}  // namespace

result<std::string> read_input_file(const std::filesystem::path& path, std::string_view expected) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    return open_error(path,
                      std::string("cannot open ") + std::string(expected) + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    return open_error(path, std::string("cannot read the file: ") + std::strerror(err));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    return open_error(path, folder_message(expected));
  }
  std::string bytes;
  if (S_ISREG(st.st_mode) && st.st_size > 0) bytes.reserve(static_cast<std::size_t>(st.st_size));
  char block[65536];
  for (;;) {
    const ssize_t n = ::read(fd, block, sizeof block);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      return open_error(path, std::string("cannot read the file: ") + std::strerror(err));
    }
    if (n == 0) break;
    bytes.append(block, static_cast<std::size_t>(n));
  }
  remember(st, path);
  ::close(fd);
  return bytes;
}

status check_input_file(const std::filesystem::path& path, std::string_view expected) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return open_error(path,
                      std::string("cannot open ") + std::string(expected) + ": " + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) return open_error(path, folder_message(expected));
  remember(st, path);
  return ok_status();
}

void note_input_file(int fd, const std::filesystem::path& path) {
  struct stat st {};
  if (::fstat(fd, &st) == 0) remember(st, path);
}

std::optional<std::string> input_file_at(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  const std::lock_guard lock(g_inputs_mutex);
  for (const input_identity& i : inputs()) {
    if (i.device == st.st_dev && i.inode == st.st_ino) return i.name;
  }
  return std::nullopt;
}

void forget_input_files() {
  const std::lock_guard lock(g_inputs_mutex);
  inputs().clear();
}

}  // namespace dancecut
