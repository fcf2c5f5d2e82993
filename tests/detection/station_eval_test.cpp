// Acceptance test of issue 4 on the shipped station: soft heatmaps along its trajectory, with its
// default (mild) degradations, scored against ground truth. Needs an OpenGL (OSMesa) context.
#include <gtest/gtest.h>

#include <map>

#include "harness/detect_eval.h"
#include "scenes/scene.h"

namespace semloc::harness {
namespace {

TEST(StationDetectEval, SoftHeatmapsReachTheIssueRecallAndAuc) {
  const scenes::SceneDescription scene =
      scenes::LoadScene(std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml");
  DetectEvalOptions options;
  options.hard = false;
  // Every second frame of the 90 (45 panoramas, every 4 m) keeps the test near a minute on two
  // cores; the README's table is of the same subset.
  options.frame_stride = 2;
  options.picture_stride = 0;
  const DetectEvalReport report = RunDetectEval(scene, options);
  ASSERT_TRUE(report.degraded);
  ASSERT_EQ(report.frames, 45);
  const std::map<std::string, double> min_recall = {
      {"clock", 0.8}, {"ticket_machine", 0.8}, {"trashcan", 0.6}, {"payphone", 0.6}};
  ASSERT_EQ(report.rows.size(), 4u);
  for (const DetectEvalRow& row : report.rows) {
    SCOPED_TRACE(row.class_name);
    EXPECT_GT(row.result.n_landmarks, 0);
    EXPECT_GE(row.result.recall, min_recall.at(row.class_name));
    EXPECT_GE(row.result.auc, 0.85);
  }
}

}  // namespace
}  // namespace semloc::harness
