#include "stress/stress_runner.h"

#include <chrono>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"
#include "core/text_file.h"
#include "harness/closed_loop.h"
#include "harness/floor_plan_builder.h"
#include "harness/report.h"
#include "harness/scene_file.h"
#include "scenes/scene.h"
#include "stress/internal/pictures.h"
#include "stress/run_metrics.h"
#include "stress/scene_oracle.h"
#include "stress/transform_registry.h"

namespace semloc::stress {
namespace {

namespace fs = std::filesystem;

// Oracles by the map scene they were built for: the runs of a case and its seeds share them.
class OracleCache {
 public:
  const AmbiguityOracle& Get(const scenes::SceneDescription& map, double cell_m,
                             double max_range_m) {
    const std::string key = scenes::SceneToYaml(map) + "\ncell " + std::to_string(cell_m) +
                            " range " + std::to_string(max_range_m);
    auto found = oracles_.find(key);
    if (found != oracles_.end()) return *found->second;
    SceneOracleOptions options;
    options.oracle.cell_m = cell_m;
    options.max_range_m = max_range_m;
    if (oracles_.size() >= 8) oracles_.clear();  // bounds memory on suites of many worlds.
    auto oracle = std::make_unique<AmbiguityOracle>(MakeSceneOracle(map, options));
    return *oracles_.emplace(key, std::move(oracle)).first->second;
  }

 private:
  std::map<std::string, std::unique_ptr<AmbiguityOracle>> oracles_;
};

// The oracle along the run's true path; a kidnapping restarts the history (the robot cannot
// know the jump).
PathAmbiguitySummary OracleAlongRun(const AmbiguityOracle& oracle, const std::vector<Pose2>& path,
                                    std::optional<int> kidnap_step) {
  if (!kidnap_step || *kidnap_step < 2 || *kidnap_step > static_cast<int>(path.size())) {
    return oracle.AlongPath(path);
  }
  const auto split = path.begin() + (*kidnap_step - 1);
  PathAmbiguitySummary before = oracle.AlongPath({path.begin(), split});
  const PathAmbiguitySummary after = oracle.AlongPath({split, path.end()});
  before.steps.insert(before.steps.end(), after.steps.begin(), after.steps.end());
  int ambiguous = 0;
  for (const PathAmbiguity& s : before.steps) ambiguous += s.single_frame_far_clusters > 0;
  before.ambiguous_fraction = static_cast<double>(ambiguous) / before.steps.size();
  int at = static_cast<int>(before.steps.size());
  while (at > 0 && before.steps[at - 1].history_far_clusters == 0) --at;
  before.disambiguated_at = at;
  return before;
}

harness::ClosedLoopOptions LoopOptions(const SuiteCase& c, const RunSpec& run,
                                       const TransformedScene& t,
                                       const harness::DetectorSettings& settings) {
  harness::ClosedLoopOptions o;
  o.detectors = c.run.detectors;
  o.localizer = c.run.localizer;
  o.particle_filter.num_particles = c.run.particles;
  if (c.run.injection) harness::SetInjection(o.particle_filter, *c.run.injection);
  if (c.run.initial_reset) o.particle_filter.sensor_reset.initial_share = *c.run.initial_reset;
  if (c.run.initial_particles) o.particle_filter.initial_particles = *c.run.initial_particles;
  if (c.run.initial_modes) o.particle_filter.sensor_reset.initial_modes = *c.run.initial_modes;
  if (c.run.gain) {
    o.particle_filter.likelihood.gain = *c.run.gain;
    o.image_likelihood_gain = *c.run.gain;
  }
  if (c.run.tempering) o.particle_filter.likelihood.tempering_exponent = *c.run.tempering;
  o.num_steps = c.run.steps;
  o.seed = run.seed;
  o.first_frame = run.first_frame;
  o.kidnap_step = t.kidnap_step;
  o.kidnap_jump_frames = t.kidnap_jump_frames;
  o.oracle = t.oracle;
  o.detector_settings = settings;
  o.snapshot_steps = {1, std::max(1, c.run.steps / 2), c.run.steps};
  return o;
}

ResultRow MakeRow(const Suite& suite, const SuiteCase& c, const RunSpec& run,
                  const TransformedScene& t, const harness::ClosedLoopResult& result, size_t d,
                  const RunAmbiguityMetrics& m) {
  const harness::DetectorRun& r = result.runs[d];
  ResultRow row;
  row.run = run.index;
  row.suite = suite.name;
  row.case_name = c.name;
  row.group = run.group;
  row.params = run.label;
  row.detector = harness::ToString(c.run.detectors[d]);
  row.localizer = harness::ToString(c.run.localizer);
  row.scene = result.scene_name;
  row.particles = result.num_particles;
  row.steps = static_cast<int>(r.steps.size());
  row.seed = run.seed;
  row.first_frame = run.first_frame;
  row.kidnap_step = result.kidnap_step;
  row.mismatch = t.mismatch;
  row.succeeded = r.succeeded();
  row.converged_step = r.converged_step;
  row.final_position_error_m = r.final_error().position_m;
  row.final_heading_error_deg = RadToDeg(r.final_error().heading);
  row.mean_position_error_after_convergence_m = r.mean_position_error_after_convergence_m;
  row.reconverged_step = r.reconverged_step;
  row.ambiguous_fraction = m.ambiguous_fraction;
  row.ambiguous_steps = m.ambiguous_steps;
  row.oracle_ambiguous_until = m.oracle_ambiguous_until;
  row.max_alias_spread_m = m.max_alias_spread_m;
  row.mean_far_aliases = m.mean_far_aliases;
  if (m.has_modes) {
    row.covered_steps = m.covered_steps;
    row.overconfident_steps = m.overconfident_steps;
  }
  row.time_to_disambiguate = m.time_to_disambiguate;
  row.outcome = ToString(m.outcome);
  return row;
}

std::vector<Pose2> TruePath(const harness::DetectorRun& run) {
  std::vector<Pose2> path;
  for (const harness::StepRecord& s : run.steps) path.push_back(s.truth);
  return path;
}

// Per step: the oracle's alias counts and where the posterior's mass was.
std::string AmbiguityCsv(const harness::DetectorRun& run, const RunAmbiguityMetrics& m) {
  std::ostringstream out;
  out << "step,far_aliases,history_aliases,mass_near_truth,mass_on_aliases,covered,"
         "overconfident,position_error_m\n";
  out.setf(std::ios::fixed);
  for (size_t k = 0; k < m.steps.size(); ++k) {
    const StepAmbiguity& a = m.steps[k];
    out << k + 1 << "," << a.single_frame_far_clusters << "," << a.history_far_clusters << ","
        << std::setprecision(3) << a.mass_near_truth << "," << a.mass_on_aliases << ","
        << (a.covered ? "true" : "false") << "," << (a.overconfident ? "true" : "false") << ","
        << std::setprecision(3) << run.steps[k].error.position_m << "\n";
  }
  return out.str();
}

void WriteFailure(const fs::path& dir, const SuiteCase& c, const RunSpec& run,
                  const TransformedScene& t, const harness::ClosedLoopResult& result, size_t d,
                  const ResultRow& row, const PathAmbiguitySummary& oracle,
                  const RunAmbiguityMetrics& metrics) {
  fs::create_directories(dir);
  WriteTextFile(dir / "ambiguity.csv", AmbiguityCsv(result.runs[d], metrics));
  WriteTextFile(dir / "scene.yaml", scenes::SceneToYaml(t.world));
  const fs::path map_file = dir / "map_scene.yaml";
  if (t.mismatch) WriteTextFile(map_file, scenes::SceneToYaml(t.map));
  const std::string command =
      RerunCommand(c, row, dir / "scene.yaml", t.mismatch ? &map_file : nullptr, run.calls);
  WriteTextFile(dir / "rerun.sh", "#!/bin/sh\n# " + row.case_name + " " + row.params + " seed " +
                                      std::to_string(row.seed) + ": " + row.outcome + "\n" +
                                      command + " \"$@\"\n");
  fs::permissions(dir / "rerun.sh", fs::perms::owner_exec | fs::perms::group_exec,
                  fs::perm_options::add);
  harness::WriteReport(result, static_cast<int>(d), dir / "report");
  internal::WriteAliasMap(dir / "aliases.png", result.floor_plan, result.map,
                          TruePath(result.runs[d]), oracle);
}

}  // namespace

ShardSpec ShardSpec::Parse(const std::string& text, const std::string& flag) {
  ShardSpec s;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || !in.eof() || s.count < 1 ||
      s.index < 1 || s.index > s.count) {
    throw InputError(Problem{.key = flag,
                             .value = text,
                             .expected = "expected I/N with 1 <= I <= N (shard I of N), e.g. 2/4"});
  }
  return s;
}

std::string ShardSpec::ToString() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

fs::path FailureDir(const fs::path& failures, int run, const std::string& detector) {
  return failures / (std::to_string(run) + "_" + detector);
}

std::string ReadRerunCommand(const fs::path& failure_dir) {
  std::error_code error;
  if (!fs::exists(failure_dir / "rerun.sh", error)) return "";
  std::istringstream lines(ReadTextFile(failure_dir / "rerun.sh"));
  std::string line, command;
  while (std::getline(lines, line)) {
    // The command line, without the "$@" that passes the script's own arguments on.
    if (!line.empty() && line[0] != '#') command = line.substr(0, line.rfind(" \"$@\""));
  }
  return command;
}

std::string RerunCommand(const SuiteCase& c, const ResultRow& row, const fs::path& scene_file,
                         const fs::path* map_scene_file, const std::vector<TransformCall>& calls) {
  std::ostringstream cmd;
  cmd << "semloc run '" << scene_file.string() << "' --detector " << row.detector << " --localizer "
      << row.localizer << " --steps " << row.steps << " --seed " << row.seed << " --first-frame "
      << row.first_frame;
  if (row.localizer == "pf") cmd << " --particles " << c.run.particles;
  if (c.run.injection) cmd << " --injection " << *c.run.injection;
  if (c.run.initial_reset) cmd << " --initial-reset " << *c.run.initial_reset;
  if (c.run.initial_particles) cmd << " --initial-particles " << *c.run.initial_particles;
  if (c.run.initial_modes) {
    cmd << " --initial-modes "
        << (*c.run.initial_modes == localization::ResetModes::kLikelihood ? "likelihood" : "grid");
  }
  if (c.run.gain) cmd << " --gain " << *c.run.gain;
  if (c.run.tempering) cmd << " --tempering " << *c.run.tempering;
  if (map_scene_file) cmd << " --map-scene '" << map_scene_file->string() << "'";
  for (const TransformCall& call : calls) {
    if (call.name == "kidnap") {
      cmd << " --kidnap-step " << call.Get("step").Label() << " --kidnap-jump "
          << call.Get("jump_frames").Label();
    } else if (call.name == "detector_faults") {
      cmd << " --oracle-miss " << call.Get("miss").Label() << " --oracle-hallucinations "
          << call.Get("hallucinations").Label() << " --oracle-confusion "
          << call.Get("confusion").Label();
    }
  }
  return cmd.str();
}

struct SuiteRunner::Caches {
  std::map<int, harness::SceneFile> files;
  OracleCache oracles;
};

SuiteRunner::SuiteRunner(const Suite& suite) : suite_(suite), caches_(std::make_unique<Caches>()) {}
SuiteRunner::~SuiteRunner() = default;

std::vector<ResultRow> SuiteRunner::Run(const RunSpec& run, const fs::path* failures,
                                        const fs::path* aliases) {
  const SuiteCase& c = suite_.cases.at(run.case_index);
  auto file = caches_->files.find(run.case_index);
  if (file == caches_->files.end()) {
    file = caches_->files.emplace(run.case_index, harness::LoadSceneFile(c.scene)).first;
  }
  return RunTransformed(run, ApplyTransforms(file->second.scene, run.calls, run.seed),
                        file->second.detector_settings, failures, aliases);
}

std::vector<ResultRow> SuiteRunner::RunFiles(const RunSpec& run, const fs::path& scene_file,
                                             const fs::path* map_scene_file) {
  const harness::SceneFile world = harness::LoadSceneFile(scene_file);
  std::vector<TransformCall> settings;
  for (const TransformCall& call : run.calls) {
    if (call.name == "kidnap" || call.name == "detector_faults") settings.push_back(call);
  }
  TransformedScene t = ApplyTransforms(world.scene, settings, run.seed);
  if (map_scene_file) {
    t.map = harness::LoadSceneFile(*map_scene_file).scene;
    t.mismatch = true;
  }
  return RunTransformed(run, t, world.detector_settings, nullptr, nullptr);
}

std::vector<ResultRow> SuiteRunner::RunTransformed(const RunSpec& run, const TransformedScene& t,
                                                   const harness::DetectorSettings& settings,
                                                   const fs::path* failures,
                                                   const fs::path* aliases) {
  const SuiteCase& c = suite_.cases.at(run.case_index);
  const harness::ClosedLoopOptions loop = LoopOptions(c, run, t, settings);
  const harness::ClosedLoopResult result = t.mismatch
                                               ? harness::RunClosedLoopWithMap(t.world, t.map, loop)
                                               : harness::RunClosedLoop(t.world, loop);
  const std::vector<Pose2> path = TruePath(result.runs[0]);
  const AmbiguityOracle& oracle =
      caches_->oracles.Get(t.map, c.oracle_cell_m, loop.oracle.max_range_m);
  const PathAmbiguitySummary along = OracleAlongRun(oracle, path, result.kidnap_step);
  std::vector<ResultRow> rows;
  for (size_t d = 0; d < result.runs.size(); ++d) {
    const RunAmbiguityMetrics m = ComputeRunMetrics(result.runs[d], along);
    rows.push_back(MakeRow(suite_, c, run, t, result, d, m));
    if (failures && !rows.back().succeeded) {
      WriteFailure(FailureDir(*failures, run.index, rows.back().detector), c, run, t, result, d,
                   rows.back(), along, m);
    }
  }
  if (aliases) internal::WriteAliasMap(*aliases, result.floor_plan, result.map, path, along);
  return rows;
}

ShardResult RunShard(const Suite& suite, const fs::path& out, const StressRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<RunSpec> all = ExpandSuite(suite);
  std::vector<const RunSpec*> mine;
  for (const RunSpec& run : all) {
    if (run.index % options.shard.count == options.shard.index - 1) mine.push_back(&run);
  }
  std::error_code error;
  fs::create_directories(out / "aliases", error);
  if (error) {
    throw InputError(
        Problem{.key = "--out",
                .value = out.string(),
                .expected = "expected a folder that can be created: " + error.message()});
  }
  // A previous run's results must not pass for this one's until it has finished.
  fs::remove(out / "results.csv", error);
  fs::remove(out / "summary.json", error);
  fs::remove(out / "junit.xml", error);
  fs::remove_all(out / "failures", error);
  SuiteRunner runner(suite);
  ShardResult shard;
  const fs::path failures = out / "failures";
  for (size_t i = 0; i < mine.size(); ++i) {
    const RunSpec& run = *mine[i];
    const SuiteCase& c = suite.cases[run.case_index];
    const bool first_of_group =
        run.seed == c.seeds.front() && run.first_frame == c.run.first_frames.front();
    const fs::path aliases = out / "aliases" / (c.name + "_g" + std::to_string(run.group) + ".png");
    std::vector<ResultRow> rows;
    try {
      rows = runner.Run(run, &failures, first_of_group ? &aliases : nullptr);
    } catch (const InputError& e) {
      // Which run could not be set up, then why.
      std::vector<Problem> problems = {
          Problem{.file = suite.file.string(),
                  .line = c.line,
                  .key = "cases." + c.name,
                  .value = (run.label.empty() ? "" : run.label + " ") + "seed " +
                           std::to_string(run.seed) + " frame " + std::to_string(run.first_frame),
                  .expected = "expected a run that can be set up; it could not:"}};
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
      throw InputError(std::move(problems));
    }
    shard.rows.insert(shard.rows.end(), rows.begin(), rows.end());
    if (options.progress) {
      StressProgress p{
          .done = static_cast<int>(i) + 1, .total = static_cast<int>(mine.size()), .run = &run};
      for (size_t r = shard.rows.size() - rows.size(); r < shard.rows.size(); ++r) {
        p.rows.push_back(&shard.rows[r]);
      }
      options.progress(p);
    }
  }
  WriteResultsCsv(out / "results.csv", shard.rows);
  shard.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code absolute_error;
  const fs::path suite_path = fs::absolute(suite.file, absolute_error);
  const nlohmann::ordered_json json = {
      {"format", "semloc-stress-shard/1"}, {"suite", suite_path.lexically_normal().string()},
      {"shard", options.shard.ToString()}, {"runs", mine.size()},
      {"suite_runs", all.size()},          {"wall_s", shard.wall_s},
      {"suite_text", suite.text}};
  WriteTextFile(out / "shard.json", json.dump(1) + "\n");
  return shard;
}

}  // namespace semloc::stress
