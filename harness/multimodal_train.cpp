#include "harness/multimodal_train.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "harness/internal/multimodal_outputs.h"
#include "harness/internal/multimodal_pipeline.h"
#include "harness/scene_file.h"

namespace semloc::harness {
namespace fs = std::filesystem;

MultimodalTrainSummary RunMultimodalTrain(const MultimodalEvalOptions& options) {
  ThrowIfInvalid(options.Validate());
  const SceneFile file = LoadSceneFile(options.scene, options.overrides);
  CheckMultimodalOffice(file.scene);
  internal::PrepareMultimodalOutputs(options.out, "model.json");
  MultimodalEvalSummary summary;
  for (const std::string& n : internal::ClassNames(options)) {
    summary.classes.push_back({.class_name = n});
  }
  const std::vector<multimodal::ImageDetector> detectors =
      internal::TrainDetectors(file.scene, options, summary);
  const std::vector<internal::EvaluatedView> views =
      internal::EvaluateViews(file.scene, options, detectors, summary);

  nlohmann::ordered_json classes = nlohmann::ordered_json::array();
  for (size_t c = 0; c < detectors.size(); ++c) {
    const std::string name = summary.classes[c].class_name;
    const std::string detector_file = "detector_" + name + ".yml.gz";
    detectors[c].Save((options.out / detector_file).string());
    std::vector<multimodal::MultimodalExample> examples;
    std::vector<int> fold;
    for (const internal::EvaluatedView& v : views) {
      for (const multimodal::MultimodalExample& e : v.examples[c]) {
        examples.push_back(e);
        fold.push_back(v.scene % options.folds);
      }
    }
    const multimodal::MultimodalModel model = multimodal::FitMultimodal(
        multimodal::FeatureSet::kMultimodal, examples, fold, options.l2_candidates);
    classes.push_back(
        {{"class", name},
         {"aspect", summary.classes[c].aspect},
         {"window_px", options.windows.window_px},
         {"detector", detector_file},
         {"features", "multimodal"},
         {"theta", std::vector<double>(model.logistic.theta.data(),
                                       model.logistic.theta.data() + model.logistic.theta.size())},
         {"bias", model.logistic.bias},
         {"examples", examples.size()},
         {"positives", summary.classes[c].positives}});
  }
  nlohmann::ordered_json j;
  j["format"] = "semloc-multimodal-model/1";
  j["scene"] = file.scene.name;
  j["seed"] = options.views.seed;
  j["views"] = summary.views;
  j["search"] = SearchName(options);
  if (j["search"] != "exact") j["cascade_slack"] = options.cascade_slack;
  j["detector_views"] = summary.detector_views;
  j["min_probability"] = options.min_probability;
  j["classes"] = std::move(classes);
  const fs::path path = options.out / "model.json";
  std::ofstream out(path, std::ios::binary);
  out << j.dump(1) << "\n";
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return {static_cast<int>(detectors.size()), summary.views, summary.detector_views};
}

}  // namespace semloc::harness
