// `pelorus eval` under faults: a signal to eval's own pid (what timeout, CI and
// systemd send) stops its workers and leaves a resumable folder (exit 130), and
// a run whose result says it was killed is run again on resume.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "pelorus/eval/json.hpp"

namespace pelorus::eval {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string bin() {
  const char* b = std::getenv("PELORUS_BIN");
  return b && *b ? b : EVAL_PELORUS_BIN;
}

pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  pid_t pid = fork();
  if (pid == 0) {
    FILE* f = std::freopen(log.c_str(), "w", stdout);
    (void)f;
    dup2(fileno(stdout), 2);
    std::vector<char*> a;
    for (const auto& s : args) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execv(a[0], a.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

TEST(eval_faults, SigtermToEvalStopsItsWorkersAndResumeRetriesKilledRuns) {
  fs::path src = PELORUS_SOURCE_DIR;
  fs::path out = fs::temp_directory_path() / ("eval_faults_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  const std::string scenario = (src / "scenarios/basic/head_on.yaml").string();
  const std::string graph = (src / "configs/ground-truth.yaml").string();
  // Paced at real time, so that the run is still going when the signal comes.
  pid_t pid = start({bin(), "eval", scenario, "--graph", graph, "--seeds", "1", "--jobs", "1",
                     "--set", "clock.realtime_factor=1", "--out", out.string(), "--no-report"},
                    out / "eval.log");
  const fs::path rec = out / "runs" / "head_on_s1.mcap";
  while (!fs::exists(rec) || fs::file_size(rec) < 2000)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 130) << slurp(out / "eval.log");
  EXPECT_FALSE(fs::exists(out / "runs" / "head_on_s1.json")) << "an interrupted run is no result";
  // The worker stopped too and closed its recording (it is complete, not cut off).
  std::string list;
  {
    FILE* p = popen((bin() + " export " + rec.string() + " --list 2>&1").c_str(), "r");
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) list.append(buf, n);
    pclose(p);
  }
  EXPECT_NE(list.find("complete, data CRC verified"), std::string::npos) << list;

  // A result file from a run killed by SIGKILL: resume must run it again.
  std::ofstream(out / "runs" / "head_on_s1.json")
      << R"J({"name": "head_on_s1", "exit_code": 137, "error": "run failed (exit 137)"})J";
  pid = start({bin(), "eval", scenario, "--graph", graph, "--seeds", "1", "--jobs", "1",
               "--duration", "20", "--out", out.string(), "--no-report"},
              out / "resume.log");
  int rc = wait_exit(pid);
  std::string log = slurp(out / "resume.log");
  EXPECT_NE(log.find("0 already done"), std::string::npos) << log;
  Json j = Json::parse(slurp(out / "runs" / "head_on_s1.json"));
  EXPECT_EQ(j.num_or("exit_code", -1), 0) << log;
  EXPECT_EQ(rc, 0) << log;
  fs::remove_all(out);
}

}  // namespace
}  // namespace pelorus::eval
