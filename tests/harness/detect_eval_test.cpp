// Acceptance test of the soft detector on the shipped station: soft heatmaps along its trajectory,
// with its default (mild) degradations, scored against ground truth. Needs an OpenGL (OSMesa)
// context.
//
// It asserts the detection goals: recall >= 0.8 for clocks and ticket machines and >= 0.6 for
// trashcans and payphones, AUC >= 0.85 for every class, with detect-eval's defaults (templates cut
// at 14 m without margin, masked, a block counting when 3/4 covered; sigma 1.5 px; per-class
// elevation bands from the class heights). The measured rows: docs/detection.md.
#include "harness/detect_eval.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "scenes/scene.h"

namespace semloc::harness {
namespace {

struct ClassGoals {
  double min_recall;
  double min_auc;
};

TEST(StationDetectEval, SoftHeatmapsMeetTheRecallAndAucGoals) {
  const scenes::SceneDescription scene =
      scenes::LoadScene(std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml");
  DetectEvalOptions options;
  // Every second frame of the 90 (the even ones, 45 panoramas, every 4 m) keeps the test near a
  // minute on two cores; docs/detection.md's table is of the same subset. The hard thresholds were
  // chosen on the odd frames, so the hard rows printed here are held-out figures.
  options.frame_stride = 2;
  options.picture_stride = 0;
  const DetectEvalReport report = RunDetectEval(scene, options);
  ASSERT_TRUE(report.degraded);
  ASSERT_EQ(report.frames, 45);
  const std::map<std::string, ClassGoals> goals = {{"clock", {0.8, 0.85}},
                                                   {"trashcan", {0.6, 0.85}},
                                                   {"payphone", {0.6, 0.85}},
                                                   {"ticket_machine", {0.8, 0.85}}};
  ASSERT_EQ(report.rows.size(), 8u);  // soft, then hard.
  for (const DetectEvalRow& row : report.rows) {
    SCOPED_TRACE(row.detector + " " + row.class_name);
    const ClassGoals& g = goals.at(row.class_name);
    std::printf("%s %-15s n %3d  recall %.3f  AUC %.3f  false peaks/pano %.1f\n",
                row.detector.c_str(), row.class_name.c_str(), row.result.n_landmarks,
                row.result.recall, row.result.auc, row.result.false_peaks_per_panorama);
    EXPECT_GT(row.result.n_landmarks, 0);
    if (row.detector != "soft") continue;  // the goals are for the soft heatmaps.
    EXPECT_GE(row.result.recall, g.min_recall);
    EXPECT_GE(row.result.auc, g.min_auc);
  }
}

}  // namespace
}  // namespace semloc::harness
