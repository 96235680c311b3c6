// Helpers shared by the tests that drive the `pelorus` binary: run a shell
// command and capture its output and exit code, start one in the background,
// wait for it, read a file. Test-only; needs the PELORUS_BINARY_DIR definition
// that pel_add_gtest() sets.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace pelorus_test {

/// The pelorus binary under test (PELORUS_BIN, set by CTest, or the build tree's).
inline std::string bin() {
  const char* b = std::getenv("PELORUS_BIN");
  return b ? b : std::string(PELORUS_BINARY_DIR) + "/bin/pelorus";
}

/// Runs `cmd` with /bin/sh, stderr merged into the returned output.
inline std::string sh(const std::string& cmd, int* code = nullptr) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf;
  size_t n;
  while (p && (n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  int st = p ? pclose(p) : -1;
  if (code) *code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

/// Starts `cmd` with /bin/sh in the background; returns its pid.
inline pid_t spawn(const std::string& cmd) {
  pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

/// Exit code of a spawned command (-1 if it did not exit normally).
inline int wait_exit(pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

inline std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace pelorus_test
