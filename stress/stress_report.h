#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "stress/results_table.h"
#include "stress/suite.h"

namespace semloc::stress {

// One measured quantity of a seed group against its expectation.
struct ExpectationCheck {
  std::string name;                // "min_success_rate", ...
  double bound = 0.0;              // the suite's value.
  std::optional<double> measured;  // nullopt: nothing to measure (e.g. no ambiguous step).
  bool passed = false;             // an unmeasured quantity fails a min_ and passes a max_.
};

// A seed group: one case, one combination of swept values, one detector; every seed and start
// frame pooled.
struct GroupSummary {
  std::string case_name;
  int group = 0;
  std::string params;
  std::string detector;
  int runs = 0;
  double success_rate = 0.0;
  std::optional<double> median_converged_step;  // over the converged runs.
  std::optional<double> mode_coverage;          // pooled over the ambiguous steps.
  std::optional<double> overconfidence;
  int ambiguous_steps = 0;
  double ambiguous_fraction = 0.0;  // mean over the runs.
  double max_alias_spread_m = 0.0;
  int world_ambiguous = 0, chose_wrongly = 0, lost = 0;  // failures by class.
  std::vector<ExpectationCheck> checks;
  std::vector<int> failed_runs;  // run indices of the failed runs (for rerun commands).
  bool passed() const;
};

struct StressSummary {
  std::vector<GroupSummary> groups;  // in results order.
  int failed_groups = 0;
  bool passed() const { return failed_groups == 0; }
};

// Groups `rows` (sorted by run) per case, group and detector and checks the case's
// expectations.
StressSummary Summarize(const Suite& suite, const std::vector<ResultRow>& rows);

// Writes summary.json, junit.xml (one testsuite for the suite, one testcase per seed group;
// a failure carries the measured numbers and the rerun commands of the failed runs) and
// sweeps/CASE_PARAM.png (success and mode coverage against each swept parameter) into `out`.
// `wall_s` (the runs' time) is the one non-deterministic number, in summary.json only.
// Throws std::runtime_error if a file cannot be written.
StressSummary WriteStressReport(const Suite& suite, const std::vector<ResultRow>& rows,
                                const std::filesystem::path& out, double wall_s);

// Joins shard folders (RunShard's outputs) into `out`: results.csv sorted by run (byte for byte
// what one process writes), failures/ and aliases/ copied, then WriteStressReport. Throws
// InputError naming the folder when a shard is missing or repeated, the shards ran different
// suites, or the suite file changed since.
StressSummary MergeShards(const std::vector<std::filesystem::path>& shards,
                          const std::filesystem::path& out);

}  // namespace semloc::stress
