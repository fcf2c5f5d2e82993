#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/closed_loop.h"
#include "stress/ambiguity_oracle.h"

namespace semloc::stress {

// Why a run failed (docs/stress.md, "Classification").
enum class Outcome {
  kSucceeded,
  kWorldAmbiguous,  // at the end the oracle still finds a history-consistent far alias.
  kChoseWrongly,    // the world told them apart, but the filter ended on an alias it once had.
  kLost,            // failed anywhere else.
};
// "ok", "world_ambiguous", "filter_chose_wrongly", "lost".
std::string ToString(Outcome outcome);
std::optional<Outcome> ParseOutcome(const std::string& text);

// Thresholds of the filter-side metrics; the defaults are the ones docs/stress.md states.
struct FilterMetricOptions {
  double near_m = 1.0;              // a mode or estimate "at" a pose: within this ...
  double near_deg = 10.0;           // ... and this.
  double covering_mass = 0.05;      // a mode covering the truth holds at least this.
  double overconfident_mass = 0.9;  // mass on wrong aliases that counts as overconfident.
};

// One step of a run against the oracle (failures/RUN_DETECTOR/ambiguity.csv).
struct StepAmbiguity {
  int single_frame_far_clusters = 0;
  int history_far_clusters = 0;
  double mass_near_truth = 0.0;  // posterior modes within near_* of the truth.
  double mass_on_aliases = 0.0;  // modes within near_* of a history-consistent far alias.
  bool covered = false;          // a mode of >= covering_mass at the truth.
  bool overconfident = false;    // mass_on_aliases >= overconfident_mass, while ambiguous.
};

// One run's ambiguity and filter-side metrics against the oracle.
struct RunAmbiguityMetrics {
  double ambiguous_fraction = 0.0;  // steps with a far alias in that frame alone.
  int ambiguous_steps = 0;          // steps with a history-consistent far alias.
  // The last step with a history-consistent far alias (PathAmbiguitySummary::disambiguated_at:
  // 0 if none, the run's length if the path never disambiguates it).
  int oracle_ambiguous_until = 0;
  double max_alias_spread_m = 0.0;
  double mean_far_aliases = 0.0;  // per step, this frame alone.
  // Of the ambiguous steps (PF only; the grid localizer has no posterior masses): those with a
  // mode of >= covering_mass within near_* of the truth, and those with >= overconfident_mass
  // within near_* of a history-consistent far alias.
  int covered_steps = 0;
  int overconfident_steps = 0;
  bool has_modes = false;  // the localizer reported posterior modes.
  // The filter's converged step minus oracle_ambiguous_until (steps; nullopt if the
  // filter never converged).
  std::optional<int> time_to_disambiguate;
  Outcome outcome = Outcome::kSucceeded;
  std::vector<StepAmbiguity> steps;  // one per step.
};

// Compares a detector's run with the oracle's path summary (one entry per step of the run).
// Throws std::invalid_argument if the sizes differ.
RunAmbiguityMetrics ComputeRunMetrics(const harness::DetectorRun& run,
                                      const PathAmbiguitySummary& oracle,
                                      const FilterMetricOptions& options = {});

}  // namespace semloc::stress
