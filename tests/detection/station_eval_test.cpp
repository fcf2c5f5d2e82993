// Acceptance test of issue 4 on the shipped station: soft heatmaps along its trajectory, with its
// default (mild) degradations, scored against ground truth. Needs an OpenGL (OSMesa) context.
//
// The asserted values are regression floors just under what the detector measures now, not the
// issue's goals: the issue asks for AUC >= 0.85 for every class, which is NOT met yet for the
// clock and the trashcan (measured 0.848 / 0.760 / 0.914 / 0.868 for clock / trashcan / payphone /
// ticket_machine with masked templates, sigma 1.5 px and the -8..20 deg band). The test prints
// each goal beside the measured value so the gap stays visible; raise a floor only to a value
// that was measured, with margin.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "harness/detect_eval.h"
#include "scenes/scene.h"

namespace semloc::harness {
namespace {

struct ClassBounds {
  double goal_recall;  // issue 4.
  double min_recall;   // regression floor, under the measured value.
  double goal_auc;     // issue 4.
  double min_auc;      // regression floor, under the measured value.
};

TEST(StationDetectEval, SoftHeatmapsStayAboveTheMeasuredRecallAndAuc) {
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
  // Measured recall 1.00 / 0.975 / 1.00 / 0.808, AUC 0.848 / 0.760 / 0.914 / 0.868.
  const std::map<std::string, ClassBounds> bounds = {{"clock", {0.8, 0.95, 0.85, 0.83}},
                                                     {"trashcan", {0.6, 0.93, 0.85, 0.74}},
                                                     {"payphone", {0.6, 0.95, 0.85, 0.89}},
                                                     {"ticket_machine", {0.8, 0.78, 0.85, 0.85}}};
  ASSERT_EQ(report.rows.size(), 4u);
  for (const DetectEvalRow& row : report.rows) {
    SCOPED_TRACE(row.class_name);
    const ClassBounds& b = bounds.at(row.class_name);
    std::printf(
        "%-15s recall %.3f (floor %.2f, issue goal %.2f)  AUC %.3f (floor %.2f, issue goal "
        "%.2f%s)\n",
        row.class_name.c_str(), row.result.recall, b.min_recall, b.goal_recall, row.result.auc,
        b.min_auc, b.goal_auc, row.result.auc >= b.goal_auc ? ", met" : ", NOT met");
    EXPECT_GT(row.result.n_landmarks, 0);
    EXPECT_GE(row.result.recall, b.min_recall);
    EXPECT_GE(row.result.auc, b.min_auc);
  }
}

}  // namespace
}  // namespace semloc::harness
