// core: the rules of the atomic writer (core/atomic_file.h) and the input registry
// (core/input_file.h): temporary names within NAME_MAX, stale temporaries of dead writers,
// removal on a real SIGTERM in a child process, devices written in place, an input never replaced,
// a folder refused as an input, full-disk errors as runtime failures.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/detail/temp_files.h"
#include "dancecut/core/atomic_file.h"
#include "dancecut/core/input_file.h"

namespace dancecut {
namespace {

class output_rules : public ::testing::Test {
 protected:
  void SetUp() override {
    // A folder of its own per test: the stale clean-up runs once per folder per process.
    static int counter = 0;
    dir_ = std::filesystem::temp_directory_path() /
           ("dancecut_output_rules_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(dir_);
    forget_input_files();
  }
  void TearDown() override {
    forget_input_files();
    std::filesystem::remove_all(dir_);
  }
  std::size_t temporaries() const {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir_))
      n += detail::is_temp_name(e.path().filename().string());
    return n;
  }
  // The content of `p`, read without leaving it among the inputs.
  static std::string read(const std::filesystem::path& p) {
    auto text = read_input_file(p, "a test output");
    forget_input_files();
    return text ? *text : std::string("(unreadable)");
  }
  // A PID that is certainly not running: a child that has exited and been reaped.
  static pid_t dead_pid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;
  }
  std::filesystem::path dir_;
};

TEST_F(output_rules, temporary_names_fit_name_max_and_are_recognised) {
  for (std::size_t len : {1u, 50u, 200u, 230u, 250u, 255u}) {
    const std::string name(len, 'a');
    const auto tmp = detail::temp_path_in(dir_, name);
    EXPECT_LE(tmp.filename().string().size(), 255u) << len;
    EXPECT_TRUE(detail::is_temp_name(tmp.filename().string())) << tmp;
  }
  EXPECT_TRUE(detail::is_temp_name(".out.json.tmp-123-4-56789"));     // the naming before this version
  EXPECT_FALSE(detail::is_temp_name("out.json.tmp-dancecut-1-2-3"));  // not hidden
  EXPECT_FALSE(detail::is_temp_name(".out.json.tmp-dancecut-x-2-3"));
  EXPECT_FALSE(detail::is_temp_name(".notes.tmp-1-2"));
  EXPECT_FALSE(detail::is_temp_name(".out.json"));
}

TEST_F(output_rules, names_up_to255_characters_can_be_written) {
  for (std::size_t len : {246u, 250u, 255u}) {
    const auto p = dir_ / std::string(len, 'n');
    ASSERT_TRUE(write_file_atomically(p, "x")) << len;
    EXPECT_EQ(read(p), "x");
  }
  EXPECT_EQ(temporaries(), 0u);
}

TEST_F(output_rules, stale_temporaries_of_dead_writers_are_removed_others_kept) {
  const pid_t gone = dead_pid();
  const auto stale = dir_ / (".a.json.tmp-dancecut-" + std::to_string(gone) + "-0-ab12");
  const auto old_style = dir_ / (".b.json.tmp-" + std::to_string(gone) + "-3-12345");
  const auto alive = dir_ / (".c.json.tmp-dancecut-" + std::to_string(::getppid()) + "-0-ab12");
  const auto not_ours = dir_ / ".notes.tmp-dancecut-draft";
  for (const auto& p : {stale, old_style, alive, not_ours}) std::ofstream(p) << "x";
  // A dead PID whose file is still locked (a writer in another PID namespace): kept.
  const auto locked = dir_ / (".d.json.tmp-dancecut-" + std::to_string(gone) + "-1-ab12");
  std::ofstream(locked) << "x";
  const int fd = ::open(locked.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  const pid_t holder = ::fork();
  if (holder == 0) {  // a separate open file description, so the lock conflicts with the parent's
    const int own = ::open(locked.c_str(), O_RDONLY);
    ::flock(own, LOCK_EX);
    ::pause();
    ::_exit(0);
  }
  ::close(fd);
  for (int i = 0; i < 200; ++i) {  // wait until the child holds the lock
    const int probe = ::open(locked.c_str(), O_RDONLY);
    const bool free = ::flock(probe, LOCK_EX | LOCK_NB) == 0;
    ::close(probe);
    if (!free) break;
    ::usleep(10000);
  }
  detail::remove_stale_temps(dir_);
  ::kill(holder, SIGKILL);
  ::waitpid(holder, nullptr, 0);
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_FALSE(std::filesystem::exists(old_style));
  EXPECT_TRUE(std::filesystem::exists(alive));
  EXPECT_TRUE(std::filesystem::exists(not_ours));
  EXPECT_TRUE(std::filesystem::exists(locked));
}

TEST_F(output_rules, sigterm_during_a_write_removes_the_temporary) {
  const auto p = dir_ / "out.txt";
  ASSERT_TRUE(write_file_atomically(p, "kept"));
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(ready[0]);
    (void)write_file_atomically(p, [&](std::ostream& out) -> status {
      out << "half of it";
      out.flush();
      const char c = 1;
      (void)::write(ready[1], &c, 1);
      for (;;) ::pause();  // the parent's SIGTERM ends this
    });
    ::_exit(3);
  }
  ::close(ready[1]);
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ::close(ready[0]);
  EXPECT_EQ(temporaries(), 1u) << "the write is under way";
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), SIGTERM) << "the process still ends by the signal";
  EXPECT_EQ(temporaries(), 0u);
  EXPECT_EQ(read(p), "kept");
}

TEST_F(output_rules, an_input_is_never_replaced) {
  const auto in = dir_ / "take.bvh";
  ASSERT_TRUE(write_file_atomically(in, "HIERARCHY"));
  ASSERT_TRUE(read_input_file(in, "a BVH file"));
  std::filesystem::create_hard_link(in, dir_ / "hard.json");
  std::filesystem::create_symlink(in, dir_ / "soft.json");
  for (const auto& target : {in, dir_ / "hard.json", dir_ / "soft.json", dir_ / "." / "take.bvh"}) {
    auto st = write_file_atomically(target, "{}");
    ASSERT_FALSE(st) << target;
    EXPECT_EQ(st.error().code, error_code::usage);
    EXPECT_NE(st.error().message.find("same file as the input"), std::string::npos) << st.error().message;
  }
  EXPECT_EQ(read(in), "HIERARCHY");
  EXPECT_TRUE(std::filesystem::is_symlink(dir_ / "soft.json"));
  forget_input_files();
  EXPECT_TRUE(write_file_atomically(dir_ / "soft.json", "{}"));
  EXPECT_TRUE(std::filesystem::is_symlink(dir_ / "soft.json")) << "the link is kept, its file replaced";
  EXPECT_EQ(read(in), "{}");
}

TEST_F(output_rules, devices_and_fifos_are_written_in_place) {
  // As root, a private null device: a regression must not replace the system's /dev/null.
  std::filesystem::path null_device = "/dev/null";
  if (::geteuid() == 0 && ::mknod((dir_ / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0)
    null_device = dir_ / "null";
  ASSERT_TRUE(write_file_atomically(null_device, "nothing"));
  EXPECT_TRUE(std::filesystem::is_character_file(null_device));
  if (::access("/dev/full", W_OK) == 0) {
    auto st = write_file_atomically("/dev/full", std::string(100000, 'x'));
    ASSERT_FALSE(st);
    EXPECT_EQ(st.error().code, error_code::runtime) << st.error().message;
    EXPECT_NE(st.error().message.find("No space left"), std::string::npos) << st.error().message;
  }
  const auto fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const pid_t reader = ::fork();
  if (reader == 0) {
    std::ifstream in(fifo, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    ::_exit(s.str() == "through the pipe" ? 0 : 1);
  }
  ASSERT_TRUE(write_file_atomically(fifo, "through the pipe"));
  int status = 0;
  ::waitpid(reader, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  EXPECT_EQ(temporaries(), 0u);
}

TEST_F(output_rules, full_disk_is_a_runtime_failure_other_errors_the_users) {
  EXPECT_EQ(detail::errno_error("f", "writing failed", ENOSPC).code, error_code::runtime);
  EXPECT_EQ(detail::errno_error("f", "writing failed", EIO).code, error_code::runtime);
  EXPECT_EQ(detail::errno_error("f", "cannot create", EACCES).code, error_code::io);
  const error e = detail::errno_error("f", "cannot move the finished output into place", EISDIR);
  EXPECT_EQ(e.message, "cannot move the finished output into place: Is a directory");
}

}  // namespace
}  // namespace dancecut
