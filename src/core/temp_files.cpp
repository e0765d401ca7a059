// Temporary files of the atomic writer: names, removal on signals, stale clean-up
// (src/core/detail/temp_files.h).
#include "core/detail/temp_files.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <random>
#include <set>
#include <thread>

namespace dancecut::detail {
namespace {

constexpr std::string_view k_marker = ".tmp-dancecut-";
constexpr std::size_t k_name_max = 255;  // NAME_MAX on Linux file systems
constexpr int k_signals[] = {SIGINT, SIGTERM, SIGHUP};

// The paths to remove on a signal: a list that only grows (nodes are never freed or reused, so the
// handler can walk it at any moment without a lock); a node is switched off when its file is
// renamed into place or removed.
struct node {
  node* next = nullptr;
  std::atomic<bool> active{true};
  remove_on_signal::kind what = remove_on_signal::kind::file;
  char* path = nullptr;  // absolute, NUL-terminated, never changed once published
};
std::atomic<node*> g_head{nullptr};
std::once_flag g_install_once;

extern "C" void on_terminating_signal(int sig) {
  const int saved = errno;
  for (node* n = g_head.load(std::memory_order_acquire); n != nullptr; n = n->next) {
    if (!n->active.load(std::memory_order_acquire)) continue;
    switch (n->what) {
      case remove_on_signal::kind::file:
        ::unlink(n->path);
        break;
      case remove_on_signal::kind::folder_of_files:
        remove_folder_of_files(n->path);
        break;
      case remove_on_signal::kind::empty_folder:
        ::rmdir(n->path);
        break;
    }
  }
  errno = saved;
  // SA_RESETHAND restored the default action: raise it again so the process ends by this signal
  // (it is delivered when the handler returns and the mask is restored).
  ::raise(sig);
}

void install_handlers() {
  for (int sig : k_signals) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0) continue;
    if ((old.sa_flags & SA_SIGINFO) != 0 || old.sa_handler != SIG_DFL) continue;  // not ours to replace
    struct sigaction sa {};
    sa.sa_handler = on_terminating_signal;
    sigemptyset(&sa.sa_mask);
    for (int other : k_signals) sigaddset(&sa.sa_mask, other);
    sa.sa_flags = static_cast<int>(SA_RESETHAND);  // 0x80000000 is an unsigned literal; sa_flags is int
    ::sigaction(sig, &sa, nullptr);
  }
}

// Parses "PID-N-RAND" (decimal, decimal, hex or decimal) at the end of a name; returns the PID or 0.
long parse_owner(std::string_view tail) {
  long pid = 0;
  const char* p = tail.data();
  const char* end = tail.data() + tail.size();
  auto r = std::from_chars(p, end, pid);
  if (r.ec != std::errc{} || pid <= 0 || r.ptr == end || *r.ptr != '-') return 0;
  unsigned long long n = 0;
  r = std::from_chars(r.ptr + 1, end, n);
  if (r.ec != std::errc{} || r.ptr == end || *r.ptr != '-') return 0;
  r = std::from_chars(r.ptr + 1, end, n, 16);
  if (r.ec != std::errc{} || r.ptr != end) return 0;
  return pid;
}

// The owner PID of a temporary name, 0 when the name is not ours.
long owner_of(std::string_view name) {
  if (name.size() < 2 || name[0] != '.') return 0;
  if (const auto at = name.rfind(k_marker); at != std::string_view::npos && at > 0) {
    return parse_owner(name.substr(at + k_marker.size()));
  }
  // The naming before the marker: ".NAME.tmp-PID-N-RAND" (decimal RAND).
  if (const auto at = name.rfind(".tmp-"); at != std::string_view::npos && at > 1) {
    return parse_owner(name.substr(at + 5));
  }
  return 0;
}

bool process_is_gone(long pid) { return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

// True when no process holds the writer's lock on `name` in the folder `dir_fd`.
bool unlocked(int dir_fd, const char* name) {
  const int fd = ::openat(dir_fd, name, O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return false;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);
  return free;
}

struct linux_dirent64 {
  ino64_t d_ino;
  off64_t d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[1];  // NUL-terminated, as long as d_reclen allows
};

}  // namespace

std::filesystem::path temp_path_in(const std::filesystem::path& folder, std::string_view name) {
  static std::atomic<unsigned> counter{0};
  thread_local std::minstd_rand rng{std::random_device{}()};
  char hex[16];
  const auto r = std::to_chars(hex, hex + sizeof hex, static_cast<unsigned long>(rng() & 0xffffffu), 16);
  const std::string suffix = std::string(k_marker) + std::to_string(::getpid()) + "-" +
                             std::to_string(counter.fetch_add(1)) + "-" + std::string(hex, r.ptr);
  std::string base(name);
  const std::size_t room = k_name_max - 1 - suffix.size();
  if (base.size() > room) {
    std::size_t cut = room;
    while (cut > 0 && (static_cast<unsigned char>(base[cut]) & 0xC0u) == 0x80u)
      --cut;  // whole UTF-8 characters
    base.resize(cut);
  }
  return folder / ("." + base + suffix);
}

bool is_temp_name(std::string_view file_name) { return owner_of(file_name) != 0; }

void remove_stale_temps(const std::filesystem::path& folder) {
  static std::mutex mutex;
  static std::set<std::string> done;
  const std::string key = folder.empty() ? std::string(".") : folder.string();
  {
    const std::lock_guard lock(mutex);
    if (!done.insert(key).second) return;
  }
  DIR* dir = ::opendir(key.c_str());
  if (dir == nullptr) return;
  const int dir_fd = ::dirfd(dir);
  const long self = ::getpid();
  while (const dirent* e = ::readdir(dir)) {
    const long pid = owner_of(e->d_name);
    if (pid == 0 || pid == self || !process_is_gone(pid) || !unlocked(dir_fd, e->d_name)) continue;
    struct stat st {};
    if (::fstatat(dir_fd, e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0) continue;
    if (S_ISREG(st.st_mode)) {
      ::unlinkat(dir_fd, e->d_name, 0);
    } else if (S_ISDIR(st.st_mode)) {
      remove_folder_of_files((key + "/" + e->d_name).c_str());
    }
  }
  ::closedir(dir);
}

remove_on_signal::remove_on_signal(const std::filesystem::path& path, kind what) {
  std::call_once(g_install_once, install_handlers);
  std::error_code ec;
  std::string full = std::filesystem::absolute(path, ec).string();
  if (ec) full = path.string();
  auto* n = new node;  // never freed: the handler may be reading it (see node)
  n->what = what;
  n->path = new char[full.size() + 1];
  std::memcpy(n->path, full.c_str(), full.size() + 1);
  node* head = g_head.load(std::memory_order_relaxed);
  do {
    n->next = head;
  } while (!g_head.compare_exchange_weak(head, n, std::memory_order_release, std::memory_order_relaxed));
  node_ = n;
}

remove_on_signal::~remove_on_signal() { release(); }

void remove_on_signal::release() {
  if (node_ != nullptr) static_cast<node*>(node_)->active.store(false, std::memory_order_release);
  node_ = nullptr;
}

signals_blocked::signals_blocked() {
  sigset_t set;
  sigemptyset(&set);
  for (int sig : k_signals) sigaddset(&set, sig);
  ::pthread_sigmask(SIG_BLOCK, &set, &saved_);
}

signals_blocked::~signals_blocked() { ::pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }

void remove_folder_of_files(const char* folder) noexcept {
  const int fd = ::open(folder, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd >= 0) {
    alignas(linux_dirent64) char buffer[4096];
    // Read from the start again after each pass that removed something, until a pass finds
    // nothing left (removing entries while reading a folder may skip some).
    for (bool removed = true; removed;) {
      removed = false;
      ::lseek(fd, 0, SEEK_SET);
      for (;;) {
        const long got = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
        if (got <= 0) break;
        for (long at = 0; at < got;) {
          const auto* e = reinterpret_cast<const linux_dirent64*>(buffer + at);
          at += e->d_reclen;
          const char* n = e->d_name;
          if (n[0] == '.' && (n[1] == '\0' || (n[1] == '.' && n[2] == '\0'))) continue;
          if (::unlinkat(fd, n, 0) == 0) removed = true;
        }
      }
    }
    ::close(fd);
  }
  ::rmdir(folder);
}

error errno_error(const std::filesystem::path& path, std::string what, int err) {
  const bool system = err == ENOSPC || err == EDQUOT || err == EIO || err == EFBIG || err == ENOMEM;
  std::string message = std::move(what) + ": " + std::strerror(err);
  if (err == ENOSPC || err == EDQUOT) message += " (the disk is full; free some space and run again)";
  return with_file(make_error(system ? error_code::runtime : error_code::io, std::move(message)),
                   path.string());
}

void pause_for_tests() {
  static const double seconds = [] {
    const char* v = std::getenv("DANCECUT_TEST_WRITE_PAUSE_S");
    if (v == nullptr) return 0.0;
    char* end = nullptr;
    const double s = std::strtod(v, &end);
    return end != v && s > 0.0 && s <= 60.0 ? s : 0.0;
  }();
  if (seconds > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

}  // namespace dancecut::detail
