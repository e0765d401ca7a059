#include "dancecut/core/atomic_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <optional>
#include <streambuf>
#include <string>
#include <system_error>

#include "core/detail/temp_files.h"
#include "dancecut/core/input_file.h"

namespace dancecut {

namespace {

// An output stream buffer on a file descriptor that remembers the first write error's errno
// (std::ofstream loses it, which made a failed write read "Success").
class fd_buffer final : public std::streambuf {
 public:
  explicit fd_buffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
  int error() const { return error_; }
  // Writes what is buffered; false (and error() set) when a write failed.
  bool drain() { return sync() == 0; }

 protected:
  int_type overflow(int_type ch) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  int sync() override {
    if (error_ != 0) return -1;
    const char* p = pbase();
    while (p < pptr()) {
      const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return -1;
      }
      p += n;
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return 0;
  }

 private:
  int fd_;
  int error_ = 0;
  char buffer_[65536];
};

error usage_error(const std::filesystem::path& path, std::string message) {
  return with_file(make_error(error_code::usage, std::move(message)), path.string());
}

// Runs `write` on a stream over `fd`; the error (with `path` as its file) when it or a write failed.
status write_through(int fd, const std::filesystem::path& path, const std::string& what,
                     const std::function<status(std::ostream& out)>& write) {
  fd_buffer buffer(fd);
  std::ostream out(&buffer);
  status st = write(out);
  if (!st) return with_file(std::move(st).take_error(), path.string());
  out.flush();
  if (!buffer.drain() || !out) {
    return detail::errno_error(path, what, buffer.error() != 0 ? buffer.error() : EIO);
  }
  return ok_status();
}

// The descriptor a name of a standard stream means, if it is one.
std::optional<int> standard_stream(const std::filesystem::path& path) {
  const std::string s = path.string();
  if (s == "/dev/stdout") return STDOUT_FILENO;
  if (s == "/dev/stderr") return STDERR_FILENO;
  for (std::string_view prefix : {std::string_view("/dev/fd/"), std::string_view("/proc/self/fd/")}) {
    if (s.size() > prefix.size() && s.compare(0, prefix.size(), prefix) == 0) {
      int fd = -1;
      const auto r = std::from_chars(s.data() + prefix.size(), s.data() + s.size(), fd);
      if (r.ec == std::errc{} && r.ptr == s.data() + s.size() && fd >= 0) return fd;
    }
  }
  return std::nullopt;
}

status write_in_place(const std::filesystem::path& path,
                      const std::function<status(std::ostream& out)>& write) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return detail::errno_error(path, "cannot open the output for writing", errno);
  status st = write_through(fd, path, "writing failed", write);
  if (::close(fd) != 0 && st) return detail::errno_error(path, "writing failed", errno);
  return st;
}

}  // namespace

status write_file_atomically(const std::filesystem::path& path,
                             const std::function<status(std::ostream& out)>& write) {
  if (path.empty()) return usage_error(path, "the output file name is empty");
  if (const auto fd = standard_stream(path)) {
    std::fflush(nullptr);  // what stdio holds for that stream goes first
    return write_through(*fd, path, "writing failed", write);
  }
  std::filesystem::path target = path;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      return with_file(make_error(error_code::io, "is a folder; expected a file name for the output"),
                       path.string());
    }
    if (!S_ISREG(st.st_mode)) return write_in_place(path, write);  // a device or FIFO: never replaced
    if (const auto input = input_file_at(path)) {
      return usage_error(path, "is the same file as the input " + *input +
                                   "; writing would replace it. Write the output to another file");
    }
    struct stat link {};
    if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
      std::error_code ec;
      auto resolved = std::filesystem::canonical(path, ec);
      if (!ec) target = std::move(resolved);  // replace the file, keep the link
    }
  }
  const std::filesystem::path folder =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  detail::remove_stale_temps(folder);
  const auto tmp = detail::temp_path_in(folder, target.filename().string());
  // Watched before it exists, so a signal cannot come between its creation and the watch.
  detail::remove_on_signal guard(tmp, detail::remove_on_signal::kind::file);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int err = errno;
    if (err == ENOENT)
      return detail::errno_error(path, "cannot create the output: its folder does not exist", err);
    return detail::errno_error(path, "cannot create the output in its folder", err);
  }
  ::flock(fd, LOCK_EX);  // tells a later run that this temporary's writer is alive
  if (S_ISREG(st.st_mode)) ::fchmod(fd, st.st_mode & 07777);  // a replaced file keeps its permissions
  status written = write_through(fd, path, "writing failed", write);
  if (written) detail::pause_for_tests();
  if (::close(fd) != 0 && written) written = detail::errno_error(path, "writing failed", errno);
  if (!written) {
    ::unlink(tmp.c_str());
    return written;
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;  // before unlink can change it
    ::unlink(tmp.c_str());
    return detail::errno_error(path, "cannot move the finished output into place", err);
  }
  guard.release();
  return ok_status();
}

status write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  return write_file_atomically(path, [&](std::ostream& out) -> status {
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    return ok_status();
  });
}

status write_to_stdout(const std::function<status(std::ostream& out)>& write) {
  std::fflush(nullptr);
  status st = write_through(STDOUT_FILENO, "", "cannot write to standard output", write);
  if (!st) {
    error e = std::move(st).take_error();
    if (e.code == error_code::io)
      e.code = error_code::runtime;  // a closed pipe, a full disk: not the input's fault
    return e;
  }
  return st;
}

}  // namespace dancecut
