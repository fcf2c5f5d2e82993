// Seed 002's experiment end to end on a few small views: the detectors, the candidates, the
// cross-validated feature sets and the files they are reported in.
#include "harness/multimodal_eval.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/multimodal_train.h"
#include "multimodal/image_detector.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

MultimodalEvalOptions Small(const std::string& out) {
  MultimodalEvalOptions o;
  o.scene = fs::path(SEMLOC_SOURCE_DIR) / "scenes/office.yaml";
  o.overrides = {"sensors.camera.width=320", "sensors.camera.height=240"};
  o.views.scenes = 3;
  o.views.views_per_scene = 4;
  o.detector_scenes = 3;
  o.folds = 3;
  o.negatives = 600;
  o.detector.first_stage_negatives = 300;
  o.classes = {"monitor", "mug"};
  o.out = fs::temp_directory_path() / out;
  fs::remove_all(o.out);
  return o;
}

TEST(MultimodalEval, WritesEveryFeatureSetPerClassAndRepeatsByteForByte) {
  const MultimodalEvalOptions options = Small("semloc_multimodal_eval_a");
  const MultimodalEvalSummary s = RunMultimodalEval(options);
  EXPECT_EQ(s.views, 12);
  EXPECT_EQ(s.detector_views, 12);
  ASSERT_EQ(s.rows.size(), 14u);  // 7 feature sets x 2 classes.
  EXPECT_EQ(s.rows[0].features, "image_only");
  EXPECT_EQ(s.rows[13].features, "multimodal");
  for (const MaxF1Row& r : s.rows) {
    EXPECT_GE(r.max_f1, 0.0) << r.features << " " << r.class_name;
    EXPECT_LE(r.max_f1, 1.0) << r.features << " " << r.class_name;
  }
  EXPECT_EQ(s.rows[0].delta, 0.0);
  EXPECT_GT(s.classes[0].positives, 10);  // monitors, mirrored.
  EXPECT_GT(s.classes[0].labelled, 5);
  // Monitors are large and distinct: even this little data finds some.
  EXPECT_GT(s.rows[0].max_f1, 0.2);
  const std::string csv = Read(options.out / "max_f1.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "features,class,max_f1,delta");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 15);
  EXPECT_TRUE(fs::exists(options.out / "pr_curves.png"));
  EXPECT_TRUE(fs::exists(options.out / "max_f1.md"));
  const nlohmann::json summary = nlohmann::json::parse(Read(options.out / "summary.json"));
  EXPECT_EQ(summary["views"], 12);
  EXPECT_EQ(summary["max_f1"].size(), 14u);

  const MultimodalEvalOptions again = Small("semloc_multimodal_eval_b");
  RunMultimodalEval(again);
  EXPECT_EQ(Read(again.out / "max_f1.csv"), csv);
  EXPECT_EQ(Read(again.out / "pr.csv"), Read(options.out / "pr.csv"));
}

TEST(MultimodalTrain, WritesAModelWhoseDetectorsLoad) {
  MultimodalEvalOptions options = Small("semloc_multimodal_train");
  options.classes = {"monitor"};
  const MultimodalTrainSummary s = RunMultimodalTrain(options);
  EXPECT_EQ(s.classes, 1);
  const nlohmann::json model = nlohmann::json::parse(Read(options.out / "model.json"));
  EXPECT_EQ(model["format"], "semloc-multimodal-model/1");
  ASSERT_EQ(model["classes"].size(), 1u);
  EXPECT_EQ(model["classes"][0]["theta"].size(), 18u);  // f^2d and the 17 3D features.
  const multimodal::ImageDetector detector = multimodal::ImageDetector::Load(
      (options.out / model["classes"][0]["detector"].get<std::string>()).string());
  EXPECT_GT(detector.dictionary().patches.size(), 0u);
}

}  // namespace
}  // namespace semloc::harness
