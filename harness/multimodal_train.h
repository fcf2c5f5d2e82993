#pragma once

#include "harness/multimodal_eval.h"

namespace semloc::harness {

// What RunMultimodalTrain did.
struct MultimodalTrainSummary {
  int classes = 0;
  int views = 0;           // views the multi-modal models were fitted on.
  int detector_views = 0;  // views the image-only detectors were trained on.
};

// `semloc multimodal train`: as RunMultimodalEval, but every evaluated scene trains: one
// image-only detector and one multi-modal model (all 17 3D features, l2 cross-validated over
// options.folds scene folds) per class, written to options.out as model.json (classes, window
// sizes, logistic weights) and detector_<class>.yml.gz (the patch dictionary and the boosted
// trees). Throws as RunMultimodalEval.
MultimodalTrainSummary RunMultimodalTrain(const MultimodalEvalOptions& options);

}  // namespace semloc::harness
