#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <map>

#include "apps/cli.h"
#include "apps/command.h"
#include "apps/flags.h"
#include "core/error.h"
#include "stress/failure_search.h"
#include "stress/stress_report.h"
#include "stress/stress_runner.h"

extern char** environ;

namespace semloc::cli {
namespace {

namespace fs = std::filesystem;

// The semloc binary that runs the shards of --jobs: $SEMLOC_EXECUTABLE, else this process's.
std::string SelfExecutable() {
  if (const char* exe = std::getenv("SEMLOC_EXECUTABLE")) return exe;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot find the semloc executable: " + error.message());
  return self.string();
}

void PrintSummary(std::ostream& out, const stress::StressSummary& s, const fs::path& dir) {
  for (const stress::GroupSummary& g : s.groups) {
    out << (g.passed() ? "  pass  " : "  FAIL  ") << g.case_name << " "
        << (g.params.empty() ? "" : "[" + g.params + "] ") << g.detector << ": success "
        << std::fixed << std::setprecision(2) << g.success_rate << " of " << g.runs;
    if (g.mode_coverage) out << ", mode coverage " << *g.mode_coverage;
    if (g.overconfidence) out << ", overconfidence " << *g.overconfidence;
    if (g.world_ambiguous + g.chose_wrongly + g.lost > 0) {
      out << "; failures: " << g.world_ambiguous << " world ambiguous, " << g.chose_wrongly
          << " filter chose wrongly, " << g.lost << " lost";
    }
    out << "\n";
    for (const stress::ExpectationCheck& c : g.checks) {
      if (c.passed) continue;
      out << "        " << c.name << " " << c.bound << ": measured "
          << (c.measured ? std::to_string(*c.measured) : std::string("nothing")) << "\n";
    }
  }
  out << s.groups.size() - s.failed_groups << " of " << s.groups.size()
      << " seed groups meet their expectations; wrote " << (dir / "results.csv").string()
      << ", summary.json, junit.xml\n";
}

class StressCommand : public Command {
 public:
  FlagSet* Register(Subcommands& app) override {
    FlagSet* sub = app.add_subcommand(
        "stress",
        "Run a semloc-suite/1 stress suite: transformed scenes, the closed loop, the ambiguity "
        "oracle; write results.csv, summary.json, junit.xml and pictures. Exit 0 when every "
        "expectation holds, 1 when some fail");
    sub->add_option("SUITE", suite_, "semloc-suite/1 YAML file (shipped: suites/*.yaml)");
    sub->add_option("--out", out_, "output folder (created; default stress_out/SUITE_NAME)");
    sub->add_option("--jobs", jobs_, "run the suite as this many local processes, then merge")
        ->capture_default_str();
    sub->add_option("--shard", shard_, "run only shard I of N (I/N), for merging later");
    merge_ = sub->add_optional_subcommand(
        "merge",
        "Join shard folders of one suite into one output (results.csv byte for byte "
        "as one run's), then check the expectations");
    merge_->add_option("DIRS", merge_dirs_, "shard folders")->required();
    merge_->add_option("--out", merge_out_, "output folder (created)")->required();
    search_ = sub->add_optional_subcommand(
        "search",
        "Search a case's swept parameter ranges for failing runs, shrink each to the "
        "smallest perturbation that still fails, write its scene and rerun command");
    search_->add_option("SUITE", search_suite_, "semloc-suite/1 YAML file")->required();
    search_->add_option("--case", search_case_, "the case to search (default: the first)");
    search_->add_option("--sampler", search_sampler_, "random | halton | cem")
        ->capture_default_str();
    search_->add_option("--budget", search_options_.budget, "runs the sampler may spend")
        ->capture_default_str();
    search_->add_option("--seed", search_options_.seed, "seeds the sampler")->capture_default_str();
    search_->add_option("--out", search_out_, "output folder (created)")->required();
    return sub;
  }

  int Execute(std::ostream& out, std::ostream& err) override {
    if (merge_->parsed()) return Merge(out);
    if (search_->parsed()) return Search(out, err);
    if (!suite_) {
      throw InputError(Problem{.key = "SUITE",
                               .expected = "missing; expected a semloc-suite/1 file, e.g. "
                                           "suites/ci.yaml (or `semloc stress merge DIR...`)"});
    }
    std::vector<Problem> problems;
    if (jobs_ < 1) {
      problems.push_back(
          {.key = "--jobs", .value = std::to_string(jobs_), .expected = "must be >= 1"});
    }
    std::optional<stress::ShardSpec> shard;
    if (shard_) {
      try {
        shard = stress::ShardSpec::Parse(*shard_);
      } catch (const InputError& e) {
        problems.insert(problems.end(), e.problems().begin(), e.problems().end());
      }
      if (jobs_ > 1) {
        problems.push_back({.key = "--shard",
                            .value = *shard_,
                            .expected = "expected either --shard or --jobs > 1, not both"});
      }
    }
    ThrowIfAny(problems);
    const stress::Suite suite = stress::LoadSuite(*suite_);
    const fs::path dir = out_ ? fs::path(*out_) : fs::path("stress_out") / suite.name;
    if (jobs_ > 1) return RunJobs(suite, dir, out, err);

    stress::StressRunOptions options;
    if (shard) options.shard = *shard;
    // On a terminal one line redrawn; in a log (a shard's log.txt, CI) one line per run.
    const bool terminal = StderrIsTerminal();
    options.progress = [&err, &suite, terminal](const stress::StressProgress& p) {
      err << (terminal ? "\r" : "") << "[" << p.done << "/" << p.total << "] "
          << suite.cases[p.run->case_index].name << (p.run->label.empty() ? "" : " ")
          << p.run->label << " seed " << p.run->seed << " frame " << p.run->first_frame << ":";
      for (const stress::ResultRow* r : p.rows) err << " " << r->detector << " " << r->outcome;
      err << (terminal ? "          " : "") << (!terminal || p.done == p.total ? "\n" : "")
          << std::flush;
    };
    const stress::ShardResult result = stress::RunShard(suite, dir, options);
    if (shard) {
      out << "shard " << shard->ToString() << ": " << result.rows.size() << " rows in "
          << (dir / "results.csv").string() << "; join the shards with semloc stress merge\n";
      return kExitOk;
    }
    // The report reads the rows back, exactly as a merge of shards does.
    const stress::StressSummary summary = stress::WriteStressReport(
        suite, stress::ReadResultsCsv(dir / "results.csv"), dir, result.wall_s);
    PrintSummary(out, summary, dir);
    return summary.passed() ? kExitOk : kExitFailure;
  }

 private:
  int RunJobs(const stress::Suite& suite, const fs::path& dir, std::ostream& out,
              std::ostream& err) {
    const std::string exe = SelfExecutable();
    std::vector<fs::path> shards;
    std::map<pid_t, int> children;
    for (int i = 1; i <= jobs_; ++i) {
      const fs::path shard_dir = dir / "shards" / std::to_string(i);
      fs::create_directories(shard_dir);
      shards.push_back(shard_dir);
      const std::string spec = std::to_string(i) + "/" + std::to_string(jobs_);
      std::vector<std::string> args = {exe,  "stress", fs::absolute(*suite_).string(),  "--shard",
                                       spec, "--out",  fs::absolute(shard_dir).string()};
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      posix_spawn_file_actions_t actions;
      posix_spawn_file_actions_init(&actions);
      const std::string log = (shard_dir / "log.txt").string();
      posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
      pid_t pid = 0;
      const int failed = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
      posix_spawn_file_actions_destroy(&actions);
      if (failed != 0) {
        throw std::runtime_error("cannot start " + exe + ": " + std::strerror(failed));
      }
      children[pid] = i;
    }
    int finished = 0, worst = 0;
    while (!children.empty()) {
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0 && errno == EINTR) continue;
      if (pid < 0) break;
      const int shard = children[pid];
      children.erase(pid);
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : kExitFailure;
      worst = std::max(worst, code);
      ++finished;
      if (code != kExitOk) {
        err << "shard " << shard << "/" << jobs_ << " exited with " << code << ": see "
            << (shards[shard - 1] / "log.txt").string() << "\n";
      } else if (StderrIsTerminal()) {
        err << "\rshards done: " << finished << "/" << jobs_ << (children.empty() ? "\n" : "")
            << std::flush;
      }
    }
    if (worst != kExitOk) return worst;
    const stress::StressSummary summary = stress::MergeShards(shards, dir);
    PrintSummary(out, summary, dir);
    return summary.passed() ? kExitOk : kExitFailure;
  }

  int Merge(std::ostream& out) {
    std::vector<fs::path> dirs(merge_dirs_.begin(), merge_dirs_.end());
    const stress::StressSummary summary = stress::MergeShards(dirs, merge_out_);
    PrintSummary(out, summary, merge_out_);
    return summary.passed() ? kExitOk : kExitFailure;
  }

  int Search(std::ostream& out, std::ostream& err) {
    search_options_.sampler = stress::ParseSampler(search_sampler_, "--sampler");
    const stress::Suite suite = stress::LoadSuite(search_suite_);
    if (StderrIsTerminal()) {
      search_options_.progress = [&err](const std::string& stage, int done, int total) {
        err << "\r" << stage << " " << done << "/" << total << "      " << std::flush;
        if (done == total) err << "\n";
      };
    }
    const stress::SearchResult result =
        stress::SearchFailures(suite, search_case_, search_out_, search_options_);
    out << stress::SearchReport(result);
    out << "wrote " << (fs::path(search_out_) / "failures.csv").string() << " and "
        << result.failures.size() << " failure folder(s)\n";
    return kExitOk;
  }

  std::optional<std::string> suite_;
  std::optional<std::string> out_;
  std::optional<std::string> shard_;
  int jobs_ = 1;
  FlagSet* merge_ = nullptr;
  std::vector<std::string> merge_dirs_;
  std::string merge_out_;
  FlagSet* search_ = nullptr;
  std::string search_suite_;
  std::string search_case_;
  std::string search_sampler_ = "cem";
  std::string search_out_;
  stress::SearchOptions search_options_;
};

}  // namespace

std::unique_ptr<Command> MakeStressCommand() { return std::make_unique<StressCommand>(); }

}  // namespace semloc::cli
