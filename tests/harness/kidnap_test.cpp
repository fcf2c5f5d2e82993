#include <gtest/gtest.h>

#include <string>

#include "core/angles.h"
#include "harness/closed_loop.h"
#include "scenes/scene.h"

namespace semloc::harness {
namespace {

const std::string kKidnapStation = std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml";

// Kidnapping in CI: the CI loop's setup (station, oracle, 2,000 particles, start frame 55,
// 512 x 128), the robot teleported half the trajectory ahead at step 20, injection as
// `semloc run --injection 0.02` sets it (augmented MCL, alpha_slow 0.05, alpha_fast 0.5, with
// the default sensor resetting: 0.8 of the injected particles around the grid localizer's
// modes for the panorama). A run is deterministic for a seed, so this guards the recovery end
// to end; the sweep over seeds: docs/experiments.md.
TEST(ClosedLoopKidnapping, OracleParticleFilterReconvergesWithinTwentySteps) {
  ClosedLoopOptions options;
  options.detectors = {DetectorKind::kOracle};
  options.particle_filter.num_particles = 2000;
  options.particle_filter.injection.fraction = 0.02;
  options.particle_filter.injection.alpha_slow = 0.05;
  options.particle_filter.injection.alpha_fast = 0.5;
  options.num_steps = 40;
  options.seed = 4;
  options.first_frame = 55;
  options.width = 512;
  options.height = 128;
  options.kidnap_step = 20;
  const ClosedLoopResult result = RunClosedLoop(scenes::LoadScene(kKidnapStation), options);
  ASSERT_EQ(result.runs.size(), 1u);
  const DetectorRun& run = result.runs[0];
  ASSERT_EQ(run.steps.size(), 40u);
  EXPECT_TRUE(run.steps[19].kidnapped);
  // The teleport moves the robot far from where the cloud is.
  EXPECT_GT(run.steps[19].error.position_m, 5.0);
  ASSERT_TRUE(run.reconverged_step.has_value());
  EXPECT_LE(*run.reconverged_step - 20, 20);
  EXPECT_LT(run.final_error().position_m, 1.0);
  EXPECT_LT(run.final_error().heading, DegToRad(10.0));
}

}  // namespace
}  // namespace semloc::harness
