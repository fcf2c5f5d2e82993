#include "harness/internal/multimodal_pipeline.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <random>

#include "core/error.h"
#include "core/opencv_bridge.h"
#include "core/random.h"
#include "depth/normals.h"
#include "depth/super_resolution.h"
#include "harness/internal/timing.h"
#include "harness/multimodal_views.h"
#include "multimodal/training_windows.h"

namespace semloc::harness::internal {
using multimodal::Detection;
using multimodal::ImageDetector;
using multimodal::MultimodalExample;
using multimodal::PixelBox;

namespace {

constexpr std::uint64_t kNegativeStream = 0x5eed002100000000ull;
constexpr std::uint64_t kDetectorStream = 0x5eed002200000000ull;

// A view kept for cutting training windows: its colour image and annotations only.
struct DetectorView {
  CameraImage image;
  CameraAnnotations annotations;
};

PixelBox BoxOf(const CameraLandmarkAnnotation& l) {
  return {l.box[0], l.box[1], l.box[2], l.box[3]};
}

// The class's objects in a view: `training` (visible enough and at least windows.min_box_px:
// the labelled boxes of the training set), `sought` (those also at least min_object_px: what
// the evaluation counts) and `ignored` (every other visible one).
void Objects(const CameraAnnotations& annotations, const std::string& name,
             const MultimodalEvalOptions& options, std::vector<PixelBox>& training,
             std::vector<PixelBox>& sought, std::vector<PixelBox>& ignored) {
  for (const CameraLandmarkAnnotation& l : annotations.landmarks) {
    if (l.class_name != name || l.visible_pixels == 0) continue;
    const PixelBox b = BoxOf(l);
    const int side = std::min(b.u1 - b.u0 + 1, b.v1 - b.v0 + 1);
    const bool visible = l.visible_fraction >= options.min_visible_fraction;
    if (visible && side >= options.windows.min_box_px) training.push_back(b);
    (visible && side >= options.min_object_px ? sought : ignored).push_back(b);
  }
}

// The median width / height of the class's positive boxes (1 without any), in [0.25, 4].
double ClassAspect(const std::vector<DetectorView>& views, const std::string& name,
                   const multimodal::WindowCutOptions& windows) {
  std::vector<double> aspects;
  for (const DetectorView& v : views) {
    for (const CameraLandmarkAnnotation& l : v.annotations.landmarks) {
      if (l.class_name != name || l.visible_fraction < windows.min_visible_fraction) continue;
      const PixelBox b = BoxOf(l);
      const int w = b.u1 - b.u0 + 1, h = b.v1 - b.v0 + 1;
      if (std::min(w, h) >= windows.min_box_px) aspects.push_back(static_cast<double>(w) / h);
    }
  }
  if (aspects.empty()) return 1.0;
  std::nth_element(aspects.begin(), aspects.begin() + aspects.size() / 2, aspects.end());
  return std::clamp(aspects[aspects.size() / 2], 0.25, 4.0);
}

ImageRgb8 Mirrored(const ImageRgb8& window) {
  ImageRgb8 out(window.width, window.height, window.channels);
  cv::Mat dst = cv_bridge::AsMat(out);
  cv::flip(cv_bridge::AsMat(window), dst, 1);
  return out;
}

// The cascade's rejection trace lowered to the windows the search meets on objects: over up to
// 40 detector views showing the class, every window the exact search keeps that overlaps a
// positive box by more than 50 % (IoU), cut as the detector sees it. The training positives
// alone, cut around their boxes, give a trace that drops most door handles and ski boots
// (docs/multimodal.md, "Speed").
std::vector<double> CalibratedTrace(const std::vector<DetectorView>& views,
                                    const ImageDetector& detector, const std::string& name,
                                    double aspect, const MultimodalEvalOptions& options) {
  constexpr int kViews = 40;
  std::vector<std::vector<double>> sums{detector.rejection_trace()};
  int used = 0;
  for (const DetectorView& v : views) {
    const std::vector<PixelBox> boxes =
        multimodal::PositiveBoxes(v.annotations, name, options.windows);
    if (boxes.empty()) continue;
    if (used++ == kViews) break;
    for (const Detection& d : detector.Detect(v.image.rgb, multimodal::kRejectionMinLogOdds)) {
      double overlap = 0.0;
      for (const PixelBox& b : boxes) overlap = std::max(overlap, multimodal::Overlap(d.box, b));
      if (overlap <= 0.5) continue;
      sums.push_back(
          detector.PartialSums(multimodal::CutWindow(v.image, d.box, aspect, options.windows)));
    }
  }
  return multimodal::LeastPartialSums(sums);
}

// Cuts the class's training windows from the detector views and trains its detector.
ImageDetector TrainClass(const std::vector<DetectorView>& views, int class_index,
                         const MultimodalEvalOptions& options, MultimodalClassSummary& summary) {
  const std::string& name = summary.class_name;
  summary.aspect = ClassAspect(views, name, options.windows);
  std::mt19937_64 rng(
      DeriveSeed(options.views.seed, kNegativeStream, static_cast<std::uint64_t>(class_index)));
  const int per_view =
      (options.negatives + static_cast<int>(views.size()) - 1) / static_cast<int>(views.size());
  std::vector<ImageRgb8> positives, negatives;
  for (const DetectorView& v : views) {
    for (ImageRgb8& p :
         multimodal::CutPositives(v.image, v.annotations, name, summary.aspect, options.windows)) {
      if (options.mirror_positives) positives.push_back(Mirrored(p));
      positives.push_back(std::move(p));
    }
    const int want = std::min(per_view, options.negatives - static_cast<int>(negatives.size()));
    if (want <= 0) continue;
    for (ImageRgb8& n : multimodal::CutNegatives(v.image, v.annotations, name, summary.aspect, want,
                                                 options.windows, rng)) {
      negatives.push_back(std::move(n));
    }
  }
  summary.positives = static_cast<int>(positives.size());
  summary.negatives = static_cast<int>(negatives.size());
  if (positives.empty()) {
    throw InputError("multimodal eval: no training positive of class '" + name + "' in " +
                     std::to_string(views.size()) +
                     " detector views; expected at least one (use more --detector-scenes)");
  }
  const auto start = Clock::now();
  std::mt19937_64 train_rng(
      DeriveSeed(options.views.seed, kDetectorStream, static_cast<std::uint64_t>(class_index)));
  ImageDetector detector = ImageDetector::Train(positives, negatives, options.detector, train_rng);
  if (options.search == multimodal::DetectSearch::kCascade && options.calibrate_trace) {
    detector.SetRejectionTrace(CalibratedTrace(views, detector, name, summary.aspect, options));
  }
  summary.train_s = MsSince(start) / 1e3;
  summary.dictionary_patches = static_cast<int>(detector.dictionary().patches.size());
  return detector;
}

// Runs every class's detector on one view and builds its candidates with 3D features.
EvaluatedView EvaluateView(const MultimodalView& view, const std::vector<ImageDetector>& detectors,
                           const MultimodalEvalOptions& options,
                           std::vector<MultimodalClassSummary>& classes, double& sr_ms,
                           double& detect_ms, double& features_ms) {
  auto start = Clock::now();
  const depth::SuperResolutionResult dense =
      depth::SolveMrf(view.image.rgb, view.laser, options.mrf);
  const SceneRepresentation scene = depth::MakeSceneRepresentation(
      view.image.rgb, dense.depth_m, view.image.camera, options.normals);
  sr_ms += MsSince(start);
  const Eigen::Isometry3d T_floor_camera = multimodal::FloorFromCamera(view.annotations.sensor);
  const double min_log_odds = std::log(options.min_probability / (1.0 - options.min_probability));
  const int n = static_cast<int>(detectors.size());
  EvaluatedView out;
  out.scene = view.scene;
  out.examples.resize(n);
  out.truth.resize(n);
  out.ignored.resize(n);
  std::vector<std::vector<Detection>> detections(n);
  std::vector<double> class_ms(n, 0.0);
  // Classes in parallel; each detector is single-threaded, so each time is its own.
  cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& r) {
    for (int c = r.start; c < r.end; ++c) {
      const auto t = Clock::now();
      detections[c] =
          detectors[c].Detect(view.image.rgb, min_log_odds, options.search, options.cascade_slack);
      class_ms[c] = MsSince(t);
    }
  });
  for (int c = 0; c < n; ++c) {
    detect_ms += class_ms[c];
    classes[c].detect_ms += class_ms[c];
  }
  start = Clock::now();
  for (int c = 0; c < n; ++c) {
    std::vector<PixelBox> training;
    Objects(view.annotations, classes[c].class_name, options, training, out.truth[c],
            out.ignored[c]);
    multimodal::TrainingImage image{.scene = &scene,
                                    .T_floor_camera = T_floor_camera,
                                    .detections = std::move(detections[c]),
                                    .labelled = training};
    const auto score_box = [&](int, const PixelBox& box) {
      return detectors[c].LogOdds(
          multimodal::CutWindow(view.image, box, classes[c].aspect, options.windows));
    };
    out.examples[c] = multimodal::BuildTrainingSet(
        {image}, options.features, score_box, options.min_probability, options.candidate_overlap);
    for (const MultimodalExample& e : out.examples[c]) classes[c].candidates += e.added ? 0 : 1;
    classes[c].labelled += static_cast<int>(out.truth[c].size());
  }
  features_ms += MsSince(start);
  return out;
}

}  // namespace

std::vector<std::string> ClassNames(const MultimodalEvalOptions& options) {
  if (!options.classes.empty()) return options.classes;
  return {std::begin(kSeed002Classes), std::end(kSeed002Classes)};
}

std::vector<ImageDetector> TrainDetectors(const scenes::SceneDescription& office,
                                          const MultimodalEvalOptions& options,
                                          MultimodalEvalSummary& summary) {
  MultimodalViewOptions detector_views = options.views;
  detector_views.first_scene = options.views.first_scene + options.views.scenes;
  detector_views.scenes = options.detector_scenes;
  const int total = detector_views.scenes * detector_views.views_per_scene;
  std::vector<DetectorView> training;
  GenerateMultimodalViews(office, detector_views, [&](const MultimodalView& v) {
    DetectorView kept{.annotations = v.annotations};
    kept.image.camera = v.image.camera;
    kept.image.T_world_camera = v.image.T_world_camera;
    kept.image.rgb = v.image.rgb;
    training.push_back(std::move(kept));
    if (options.progress) {
      options.progress("detector views", static_cast<int>(training.size()), total);
    }
  });
  summary.detector_views = static_cast<int>(training.size());
  std::vector<ImageDetector> detectors;
  for (size_t c = 0; c < summary.classes.size(); ++c) {
    detectors.push_back(TrainClass(training, static_cast<int>(c), options, summary.classes[c]));
    if (options.progress) {
      options.progress("training", static_cast<int>(c) + 1,
                       static_cast<int>(summary.classes.size()));
    }
  }
  return detectors;
}

std::vector<EvaluatedView> EvaluateViews(const scenes::SceneDescription& office,
                                         const MultimodalEvalOptions& options,
                                         const std::vector<ImageDetector>& detectors,
                                         MultimodalEvalSummary& summary) {
  std::vector<EvaluatedView> views;
  const int total = options.views.scenes * options.views.views_per_scene;
  GenerateMultimodalViews(office, options.views, [&](const MultimodalView& v) {
    views.push_back(EvaluateView(v, detectors, options, summary.classes,
                                 summary.super_resolution_ms, summary.detect_ms,
                                 summary.features_ms));
    if (options.progress) options.progress("views", static_cast<int>(views.size()), total);
  });
  summary.views = static_cast<int>(views.size());
  for (MultimodalClassSummary& c : summary.classes) c.detect_ms /= summary.views;
  summary.super_resolution_ms /= summary.views;
  summary.detect_ms /= summary.views;
  summary.features_ms /= summary.views;
  return views;
}

}  // namespace semloc::harness::internal
