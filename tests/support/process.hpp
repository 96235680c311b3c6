// Helpers shared by the tests that drive the `pelorus` binary: run a shell
// command and capture its output and exit code, start one in the background,
// wait for it, read and write files in a per-process scratch folder. Test-only; needs the
// PELORUS_BINARY_DIR definition that pel_add_gtest() sets.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace pelorus_test {

/// The pelorus binary under test (PELORUS_BIN, set by CTest, or the build tree's: the
/// environment pel_add_gtest() gives may not reach every discovered test).
inline std::string bin() {
  const char* b = std::getenv("PELORUS_BIN");
  return b && *b ? b : std::string(PELORUS_BINARY_DIR) + "/bin/pelorus";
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

/// Output and exit code of a command (`sh` in one value, for EXPECT chains).
struct Result {
  int code = -1;
  std::string out;
};

inline Result run(const std::string& cmd) {
  Result r;
  r.out = sh(cmd, &r.code);
  return r;
}

inline bool has(const Result& r, const std::string& s) {
  return r.out.find(s) != std::string::npos;
}

/// A fresh folder `<tmp>/<prefix>_<pid>_<name>` (the pid keeps parallel test binaries apart).
inline std::string scratch_dir(const std::string& prefix, const std::string& name) {
  auto d = std::filesystem::temp_directory_path() /
           (prefix + "_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

/// Writes `text` to dir/name; returns the path.
inline std::string write_file(const std::string& dir, const std::string& name,
                              const std::string& text) {
  std::string p = dir + "/" + name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

inline std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace pelorus_test
