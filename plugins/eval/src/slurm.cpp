// `pelorus eval --slurm`: a campaign as a Slurm job array (one shard per array
// task) plus a merge job that starts when every task has succeeded.
//
// Everything goes through the ordinary client commands (sbatch, squeue), so it
// works on any cluster where the user can submit jobs; the campaign folder must
// be on a file system that the submit host and every compute node see at the
// same path (the array tasks write their runs into it, the merge reads them).
// An array task's exit status says whether its shard completed, not whether
// its runs succeeded: a failed run is a result of the campaign (it is in its
// run JSON and in the summary) and must not keep the merge from running.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "pelorus/eval/process.hpp"
#include "pelorus/eval/suite.hpp"

namespace pelorus::eval {

namespace fs = std::filesystem;

namespace {

std::string sh_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

// Runs a client command; its stdout lines, or throws with its stderr.
std::vector<std::string> run_client(const std::vector<std::string>& argv, const fs::path& err) {
  std::vector<std::string> lines;
  int rc = -1;
  try {
    rc = run_process_lines(
        argv, [&](const std::string& l) { lines.push_back(l); }, err.string());
  } catch (const std::exception& e) {
    throw std::runtime_error(argv[0] + " could not be started (" + e.what() +
                             "); is Slurm installed and in PATH?");
  }
  if (rc != 0) {
    std::ifstream f(err);
    std::stringstream ss;
    ss << f.rdbuf();
    std::string msg = ss.str();
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == '\r')) msg.pop_back();
    throw std::runtime_error(argv[0] + " failed (exit " + std::to_string(rc) + ")" +
                             (msg.empty() ? std::string() : ": " + msg));
  }
  return lines;
}

// Finds argv[0] in PATH (posix_spawn is not a shell and does not search it).
std::string which(const std::string& prog) {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(ss, d, ':')) {
    fs::path p = fs::path(d.empty() ? "." : d) / prog;
    if (access(p.c_str(), X_OK) == 0) return p.string();
  }
  throw std::runtime_error(prog + " not found in PATH: --slurm needs the Slurm client commands");
}

// The job id from `sbatch --parsable` ("id" or "id;cluster").
std::string job_id(const std::vector<std::string>& lines) {
  for (const auto& l : lines) {
    std::string id = l.substr(0, l.find(';'));
    if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos) return id;
  }
  throw std::runtime_error("sbatch printed no job id");
}

fs::path status_file(const fs::path& out, int k, int n) {
  return out / "shards" / (std::to_string(k) + "-of-" + std::to_string(n) + ".json");
}

bool shard_complete(const fs::path& out, int k, int n) {
  try {
    Json st = read_json_file(status_file(out, k, n).string());
    const Json* c = st.find("complete");
    return c && c->is_bool() && c->boolean();
  } catch (const std::exception&) {
    return false;
  }
}

void write_script(const fs::path& p, const std::string& body) {
  std::ofstream f(p);
  f << "#!/bin/sh\n# Written by `pelorus eval --slurm`; submitted with sbatch.\n" << body;
  if (!f) throw std::runtime_error("cannot write " + p.string());
  f.close();
  fs::permissions(p, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec,
                  fs::perm_options::add);
}

}  // namespace

int slurm_main(const std::string& exe, const EvalOptions& o, const std::vector<std::string>& args,
               const std::vector<std::string>& run_names) {
  const fs::path out = fs::absolute(o.out_dir).lexically_normal();
  const fs::path sdir = out / "slurm";
  const int n = o.array_size ? std::min<int>(o.array_size, int(run_names.size()))
                             : std::min<int>(100, int(run_names.size()));
  // What every array task runs: this command line without the Slurm options.
  std::vector<std::string> fwd;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--slurm" || a == "--wait" || a == "--resume") continue;
    if (a == "--partition" || a == "--array-size" || a == "--time") {
      ++i;
      continue;
    }
    fwd.push_back(a);
  }
  try {
    const std::string sbatch = which("sbatch");
    fs::create_directories(sdir);
    std::string shard_cmd = sh_quote(exe) + " eval";
    for (const auto& a : fwd) shard_cmd += " " + sh_quote(a);
    const std::string status = sh_quote((out / "shards").string()) + "/\"$SLURM_ARRAY_TASK_ID-of-" +
                               std::to_string(n) + ".json\"";
    write_script(sdir / "shard.sh",
                 shard_cmd + " --shard \"$SLURM_ARRAY_TASK_ID/" + std::to_string(n) +
                     "\"\nrc=$?\n"
                     "# 4 with a complete shard: every run was done and some failed; those\n"
                     "# failures are results (in their run JSON), the task succeeded.\n"
                     "if [ \"$rc\" -eq 4 ] && grep -q '\"complete\": true' " +
                     status + "; then rc=0; fi\nexit \"$rc\"\n");
    write_script(sdir / "merge.sh", sh_quote(exe) + " eval merge " + sh_quote(out.string()) +
                                        " --out " + sh_quote(out.string()) +
                                        (o.report ? "" : " --no-report") + "\n");

    // The array: every shard, or with --resume those without a complete status.
    std::vector<int> tasks;
    for (int k = 1; k <= n; ++k)
      if (!o.resume || !shard_complete(out, k, n)) tasks.push_back(k);
    std::vector<std::string> common = {sbatch, "--parsable",
                                       "--chdir=" + fs::current_path().string()};
    if (!o.partition.empty()) common.push_back("--partition=" + o.partition);
    std::string array_id;
    if (!tasks.empty()) {
      std::string spec;
      if (tasks.size() == size_t(n))
        spec = "1-" + std::to_string(n);
      else
        for (int k : tasks) spec += (spec.empty() ? "" : ",") + std::to_string(k);
      std::vector<std::string> a = common;
      a.insert(a.end(), {"--job-name=pelorus-eval", "--array=" + spec,
                         "--cpus-per-task=" + std::to_string(o.jobs),
                         "--output=" + (sdir / "shard-%a.out").string()});
      if (!o.time_limit.empty()) a.push_back("--time=" + o.time_limit);
      a.push_back((sdir / "shard.sh").string());
      array_id = job_id(run_client(a, sdir / "sbatch.err"));
    }
    std::vector<std::string> m = common;
    m.insert(m.end(), {"--job-name=pelorus-eval-merge", "--cpus-per-task=1",
                       "--output=" + (sdir / "merge.out").string()});
    if (!array_id.empty()) {
      // Never run on an incomplete campaign; drop the merge if a task fails.
      m.push_back("--dependency=afterok:" + array_id);
      m.push_back("--kill-on-invalid-dep=yes");
    }
    m.push_back((sdir / "merge.sh").string());
    // The summary (from an earlier run) must not pass for this campaign's.
    std::error_code rec;
    fs::remove(out / "summary.json", rec);
    const std::string merge_id = job_id(run_client(m, sdir / "sbatch.err"));

    Json jobs = Json::object();
    jobs.set("array_job", array_id.empty() ? Json() : Json(array_id));
    jobs.set("merge_job", merge_id);
    jobs.set("shards", n);
    Json t = Json::array();
    for (int k : tasks) t.push(k);
    jobs.set("tasks", t);
    write_json_file((sdir / "jobs.json").string(), jobs);
    std::cerr << "eval: " << run_names.size() << " runs in " << n << " shards; ";
    if (array_id.empty())
      std::cerr << "every shard is complete, ";
    else
      std::cerr << "array job " << array_id << " (" << tasks.size() << " task(s)), ";
    std::cerr << "merge job " << merge_id << "; logs in " << sdir.string() << "\n";
    std::cout << (array_id.empty() ? merge_id : array_id) << "\n";
    if (!o.wait) {
      std::cerr << "eval: progress: squeue -j " << (array_id.empty() ? "" : array_id + ",")
                << merge_id << "; results in " << (out / "summary.json").string()
                << " once the merge job has run\n";
      return 0;
    }

    // --wait: follow the jobs (squeue) and the runs (their JSON) until none is queued.
    const std::string squeue = which("squeue");
    std::string last;
    const std::string ids = (array_id.empty() ? "" : array_id + ",") + merge_id;
    // States in which a job may still do something (squeue -j also lists finished jobs
    // until the controller forgets them, and refuses ids it has forgotten).
    const std::set<std::string> active = {"PENDING",    "RUNNING",      "CONFIGURING",
                                          "COMPLETING", "SUSPENDED",    "REQUEUED",
                                          "RESIZING",   "REQUEUE_HOLD", "STAGE_OUT"};
    int squeue_errors = 0;
    for (;;) {
      std::vector<std::string> q;
      try {
        q = run_client({squeue, "-h", "-j", ids, "-o", "%i %T %r"}, sdir / "squeue.err");
        squeue_errors = 0;
      } catch (const std::exception& e) {
        // "Invalid job id" once every job is forgotten; a busy controller times out
        // now and then, so only several failures in a row end the wait.
        if (++squeue_errors < 5) {
          std::this_thread::sleep_for(std::chrono::seconds(3));
          continue;
        }
        q.clear();
      }
      std::map<std::string, int> states;
      bool merge_active = false, merge_orphaned = false;
      for (const auto& l : q) {
        std::istringstream ls(l);
        std::string id, state, reason;
        ls >> id >> state >> reason;
        if (!active.count(state)) continue;
        if (id == merge_id) {
          merge_active = true;
          merge_orphaned = reason.find("DependencyNeverSatisfied") != std::string::npos;
        } else if (!id.empty()) {
          ++states[state];
        }
      }
      size_t done = 0;
      for (const auto& nm : run_names) done += fs::exists(out / "runs" / (nm + ".json"));
      std::ostringstream line;
      line << "eval: runs " << done << "/" << run_names.size() << "; array tasks";
      if (states.empty()) line << " none queued";
      for (const auto& [st, c] : states) line << " " << c << " " << st;
      line << "; merge " << (merge_active ? "queued" : "not queued");
      if (line.str() != last) std::cerr << line.str() << "\n", last = line.str();
      if (states.empty() && !merge_active) break;
      if (states.empty() && merge_orphaned) {
        // A task failed; clusters without kill-on-invalid-dep keep the merge pending forever.
        run_process({which("scancel"), merge_id}, (sdir / "scancel.log").string());
        break;
      }
      std::this_thread::sleep_for(std::chrono::seconds(3));
    }
    std::vector<int> failed;
    for (int k : tasks)
      if (!shard_complete(out, k, n)) failed.push_back(k);
    if (!failed.empty()) {
      std::cerr << "eval: " << failed.size() << " shard(s) did not complete:";
      for (int k : failed) std::cerr << " " << k << "/" << n;
      std::cerr << " (logs " << (sdir / "shard-K.out").string()
                << "); the merge job was not run. Submit them again with the same command and "
                   "--resume (runs already done are kept)\n";
      return 4;
    }
    // The merge job's verdict: its summary (written by write_suite_outputs).
    Json summary;
    try {
      summary = read_json_file((out / "summary.json").string());
    } catch (const std::exception& e) {
      std::cerr << "error: the merge job left no summary (" << e.what() << "); see "
                << (sdir / "merge.out").string() << "\n";
      return 4;
    }
    std::cout << summary_table(summary);
    std::cout << "summary: " << (out / "summary.json").string() << "\n";
    bool ok = summary.items().size() == run_names.size();
    for (const auto& r : summary.items()) {
      const Json* e = r.find("error");
      if ((e && e->is_string()) || r.num_or("exit_code", 1) != 0) ok = false;
    }
    return ok ? 0 : 4;
  } catch (const std::exception& e) {
    std::cerr << "error: --slurm: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace pelorus::eval
