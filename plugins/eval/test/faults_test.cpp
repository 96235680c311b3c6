// `pelorus eval` under faults: a signal to eval's own pid (what timeout, CI and
// systemd send) stops its workers and leaves a resumable folder (exit 130), and
// a run whose result says it was killed is run again on resume; a worker hung
// in a plugin that ignores SIGTERM is killed after a grace period, reported
// failed with the reason, and retried on resume.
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
#include "process.hpp"

namespace pelorus::eval {
namespace {

namespace fs = std::filesystem;

using pelorus_test::slurp;

using pelorus_test::bin;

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

// A graph whose extra node hangs in step() after taking SIGTERM away from the
// host, but only until `marker` exists (so that the retry on resume runs).
fs::path stubborn_graph(const fs::path& dir, const fs::path& marker) {
  fs::path g = dir / "stubborn.yaml";
  std::ofstream(g) << "include: " << (fs::path(PELORUS_SOURCE_DIR) / "configs/ground-truth.yaml")
                   << "\nnodes:\n  stuck:\n    plugin: org.pelorus.test.faulty\n    rate_hz: 1\n"
                   << "    params: {mode: stubborn, marker: " << marker << "}\n";
  return g;
}

std::vector<std::string> stubborn_eval(const fs::path& out, const std::vector<std::string>& more) {
  std::vector<std::string> a = {
      bin(),
      "eval",
      (fs::path(PELORUS_SOURCE_DIR) / "scenarios/basic/head_on.yaml").string(),
      "--graph",
      stubborn_graph(out, out / "stuck.marker").string(),
      "--seeds",
      "1",
      "--jobs",
      "1",
      "--duration",
      "20",
      "--out",
      out.string(),
      "--no-report",
      "--kill-after",
      "1"};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

fs::path fresh_dir(const std::string& name) {
  fs::path out = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  // The workers inherit the search path of the test plugins.
  setenv("PELORUS_PLUGIN_PATH", EVAL_TEST_PLUGIN_DIR, 1);
  return out;
}

TEST(eval_faults, WorkerHungIgnoringSigtermIsKilledAfterTheGracePeriodAndRetried) {
  fs::path out = fresh_dir("eval_faults_stubborn");
  pid_t pid = start(stubborn_eval(out, {}), out / "eval.log");
  while (!fs::exists(out / "stuck.marker"))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGTERM);  // passed on to the worker, which ignores it
  EXPECT_EQ(wait_exit(pid), 130) << slurp(out / "eval.log");
  const fs::path result = out / "runs" / "head_on_s1.json";
  ASSERT_TRUE(fs::exists(result)) << "a killed run is a failed result: " << slurp(out / "eval.log");
  Json j = Json::parse(slurp(result));
  EXPECT_EQ(j.num_or("exit_code", -1), 137);
  ASSERT_TRUE(j.find("error") && j.find("error")->is_string());
  EXPECT_NE(j.find("error")->str().find("killed with SIGKILL"), std::string::npos)
      << j.find("error")->str();
  EXPECT_NE(slurp(out / "eval.log").find("SIGKILL"), std::string::npos) << slurp(out / "eval.log");

  // Resume: the failed run is run again (the marker now lets it through).
  pid = start(stubborn_eval(out, {}), out / "resume.log");
  int rc = wait_exit(pid);
  std::string log = slurp(out / "resume.log");
  EXPECT_NE(log.find("0 already done"), std::string::npos) << log;
  j = Json::parse(slurp(result));
  EXPECT_EQ(j.num_or("exit_code", -1), 0) << log;
  EXPECT_EQ(rc, 0) << log;
  fs::remove_all(out);
}

TEST(eval_faults, RunTimeoutEndsAHungWorkerAndReportsItFailed) {
  fs::path out = fresh_dir("eval_faults_timeout");
  pid_t pid = start(stubborn_eval(out, {"--run-timeout", "2"}), out / "eval.log");
  int rc = wait_exit(pid);
  std::string log = slurp(out / "eval.log");
  EXPECT_EQ(rc, 4) << log;  // a failed run, not an interrupted suite
  Json j = Json::parse(slurp(out / "runs" / "head_on_s1.json"));
  EXPECT_EQ(j.num_or("exit_code", -1), 137) << log;
  ASSERT_TRUE(j.find("error") && j.find("error")->is_string()) << log;
  const std::string e = j.find("error")->str();
  EXPECT_NE(e.find("timed out after 2 s"), std::string::npos) << e;
  EXPECT_NE(e.find("SIGKILL"), std::string::npos) << e;
  fs::remove_all(out);
}

}  // namespace
}  // namespace pelorus::eval
