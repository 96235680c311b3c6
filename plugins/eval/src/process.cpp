#include "pelorus/eval/process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace pelorus::eval {

namespace {

// Children alive now, so that a signal to eval reaches them too (a kill of
// eval's own pid, as timeout/CI/systemd send, does not reach its workers).
constexpr int kSlots = 256;
std::atomic<pid_t> g_children[kSlots];
std::atomic<bool> g_stop{false};

void remember(pid_t pid) {
  for (auto& s : g_children) {
    pid_t none = 0;
    if (s.compare_exchange_strong(none, pid)) return;
  }
}
void forget(pid_t pid) {
  for (auto& s : g_children) {
    pid_t p = pid;
    if (s.compare_exchange_strong(p, 0)) return;
  }
}

void on_stop(int) {
  g_stop.store(true);
  for (auto& s : g_children)
    if (pid_t p = s.load(); p > 0) kill(p, SIGTERM);  // a run then flushes its recording
}

struct FileActions {
  posix_spawn_file_actions_t fa;
  FileActions() { posix_spawn_file_actions_init(&fa); }
  ~FileActions() { posix_spawn_file_actions_destroy(&fa); }
};

pid_t spawn(const std::vector<std::string>& argv, posix_spawn_file_actions_t* fa) {
  if (argv.empty()) throw std::runtime_error("empty command line");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (g_stop.load()) return -1;
  int rc = posix_spawn(&pid, argv[0].c_str(), fa, nullptr, args.data(), environ);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  remember(pid);
  // A signal that came between the check above and remember() is forwarded here.
  if (g_stop.load()) kill(pid, SIGTERM);
  return pid;
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 127;
}

int wait_for(pid_t pid) {
  if (pid < 0) return 130;  // not started: the suite is stopping
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      forget(pid);
      return 127;
    }
  }
  forget(pid);
  return exit_code_of(status);
}

std::string seconds_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g s", s);
  return b;
}

// As wait_for, but a child that outlives its time limit gets SIGTERM, and one
// that is still there `kill_after_s` after a SIGTERM (its own limit's or the
// one a stop of the suite sent) gets SIGKILL: a plugin hung in a call that
// ignores SIGTERM must not hold the suite forever.
int wait_watched(pid_t pid, const Watchdog& w, std::string* why) {
  if (pid < 0) return 130;
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  std::optional<clock::time_point> term_at;
  std::string reason;
  auto secs = [](clock::duration d) { return std::chrono::duration<double>(d).count(); };
  for (;;) {
    int status = 0;
    pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) {
      forget(pid);
      if (why) *why = reason;
      return exit_code_of(status);
    }
    if (r < 0 && errno != EINTR) {
      forget(pid);
      return 127;
    }
    const auto now = clock::now();
    if (!term_at && g_stop.load()) {
      term_at = now;  // on_stop() sent the SIGTERM
      reason = "stopped by a signal to eval";
    }
    if (!term_at && w.timeout_s > 0 && secs(now - start) > w.timeout_s) {
      kill(pid, SIGTERM);
      term_at = now;
      reason = "timed out after " + seconds_text(w.timeout_s) + " (--run-timeout)";
    }
    if (term_at && reason.find("SIGKILL") == std::string::npos &&
        secs(now - *term_at) > w.kill_after_s) {
      kill(pid, SIGKILL);
      reason += "; still running " + seconds_text(w.kill_after_s) +
                " after SIGTERM (hung in a plugin?): killed with SIGKILL (--kill-after)";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

void install_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() {
  return g_stop.load();
}

int run_process(const std::vector<std::string>& argv, const std::string& log_path) {
  FileActions f;
  if (!log_path.empty()) {
    posix_spawn_file_actions_addopen(&f.fa, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                     0644);
    posix_spawn_file_actions_adddup2(&f.fa, 1, 2);
  }
  return wait_for(spawn(argv, &f.fa));
}

int run_process(const std::vector<std::string>& argv, const std::string& log_path,
                const Watchdog& watchdog, std::string* killed) {
  if (killed) killed->clear();
  FileActions f;
  if (!log_path.empty()) {
    posix_spawn_file_actions_addopen(&f.fa, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                     0644);
    posix_spawn_file_actions_adddup2(&f.fa, 1, 2);
  }
  std::string why;
  int rc = wait_watched(spawn(argv, &f.fa), watchdog, &why);
  // Only a SIGTERM or SIGKILL of ours explains the exit; a run that stopped
  // cleanly on the suite's SIGTERM exits 130 as before.
  if (killed && (rc == 128 + SIGKILL || why.find("--run-timeout") != std::string::npos))
    *killed = why;
  return rc;
}

int run_process_lines(const std::vector<std::string>& argv,
                      const std::function<void(const std::string&)>& on_line,
                      const std::string& stderr_path) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  FileActions f;
  posix_spawn_file_actions_adddup2(&f.fa, fds[1], 1);
  posix_spawn_file_actions_addopen(&f.fa, 2,
                                   stderr_path.empty() ? "/dev/null" : stderr_path.c_str(),
                                   O_WRONLY | O_CREAT | O_APPEND, 0644);
  pid_t pid;
  try {
    pid = spawn(argv, &f.fa);
  } catch (...) {
    close(fds[0]);
    close(fds[1]);
    throw;
  }
  close(fds[1]);
  std::string buf;
  char chunk[1 << 16];
  std::exception_ptr failure;
  for (;;) {
    ssize_t n = read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    buf.append(chunk, size_t(n));
    size_t start = 0, nl;
    while ((nl = buf.find('\n', start)) != std::string::npos) {
      if (!failure) {
        try {
          on_line(buf.substr(start, nl - start));
        } catch (...) {
          // Keep draining so the child is not blocked on a full pipe.
          failure = std::current_exception();
        }
      }
      start = nl + 1;
    }
    buf.erase(0, start);
  }
  close(fds[0]);
  int rc = wait_for(pid);
  if (failure) std::rethrow_exception(failure);
  if (!buf.empty()) on_line(buf);
  return rc;
}

}  // namespace pelorus::eval
