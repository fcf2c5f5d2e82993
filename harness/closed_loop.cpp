#include "harness/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <random>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"
#include "core/random.h"
#include "harness/dataset_job.h"
#include "harness/report.h"
#include "localization/bearings.h"
#include "sim/degradation.h"
#include "sim/odometry.h"
#include "sim/robot.h"
#include "sim/simulator.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Streams of a run; distinct constants so they never coincide with each other.
constexpr std::uint64_t kOdometryStream = 0x10c0d0e7e5000001ull;
constexpr std::uint64_t kDegradeStream = 0x10cde9ade0000002ull;
constexpr std::uint64_t kOracleStream = 0x10c0ac1e00000003ull;
constexpr std::uint64_t kFilterStream = 0x10cf117e70000004ull;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::uint64_t Stream(std::uint64_t seed, std::uint64_t stream, int index) {
  return DeriveSeed(DeriveSeed(seed, streams::kFrame, stream & 0x7fffffff) ^ stream,
                    streams::kFrame, index);
}

// What the loop gets at one step, whatever the source.
struct SourceFrame {
  int frame = 0;
  double timestamp = 0.0;
  Pose2 truth;
  // Measured readings from the previous step's time to this one's; the first marks the start
  // (empty at step 1).
  std::vector<OdometrySample> odometry;
  Panorama panorama;
  FrameAnnotations annotations;
  double render_ms = 0.0;
  bool kidnapped = false;
};

using FrameSourceFn = std::function<SourceFrame(int step)>;

bool NeedsImages(const ClosedLoopOptions& options) {
  for (DetectorKind d : options.detectors) {
    if (d != DetectorKind::kOracle) return true;
  }
  return false;
}

bool NeedsOracle(const ClosedLoopOptions& options) {
  return std::find(options.detectors.begin(), options.detectors.end(), DetectorKind::kOracle) !=
         options.detectors.end();
}

// The grid localizer's "modes": the best pose and the runner-ups within twice its cost.
int GridModes(const localization::GridLocalizerResult& r) {
  int modes = 1;
  for (const auto& m : r.runner_ups) modes += m.cost <= 2.0 * r.best.cost + 1e-9;
  return modes;
}

std::optional<int> ReconvergedStep(const std::vector<StepRecord>& steps, int kidnap_step) {
  if (kidnap_step < 1 || kidnap_step > static_cast<int>(steps.size())) return std::nullopt;
  std::vector<localization::PoseError> after;
  for (size_t i = kidnap_step - 1; i < steps.size(); ++i) after.push_back(steps[i].error);
  const auto k = localization::ConvergedStep(after);
  if (!k) return std::nullopt;
  return *k + kidnap_step - 1;
}

// z - opening(z) in place (circular bins), the opening a minimum then a maximum over windows of
// `width` radians: what remains are the peaks narrower than the window.
void WhiteTopHat(BearingHeatmap& heatmap, double width) {
  const int n = heatmap.num_bins();
  const int half = static_cast<int>(std::lround(0.5 * width / (2.0 * kPi / n)));
  if (half < 1 || n < 2 * half + 1) return;
  auto window = [&](const std::vector<double>& in, bool take_min) {
    std::vector<double> out(n);
    for (int b = 0; b < n; ++b) {
      double v = in[b];
      for (int d = -half; d <= half; ++d) {
        const double w = in[((b + d) % n + n) % n];
        v = take_min ? std::min(v, w) : std::max(v, w);
      }
      out[b] = v;
    }
    return out;
  };
  const std::vector<double> opening = window(window(heatmap.values, true), false);
  for (int b = 0; b < n; ++b) heatmap.values[b] = std::max(0.0, heatmap.values[b] - opening[b]);
}

// clamp((z - median) / (top - median), 0, 1) in place, top = the maximum or, if given, the
// threshold; a flat heatmap (or a threshold not above the median) becomes all zeros.
void StretchContrast(BearingHeatmap& heatmap, std::optional<double> threshold = std::nullopt) {
  std::vector<double> sorted = heatmap.values;
  if (sorted.empty()) return;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double top =
      threshold ? *threshold : *std::max_element(heatmap.values.begin(), heatmap.values.end());
  const double span = top - median;
  for (double& v : heatmap.values)
    v = span > 1e-9 ? std::clamp((v - median) / span, 0.0, 1.0) : 0.0;
}

// The detect-localize loop shared by live simulation and datasets.
ClosedLoopResult RunLoop(const std::string& scene_name, const ObjectMap& map,
                         localization::FloorPlan floor_plan, const Eigen::Vector2d& floor_min,
                         const Eigen::Vector2d& floor_max, double camera_height,
                         const PanoramaCamera& camera, const ClosedLoopOptions& options,
                         const FrameSourceFn& source) {
  ClosedLoopResult result;
  result.scene_name = scene_name;
  result.map = map;
  result.floor_plan = floor_plan;
  result.camera_height = camera_height;
  result.localizer = options.localizer;
  result.num_particles = options.localizer == LocalizerKind::kParticleFilter
                             ? options.particle_filter.num_particles
                             : 0;
  result.seed = options.seed;
  result.first_frame = options.first_frame;
  result.kidnap_step = options.kidnap_step;
  const int num_classes = static_cast<int>(map.class_names.size());
  const int num_bins = options.oracle.num_bins;

  std::unique_ptr<detection::SoftDetector> soft;
  if (NeedsImages(options)) {
    std::vector<detection::SoftTemplate> templates = options.templates;
    SetClassBands(templates, options.class_bands, map.ClassHeights(), camera, camera_height,
                  options.soft, options.template_distance_m,
                  options.particle_filter.visibility.range_m);
    soft = std::make_unique<detection::SoftDetector>(options.soft, std::move(templates), camera);
  }
  std::unique_ptr<OracleDetector> oracle;
  if (NeedsOracle(options)) {
    oracle = std::make_unique<OracleDetector>(options.oracle, map.class_names);
  }
  // Lines of sight start at the camera this run renders from (scene or dataset), whatever the
  // options say.
  localization::ParticleFilterOptions filter_options = options.particle_filter;
  filter_options.visibility.camera_height_m = camera_height;
  std::vector<std::unique_ptr<localization::ParticleFilter>> filters;
  std::unique_ptr<localization::GridLocalizer> grid;
  if (options.localizer == LocalizerKind::kParticleFilter) {
    for (size_t d = 0; d < options.detectors.size(); ++d) {
      localization::ParticleFilterOptions detector_options = filter_options;
      if (options.detectors[d] != DetectorKind::kOracle && options.image_likelihood_gain) {
        detector_options.likelihood.gain = *options.image_likelihood_gain;
      }
      filters.push_back(std::make_unique<localization::ParticleFilter>(
          detector_options, map,
          std::mt19937_64(Stream(options.seed, kFilterStream, static_cast<int>(d))), floor_plan));
    }
  } else {
    grid = std::make_unique<localization::GridLocalizer>(options.grid, map, floor_min, floor_max,
                                                         floor_plan);
  }
  // Eq. 7 at the true pose for the report, from a one-particle filter when there is none.
  localization::ParticleFilterOptions expected_options = filter_options;
  expected_options.num_particles = 1;
  const localization::ParticleFilter expected_model(expected_options, map, std::mt19937_64(0),
                                                    floor_plan);

  const int heatmap_step = options.heatmap_step > 0
                               ? std::min(options.heatmap_step, options.num_steps)
                               : options.num_steps;
  result.runs.resize(options.detectors.size());
  for (size_t d = 0; d < options.detectors.size(); ++d) {
    result.runs[d].detector = options.detectors[d];
    result.runs[d].heatmap_step = heatmap_step;
  }

  double start_time = 0.0;
  for (int step = 1; step <= options.num_steps; ++step) {
    SourceFrame frame = source(step);
    if (step == 1) start_time = frame.timestamp;

    detection::SoftDetection soft_detection;
    double soft_ms = 0.0;
    if (soft) {
      const auto t0 = Clock::now();
      soft_detection = soft->Detect(frame.panorama);
      soft_ms = MsSince(t0);
    }
    StepProgress progress{.step = step, .num_steps = options.num_steps};
    for (size_t d = 0; d < options.detectors.size(); ++d) {
      DetectorRun& run = result.runs[d];
      const DetectorKind kind = options.detectors[d];
      StepRecord record;
      record.step = step;
      record.frame = frame.frame;
      record.timestamp = frame.timestamp - start_time;
      record.truth = frame.truth;
      record.kidnapped = frame.kidnapped;

      // Detection: heatmaps for the filter, labelled bearings for the grid.
      const auto t_detect = Clock::now();
      std::vector<BearingHeatmap> heatmaps;
      LabelledBearings bearings;
      bool bearings_from_heatmaps = false;
      if (kind == DetectorKind::kOracle) {
        std::mt19937_64 rng(Stream(options.seed, kOracleStream, step));
        bearings = oracle->DetectBearings(frame.annotations, rng);
        heatmaps = localization::HeatmapsFromBearings(bearings, num_classes, num_bins,
                                                      options.oracle.heatmap_sigma);
      } else {
        std::vector<BearingHeatmap> soft_maps;
        std::vector<std::string> names;
        for (const auto& c : soft_detection.classes) {
          soft_maps.push_back(c.bearing);
          names.push_back(c.class_name);
        }
        if (kind == DetectorKind::kSoft) {
          heatmaps = std::move(soft_maps);
          if (options.soft_tophat_width > 0.0) {
            for (BearingHeatmap& h : heatmaps) WhiteTopHat(h, options.soft_tophat_width);
          }
          if (options.soft_contrast_stretch) {
            for (size_t c = 0; c < heatmaps.size(); ++c) {
              std::optional<double> threshold;
              if (options.soft_stretch_to_threshold) {
                const auto it = options.hard.thresholds.find(names[c]);
                threshold = it != options.hard.thresholds.end() ? it->second
                                                                : options.hard.default_threshold;
              }
              StretchContrast(heatmaps[c], threshold);
            }
          }
          bearings_from_heatmaps = true;
        } else {
          const detection::HardResult hard = detection::DetectHard(soft_maps, names, options.hard);
          heatmaps = hard.heatmaps;
          for (const auto& h : hard.detections) bearings.push_back({h.class_id, h.bearing, 1.0});
        }
      }
      record.detect_ms = soft_ms + MsSince(t_detect);

      const auto t_localize = Clock::now();
      if (options.localizer == LocalizerKind::kParticleFilter) {
        localization::ParticleFilter& filter = *filters[d];
        if (step > 1 && frame.odometry.size() > 1) filter.PredictOdometry(frame.odometry);
        const localization::ParticleFilterSummary summary = filter.Update(heatmaps);
        record.estimate = summary.estimate;
        record.num_modes = summary.num_modes;
      } else {
        const localization::GridLocalizerResult located =
            bearings_from_heatmaps
                ? grid->Locate(heatmaps, options.grid_peak_threshold, options.grid_peak_separation)
                : grid->Locate(bearings);
        record.estimate = located.best.pose;
        record.num_modes = GridModes(located);
      }
      record.localize_ms = MsSince(t_localize);
      record.error = localization::ComputePoseError(record.estimate, record.truth);

      if (std::find(options.snapshot_steps.begin(), options.snapshot_steps.end(), step) !=
          options.snapshot_steps.end()) {
        ParticleSnapshot snapshot{.step = step};
        if (!filters.empty()) {
          snapshot.poses = filters[d]->Poses();
          snapshot.weights = filters[d]->Weights();
        }
        run.snapshots.push_back(std::move(snapshot));
      }
      if (step == heatmap_step) {
        run.observed_heatmaps = heatmaps;
        run.expected_heatmaps.clear();
        for (int c = 1; c <= num_classes; ++c) {
          run.expected_heatmaps.push_back(expected_model.ExpectedHeatmap(frame.truth, c, num_bins));
        }
      }
      run.render_ms += frame.render_ms;
      run.detect_ms += record.detect_ms;
      run.localize_ms += record.localize_ms;
      progress.errors.push_back(record.error);
      run.steps.push_back(record);
    }
    if (options.progress) options.progress(progress);
  }

  for (DetectorRun& run : result.runs) {
    std::vector<localization::PoseError> errors;
    for (const StepRecord& r : run.steps) errors.push_back(r.error);
    run.converged_step = localization::ConvergedStep(errors);
    if (run.converged_step) {
      run.mean_position_error_after_convergence_m =
          localization::MeanPositionErrorFrom(errors, *run.converged_step);
    }
    if (options.kidnap_step)
      run.reconverged_step = ReconvergedStep(run.steps, *options.kidnap_step);
    const double n = static_cast<double>(run.steps.size());
    run.render_ms /= n;
    run.detect_ms /= n;
    run.localize_ms /= n;
  }
  return result;
}

std::string JsonNumber(double value, int precision) {
  if (!std::isfinite(value)) return "null";
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << value;
  return out.str();
}

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void WriteTextFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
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
  if (text == "features") {
    throw InputError(Problem{.key = flag,
                             .value = text,
                             .expected = "the feature-based recognizer (seed 001) comes with a "
                                         "later issue; expected soft, hard or oracle"});
  }
  throw InputError(
      Problem{.key = flag, .value = text, .expected = "expected soft, hard, features or oracle"});
}

LocalizerKind ParseLocalizerKind(const std::string& text, const std::string& flag) {
  if (text == "pf") return LocalizerKind::kParticleFilter;
  if (text == "grid") return LocalizerKind::kGrid;
  throw InputError(Problem{.key = flag, .value = text, .expected = "expected pf or grid"});
}

localization::ParticleFilterOptions DefaultLoopFilterOptions() {
  localization::ParticleFilterOptions options;
  options.injection.fraction = 0.02;
  options.injection.alpha_slow = 0.05;
  options.injection.alpha_fast = 0.5;
  return options;
}

std::string ClosedLoopOptions::Validate() const {
  std::ostringstream errors;
  if (detectors.empty()) errors << "ClosedLoopOptions.detectors: empty: expected at least one\n";
  if (num_steps < 1) errors << "ClosedLoopOptions.num_steps = " << num_steps << ": must be >= 1\n";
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
  if (!(grid_peak_threshold >= 0.0 && grid_peak_threshold <= 1.0)) {
    errors << "ClosedLoopOptions.grid_peak_threshold = " << grid_peak_threshold
           << ": must be in [0, 1]\n";
  }
  if (image_likelihood_gain &&
      !(*image_likelihood_gain > 0.0 && std::isfinite(*image_likelihood_gain))) {
    errors << "ClosedLoopOptions.image_likelihood_gain = " << *image_likelihood_gain
           << ": must be > 0\n";
  }
  if (!(soft_tophat_width >= 0.0 && soft_tophat_width < kPi)) {
    errors << "ClosedLoopOptions.soft_tophat_width = " << soft_tophat_width
           << ": must be in [0, pi) (radians; 0 = off)\n";
  }
  if (!(grid_peak_separation >= 0.0)) {
    errors << "ClosedLoopOptions.grid_peak_separation = " << grid_peak_separation
           << ": must be >= 0 (radians)\n";
  }
  bool images = false;
  for (DetectorKind d : detectors) images = images || d != DetectorKind::kOracle;
  if (!(template_distance_m > 0.0)) {
    errors << "ClosedLoopOptions.template_distance_m = " << template_distance_m
           << ": must be > 0 (metres)\n";
  }
  if (images && templates.empty()) {
    errors << "ClosedLoopOptions.templates: empty: the soft and hard detectors need one template "
              "per class\n";
  }
  std::string text = errors.str();
  for (const std::string& v :
       {localizer == LocalizerKind::kParticleFilter ? particle_filter.Validate() : grid.Validate(),
        oracle.Validate(), images ? soft.Validate() + class_bands.Validate() : std::string(),
        images ? hard.Validate() : std::string()}) {
    if (!v.empty()) text += v + "\n";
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

ClosedLoopResult RunClosedLoop(const scenes::SceneDescription& scene,
                               const ClosedLoopOptions& options) {
  ThrowIfInvalid(options.Validate());
  if (!scene.trajectory) {
    throw InputError(Problem{.file = scene.source_file.string(),
                             .key = "trajectory",
                             .value = "missing",
                             .expected = "semloc run drives the scene's trajectory: expected "
                                         "waypoints"});
  }
  const ObjectMap map = scene.MakeObjectMap();
  if (map.landmarks.empty()) {
    throw InputError(Problem{.file = scene.source_file.string(),
                             .key = "objects",
                             .value = "[]",
                             .expected = "a map with at least one landmark to localize against"});
  }
  PanoramaCamera camera = scene.sensors.panorama;
  if (options.width) camera.width = *options.width;
  if (options.height) camera.height = *options.height;
  ThrowIfInvalid(camera.Validate(), "panorama");

  const sim::RobotOptions robot_options = sim::RobotOptionsOf(scene);
  const sim::RobotPath path = sim::DriveTrajectory(scene, robot_options);
  const int n = static_cast<int>(path.frames.size());
  const auto& waypoints = scene.trajectory->waypoints;
  const bool closed = (waypoints.front() - waypoints.back()).norm() < 0.01;

  // Unwrapped frame numbers of the steps; the kidnap step jumps ahead.
  const int jump = options.kidnap_jump_frames > 0 ? options.kidnap_jump_frames : n / 2;
  std::vector<int> frames;
  for (int step = 1; step <= options.num_steps; ++step) {
    int f = step == 1 ? options.first_frame : frames.back() + 1;
    if (options.kidnap_step && step == *options.kidnap_step) f += jump;
    frames.push_back(f);
  }
  if (!closed && frames.back() >= n) {
    throw InputError(Problem{.key = "--steps",
                             .value = std::to_string(options.num_steps),
                             .expected = "at most " + std::to_string(n) +
                                         " frames from the start frame (and kidnap jump): the "
                                         "trajectory of " +
                                         scene.name + " has " + std::to_string(n) +
                                         " frames and is not closed"});
  }

  // True readings of one frame-to-frame transition, starting with the reading at the frame.
  const double turn_rate = 2.0 * scene.trajectory->speed / robot_options.wheel_base;
  auto transition = [&](int unwrapped) {
    const int i = unwrapped % n;
    std::vector<OdometrySample> readings;
    const size_t begin = path.frames[i].odometry_index;
    const size_t end = i + 1 < n ? path.frames[i + 1].odometry_index : path.odometry.size() - 1;
    readings.assign(path.odometry.begin() + begin, path.odometry.begin() + end + 1);
    if (i + 1 == n) {
      // Closed trajectory: turn on the spot from the path's final heading to frame 0's.
      const double turn =
          WrapAngle(path.frames[0].T_world_robot.yaw - path.odometry_poses.back().yaw);
      if (std::abs(turn) > 1e-9) {
        readings.push_back({readings.back().timestamp + std::abs(turn) / turn_rate, 0.0,
                            std::copysign(turn_rate, turn)});
      }
    }
    return readings;
  };
  // The whole run's true readings as one log, then measured with the scene's noise at once.
  std::vector<OdometrySample> truth = {{0.0, 0.0, 0.0}};
  std::vector<std::pair<size_t, size_t>> step_readings = {{0, 0}};
  std::vector<double> step_time = {0.0};
  for (int step = 2; step <= options.num_steps; ++step) {
    const std::vector<OdometrySample> r = transition(frames[step - 2]);
    const size_t begin = truth.size() - 1;
    for (size_t k = 1; k < r.size(); ++k) {
      truth.push_back(
          {truth.back().timestamp + (r[k].timestamp - r[k - 1].timestamp), r[k].v, r[k].w});
    }
    step_readings.push_back({begin, truth.size() - 1});
    step_time.push_back(truth.back().timestamp);
  }
  std::mt19937_64 odometry_rng(Stream(options.seed, kOdometryStream, 0));
  const std::vector<OdometrySample> measured =
      sim::MeasureOdometry(truth, sim::OdometryNoiseOptionsOf(scene), odometry_rng);

  sim::SimulatorOptions sim_options;
  sim_options.compute_visible_fraction = NeedsOracle(options);
  sim::Simulator simulator(scene, sim_options);
  const sim::DegradationOptions degradation = sim::DegradationOptionsOf(scene);
  const bool degrade = options.degrade && NeedsImages(options) && !degradation.IsIdentity();

  const FrameSourceFn source = [&](int step) {
    SourceFrame frame;
    const int unwrapped = frames[step - 1];
    const sim::RobotFrame& robot_frame = path.frames[unwrapped % n];
    frame.frame = unwrapped % n;
    frame.timestamp = step_time[step - 1];
    frame.truth = robot_frame.T_world_robot;
    frame.kidnapped = options.kidnap_step && step == *options.kidnap_step;
    if (step > 1) {
      const auto [begin, end] = step_readings[step - 1];
      frame.odometry.assign(measured.begin() + begin, measured.begin() + end + 1);
    }
    const auto t0 = Clock::now();
    sim::RenderedFrame rendered = simulator.Render(frame.truth, camera);
    if (degrade) {
      const size_t next = std::min(robot_frame.odometry_index + 1, path.odometry.size() - 1);
      std::mt19937_64 rng(Stream(options.seed, kDegradeStream, step));
      sim::ApplyDegradations(degradation,
                             sim::CameraMotion{.linear_speed = path.odometry[next].v,
                                               .angular_speed = path.odometry[next].w},
                             rng, rendered.panorama);
    }
    frame.render_ms = MsSince(t0);
    frame.panorama = std::move(rendered.panorama);
    frame.annotations = std::move(rendered.annotations);
    return frame;
  };
  return RunLoop(scene.name, map, BuildFloorPlan(scene, options.floor_plan), scene.floor_min,
                 scene.floor_max, scene.robot.camera_height, camera, options, source);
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
  ObjectMap map = dataset.object_map();
  if (map.class_extents.empty() && scene.MakeObjectMap().class_names == map.class_names) {
    // Datasets written before map.json carried class extents: take them from scene.yaml.
    map.class_extents = scene.MakeObjectMap().class_extents;
  }
  if (map.landmarks.empty()) {
    throw InputError(Problem{.file = (dataset.dir() / "map.json").string(),
                             .key = "landmarks",
                             .value = "[]",
                             .expected = "a map with at least one landmark to localize against"});
  }
  if (options.first_frame + options.num_steps > dataset.num_frames()) {
    throw InputError(Problem{.key = "--steps",
                             .value = std::to_string(options.num_steps),
                             .expected = "at most " + std::to_string(dataset.num_frames()) +
                                         ": the dataset " + dataset.dir().string() + " has " +
                                         std::to_string(dataset.num_frames()) + " frames"});
  }
  const auto& log = dataset.odometry();
  const FrameSourceFn source = [&](int step) {
    SourceFrame frame;
    const int index = options.first_frame + step - 1;
    const auto t0 = Clock::now();
    DatasetFrame recorded = dataset.ReadFrame(index);
    frame.render_ms = MsSince(t0);  // reading the frame stands in for rendering it.
    frame.frame = index;
    frame.timestamp = recorded.timestamp;
    frame.truth = recorded.T_world_robot;
    if (step > 1) {
      const double from = dataset.ground_truth()[index - 1].timestamp;
      const double to = recorded.timestamp;
      size_t k = 0;
      while (k + 1 < log.size() && log[k + 1].timestamp <= from + 1e-9) ++k;
      frame.odometry.push_back(log[k]);
      for (++k; k < log.size() && log[k].timestamp <= to + 1e-9; ++k) {
        frame.odometry.push_back(log[k]);
      }
    }
    frame.panorama = std::move(recorded.panorama);
    frame.annotations = std::move(recorded.annotations);
    return frame;
  };
  return RunLoop(scene.name, map, BuildFloorPlan(scene, options.floor_plan), scene.floor_min,
                 scene.floor_max, dataset.meta().camera_height, dataset.meta().camera, options,
                 source);
}

std::string MetricsJson(const ClosedLoopResult& result, int run_index) {
  const DetectorRun& run = result.runs.at(run_index);
  const localization::PoseError final_error = run.final_error();
  std::ostringstream out;
  out << "{\"scene\": " << JsonString(result.scene_name)
      << ", \"detector\": " << JsonString(ToString(run.detector))
      << ", \"localizer\": " << JsonString(ToString(result.localizer))
      << ", \"seed\": " << result.seed << ",\n \"steps\": " << run.steps.size()
      << ", \"particles\": " << result.num_particles
      << ",\n \"converged\": " << (run.converged_step ? "true" : "false")
      << ", \"converged_step\": "
      << (run.converged_step ? std::to_string(*run.converged_step) : "null")
      << ",\n \"final_position_error_m\": " << JsonNumber(final_error.position_m, 4)
      << ", \"final_heading_error_deg\": " << JsonNumber(RadToDeg(final_error.heading), 3)
      << ",\n \"mean_position_error_after_convergence_m\": "
      << (run.mean_position_error_after_convergence_m
              ? JsonNumber(*run.mean_position_error_after_convergence_m, 4)
              : "null")
      << ",\n \"ms_per_step\": {\"render\": " << JsonNumber(run.render_ms, 1)
      << ", \"detect\": " << JsonNumber(run.detect_ms, 1)
      << ", \"localize\": " << JsonNumber(run.localize_ms, 1)
      << "},\n \"first_frame\": " << result.first_frame
      << ", \"succeeded\": " << (run.succeeded() ? "true" : "false");
  if (result.kidnap_step) {
    out << ", \"kidnap_step\": " << *result.kidnap_step << ", \"reconverged_step\": "
        << (run.reconverged_step ? std::to_string(*run.reconverged_step) : "null");
  }
  out << "}\n";
  return out.str();
}

std::string ErrorsCsv(const DetectorRun& run) {
  std::ostringstream out;
  out << "step,position_error_m,heading_error_deg,num_modes,frame,est_x_m,est_y_m,est_yaw_deg,"
         "true_x_m,true_y_m,true_yaw_deg\n"
      << std::fixed;
  for (const StepRecord& r : run.steps) {
    out << r.step << "," << std::setprecision(4) << r.error.position_m << ","
        << std::setprecision(3) << RadToDeg(r.error.heading) << "," << r.num_modes << "," << r.frame
        << "," << std::setprecision(4) << r.estimate.x << "," << r.estimate.y << ","
        << std::setprecision(3) << RadToDeg(r.estimate.yaw) << "," << std::setprecision(4)
        << r.truth.x << "," << r.truth.y << "," << std::setprecision(3) << RadToDeg(r.truth.yaw)
        << "\n";
  }
  return out.str();
}

void WriteClosedLoopOutputs(const ClosedLoopResult& result, int run_index, const fs::path& dir) {
  const DetectorRun& run = result.runs.at(run_index);
  std::error_code ec;
  fs::create_directories(dir / "report", ec);
  if (!fs::is_directory(dir / "report")) {
    throw InputError(Problem{.key = "--out",
                             .value = dir.string(),
                             .expected = "expected a folder that can be created"});
  }
  WriteTextFile(dir / "metrics.json", MetricsJson(result, run_index));
  WriteTextFile(dir / "errors.csv", ErrorsCsv(run));
  std::vector<StampedPose> truth, estimate;
  for (const StepRecord& r : run.steps) {
    truth.push_back({r.timestamp, r.truth});
    estimate.push_back({r.timestamp, r.estimate});
  }
  WriteTextFile(dir / "trajectory_gt.txt", GroundTruthToTum(truth, result.camera_height));
  WriteTextFile(dir / "trajectory_est.txt", GroundTruthToTum(estimate, result.camera_height));
  WriteReport(result, run_index, dir / "report");
}

}  // namespace semloc::harness
