#include "stress/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/angles.h"

namespace semloc::stress {
namespace {

bool Near(const Pose2& a, const Pose2& b, const FilterMetricOptions& o) {
  return std::hypot(a.x - b.x, a.y - b.y) <= o.near_m &&
         std::abs(WrapAngle(a.yaw - b.yaw)) <= DegToRad(o.near_deg);
}

// The run ended on a pose the world once could not tell from the truth: a far alias of the last
// frame, or an alias some step's history allowed, carried along by the true motion since.
bool EndedOnAnAlias(const harness::DetectorRun& run, const PathAmbiguitySummary& oracle,
                    const FilterMetricOptions& o) {
  const Pose2& estimate = run.steps.back().estimate;
  const Pose2& last = run.steps.back().truth;
  for (const Pose2& alias : oracle.steps.back().far_aliases) {
    if (Near(estimate, alias, o)) return true;
  }
  for (size_t k = 0; k < oracle.steps.size(); ++k) {
    for (const Pose2& alias : oracle.steps[k].history_aliases) {
      const Pose2 carried = alias * run.steps[k].truth.Inverse() * last;
      if (Near(estimate, carried, o)) return true;
    }
  }
  return false;
}

}  // namespace

std::string ToString(Outcome outcome) {
  switch (outcome) {
    case Outcome::kSucceeded:
      return "ok";
    case Outcome::kWorldAmbiguous:
      return "world_ambiguous";
    case Outcome::kChoseWrongly:
      return "filter_chose_wrongly";
    case Outcome::kLost:
      return "lost";
  }
  return "lost";
}

std::optional<Outcome> ParseOutcome(const std::string& text) {
  for (Outcome o :
       {Outcome::kSucceeded, Outcome::kWorldAmbiguous, Outcome::kChoseWrongly, Outcome::kLost}) {
    if (ToString(o) == text) return o;
  }
  return std::nullopt;
}

RunAmbiguityMetrics ComputeRunMetrics(const harness::DetectorRun& run,
                                      const PathAmbiguitySummary& oracle,
                                      const FilterMetricOptions& options) {
  if (run.steps.size() != oracle.steps.size() || run.steps.empty()) {
    throw std::invalid_argument("ComputeRunMetrics: " + std::to_string(run.steps.size()) +
                                " steps run, " + std::to_string(oracle.steps.size()) +
                                " in the oracle's summary; expected the same, >= 1");
  }
  RunAmbiguityMetrics m;
  m.ambiguous_fraction = oracle.ambiguous_fraction;
  m.oracle_ambiguous_until = oracle.disambiguated_at;
  double far = 0.0;
  for (size_t k = 0; k < run.steps.size(); ++k) {
    const harness::StepRecord& step = run.steps[k];
    const PathAmbiguity& world = oracle.steps[k];
    m.max_alias_spread_m = std::max(m.max_alias_spread_m, world.spread_m);
    far += world.single_frame_far_clusters;
    m.has_modes = m.has_modes || !step.modes.empty();
    StepAmbiguity a{.single_frame_far_clusters = world.single_frame_far_clusters,
                    .history_far_clusters = world.history_far_clusters};
    for (const localization::PoseMode& mode : step.modes) {
      if (Near(mode.pose, step.truth, options)) {
        a.mass_near_truth += mode.mass;
        a.covered = a.covered || mode.mass >= options.covering_mass;
        continue;
      }
      const bool on_alias =
          std::any_of(world.history_aliases.begin(), world.history_aliases.end(),
                      [&](const Pose2& p) { return Near(mode.pose, p, options); });
      if (on_alias) a.mass_on_aliases += mode.mass;
    }
    const bool ambiguous = world.history_far_clusters > 0;
    a.overconfident = ambiguous && a.mass_on_aliases >= options.overconfident_mass;
    m.steps.push_back(a);
    if (!ambiguous) continue;
    ++m.ambiguous_steps;
    m.covered_steps += a.covered ? 1 : 0;
    m.overconfident_steps += a.overconfident ? 1 : 0;
  }
  m.mean_far_aliases = far / static_cast<double>(run.steps.size());
  if (run.converged_step) m.time_to_disambiguate = *run.converged_step - oracle.disambiguated_at;
  if (run.succeeded()) {
    m.outcome = Outcome::kSucceeded;
  } else if (oracle.steps.back().history_far_clusters > 0) {
    m.outcome = Outcome::kWorldAmbiguous;
  } else if (EndedOnAnAlias(run, oracle, options)) {
    m.outcome = Outcome::kChoseWrongly;
  } else {
    m.outcome = Outcome::kLost;
  }
  return m;
}

}  // namespace semloc::stress
