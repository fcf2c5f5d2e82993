#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "harness/detector_settings.h"
#include "stress/results_table.h"
#include "stress/suite.h"

namespace semloc::stress {

// Which runs of a suite one process takes: run r belongs to shard (r mod count) + 1.
struct ShardSpec {
  int index = 1;  // 1-based, <= count.
  int count = 1;  // >= 1.
  // Parses "I/N" (1 <= I <= N); throws InputError naming `flag`.
  static ShardSpec Parse(const std::string& text, const std::string& flag = "--shard");
  std::string ToString() const;  // "I/N".
};

// One finished run, for progress reports.
struct StressProgress {
  int done = 0;
  int total = 0;                       // runs in this shard.
  const RunSpec* run = nullptr;        // the run just finished.
  std::vector<const ResultRow*> rows;  // its rows, one per detector.
};

struct StressRunOptions {
  ShardSpec shard;
  std::function<void(const StressProgress&)> progress;  // may be empty.
};

// What a shard did.
struct ShardResult {
  std::vector<ResultRow> rows;
  double wall_s = 0.0;
};

struct TransformedScene;  // stress/transform_registry.h

// Runs single runs of a suite, keeping the loaded scenes and the oracles between them.
class SuiteRunner {
 public:
  explicit SuiteRunner(const Suite& suite);
  ~SuiteRunner();
  SuiteRunner(const SuiteRunner&) = delete;
  SuiteRunner& operator=(const SuiteRunner&) = delete;

  // Runs `run` (its case's settings, its transforms): one row per detector of the case. With a
  // `failures` folder, every failed detector's run is written to failures/RUN_DETECTOR/ (see
  // RunShard); with an `aliases` path, the oracle's alias map of the run is drawn there. Throws
  // InputError for a scene or transform values that do not fit.
  std::vector<ResultRow> Run(const RunSpec& run, const std::filesystem::path* failures = nullptr,
                             const std::filesystem::path* aliases = nullptr);
  // The same run on scene files as a failure folder holds them (scene.yaml and, for a world
  // that differs from the map, map_scene.yaml): what `semloc run` of its rerun.sh does. The
  // run's kidnap and detector_faults transforms still set the run; its other transforms are
  // taken to be in the files already.
  std::vector<ResultRow> RunFiles(const RunSpec& run, const std::filesystem::path& scene_file,
                                  const std::filesystem::path* map_scene_file);

 private:
  struct Caches;
  std::vector<ResultRow> RunTransformed(const RunSpec& run, const TransformedScene& t,
                                        const harness::DetectorSettings& settings,
                                        const std::filesystem::path* failures,
                                        const std::filesystem::path* aliases);
  const Suite& suite_;
  std::unique_ptr<Caches> caches_;
};

// Runs the shard's runs of `suite` (ExpandSuite order) and writes into `out` (created):
// results.csv, shard.json (the suite's path and bytes, the shard), failures/RUN_DETECTOR/ for
// every failed run (scene.yaml, map_scene.yaml when the world differs from the map, rerun.sh:
// the `semloc run` command that repeats it, report/ with the posterior snapshots, aliases.png)
// and aliases/CASE_gGROUP.png (the oracle's aliases along the first run of every group).
// Throws InputError for a scene or transform values that do not fit, std::runtime_error for
// files that cannot be written.
ShardResult RunShard(const Suite& suite, const std::filesystem::path& out,
                     const StressRunOptions& options = {});

// The folder of a failed row under `failures`: failures/RUN_DETECTOR.
std::filesystem::path FailureDir(const std::filesystem::path& failures, int run,
                                 const std::string& detector);
// The `semloc run` command a failure folder's rerun.sh holds, or "" without one.
std::string ReadRerunCommand(const std::filesystem::path& failure_dir);

// The `semloc run` command line that repeats one run on written scene files (paths as given).
std::string RerunCommand(const SuiteCase& c, const ResultRow& row,
                         const std::filesystem::path& scene_file,
                         const std::filesystem::path* map_scene_file,
                         const std::vector<TransformCall>& calls);

}  // namespace semloc::stress
