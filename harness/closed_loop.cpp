#include "harness/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"
#include "core/random.h"
#include "detection/bearing_detectors.h"
#include "detection/class_bands.h"
#include "detection/templates.h"
#include "harness/internal/frame_prefetcher.h"
#include "harness/internal/loop_localizer.h"
#include "harness/internal/timing.h"
#include "harness/templates.h"
#include "recognition/feature_detector.h"
#include "sim/episode.h"

namespace semloc::harness {
namespace {

using internal::Clock;
using internal::MsSince;

// Whether the detectors include the template-based soft or hard detector.
bool NeedsImages(const std::vector<DetectorKind>& detectors) {
  return std::any_of(detectors.begin(), detectors.end(), [](DetectorKind d) {
    return d == DetectorKind::kSoft || d == DetectorKind::kHard;
  });
}

bool NeedsFeatures(const std::vector<DetectorKind>& detectors) {
  return std::find(detectors.begin(), detectors.end(), DetectorKind::kFeatures) != detectors.end();
}

std::optional<int> ReconvergedStep(const std::vector<StepRecord>& steps, int kidnap_step) {
  if (kidnap_step < 1 || kidnap_step > static_cast<int>(steps.size())) return std::nullopt;
  std::vector<localization::PoseError> after;
  for (size_t i = kidnap_step - 1; i < steps.size(); ++i) after.push_back(steps[i].error);
  const auto k = localization::ConvergedStep(after);
  if (!k) return std::nullopt;
  return *k + kidnap_step - 1;
}

void ThrowIfNoLandmarks(const ObjectMap& map, const std::string& file, const std::string& key) {
  if (map.landmarks.empty()) {
    throw InputError(Problem{.file = file,
                             .key = key,
                             .value = "[]",
                             .expected = "a map with at least one landmark to localize against"});
  }
}

// Convergence, mean error after it and reconvergence after a kidnapping; times per step.
void Summarize(DetectorRun& run, std::optional<int> kidnap_step) {
  std::vector<localization::PoseError> errors;
  for (const StepRecord& r : run.steps) errors.push_back(r.error);
  run.converged_step = localization::ConvergedStep(errors);
  if (run.converged_step) {
    run.mean_position_error_after_convergence_m =
        localization::MeanPositionErrorFrom(errors, *run.converged_step);
  }
  if (kidnap_step) run.reconverged_step = ReconvergedStep(run.steps, *kidnap_step);
  const double n = static_cast<double>(run.steps.size());
  run.render_ms /= n;
  run.detect_ms /= n;
  run.localize_ms /= n;
}

// options.templates, or those of templates_dir, or templates cut from the scene for `camera`.
ClosedLoopOptions WithTemplates(const ClosedLoopOptions& options,
                                const scenes::SceneDescription& scene,
                                const PanoramaCamera& camera) {
  ClosedLoopOptions with = options;
  if (NeedsFeatures(options.detectors) && !options.feature_database) {
    with.feature_database = std::make_shared<const recognition::ObjectDatabase>(
        LoadOrTrainFeatureDatabase(scene, camera, options.features));
  }
  if (!NeedsImages(options.detectors) || !options.templates.empty()) return with;
  std::vector<std::string> names;
  for (const auto& c : scene.classes) names.push_back(c.name);
  with.templates = options.templates_dir
                       ? detection::ReadTemplates(*options.templates_dir, names)
                       : CutTemplates(scene, camera, options.detector_settings.cut);
  return with;
}

// One localizer per detector: the filter seeded per detector, with the detector's gain.
std::vector<std::unique_ptr<internal::LoopLocalizer>> MakeLocalizers(
    const std::vector<LoopDetector>& detectors, const LoopWorld& world,
    const ClosedLoopOptions& options, const localization::ParticleFilterOptions& filter_options) {
  std::vector<std::unique_ptr<internal::LoopLocalizer>> localizers;
  for (size_t d = 0; d < detectors.size(); ++d) {
    if (options.localizer == LocalizerKind::kGrid) {
      localizers.push_back(internal::MakeGridLocalizer(options.grid, world.map, world.floor_min,
                                                       world.floor_max, world.floor_plan));
      continue;
    }
    localization::ParticleFilterOptions detector_options = filter_options;
    if (detectors[d].likelihood_gain) {
      detector_options.likelihood.gain = *detectors[d].likelihood_gain;
    }
    localizers.push_back(internal::MakeParticleFilterLocalizer(
        detector_options, world.map,
        std::mt19937_64(DeriveSeed(options.seed, streams::kLocalizer, d)), world.floor_plan));
  }
  return localizers;
}

}  // namespace

std::string ToString(DetectorKind detector) {
  switch (detector) {
    case DetectorKind::kSoft:
      return "soft";
    case DetectorKind::kHard:
      return "hard";
    case DetectorKind::kOracle:
      return "oracle";
    case DetectorKind::kFeatures:
      return "features";
  }
  return "?";
}

std::string ToString(LocalizerKind localizer) {
  return localizer == LocalizerKind::kParticleFilter ? "pf" : "grid";
}

DetectorKind ParseDetectorKind(const std::string& text, const std::string& flag) {
  if (text == "soft") return DetectorKind::kSoft;
  if (text == "hard") return DetectorKind::kHard;
  if (text == "oracle") return DetectorKind::kOracle;
  if (text == "features") return DetectorKind::kFeatures;
  throw InputError(
      Problem{.key = flag, .value = text, .expected = "expected soft, hard, features or oracle"});
}

LocalizerKind ParseLocalizerKind(const std::string& text, const std::string& flag) {
  if (text == "pf") return LocalizerKind::kParticleFilter;
  if (text == "grid") return LocalizerKind::kGrid;
  throw InputError(Problem{.key = flag, .value = text, .expected = "expected pf or grid"});
}

void SetInjection(localization::ParticleFilterOptions& options, double floor) {
  const bool off = floor == 0.0;
  options.injection.fraction = floor;
  options.injection.alpha_slow = off ? 0.0 : 0.05;
  options.injection.alpha_fast = off ? 0.0 : 0.5;
}

localization::ParticleFilterOptions DefaultLoopFilterOptions() {
  localization::ParticleFilterOptions options;
  SetInjection(options, 0.02);
  return options;
}

std::string ClosedLoopOptions::Validate() const {
  std::ostringstream errors;
  if (detectors.empty()) errors << "ClosedLoopOptions.detectors: empty: expected at least one\n";
  if (num_steps < 1) errors << "ClosedLoopOptions.num_steps = " << num_steps << ": must be >= 1\n";
  if (num_steps > sim::kMaxEpisodeSteps) {
    errors << "ClosedLoopOptions.num_steps = " << num_steps
           << ": must be <= " << sim::kMaxEpisodeSteps << "\n";
  }
  if (first_frame < 0) {
    errors << "ClosedLoopOptions.first_frame = " << first_frame << ": must be >= 0\n";
  }
  if (width && *width <= 0) errors << "ClosedLoopOptions.width = " << *width << ": must be > 0\n";
  if (height && *height <= 0) {
    errors << "ClosedLoopOptions.height = " << *height << ": must be > 0\n";
  }
  if (kidnap_step && (*kidnap_step < 2 || *kidnap_step > num_steps)) {
    errors << "ClosedLoopOptions.kidnap_step = " << *kidnap_step << ": must be in [2, " << num_steps
           << "] (the number of steps)\n";
  }
  if (kidnap_jump_frames < 0) {
    errors << "ClosedLoopOptions.kidnap_jump_frames = " << kidnap_jump_frames << ": must be >= 0\n";
  }
  if (image_likelihood_gain &&
      !(*image_likelihood_gain > 0.0 && std::isfinite(*image_likelihood_gain))) {
    errors << "ClosedLoopOptions.image_likelihood_gain = " << *image_likelihood_gain
           << ": must be > 0\n";
  }
  const bool images = NeedsImages(detectors);
  std::string text = errors.str();
  for (const std::string& v :
       {localizer == LocalizerKind::kParticleFilter ? particle_filter.Validate() : grid.Validate(),
        oracle.Validate(), images ? detector_settings.Validate() : std::string()}) {
    if (!v.empty()) text += v + (v.back() == '\n' ? "" : "\n");
  }
  if (!text.empty()) text.pop_back();
  return text;
}

bool DetectorRun::succeeded() const {
  if (!converged_step || steps.empty()) return false;
  const localization::ConvergenceCriteria criteria;
  return final_error().position_m < criteria.max_position_m &&
         final_error().heading < criteria.max_heading;
}

std::vector<LoopDetector> MakeLoopDetectors(const ClosedLoopOptions& options, const ObjectMap& map,
                                            const PanoramaCamera& camera, double camera_height_m) {
  ThrowIfInvalid(options.Validate());
  if (NeedsImages(options.detectors) && options.templates.empty()) {
    throw InputError(
        "ClosedLoopOptions.templates: empty: the soft and hard detectors need one template per "
        "class");
  }
  const DetectorSettings& settings = options.detector_settings;
  std::vector<detection::SoftTemplate> templates = options.templates;
  if (NeedsImages(options.detectors)) {
    detection::SetClassBands(templates, settings.class_bands,
                             settings.class_bands.enabled
                                 ? map.ClassHeights()
                                 : std::map<std::string, ClassHeightRange>{},
                             camera, camera_height_m, settings.soft, settings.cut.distance_m,
                             options.particle_filter.visibility.range_m);
  }
  std::vector<LoopDetector> detectors;
  for (size_t d = 0; d < options.detectors.size(); ++d) {
    LoopDetector loop_detector;
    switch (options.detectors[d]) {
      case DetectorKind::kSoft: {
        const detection::SoftBearingDetectorOptions soft{
            .soft = settings.soft,
            .conditioning = settings.conditioning,
            .stretch_thresholds = settings.hard.thresholds,
            .default_stretch_threshold = settings.hard.default_threshold,
            .peak_threshold = settings.peak_threshold,
            .peak_separation = settings.peak_separation};
        loop_detector.detector =
            std::make_unique<detection::SoftBearingDetector>(soft, templates, camera);
        loop_detector.likelihood_gain = options.image_likelihood_gain;
        break;
      }
      case DetectorKind::kHard:
        loop_detector.detector = std::make_unique<detection::HardBearingDetector>(
            settings.soft, settings.hard, templates, camera);
        loop_detector.likelihood_gain = options.image_likelihood_gain;
        break;
      case DetectorKind::kOracle:
        loop_detector.detector = std::make_unique<detection::OracleDetector>(
            options.oracle, map.class_names,
            std::mt19937_64(DeriveSeed(options.seed, streams::kDetector, d)));
        break;
      case DetectorKind::kFeatures: {
        if (!options.feature_database) {
          throw InputError(
              "ClosedLoopOptions.feature_database: empty: the features detector needs an object "
              "database");
        }
        const recognition::ExtractorKind kind = options.feature_database->extractor;
        loop_detector.detector = std::make_unique<recognition::FeatureDetector>(
            recognition::Recognizer(*options.feature_database, recognition::MakeExtractor(kind)));
        loop_detector.likelihood_gain = options.image_likelihood_gain;
        break;
      }
    }
    detectors.push_back(std::move(loop_detector));
  }
  return detectors;
}

ClosedLoopResult RunLoop(FrameSource& frames, const LoopWorld& world,
                         std::vector<LoopDetector> detectors, const ClosedLoopOptions& options) {
  const std::string violations = options.localizer == LocalizerKind::kParticleFilter
                                     ? options.particle_filter.Validate()
                                     : options.grid.Validate();
  ThrowIfInvalid(violations);
  ThrowIfNoLandmarks(world.map, "", "map.landmarks");
  if (detectors.empty()) throw InputError("RunLoop: no detectors: expected at least one");
  ClosedLoopResult result;
  result.scene_name = world.scene_name;
  result.map = world.map;
  result.floor_plan = world.floor_plan;
  result.camera_height = frames.camera_height_m();
  result.localizer = options.localizer;
  result.num_particles = options.localizer == LocalizerKind::kParticleFilter
                             ? options.particle_filter.num_particles
                             : 0;
  result.seed = options.seed;
  result.first_frame = options.first_frame;
  const int num_steps = frames.num_frames();
  const int num_classes = static_cast<int>(world.map.class_names.size());

  // Lines of sight start at the camera the frames come from, whatever the options say.
  localization::ParticleFilterOptions filter_options = options.particle_filter;
  filter_options.visibility.camera_height_m = frames.camera_height_m();
  std::vector<std::unique_ptr<internal::LoopLocalizer>> localizers =
      MakeLocalizers(detectors, world, options, filter_options);
  // Eq. 7 at the true pose for the report, from a one-particle filter.
  localization::ParticleFilterOptions expected_options = filter_options;
  expected_options.num_particles = 1;
  const localization::ParticleFilter expected_model(expected_options, world.map, std::mt19937_64(0),
                                                    world.floor_plan);

  const int heatmap_step =
      options.heatmap_step > 0 ? std::min(options.heatmap_step, num_steps) : num_steps;
  result.runs.resize(detectors.size());
  for (size_t d = 0; d < detectors.size(); ++d) {
    result.runs[d].detector = detectors[d].detector->name();
    result.runs[d].heatmap_step = heatmap_step;
  }

  double start_time = 0.0;
  internal::FramePrefetcher prefetcher(frames, options.prefetch_frames);
  for (int step = 1; step <= num_steps; ++step) {
    internal::FramePrefetcher::Produced produced = prefetcher.Next();
    std::optional<Frame>& frame = produced.frame;
    const double render_ms = produced.produce_ms;
    if (!frame) throw std::runtime_error("RunLoop: the frame source ended before its frames");
    if (step == 1) start_time = frame->timestamp;
    if (frame->teleported && !result.kidnap_step) result.kidnap_step = step;
    StepProgress progress{.step = step, .num_steps = num_steps};
    for (size_t d = 0; d < detectors.size(); ++d) {
      DetectorRun& run = result.runs[d];
      StepRecord record{.step = step,
                        .frame = frame->index,
                        .timestamp = frame->timestamp - start_time,
                        .truth = frame->T_world_robot,
                        .kidnapped = frame->teleported,
                        .render_ms = render_ms};
      const auto t_detect = Clock::now();
      const detection::Observation observation = detectors[d].detector->Detect(*frame);
      record.detect_ms = MsSince(t_detect);

      const auto t_localize = Clock::now();
      const internal::LocalizerStep located = localizers[d]->Step(*frame, observation);
      record.localize_ms = MsSince(t_localize);
      record.estimate = located.estimate;
      record.num_modes = located.num_modes;
      record.modes = located.modes;
      record.error = localization::ComputePoseError(record.estimate, record.truth);

      if (std::find(options.snapshot_steps.begin(), options.snapshot_steps.end(), step) !=
          options.snapshot_steps.end()) {
        run.snapshots.push_back(localizers[d]->Snapshot(step));
      }
      if (step == heatmap_step) {
        run.observed_heatmaps = observation.heatmaps;
        const int num_bins = observation.heatmaps.empty() ? options.oracle.num_bins
                                                          : observation.heatmaps[0].num_bins();
        run.expected_heatmaps.clear();
        for (int c = 1; c <= num_classes; ++c) {
          run.expected_heatmaps.push_back(
              expected_model.ExpectedHeatmap(frame->T_world_robot, c, num_bins));
        }
      }
      run.render_ms += render_ms;
      run.detect_ms += record.detect_ms;
      run.localize_ms += record.localize_ms;
      progress.errors.push_back(record.error);
      run.steps.push_back(record);
    }
    if (options.progress) options.progress(progress);
  }
  for (DetectorRun& run : result.runs) Summarize(run, result.kidnap_step);
  return result;
}

namespace {

// The map and floor plan the robot localizes in: the episode's own, or `map_scene`'s.
LoopWorld MakeLoopWorld(const sim::Episode& episode, const scenes::SceneDescription* map_scene,
                        const FloorPlanBuildOptions& plan_options) {
  const scenes::SceneDescription& known = map_scene ? *map_scene : episode.scene();
  LoopWorld world{.scene_name = episode.scene().name,
                  .map = map_scene ? map_scene->MakeObjectMap() : episode.object_map(),
                  .floor_plan = BuildFloorPlan(known, plan_options),
                  .floor_min = known.floor_min,
                  .floor_max = known.floor_max};
  if (map_scene && world.map.class_names != episode.object_map().class_names) {
    throw InputError(Problem{.file = map_scene->source_file.string(),
                             .key = "classes",
                             .value = std::to_string(world.map.class_names.size()) + " classes",
                             .expected = "the same classes, in the same order, as the scene run"});
  }
  return world;
}

ClosedLoopResult RunClosedLoopIn(const scenes::SceneDescription& scene,
                                 const scenes::SceneDescription* map_scene,
                                 const ClosedLoopOptions& options) {
  ThrowIfInvalid(options.Validate());
  if (map_scene && std::any_of(map_scene->clutter.begin(), map_scene->clutter.end(),
                               [](const auto& c) { return !c.class_name.empty(); })) {
    throw InputError(Problem{.file = map_scene->source_file.string(),
                             .key = "clutter",
                             .value = "clutter of a landmark class",
                             .expected = "a map scene whose landmarks are all in `objects`"});
  }
  const bool landmarks =
      !scene.objects.empty() || std::any_of(scene.clutter.begin(), scene.clutter.end(),
                                            [](const auto& c) { return !c.class_name.empty(); });
  if (!landmarks) ThrowIfNoLandmarks({}, scene.source_file.string(), "objects");
  sim::Episode episode(scene, sim::EpisodeOptions{.first_frame = options.first_frame,
                                                  .num_steps = options.num_steps,
                                                  .kidnap_step = options.kidnap_step,
                                                  .kidnap_jump_frames = options.kidnap_jump_frames,
                                                  .seed = options.seed,
                                                  .width = options.width,
                                                  .height = options.height});
  LoopWorld world = MakeLoopWorld(episode, map_scene, options.floor_plan);
  ThrowIfNoLandmarks(world.map, (map_scene ? *map_scene : scene).source_file.string(), "objects");
  const ClosedLoopOptions with = WithTemplates(options, scene, episode.camera());
  std::vector<LoopDetector> detectors =
      MakeLoopDetectors(with, world.map, episode.camera(), episode.camera_height_m());
  // The frames carry what the detectors read: degraded colours, laser scans, visible fractions.
  detection::DetectorNeeds needs;
  for (const LoopDetector& d : detectors) {
    const detection::DetectorNeeds n = d.detector->needs();
    needs.rgb = needs.rgb || n.rgb;
    needs.laser_scans = needs.laser_scans || n.laser_scans;
    needs.visible_fraction = needs.visible_fraction || n.visible_fraction;
  }
  episode.SetOutputs(options.degrade && needs.rgb, needs.laser_scans, needs.visible_fraction);
  return RunLoop(episode, world, std::move(detectors), with);
}

}  // namespace

ClosedLoopResult RunClosedLoop(const scenes::SceneDescription& scene,
                               const ClosedLoopOptions& options) {
  return RunClosedLoopIn(scene, nullptr, options);
}

ClosedLoopResult RunClosedLoopWithMap(const scenes::SceneDescription& world_scene,
                                      const scenes::SceneDescription& map_scene,
                                      const ClosedLoopOptions& options) {
  return RunClosedLoopIn(world_scene, &map_scene, options);
}

ClosedLoopResult RunClosedLoopOnDataset(const DatasetReader& dataset,
                                        const scenes::SceneDescription& scene,
                                        const ClosedLoopOptions& options) {
  ThrowIfInvalid(options.Validate());
  if (options.kidnap_step) {
    throw InputError(Problem{.key = "--kidnap-step",
                             .value = std::to_string(*options.kidnap_step),
                             .expected = "kidnapping needs live simulation, not --dataset"});
  }
  LoopWorld world{.scene_name = scene.name,
                  .map = dataset.object_map(),
                  .floor_plan = BuildFloorPlan(scene, options.floor_plan),
                  .floor_min = scene.floor_min,
                  .floor_max = scene.floor_max};
  ThrowIfNoLandmarks(world.map, (dataset.dir() / "map.json").string(), "landmarks");
  if (world.map.class_extents.empty() &&
      scene.MakeObjectMap().class_names == world.map.class_names) {
    // Datasets written before map.json carried class extents: take them from scene.yaml.
    world.map.class_extents = scene.MakeObjectMap().class_extents;
  }
  DatasetFrameSource frames(dataset, options.first_frame, options.num_steps);
  const ClosedLoopOptions with = WithTemplates(options, scene, frames.camera());
  std::vector<LoopDetector> detectors =
      MakeLoopDetectors(with, world.map, frames.camera(), frames.camera_height_m());
  return RunLoop(frames, world, std::move(detectors), with);
}

}  // namespace semloc::harness
