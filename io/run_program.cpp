// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/run_program.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string_view>

#include "kernel/error.h"

extern char** environ;

namespace vtm::io {
namespace {

// Closes a file descriptor when it goes out of scope.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

// Frees posix_spawn_file_actions_t when it goes out of scope.
struct FileActions {
  posix_spawn_file_actions_t actions;
  FileActions() { posix_spawn_file_actions_init(&actions); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
};

std::vector<std::string> child_environment(const RunOptions& options) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string_view entry(*e);
    const std::string_view name = entry.substr(0, entry.find('='));
    if (std::find(options.unset_env.begin(), options.unset_env.end(), name) ==
        options.unset_env.end()) {
      env.emplace_back(entry);
    }
  }
  return env;
}

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

std::string read_all(int fd) {
  std::string out;
  std::array<char, 4096> buf{};
  for (;;) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n > 0) {
      out.append(buf.data(), static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      return out;
    }
  }
}

// Like read_all, but kills the child's process group once `timeout_s` has passed; true if it
// had to.
bool read_until(int fd, pid_t group, double timeout_s, std::string& out) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s));
  std::array<char, 4096> buf{};
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      ::kill(-group, SIGKILL);
      out += read_all(fd);  // the group is gone, so the pipe ends (unless a child left it)
      return true;
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready <= 0) continue;  // timeout slice or EINTR
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n > 0) {
      out.append(buf.data(), static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      return false;
    }
  }
}

}  // namespace

ProgramResult run_program(const std::vector<std::string>& argv, const RunOptions& options) {
  VTM_REQUIRE(!argv.empty(), "run_program: argv is empty");
  VTM_REQUIRE(std::isfinite(options.timeout_s) && options.timeout_s >= 0,
              "run_program: the timeout must be finite and >= 0");
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw IoError("run_program: " + argv[0] + ": cannot create a pipe: " + std::strerror(errno));
  }
  Fd read_end(pipe_fds[0]);
  Fd write_end(pipe_fds[1]);

  FileActions fa;
  posix_spawn_file_actions_addopen(&fa.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa.actions, write_end.get(), STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&fa.actions, write_end.get(), STDERR_FILENO);

  std::vector<std::string> args = argv;
  std::vector<std::string> env = child_environment(options);
  std::vector<char*> c_args = c_strings(args);
  std::vector<char*> c_env = c_strings(env);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  if (options.timeout_s > 0) {  // a process group of its own (pgid = its pid), to kill whole
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
  }
  pid_t pid = -1;
  const int rc = ::posix_spawnp(&pid, c_args[0], &fa.actions, &attr, c_args.data(), c_env.data());
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    const bool on_path = argv[0].find('/') == std::string::npos;
    const std::string cause =
        rc == ENOENT ? (on_path ? "not found on PATH" : "no such file") : std::strerror(rc);
    throw IoError("run_program: cannot run '" + argv[0] + "': " + cause);
  }
  write_end.reset();  // the child holds the only write end now, so EOF means it is done

  ProgramResult result;
  if (options.timeout_s > 0)
    result.timed_out = read_until(read_end.get(), pid, options.timeout_s, result.output);
  else
    result.output = read_all(read_end.get());
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw IoError("run_program: waitpid failed for '" + argv[0] + "'");
  }
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
  }
  return result;
}

}  // namespace vtm::io
