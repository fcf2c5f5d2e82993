#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "depth/normals.h"
#include "depth/super_resolution.h"
#include "harness/multimodal_views.h"
#include "multimodal/evaluation.h"
#include "multimodal/features_3d.h"
#include "multimodal/image_detector.h"
#include "multimodal/training_windows.h"

namespace semloc::harness {

// Options of RunMultimodalEval (`semloc multimodal eval`): seed 002 sec. 5's experiment.
struct MultimodalEvalOptions {
  std::filesystem::path scene;         // the office (needs sensors.camera and tilting_laser).
  std::vector<std::string> overrides;  // "dotted.key=VALUE".
  // The evaluated views: scenes 0 .. views.scenes - 1 of the clutter generator for views.seed.
  MultimodalViewOptions views;
  // The image-only detectors are trained on views of other scenes of the same generator
  // (indices from views.scenes on), as seed 002 trained them on data apart from its 420
  // images; these many scenes of views.views_per_scene views.
  int detector_scenes = 42;
  int folds = 6;  // k-fold cross-validation over the evaluated scenes (scene s in fold s % k).
  // Positives per class are also mirrored left to right (seed 002 does not say; it doubles the
  // few positives of rare classes such as the door handle).
  bool mirror_positives = true;
  int negatives = 20000;  // per class, cut evenly from the detector views (seed 002: 20,000).
  multimodal::WindowCutOptions windows;
  multimodal::ImageDetectorOptions detector;
  // How the detectors search each view (multimodal::DetectSearch): kExact finds every window
  // above min_probability; kCascade drops windows by the rejection trace, faster.
  multimodal::DetectSearch search = multimodal::DetectSearch::kExact;
  double cascade_slack = 0.0;  // kCascade's slack below the trace, log-odds, >= 0.
  // With kCascade: the trace lowered to the windows the exact search finds on objects in the
  // detector views (slower than the training positives' trace, and keeps their detections).
  bool calibrate_trace = false;
  // Candidates: image-only windows with P > min_probability (seed 002: 0.001), suppressed at
  // candidate_overlap (IoU) by f^2d; each model's detections are suppressed again at
  // nms_overlap by its own score before scoring.
  double min_probability = 0.001;
  double candidate_overlap = 0.5;
  double nms_overlap = 0.3;
  // A labelled object is sought when at least min_visible_fraction of it is visible and its
  // box is at least min_object_px on its smaller side; detections of the class's other visible
  // objects are neither found nor false alarms (PASCAL VOC's "difficult"). The 32-px window
  // cannot overlap a box much smaller than itself by more than 50 %; the training set labels
  // every visible enough box of at least windows.min_box_px.
  double min_visible_fraction = 0.5;
  int min_object_px = 24;
  multimodal::Features3dOptions features;
  depth::MrfOptions mrf;
  depth::NormalOptions normals;
  std::vector<double> l2_candidates = {1e-4, 1e-3, 1e-2, 0.1, 1.0, 10.0};
  std::vector<std::string> classes;  // empty: seed 002's six.
  std::filesystem::path out;         // max_f1.csv, max_f1.md, pr.csv, summary.json, pictures.
  // (stage, done, total) as work progresses: "detector views", "training", "views", "folds".
  std::function<void(const std::string&, int, int)> progress;

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// One row of max_f1.csv: a feature set's pooled hold-out max-F1 for a class.
struct MaxF1Row {
  std::string features;  // multimodal::FeatureSets() name.
  std::string class_name;
  double max_f1 = 0.0;
  double delta = 0.0;               // max_f1 - image_only's.
  std::vector<double> fold_max_f1;  // per hold-out fold (NaN where it has no object).
  double fold_min = 0.0, fold_max = 0.0;
};

// Per class: data and timing.
struct MultimodalClassSummary {
  std::string class_name;
  int positives = 0;  // detector training windows (mirrored ones included).
  int negatives = 0;
  double aspect = 1.0;         // window width / height.
  int dictionary_patches = 0;  // after trimming.
  int labelled = 0;            // objects to find in the evaluated views.
  int candidates = 0;          // candidate windows over the evaluated views.
  double train_s = 0.0;        // image-only detector training.
  double detect_ms = 0.0;      // mean per evaluated view.
};

// The --search the options stand for: "exact", "cascade" or "calibrated" (kCascade with
// calibrate_trace).
std::string SearchName(const MultimodalEvalOptions& options);

struct MultimodalEvalSummary {
  std::string scene_name;
  int views = 0, scenes = 0, detector_views = 0, folds = 0;
  std::string search;          // SearchName of the options.
  double cascade_slack = 0.0;  // log-odds, with "cascade" or "calibrated".
  std::vector<MultimodalClassSummary> classes;
  std::vector<MaxF1Row> rows;        // feature sets in Fig. 9's order, classes within.
  double super_resolution_ms = 0.0;  // mean per view (MRF and normals).
  double detect_ms = 0.0;            // mean per view, every class (image-only pass).
  double features_ms = 0.0;          // mean per view, 3D features of every candidate.
  double total_s = 0.0;
  // Fold and class pairs whose training folds held one label only: ranked by f^2d instead of a
  // fitted model (each feature set counted).
  int fallback_models = 0;
};

// Generates the detector views and trains one image-only detector per class, generates the
// evaluated views with their scene representations (MRF super-resolution of the registered
// sweep) and candidates, and for each fold fits every feature set's logistic model (eq. 12) on
// the other folds and scores the hold-out; writes `out`. Deterministic. Throws InputError for
// invalid options or a scene it cannot use, std::runtime_error if the outputs cannot be
// written.
MultimodalEvalSummary RunMultimodalEval(const MultimodalEvalOptions& options);

// Fig. 9's table as Markdown: rows the feature sets, columns the classes, "max-F1 (delta)".
std::string MaxF1Markdown(const MultimodalEvalSummary& summary);

}  // namespace semloc::harness
