#include "app/experiment/slurm_sweep.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "db/database.hpp"
#include "db/queries.hpp"

namespace c2f::app::experiment {
namespace {

namespace fs = std::filesystem;

std::string sbatch_header(const SlurmSweep& s, const std::string& name, const std::string& output) {
  std::string h = "#!/bin/bash\n";
  h += fmt::format("#SBATCH --job-name={}\n#SBATCH --output={}\n", name, output);
  if (!s.partition.empty()) h += fmt::format("#SBATCH --partition={}\n", s.partition);
  return h;
}

/// Writes `text` to `path` atomically (a temporary file beside it, renamed), executable.
void write_file(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw ExperimentBadInput{fmt::format("--slurm: cannot write {}", tmp.string())};
  }
  ::chmod(tmp.c_str(), 0755);
  std::error_code error;
  fs::rename(tmp, path, error);
  if (error) throw ExperimentBadInput{fmt::format("--slurm: cannot write {}: {}", path.string(), error.message())};
}

/// Runs `command` (sh), returns its stdout; throws with its stderr when it fails.
std::string run_sbatch(const std::string& command, const fs::path& dir) {
  const fs::path err_file = dir / "sbatch.err";
  const std::string full = fmt::format("{} 2>{}", command, shell_quote(err_file.string()));
  FILE* pipe = ::popen(full.c_str(), "r");
  if (pipe == nullptr) throw ExperimentBadInput{fmt::format("--submit: cannot run `{}`", command)};
  std::string out;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  std::string err;
  {
    std::ifstream in(err_file);
    std::stringstream ss;
    ss << in.rdbuf();
    err = ss.str();
  }
  std::error_code ignored;
  fs::remove(err_file, ignored);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code != 0) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw ExperimentBadInput{fmt::format("--submit: `{}` failed (exit {}){}{}", command, code, err.empty() ? "" : ": ",
                                         code == 127 ? "sbatch not found (is Slurm installed?)" : err)};
  }
  // --parsable prints "jobid" or "jobid;cluster".
  const std::string id = out.substr(0, out.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw ExperimentBadInput{fmt::format("--submit: `{}` printed no job id: '{}'", command, out)};
  }
  return id;
}

}  // namespace

std::string shell_quote(const std::string& text) {
  std::string q = "'";
  for (const char c : text) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

std::string array_list(const std::vector<int>& shards) {
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < shards.size();) {
    std::size_t j = i;
    while (j + 1 < shards.size() && shards[j + 1] == shards[j] + 1) ++j;
    parts.push_back(j == i ? std::to_string(shards[i]) : fmt::format("{}-{}", shards[i], shards[j]));
    i = j + 1;
  }
  return fmt::format("{}", fmt::join(parts, ","));
}

std::string shard_database(const std::string& dir, int shard) { return fmt::format("{}/shard_{}.db", dir, shard); }

std::string array_script(const SlurmSweep& s) {
  std::string t = sbatch_header(s, "c2f-shard", s.dir + "/shard_%a.out");
  t += fmt::format("#SBATCH --array=1-{}\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task={}\n", s.shards, s.jobs);
  if (!s.time_limit.empty()) t += fmt::format("#SBATCH --time={}\n", s.time_limit);
  t += "# Written by `c2f experiment ... --slurm` (docs/cluster.md): task K runs shard K of the sweep into\n"
       "# shard_K.db. --resume: a task run again continues its shard's run, and does nothing when the\n"
       "# shard has finished. `c2f experiment ... --slurm DIR --submit` submits only unfinished shards.\n"
       "set -euo pipefail\n"
       "K=${SLURM_ARRAY_TASK_ID:?submit this script with sbatch, as a job array}\n";
  std::string args;
  for (const std::string& a : s.arguments) {
    args += ' ';  // appended piecewise: GCC 12 reports a false -Wrestrict for `" " + std::string`
    args += shell_quote(a);
  }
  t += fmt::format("exec {}{} \\\n  --shard \"$K/{}\" --db {}/shard_\"$K\".db --resume --jobs {} --no-paper\n",
                   shell_quote(s.c2f_binary), args, s.shards, shell_quote(s.dir), s.jobs);
  return t;
}

std::string merge_script(const SlurmSweep& s) {
  std::string t = sbatch_header(s, "c2f-merge", s.dir + "/merge.out");
  t += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  t += "# Written by `c2f experiment ... --slurm` (docs/cluster.md). Submit it after the array job A:\n"
       "#   sbatch --dependency=afterok:A --kill-on-invalid-dep=yes merge.sbatch\n"
       "# merged.db is rebuilt from the shards' databases every time (the merge is atomic).\n"
       "set -euo pipefail\n";
  const std::string merged = shell_quote(s.dir + "/merged.db");
  t += fmt::format("rm -f {0} {0}-wal {0}-shm\nexec {1} db merge {0}", merged, shell_quote(s.c2f_binary));
  for (int k = 1; k <= s.shards; ++k) t += fmt::format(" \\\n  {}", shell_quote(shard_database(s.dir, k)));
  return t + "\n";
}

std::vector<int> unfinished_shards(const std::string& dir, const std::string& sweep_command, int shards) {
  std::vector<int> todo;
  for (int k = 1; k <= shards; ++k) {
    const std::string path = shard_database(dir, k);
    const std::string command = fmt::format("{} --shard {}/{}", sweep_command, k, shards);
    bool finished = false;
    std::error_code error;
    if (fs::exists(path, error)) {
      try {
        db::Database database = db::Database::open(path, db::OpenMode::kReadOnly);
        for (const db::RunRow& run : db::list_runs(database)) {
          if (run.command == command) finished = run.status == "finished";
        }
      } catch (const db::DbError&) {
        finished = false;  // the task will report it
      }
    }
    if (!finished) todo.push_back(k);
  }
  return todo;
}

int write_slurm_sweep(const ExperimentOptions& o, const std::vector<std::string>& arguments,
                      const std::string& sweep_command, std::size_t plan_size) {
  std::error_code error;
  fs::create_directories(o.slurm_dir, error);
  if (error)
    throw ExperimentBadInput{fmt::format("--slurm {}: cannot create the directory: {}", o.slurm_dir, error.message())};
  SlurmSweep s;
  s.dir = fs::absolute(o.slurm_dir).lexically_normal().string();
  while (s.dir.size() > 1 && s.dir.back() == '/') s.dir.pop_back();
  if (s.dir.find_first_of(" \t\n%'\"\\") != std::string::npos) {
    throw ExperimentBadInput{
        fmt::format("--slurm {}: the path must not hold spaces, quotes or '%' (#SBATCH lines)", s.dir)};
  }
  s.c2f_binary = fs::read_symlink("/proc/self/exe", error).string();
  if (error) throw ExperimentBadInput{fmt::format("--slurm: cannot find this c2f's path: {}", error.message())};
  s.arguments = arguments;
  s.shards = o.shards;
  s.jobs = o.jobs;
  s.partition = o.partition;
  s.time_limit = o.time_limit;
  const fs::path dir(s.dir);
  write_file(dir / "array.sbatch", array_script(s));
  write_file(dir / "merge.sbatch", merge_script(s));

  nlohmann::ordered_json report{{"dir", s.dir},
                                {"array_script", (dir / "array.sbatch").string()},
                                {"merge_script", (dir / "merge.sbatch").string()},
                                {"shards", s.shards},
                                {"trials", plan_size},
                                {"submitted_shards", nlohmann::ordered_json::array()},
                                {"array_job", nullptr},
                                {"merge_job", nullptr}};
  if (!o.json) {
    fmt::print("c2f experiment --slurm: {} trials in {} shards: wrote {}/array.sbatch and {}/merge.sbatch\n", plan_size,
               s.shards, s.dir, s.dir);
  }
  if (!o.submit) {
    if (o.json) {
      fmt::print("{}\n", report.dump());
    } else {
      fmt::print(
          "submit with --submit, or:\n  A=$(sbatch --parsable {0}/array.sbatch)\n"
          "  sbatch --dependency=afterok:$A --kill-on-invalid-dep=yes {0}/merge.sbatch\n",
          s.dir);
    }
    return 0;
  }
  const std::vector<int> todo = unfinished_shards(s.dir, sweep_command, s.shards);
  std::optional<std::string> array_job;
  if (!todo.empty()) {
    array_job = run_sbatch(fmt::format("sbatch --parsable --array={} {}", array_list(todo),
                                       shell_quote((dir / "array.sbatch").string())),
                           dir);
  }
  const std::string merge_job =
      run_sbatch(fmt::format("sbatch --parsable {}{}",
                             array_job ? fmt::format("--dependency=afterok:{} --kill-on-invalid-dep=yes ", *array_job)
                                       : "",
                             shell_quote((dir / "merge.sbatch").string())),
                 dir);
  report["submitted_shards"] = todo;
  report["array_job"] = array_job ? nlohmann::ordered_json(*array_job) : nlohmann::ordered_json(nullptr);
  report["merge_job"] = merge_job;
  if (o.json) {
    fmt::print("{}\n", report.dump());
  } else if (array_job) {
    fmt::print("array job {} (shards {} of {}), merge job {} (afterok:{}) -> {}/merged.db\n", *array_job,
               array_list(todo), s.shards, merge_job, *array_job, s.dir);
  } else {
    fmt::print("every shard is finished; merge job {} -> {}/merged.db\n", merge_job, s.dir);
  }
  return 0;
}

}  // namespace c2f::app::experiment
