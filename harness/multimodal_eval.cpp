#include "harness/multimodal_eval.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <random>
#include <set>

#include "core/error.h"
#include "core/opencv_bridge.h"
#include "core/random.h"
#include "core/validation.h"
#include "harness/internal/multimodal_outputs.h"
#include "harness/internal/multimodal_pipeline.h"
#include "harness/internal/timing.h"
#include "harness/scene_file.h"
#include "multimodal/multimodal_detector.h"

namespace semloc::harness {
namespace fs = std::filesystem;
using internal::EvaluatedView;
using multimodal::Detection;
using multimodal::ImageDetector;
using multimodal::LabelledBox;
using multimodal::MultimodalExample;
using multimodal::PixelBox;

namespace {

// Detections of one model on the views of one fold, suppressed per view by the model's score.
std::vector<Detection> ScoreFold(const std::vector<EvaluatedView>& views, int fold, int folds,
                                 int c, const multimodal::MultimodalModel* model,
                                 double nms_overlap) {
  std::vector<Detection> scored;
  for (size_t i = 0; i < views.size(); ++i) {
    if (views[i].scene % folds != fold) continue;
    std::vector<Detection> view_detections;
    for (const MultimodalExample& e : views[i].examples[c]) {
      if (e.added) continue;
      // Without a model (a fold with one label only) the image-only log-odds rank.
      const double score = model ? model->Probability(e.f2d, e.f3d) : e.f2d;
      view_detections.push_back({static_cast<int>(i), e.box, score});
    }
    for (const Detection& d :
         multimodal::NonMaximumSuppression(std::move(view_detections), nms_overlap)) {
      scored.push_back(d);
    }
  }
  return scored;
}

// The l2 weight's own cross-validation folds over the training scenes of outer fold `fold`:
// the scenes in order, dealt round-robin into max(2, folds - 1) folds (by scene, as the outer).
std::map<int, int> InnerFolds(const std::vector<EvaluatedView>& views, int fold, int folds) {
  std::set<int> scenes;
  for (const EvaluatedView& v : views) {
    if (v.scene % folds != fold) scenes.insert(v.scene);
  }
  const int inner = std::max(2, folds - 1);
  std::map<int, int> out;
  int i = 0;
  for (int s : scenes) out[s] = i++ % inner;
  return out;
}

// The sought objects (or with `ignored`, those not sought) of class c in fold `fold`'s views.
std::vector<LabelledBox> FoldTruth(const std::vector<EvaluatedView>& views, int fold, int folds,
                                   int c, bool ignored = false) {
  std::vector<LabelledBox> truth;
  for (size_t i = 0; i < views.size(); ++i) {
    if (views[i].scene % folds != fold) continue;
    for (const PixelBox& b : ignored ? views[i].ignored[c] : views[i].truth[c]) {
      truth.push_back({static_cast<int>(i), b});
    }
  }
  return truth;
}

// Fits each feature set per fold on the other folds and scores the hold-outs: rows of max_f1.csv
// and the pooled curves ([set][class]).
std::vector<MaxF1Row> CrossValidate(const std::vector<EvaluatedView>& views,
                                    const MultimodalEvalOptions& options,
                                    const std::vector<MultimodalClassSummary>& classes,
                                    std::vector<std::vector<multimodal::PrCurve>>& curves,
                                    int& fallbacks) {
  const auto& sets = multimodal::FeatureSets();
  const int n_classes = static_cast<int>(classes.size()), k = options.folds;
  std::vector<std::vector<std::vector<Detection>>> pooled(
      sets.size(), std::vector<std::vector<Detection>>(n_classes));
  std::vector<std::vector<std::vector<double>>> fold_f1(
      sets.size(), std::vector<std::vector<double>>(n_classes));
  std::vector<int> class_fallbacks(n_classes, 0);
  // Classes in parallel: each writes only its own slots.
  cv::parallel_for_(cv::Range(0, n_classes), [&](const cv::Range& range) {
    for (int c = range.start; c < range.end; ++c) {
      for (int f = 0; f < k; ++f) {
        std::vector<MultimodalExample> train;
        std::vector<int> inner;
        const std::map<int, int> inner_fold = InnerFolds(views, f, k);
        for (const EvaluatedView& v : views) {
          if (v.scene % k == f) continue;
          for (const MultimodalExample& e : v.examples[c]) {
            train.push_back(e);
            inner.push_back(inner_fold.at(v.scene));
          }
        }
        const auto positives = std::count_if(
            train.begin(), train.end(), [](const MultimodalExample& e) { return e.label == 1; });
        const bool fit = positives > 0 && positives < static_cast<long>(train.size()) &&
                         std::set<int>(inner.begin(), inner.end()).size() >= 2;
        const std::vector<LabelledBox> truth = FoldTruth(views, f, k, c);
        const std::vector<LabelledBox> ignored = FoldTruth(views, f, k, c, true);
        for (size_t s = 0; s < sets.size(); ++s) {
          std::unique_ptr<multimodal::MultimodalModel> model;
          if (fit) {
            model = std::make_unique<multimodal::MultimodalModel>(
                multimodal::FitMultimodal(sets[s].first, train, inner, options.l2_candidates));
          } else {
            ++class_fallbacks[c];
          }
          std::vector<Detection> scored =
              ScoreFold(views, f, k, c, model.get(), options.nms_overlap);
          fold_f1[s][c].push_back(
              truth.empty() ? std::numeric_limits<double>::quiet_NaN()
                            : multimodal::PrecisionRecall(scored, truth, 0.5, ignored).max_f1);
          // The folds' probabilities are pooled as they are: seed 002 reports "the aggregate
          // performance over the hold-out sets".
          pooled[s][c].insert(pooled[s][c].end(), scored.begin(), scored.end());
        }
      }
    }
  });
  for (int c = 0; c < n_classes; ++c) fallbacks += class_fallbacks[c];
  if (options.progress) options.progress("folds", k, k);
  curves.assign(sets.size(), std::vector<multimodal::PrCurve>(n_classes));
  std::vector<MaxF1Row> rows;
  for (size_t s = 0; s < sets.size(); ++s) {
    for (int c = 0; c < n_classes; ++c) {
      std::vector<LabelledBox> truth, ignored;
      for (int f = 0; f < k; ++f) {
        const std::vector<LabelledBox> t = FoldTruth(views, f, k, c);
        truth.insert(truth.end(), t.begin(), t.end());
        const std::vector<LabelledBox> i = FoldTruth(views, f, k, c, true);
        ignored.insert(ignored.end(), i.begin(), i.end());
      }
      curves[s][c] = multimodal::PrecisionRecall(pooled[s][c], truth, 0.5, ignored);
      MaxF1Row row{.features = sets[s].second,
                   .class_name = classes[c].class_name,
                   .max_f1 = curves[s][c].max_f1,
                   .fold_max_f1 = fold_f1[s][c]};
      row.delta = row.max_f1 - curves[0][c].max_f1;
      row.fold_min = std::numeric_limits<double>::infinity();
      row.fold_max = -std::numeric_limits<double>::infinity();
      for (double v : row.fold_max_f1) {
        if (std::isnan(v)) continue;
        row.fold_min = std::min(row.fold_min, v);
        row.fold_max = std::max(row.fold_max, v);
      }
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace

std::string MultimodalEvalOptions::Validate() const {
  std::string v;
  const std::string p = "MultimodalEvalOptions";
  RequireFinite(v, detector_scenes >= 1, p, "detector_scenes", detector_scenes, ">= 1");
  RequireFinite(v, folds >= 2 && folds <= views.scenes, p, "folds", folds,
                ">= 2 and <= the evaluated scenes (" + std::to_string(views.scenes) + ")");
  RequireFinite(v, negatives >= 1, p, "negatives", negatives, ">= 1");
  RequireFinite(v, cascade_slack >= 0.0, p, "cascade_slack", cascade_slack, ">= 0");
  RequireFinite(v, min_probability > 0.0 && min_probability < 1.0, p, "min_probability",
                min_probability, "in (0, 1)");
  RequireFinite(v, candidate_overlap > 0.0 && candidate_overlap <= 1.0, p, "candidate_overlap",
                candidate_overlap, "in (0, 1]");
  RequireFinite(v, nms_overlap > 0.0 && nms_overlap <= 1.0, p, "nms_overlap", nms_overlap,
                "in (0, 1]");
  RequireFinite(v, min_object_px >= 1, p, "min_object_px", min_object_px, ">= 1 (pixels)");
  RequireFinite(v, min_visible_fraction >= 0.0 && min_visible_fraction <= 1.0, p,
                "min_visible_fraction", min_visible_fraction, "in [0, 1]");
  if (l2_candidates.empty()) v += p + ".l2_candidates is empty; expected at least one weight\n";
  for (double l2 : l2_candidates) {
    RequireFinite(v, l2 >= 0.0, p, "l2_candidates", l2, ">= 0");
  }
  std::set<std::string> seen;
  for (const std::string& c : classes) {
    bool known = false;
    for (const char* k : kSeed002Classes) known = known || c == k;
    if (!known) {
      v += p + ".classes = " + c + ": expected mug, cup, monitor, clock, door_handle or ski_boot\n";
    } else if (!seen.insert(c).second) {
      v += p + ".classes = " + c + ": listed twice\n";
    }
  }
  return v + views.Validate() + windows.Validate() + detector.Validate() + features.Validate() +
         mrf.Validate() + normals.Validate();
}

std::string SearchName(const MultimodalEvalOptions& options) {
  if (options.search != multimodal::DetectSearch::kCascade) return "exact";
  return options.calibrate_trace ? "calibrated" : "cascade";
}

MultimodalEvalSummary RunMultimodalEval(const MultimodalEvalOptions& options) {
  ThrowIfInvalid(options.Validate());
  const auto start = internal::Clock::now();
  const SceneFile file = LoadSceneFile(options.scene, options.overrides);
  CheckMultimodalOffice(file.scene);
  MultimodalEvalSummary summary;
  summary.scene_name = file.scene.name;
  summary.folds = options.folds;
  summary.search = SearchName(options);
  summary.cascade_slack = options.cascade_slack;
  summary.scenes = options.views.scenes;
  for (const std::string& n : internal::ClassNames(options)) {
    summary.classes.push_back({.class_name = n});
  }
  internal::PrepareMultimodalOutputs(options.out);
  const std::vector<ImageDetector> detectors =
      internal::TrainDetectors(file.scene, options, summary);
  const std::vector<EvaluatedView> views =
      internal::EvaluateViews(file.scene, options, detectors, summary);
  std::vector<std::vector<multimodal::PrCurve>> curves;
  summary.rows = CrossValidate(views, options, summary.classes, curves, summary.fallback_models);
  summary.total_s = internal::MsSince(start) / 1e3;
  internal::WriteMultimodalOutputs(options.out, summary, curves);
  return summary;
}

}  // namespace semloc::harness
