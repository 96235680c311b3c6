// Campaigns beyond one machine: the shards of `pelorus eval --shard K/N` cover
// the run list exactly once whatever the order of the inputs, `pelorus eval
// merge` of the shards equals the single-machine campaign (run JSON, summary,
// plan and report byte for byte apart from wall times), a missing shard is
// named, and a shard resumes. With root and Debian's slurm-wlm + munge, a real
// single-node Slurm cluster runs the campaign as a 4-task job array with a
// merge job, including a task that fails and is re-submitted with --resume.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "pelorus/eval/process.hpp"
#include "pelorus/eval/suite.hpp"
#include "process.hpp"

namespace pelorus::eval {
namespace {

namespace fs = std::filesystem;

using pelorus_test::slurp;

// The file without its wall-time lines (the only thing that may differ).
std::string without_wall_times(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("\"wall_time_s\"") == std::string::npos) out += line + "\n";
  return out;
}

std::set<std::string> files_in(const fs::path& d) {
  std::set<std::string> s;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(d, ec)) s.insert(e.path().filename().string());
  return s;
}

// Every suite-level output and every run's JSON, log-free files and plots of
// `got` equal those of `want` (runs/*.log hold timing-free worker output too,
// but only their presence is part of the contract).
void expect_same_campaign(const fs::path& want, const fs::path& got) {
  // Every suite-level file of the local campaign (summary.json, plan.json,
  // report.html and whatever else eval's end writes), none forgotten by merge.
  size_t suite_files = 0;
  for (const auto& f : files_in(want)) {
    if (!fs::is_regular_file(want / f)) continue;
    ++suite_files;
    ASSERT_TRUE(fs::exists(got / f)) << (got / f) << " missing";
    EXPECT_EQ(without_wall_times(want / f), without_wall_times(got / f)) << f;
  }
  EXPECT_GE(suite_files, 3u);
  EXPECT_TRUE(fs::exists(got / "summary.json"));
  EXPECT_EQ(files_in(want / "runs"), files_in(got / "runs"));
  EXPECT_EQ(files_in(want / "plots"), files_in(got / "plots"));
  for (const auto& f : files_in(want / "runs")) {
    if (fs::path(f).extension() == ".json") {
      EXPECT_EQ(without_wall_times(want / "runs" / f), without_wall_times(got / "runs" / f)) << f;
    } else if (fs::path(f).extension() == ".mcap") {
      EXPECT_EQ(slurp(want / "runs" / f), slurp(got / "runs" / f)) << f << " differs";
    }
  }
  for (const auto& f : files_in(want / "plots")) {
    if (fs::path(f).extension() == ".svg") {
      EXPECT_EQ(slurp(want / "plots" / f), slurp(got / "plots" / f)) << f;
    }
  }
}

std::vector<std::string> names_for_test() {
  std::vector<std::string> n;
  for (int s = 0; s < 7; ++s)
    for (int seed = 1; seed <= 5; ++seed)
      n.push_back("scenario" + std::to_string(s) + "_s" + std::to_string(seed));
  return n;
}

TEST(eval_shard, SlicesPartitionTheRunsEvenly) {
  const auto names = names_for_test();
  for (int n : {1, 2, 3, 4, 8, 35, 50}) {
    std::vector<int> count(names.size(), 0);
    size_t smallest = names.size(), largest = 0;
    for (int k = 1; k <= n; ++k) {
      auto idx = shard_indices(names, k, n);
      smallest = std::min(smallest, idx.size());
      largest = std::max(largest, idx.size());
      for (size_t i : idx) ++count.at(i);
    }
    for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(count[i], 1) << names[i] << " n=" << n;
    EXPECT_LE(largest - smallest, 1u) << "n=" << n;
  }
}

TEST(eval_shard, SlicesDependOnTheNamesNotOnTheirOrder) {
  auto names = names_for_test();
  auto shuffled = names;
  std::mt19937 rng(7);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  for (int k = 1; k <= 4; ++k) {
    std::set<std::string> a, b;
    for (size_t i : shard_indices(names, k, 4)) a.insert(names[i]);
    for (size_t i : shard_indices(shuffled, k, 4)) b.insert(shuffled[i]);
    EXPECT_EQ(a, b) << "shard " << k;
  }
  // Not simply consecutive blocks or every N-th scenario: the seeds of one
  // scenario (similar in cost) land in more than one shard.
  std::set<int> shards_of_scenario0;
  for (int k = 1; k <= 4; ++k)
    for (size_t i : shard_indices(names, k, 4))
      if (names[i].rfind("scenario0_", 0) == 0) shards_of_scenario0.insert(k);
  EXPECT_GT(shards_of_scenario0.size(), 1u);
}

TEST(eval_shard, BadShardOptionIsRefused) {
  for (const char* v : {"0/4", "5/4", "4", "1/0", "a/b", "1/4x", "-1/4", "1.5/4", ""}) {
    int k = 0, n = 0;
    EXPECT_THROW(parse_shard_option(v, k, n), std::invalid_argument) << v;
  }
  int k = 0, n = 0;
  parse_shard_option("3/8", k, n);
  EXPECT_EQ(k, 3);
  EXPECT_EQ(n, 8);
  bool help = false;
  EXPECT_THROW(parse_eval_args({"a.yaml", "--out", "x", "--shard", "1/2", "--slurm"}, help),
               std::invalid_argument);
  EXPECT_THROW(parse_eval_args({"a.yaml", "--out", "x", "--partition", "p"}, help),
               std::invalid_argument);
  EXPECT_THROW(parse_eval_args({"a.yaml", "--out", "x", "--slurm", "--time", "1 h"}, help),
               std::invalid_argument);
}

// Two short basic encounters x 2 seeds with ground-truth obstacles, 60 s each.
class eval_campaign : public ::testing::Test {
 protected:
  // Per process: CTest may run these tests in parallel, each in its own process.
  static fs::path root() {
    return fs::temp_directory_path() / ("eval_shard_test." + std::to_string(getpid()));
  }
  static std::string bin() { return pelorus_test::bin(); }
  static std::vector<std::string> eval_args(const fs::path& out) {
    fs::path src = PELORUS_SOURCE_DIR;
    return {bin(),
            "eval",
            (src / "scenarios/basic/head_on.yaml").string(),
            (src / "scenarios/basic/crossing_give_way.yaml").string(),
            "--graph",
            (src / "configs/ground-truth.yaml").string(),
            "--seeds",
            "2",
            "--duration",
            "60",
            "--jobs",
            "1",
            "--out",
            out.string()};
  }
  // The single-machine campaign every distributed one is compared with; the
  // folders end in the same name because the report's title is that name.
  static fs::path local() { return root() / "local" / "campaign"; }
  static void SetUpTestSuite() {
    fs::remove_all(root());
    fs::create_directories(local());
    int rc = run_process(eval_args(local()), (root() / "local.log").string());
    ASSERT_EQ(rc, 0) << slurp(root() / "local.log");
  }
  static void TearDownTestSuite() {
    if (!std::getenv("PELORUS_KEEP_TEST_OUTPUT")) fs::remove_all(root());
  }
};

TEST_F(eval_campaign, MergedShardsEqualTheLocalCampaign) {
  std::vector<fs::path> shards;
  for (int k = 1; k <= 4; ++k) shards.push_back(root() / "shards" / std::to_string(k));
  auto run_shard = [&](int k) {
    auto a = eval_args(shards[k - 1]);
    a.push_back("--shard");
    a.push_back(std::to_string(k) + "/4");
    fs::path log = root() / ("shard" + std::to_string(k) + ".log");
    fs::remove(log);
    const int rc = run_process(a, log.string());
    return std::make_pair(rc, slurp(log));
  };
  size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    auto [rc, log] = run_shard(k);
    ASSERT_EQ(rc, 0) << log;
    EXPECT_FALSE(fs::exists(shards[k - 1] / "summary.json")) << "a shard writes no summary";
    Json st = Json::parse(slurp(shards[k - 1] / "shards" / (std::to_string(k) + "-of-4.json")));
    EXPECT_TRUE(st.find("complete")->boolean());
    total += st.find("runs")->items().size();
  }
  // Shard 4 has not run: the merge names it and says the runs are not run.
  fs::path merged = root() / "merged" / "campaign";
  std::vector<std::string> m = {bin(), "eval", "merge"};
  for (const auto& s : shards) m.push_back(s.string());
  m.push_back("--out");
  m.push_back(merged.string());
  fs::path mlog = root() / "merge.log";
  EXPECT_EQ(run_process(m, mlog.string()), 4) << slurp(mlog);
  EXPECT_NE(slurp(merged / "summary.json").find("it belongs to shard 4/4"), std::string::npos)
      << slurp(merged / "summary.json");

  auto [rc4, log4] = run_shard(4);
  ASSERT_EQ(rc4, 0) << log4;
  total += Json::parse(slurp(shards[3] / "shards" / "4-of-4.json")).find("runs")->items().size();
  EXPECT_EQ(total, 4u);
  ASSERT_EQ(run_process(m, mlog.string()), 0) << slurp(mlog);
  expect_same_campaign(local(), merged);

  // A shard run again resumes: nothing is re-run.
  auto [rc, log] = run_shard(2);
  EXPECT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("1 already done"), std::string::npos) << log;
}

TEST_F(eval_campaign, MergeRefusesFoldersOfAnotherCampaign) {
  fs::path other = root() / "other";
  auto a = eval_args(other);
  a[7] = "1";  // --seeds 1: other runs
  a.push_back("--shard");
  a.push_back("1/4");
  ASSERT_EQ(run_process(a, (root() / "other.log").string()), 0) << slurp(root() / "other.log");
  fs::path log = root() / "merge_other.log";
  EXPECT_EQ(run_process({bin(), "eval", "merge", local().string(), other.string(), "--out",
                         (root() / "bad").string()},
                        log.string()),
            1);
  EXPECT_NE(slurp(log).find("lists other runs than"), std::string::npos) << slurp(log);
  EXPECT_EQ(run_process({bin(), "eval", "merge", (root() / "nothing").string(), "--out",
                         (root() / "bad").string()},
                        log.string()),
            1);
  EXPECT_NE(slurp(log).find("plan.json"), std::string::npos) << slurp(log);
}

// Starts the test cluster and stops every daemon it started when it goes out
// of scope, also when an assertion fails.
struct SlurmCluster {
  fs::path dir, script;
  bool started = false;
  std::string log;
  explicit SlurmCluster(const fs::path& d) : dir(d) {
    script = fs::path(PELORUS_SOURCE_DIR) / "plugins/eval/test/slurm_cluster.sh";
    fs::remove_all(dir);
    fs::create_directories(dir);
    started = run_process({script.string(), "start", dir.string(), "2"},
                          (dir.string() + ".start.log")) == 0;
    log = slurp(dir.string() + ".start.log");
  }
  ~SlurmCluster() {
    run_process({script.string(), "stop", dir.string()}, dir.string() + ".stop.log");
  }
};

std::string missing_slurm_program() {
  for (const char* p : {"munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "python3"}) {
    bool found = false;
    std::stringstream path(std::getenv("PATH") ? std::getenv("PATH") : "");
    std::string d;
    while (std::getline(path, d, ':'))
      if (access((fs::path(d) / p).c_str(), X_OK) == 0) found = true;
    for (const char* sbin : {"/usr/sbin", "/sbin"})
      if (access((fs::path(sbin) / p).c_str(), X_OK) == 0) found = true;
    if (!found) return p;
  }
  return "";
}

TEST_F(eval_campaign, SlurmJobArrayOnASingleNodeClusterEqualsTheLocalCampaign) {
  if (geteuid() != 0)
    GTEST_SKIP() << "needs root: the test starts its own slurmctld, slurmd and munged";
  if (auto p = missing_slurm_program(); !p.empty())
    GTEST_SKIP() << p << " not found: install Debian's slurm-wlm and munge (.ci/run does)";
  SlurmCluster cluster(root() / "cluster");
  ASSERT_TRUE(cluster.started) << cluster.log << slurp(cluster.dir / "log" / "slurmctld.log")
                               << slurp(cluster.dir / "log" / "slurmd.log");
  setenv("SLURM_CONF", (cluster.dir / "slurm.conf").c_str(), 1);
  fs::path out = root() / "slurm" / "campaign";
  fs::create_directories(out / "runs");
  auto a = eval_args(out);
  for (const char* x : {"--slurm", "--array-size", "4", "--time", "00:10:00", "--wait"})
    a.push_back(x);

  // One task fails: a folder where a run's JSON belongs makes its shard
  // incomplete; the merge job must not run and the failed shard is named.
  const Json plan = Json::parse(slurp(local() / "plan.json"));
  const std::string victim = plan.find("runs")->items()[0].find("name")->str();
  std::vector<std::string> names;
  for (const auto& r : plan.find("runs")->items()) names.push_back(r.find("name")->str());
  int victim_shard = 0;
  for (int k = 1; k <= 4; ++k)
    for (size_t i : shard_indices(names, k, 4))
      if (names[i] == victim) victim_shard = k;
  ASSERT_GT(victim_shard, 0);
  fs::create_directories(out / "runs" / (victim + ".json"));

  fs::path log1 = root() / "slurm1.log";
  EXPECT_EQ(run_process(a, log1.string()), 4) << slurp(log1);
  const std::string named = std::to_string(victim_shard) + "/4";
  EXPECT_NE(slurp(log1).find("1 shard(s) did not complete: " + named), std::string::npos)
      << slurp(log1);
  EXPECT_FALSE(fs::exists(out / "summary.json")) << "the merge job ran after a failed task";

  // Repaired and re-submitted: only the failed shard runs, then the merge.
  fs::remove_all(out / "runs" / (victim + ".json"));
  a.push_back("--resume");
  fs::path log2 = root() / "slurm2.log";
  ASSERT_EQ(run_process(a, log2.string()), 0) << slurp(log2) << slurp(out / "slurm" / "merge.out");
  EXPECT_NE(slurp(log2).find("(1 task(s))"), std::string::npos) << slurp(log2);
  Json jobs = Json::parse(slurp(out / "slurm" / "jobs.json"));
  ASSERT_EQ(jobs.find("tasks")->items().size(), 1u);
  EXPECT_EQ(int(jobs.find("tasks")->items()[0].number()), victim_shard);
  for (int k = 1; k <= 4; ++k)
    EXPECT_TRUE(fs::exists(out / "shards" / (std::to_string(k) + "-of-4.json"))) << k;
  expect_same_campaign(local(), out);
}

}  // namespace
}  // namespace pelorus::eval
