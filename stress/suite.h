#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "harness/closed_loop.h"

namespace semloc::stress {

// The `format` every suite file declares (docs/stress.md, "Suite files").
inline constexpr const char* kSuiteFormat = "semloc-suite/1";

// One value of a transform parameter: a number (numbers.size() == 1), a 2D point (2) or a text
// (numbers empty).
struct ParamValue {
  std::vector<double> numbers;
  std::string text;
  // "2", "0.5", "44:20.5" or the text: how results.csv and the junit names show it.
  std::string Label() const;
};

// A transform parameter as a suite gives it: one value, or several that the suite sweeps.
struct SweptParam {
  std::string name;
  std::vector<ParamValue> values;  // >= 1.
};

// One entry of a case's `transforms` list, every parameter of the transform present (defaults
// filled in).
struct TransformSpec {
  std::string name;
  std::vector<SweptParam> params;
  int line = 0;
};

// A transform with one value per parameter: what a run applies.
struct TransformCall {
  std::string name;
  std::vector<std::pair<std::string, ParamValue>> params;
  // The parameter's value; throws std::logic_error if the transform has no such parameter.
  const ParamValue& Get(const std::string& param) const;
};

// How each run of a case drives the loop.
struct RunSettings {
  // Compared on the same frames: one results row per detector and run.
  std::vector<harness::DetectorKind> detectors = {harness::DetectorKind::kOracle};
  harness::LocalizerKind localizer = harness::LocalizerKind::kParticleFilter;
  int particles = 2000;
  int steps = 30;
  std::vector<int> first_frames = {0};
  // The loop's random-particle injection floor (harness::SetInjection); nullopt: the loop's.
  std::optional<double> injection;
  // The share of the first cloud drawn around the first panorama's grid modes
  // (localization::SensorResetOptions::initial_share); nullopt: the loop's.
  std::optional<double> initial_reset;
  // Where that share's modes come from (localization::SensorResetOptions::initial_modes,
  // `grid` or `likelihood`); nullopt: the loop's.
  std::optional<localization::ResetModes> initial_modes;
  // Global localization's first cloud (localization::ParticleFilterOptions::initial_particles),
  // >= particles; nullopt: the loop's.
  std::optional<int> initial_particles;
  // The particle filter's likelihood gain for every detector (semloc run --gain), > 0;
  // nullopt: the loop's (1 for the oracle, 0.5 for the image detectors).
  std::optional<double> gain;
  // The likelihood's tempering exponent (semloc run --tempering), >= 0; nullopt: the loop's.
  std::optional<double> tempering;
};

// What a seed group (one combination of the swept values, one detector, every seed and start
// frame) must show; unset ones are not checked.
struct Expectations {
  std::optional<double> min_success_rate;           // share of runs that succeeded.
  std::optional<double> max_median_converged_step;  // over the converged runs.
  std::optional<double> min_mode_coverage;          // pooled over the ambiguous steps.
  std::optional<double> max_overconfidence;         // pooled over the ambiguous steps.
  std::optional<double> max_lost_rate;              // runs classified "lost".
  std::optional<double> max_wrong_choice_rate;      // runs classified "filter chose wrongly".
  std::optional<double> max_world_ambiguous_rate;   // runs classified "world ambiguous".
  bool any() const;
};

struct SuiteCase {
  std::string name;             // [a-z0-9_]+, unique in the suite.
  std::filesystem::path scene;  // absolute.
  std::vector<TransformSpec> transforms;
  RunSettings run;
  std::vector<std::uint64_t> seeds = {1};
  Expectations expect;
  double oracle_cell_m = 0.25;  // the ambiguity oracle's floor grid (metres, > 0).
  int line = 0;
};

struct Suite {
  std::string name;
  std::filesystem::path file;  // as given.
  std::string text;            // the file's bytes: shards compare them before merging.
  std::vector<SuiteCase> cases;
};

// The most runs a suite may expand to (ExpandSuite); LoadSuite refuses more.
inline constexpr long kMaxSuiteRuns = 100'000;

// Reads and validates a semloc-suite/1 file. Throws InputError listing every problem, each with
// file, line, key, value and what was expected (unknown keys and transforms included, and a
// suite of more than kMaxSuiteRuns runs).
Suite LoadSuite(const std::filesystem::path& path);

// One run of a suite: a case, a combination of its swept values (its group), a seed and a
// start frame. Runs are numbered in suite order: case, group (the last swept parameter
// fastest), seed, start frame.
struct RunSpec {
  int index = 0;  // 0-based over the whole suite.
  int case_index = 0;
  int group = 0;      // 0-based within the case.
  std::string label;  // "remove_landmarks.count=2 move_landmarks.distance_m=3", or "".
  std::vector<TransformCall> calls;
  std::uint64_t seed = 1;
  int first_frame = 0;
};

// Every run of the suite, in order.
std::vector<RunSpec> ExpandSuite(const Suite& suite);

// The calls of `spec` at one value index per swept parameter (over the params of every
// transform, in order, non-swept ones included with index 0), and their label.
std::vector<TransformCall> CallsAt(const std::vector<TransformSpec>& specs,
                                   const std::vector<int>& value_index, std::string* label);

}  // namespace semloc::stress
