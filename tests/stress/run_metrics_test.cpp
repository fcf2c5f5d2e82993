// The filter-side metrics against the oracle: mode coverage, overconfidence, classification.
#include "stress/run_metrics.h"

#include <gtest/gtest.h>

#include "core/angles.h"

namespace semloc::stress {
namespace {

// Three steps along x; the half-turn alias of each step 10 m off, which the history allows at
// steps 1-2 (`ambiguous_to` of them) and rules out after.
struct Fixture {
  harness::DetectorRun run;
  PathAmbiguitySummary oracle;

  explicit Fixture(int ambiguous_to) {
    for (int k = 0; k < 3; ++k) {
      harness::StepRecord s;
      s.step = k + 1;
      s.truth = Pose2{double(k), 0.0, 0.0};
      s.estimate = s.truth;
      run.steps.push_back(s);
      PathAmbiguity a;
      a.single_frame_far_clusters = 1;
      a.far_aliases = {Alias(k)};
      if (k < ambiguous_to) {
        a.history_far_clusters = 1;
        a.history_aliases = a.far_aliases;
      }
      oracle.steps.push_back(a);
    }
    oracle.disambiguated_at = ambiguous_to;
    oracle.ambiguous_fraction = 1.0;
  }
  static Pose2 Alias(int k) { return Pose2{10.0 - k, 0.0, kPi}; }
  void Modes(int k, std::vector<localization::PoseMode> modes) { run.steps[k].modes = modes; }
};

localization::PoseMode Mode(const Pose2& p, double mass) { return {.pose = p, .mass = mass}; }

TEST(RunMetrics, AModeOfFivePercentAtTheTruthCoversAnAmbiguousStep) {
  Fixture f(2);
  f.Modes(0, {Mode(Fixture::Alias(0), 0.85), Mode(Pose2{0.3, 0.2, 0.05}, 0.15)});
  f.Modes(1, {Mode(Fixture::Alias(1), 0.97), Mode(Pose2{1.0, 0.0, 0.0}, 0.03)});
  f.run.converged_step = 2;
  const RunAmbiguityMetrics m = ComputeRunMetrics(f.run, f.oracle);
  EXPECT_EQ(m.ambiguous_steps, 2);
  EXPECT_EQ(m.covered_steps, 1);        // step 2's mode at the truth holds 3 % only.
  EXPECT_EQ(m.overconfident_steps, 1);  // step 2: 97 % on the alias.
  EXPECT_TRUE(m.has_modes);
  EXPECT_EQ(*m.time_to_disambiguate, 0);
  EXPECT_DOUBLE_EQ(m.mean_far_aliases, 1.0);
}

TEST(RunMetrics, AFailureStillAmbiguousAtTheEndIsTheWorlds) {
  Fixture f(3);
  f.run.steps.back().estimate = Fixture::Alias(2);
  f.run.steps.back().error.position_m = 8.0;
  EXPECT_EQ(ComputeRunMetrics(f.run, f.oracle).outcome, Outcome::kWorldAmbiguous);
}

TEST(RunMetrics, EndingOnAnAliasTheHistoryRuledOutIsTheFiltersWrongChoice) {
  Fixture f(1);
  // The step-1 alias carried along the true motion: the filter kept following it.
  f.run.steps.back().estimate = Pose2{8.0, 0.0, kPi};
  f.run.steps.back().error.position_m = 6.0;
  f.oracle.steps.back().far_aliases.clear();
  EXPECT_EQ(ComputeRunMetrics(f.run, f.oracle).outcome, Outcome::kChoseWrongly);
}

TEST(RunMetrics, AFailureElsewhereIsLost) {
  Fixture f(1);
  f.run.steps.back().estimate = Pose2{-20.0, 5.0, 1.0};
  f.run.steps.back().error.position_m = 22.0;
  const RunAmbiguityMetrics m = ComputeRunMetrics(f.run, f.oracle);
  EXPECT_EQ(m.outcome, Outcome::kLost);
  EXPECT_FALSE(m.time_to_disambiguate.has_value());
  EXPECT_EQ(ToString(m.outcome), "lost");
  EXPECT_EQ(ParseOutcome("filter_chose_wrongly"), Outcome::kChoseWrongly);
}

}  // namespace
}  // namespace semloc::stress
