#include "apps/cli.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/angles.h"
#include "core/annotations.h"
#include "core/dataset.h"
#include "core/error.h"
#include "core/image_io.h"
#include "detection/templates.h"
#include "harness/closed_loop.h"
#include "harness/dataset_job.h"
#include "harness/detect_eval.h"
#include "harness/templates.h"
#include "scenes/mesh.h"
#include "scenes/scene.h"
#include "sim/simulator.h"

namespace semloc::cli {
namespace {

namespace fs = std::filesystem;

// Parses "X,Y,YAW_DEG" (metres, metres, degrees) given to `flag`.
Pose2 ParsePose(const std::string& text, const std::string& flag) {
  std::vector<double> values;
  std::stringstream stream(text);
  bool ok = true;
  for (std::string item; std::getline(stream, item, ',');) {
    try {
      size_t used = 0;
      values.push_back(std::stod(item, &used));
      while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
      if (used != item.size()) ok = false;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok || values.size() != 3 || !std::isfinite(values[0]) || !std::isfinite(values[1]) ||
      !std::isfinite(values[2])) {
    throw InputError(Problem{.key = flag,
                             .value = text,
                             .expected = "expected X,Y,YAW_DEG: three finite numbers (metres, "
                                         "metres, degrees), e.g. 10,20,90"});
  }
  return {values[0], values[1], WrapAngle(DegToRad(values[2]))};
}

void CheckPoseOnFloor(const Pose2& pose, const scenes::SceneDescription& scene,
                      const std::string& flag) {
  if (pose.x < scene.floor_min.x() || pose.x > scene.floor_max.x() ||
      pose.y < scene.floor_min.y() || pose.y > scene.floor_max.y()) {
    std::ostringstream expected;
    expected << "expected a position on the floor of " << scene.name << ": x in ["
             << scene.floor_min.x() << ", " << scene.floor_max.x() << "], y in ["
             << scene.floor_min.y() << ", " << scene.floor_max.y() << "]";
    std::ostringstream value;
    value << pose.x << "," << pose.y << "," << RadToDeg(pose.yaw);
    throw InputError(Problem{.key = flag, .value = value.str(), .expected = expected.str()});
  }
}

// Writes through a temporary sibling and renames, so a reader never sees a half-written file.
template <typename WriteFn>
void WriteAtomically(const fs::path& path, WriteFn write) {
  const fs::path temporary = path.parent_path() / (".tmp." + path.filename().string());
  write(temporary);
  fs::rename(temporary, path);
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

int Validate(const std::string& scene_path, std::ostream& out) {
  const scenes::SceneDescription scene = scenes::LoadScene(scene_path);
  scenes::MeshCache meshes;
  std::size_t triangles = 0;
  std::vector<std::string> warnings;
  auto count = [&](const scenes::MeshRef& ref, std::size_t instances) {
    const auto asset = meshes.Get(ref);
    triangles += asset->NumTriangles() * instances;
    for (const std::string& w : asset->warnings) warnings.push_back(ref.path.string() + ": " + w);
  };
  for (const auto& s : scene.structure) {
    if (s.mesh) count(*s.mesh, 1);
  }
  for (const auto& c : scene.classes) {
    std::size_t n = 0;
    for (const auto& o : scene.objects) n += o.class_id == c.class_id;
    count(c.mesh, n);
  }
  for (const auto& d : scene.distractors) count(d.mesh, 1);
  std::sort(warnings.begin(), warnings.end());
  warnings.erase(std::unique(warnings.begin(), warnings.end()), warnings.end());
  for (const std::string& w : warnings) out << "warning: " << w << "\n";

  out << scene_path << ": valid semloc-scene/1 scene '" << scene.name << "'\n"
      << "  floor " << scene.floor_max.x() - scene.floor_min.x() << " m x "
      << scene.floor_max.y() - scene.floor_min.y() << " m, ceiling " << scene.ceiling_height
      << " m\n"
      << "  " << scene.classes.size() << " classes, " << scene.objects.size() << " landmarks, "
      << scene.structure.size() << " structure elements, " << scene.distractors.size()
      << " distractors, " << triangles << " triangles\n";
  for (const auto& c : scene.classes) {
    std::size_t n = 0;
    for (const auto& o : scene.objects) n += o.class_id == c.class_id;
    out << "    " << c.name << ": " << n << "\n";
  }
  out << "  trajectory: " << scene.TrajectoryFramePoses().size() << " frames\n";
  return kExitOk;
}

struct RenderFlags {
  std::string scene;
  std::optional<std::string> pose;
  std::optional<int> width;
  std::optional<int> height;
  std::optional<std::string> model;
  std::string out;
  std::vector<std::string> overrides;
};

int Render(const RenderFlags& flags, std::ostream& out) {
  const scenes::SceneDescription scene =
      scenes::LoadScene(flags.scene, {.overrides = flags.overrides});
  PanoramaCamera camera = scene.sensors.panorama;
  if (flags.width) camera.width = *flags.width;
  if (flags.height) camera.height = *flags.height;
  if (flags.model) camera.model = ParsePanoramaModel(*flags.model, "--model");
  ThrowIfInvalid(camera.Validate());
  const Pose2 pose = flags.pose ? ParsePose(*flags.pose, "--pose") : scene.StartPose();
  CheckPoseOnFloor(pose, scene, flags.pose ? "--pose" : "robot.start");

  const fs::path dir = flags.out;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) {
    throw InputError(Problem{.key = "--out",
                             .value = flags.out,
                             .expected = "expected a directory that can be created"});
  }

  const auto start = std::chrono::steady_clock::now();
  sim::Simulator simulator(scene);
  const sim::RenderedFrame frame = simulator.Render(pose, camera);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  WriteAtomically(dir / "rgb.png", [&](const fs::path& p) { WriteRgbPng(p, frame.panorama.rgb); });
  WriteAtomically(dir / "range.tiff",
                  [&](const fs::path& p) { WriteRangeTiff(p, frame.panorama.range); });
  WriteAtomically(dir / "class.png",
                  [&](const fs::path& p) { WriteU16Png(p, frame.panorama.class_id); });
  WriteAtomically(dir / "instance.png",
                  [&](const fs::path& p) { WriteU16Png(p, frame.panorama.instance_id); });
  WriteAtomically(dir / "annotations.json",
                  [&](const fs::path& p) { WriteText(p, AnnotationsToJson(frame.annotations)); });

  int visible = 0;
  for (const auto& l : frame.annotations.landmarks) visible += l.visible_fraction > 0.0;
  out << "rendered " << scene.name << " at " << pose.ToString() << " as a " << camera.width << "x"
      << camera.height << " " << ToString(camera.model) << " panorama in " << std::fixed
      << std::setprecision(0) << ms << " ms; " << visible << " of "
      << frame.annotations.landmarks.size() << " landmarks visible\n"
      << "wrote " << (dir / "rgb.png").string() << ", range.tiff, class.png, instance.png, "
      << "annotations.json\n";
  return kExitOk;
}

struct DatasetFlags {
  std::string scene;
  std::string out;
  std::optional<int> frames;
  std::uint64_t seed = 1;
  std::optional<std::string> shard;
  std::optional<int> width;
  std::optional<int> height;
  bool force = false;
  bool no_degrade = false;
  std::vector<std::string> overrides;
};

int Dataset(const DatasetFlags& flags, std::ostream& out, std::ostream& err) {
  harness::DatasetJobOptions options;
  options.num_frames = flags.frames.value_or(0);
  options.seed = flags.seed;
  if (flags.shard) {
    std::tie(options.shard_index, options.shard_count) = harness::ParseShard(*flags.shard);
  }
  options.width = flags.width;
  options.height = flags.height;
  options.force = flags.force;
  options.degrade = !flags.no_degrade;
  options.semloc_version = SEMLOC_VERSION;
  // A progress bar only on a terminal; logs and pipes stay quiet.
  const bool bar = ::isatty(STDERR_FILENO) == 1;
  if (bar) {
    options.progress = [&err](int done, int total) {
      constexpr int kWidth = 30;
      const int filled = total > 0 ? done * kWidth / total : kWidth;
      err << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << done
          << "/" << total << " frames" << (done == total ? "\n" : "") << std::flush;
    };
  }
  const scenes::SceneDescription scene =
      scenes::LoadScene(flags.scene, {.overrides = flags.overrides});
  const harness::DatasetJobSummary s = harness::RunDatasetJob(scene, flags.out, options);
  out << "wrote " << s.dir.string() << ": " << s.frames_written << " of " << s.frames_total
      << " frames";
  if (s.shard_count > 1) out << " (shard " << s.shard_index << "/" << s.shard_count << ")";
  out << " of " << scene.name << " in " << std::fixed << std::setprecision(1) << s.seconds << " s, "
      << std::setprecision(1) << static_cast<double>(s.bytes) / 1e6 << " MB; lasers: ";
  if (s.laser_folders.empty()) out << "none";
  for (size_t i = 0; i < s.laser_folders.size(); ++i) out << (i ? ", " : "") << s.laser_folders[i];
  out << (s.settled_clutter ? "; clutter settled" : "")
      << (s.degraded ? "; images degraded" : "; images not degraded") << "\n";
  return kExitOk;
}

struct TemplatesFlags {
  std::string scene;
  std::string out;
  double distance_m = harness::TemplateCutOptions{}.distance_m;
};

int Templates(const TemplatesFlags& flags, std::ostream& out) {
  const scenes::SceneDescription scene = scenes::LoadScene(flags.scene);
  harness::TemplateCutOptions options;
  options.distance_m = flags.distance_m;
  if (!(flags.distance_m > 0.0 && std::isfinite(flags.distance_m))) {
    throw InputError(Problem{.key = "--distance",
                             .value = std::to_string(flags.distance_m),
                             .expected = "expected a distance > 0 (metres)"});
  }
  const auto templates = harness::CutTemplates(scene, scene.sensors.panorama, options);
  harness::WriteTemplates(templates, flags.out);
  out << "wrote " << templates.size() << " templates of " << scene.name << " to " << flags.out
      << ":";
  for (const auto& t : templates) {
    out << " " << t.class_name << ".png (" << t.image.width << "x" << t.image.height << ")";
  }
  out << "\n";
  return kExitOk;
}

struct DetectEvalFlags {
  std::string scene;
  std::optional<std::string> out;
  std::string detector = "both";
  std::optional<std::string> templates;
  int frames = 0;
  int stride = 1;
  std::uint64_t seed = 1;
  bool no_degrade = false;
  std::optional<double> threshold;
  std::optional<int> block_px;
  std::optional<std::vector<double>> scales;
  std::optional<double> template_distance_m;
  std::optional<std::vector<double>> band_deg;
  int first_frame = 0;
  bool no_class_bands = false;
  bool select_thresholds = false;
  std::optional<std::string> hard_thresholds;
};

int DetectEval(const DetectEvalFlags& flags, std::ostream& out, std::ostream& err) {
  harness::DetectEvalOptions options;
  if (flags.detector != "soft" && flags.detector != "hard" && flags.detector != "both") {
    throw InputError(Problem{
        .key = "--detector", .value = flags.detector, .expected = "expected soft, hard or both"});
  }
  options.soft = flags.detector != "hard";
  options.hard = flags.detector != "soft";
  options.max_frames = flags.frames;
  options.first_frame = flags.first_frame;
  options.frame_stride = flags.stride;
  options.class_bands.enabled = !flags.no_class_bands && !flags.band_deg;
  options.keep_heatmaps = flags.select_thresholds;
  if (flags.hard_thresholds) {
    options.hard_options.thresholds = harness::ReadHardThresholds(*flags.hard_thresholds);
  }
  options.seed = flags.seed;
  options.degrade = !flags.no_degrade;
  if (flags.templates) options.templates_dir = *flags.templates;
  if (flags.block_px) options.soft_options.block_px = *flags.block_px;
  if (flags.scales) options.soft_options.scales = *flags.scales;
  if (flags.template_distance_m) options.cut_options.distance_m = *flags.template_distance_m;
  if (flags.band_deg) {
    if (flags.band_deg->size() != 2 || !((*flags.band_deg)[0] < (*flags.band_deg)[1])) {
      throw InputError(Problem{.key = "--band",
                               .value = std::to_string(flags.band_deg->size()) + " values",
                               .expected = "expected MIN_DEG,MAX_DEG with MIN_DEG < MAX_DEG"});
    }
    options.soft_options.band_min_elevation = DegToRad((*flags.band_deg)[0]);
    options.soft_options.band_max_elevation = DegToRad((*flags.band_deg)[1]);
  }
  if (flags.threshold) {
    if (!(*flags.threshold >= 0.0 && *flags.threshold <= 1.0)) {
      throw InputError(Problem{.key = "--threshold",
                               .value = std::to_string(*flags.threshold),
                               .expected = "expected a heatmap value in [0, 1]"});
    }
    options.hard_options.default_threshold = *flags.threshold;
    options.hard_options.thresholds.clear();
  }
  if (::isatty(STDERR_FILENO) == 1) {
    options.progress = [&err](int done, int total) {
      err << "\r" << done << "/" << total << " frames" << (done == total ? "\n" : "") << std::flush;
    };
  }
  const scenes::SceneDescription scene = scenes::LoadScene(flags.scene);
  std::optional<fs::path> dir;
  if (flags.out) dir = fs::path(*flags.out);
  const harness::DetectEvalReport report = harness::RunDetectEval(scene, options, dir);
  out << harness::DetectEvalCsv(report) << report.frames << " frames of " << scene.name
      << (report.degraded ? " (degraded)" : " (not degraded)") << "; " << std::fixed
      << std::setprecision(0) << report.ms_render_per_frame << " ms render, "
      << report.ms_detect_per_frame << " ms soft detection per frame\n";
  if (dir) out << "wrote " << (*dir / "detect_eval.csv").string() << ", templates/, pictures/\n";
  if (flags.select_thresholds) {
    const std::string csv =
        harness::HardThresholdsCsv(harness::SelectHardThresholds(report, options));
    out << "hard thresholds (F1-optimal on these frames):\n" << csv;
    if (dir) {
      const fs::path path = *dir / "hard_thresholds.csv";
      std::ofstream file(path, std::ios::binary);
      file << csv;
      if (!file) throw std::runtime_error("cannot write " + path.string());
      out << "wrote " << path.string() << " (load it with --hard-thresholds)\n";
    }
  }
  return kExitOk;
}

struct RunFlags {
  std::optional<std::string> scene;
  std::string detector = "soft";
  std::string localizer = "pf";
  int particles = harness::ClosedLoopOptions{}.particle_filter.num_particles;
  int steps = 40;
  std::uint64_t seed = 1;
  std::optional<std::string> dataset;
  std::optional<std::string> out;
  std::optional<int> width;
  std::optional<int> height;
  std::optional<double> sigma_deg;
  int first_frame = 0;
  std::optional<int> kidnap_step;
  std::optional<double> injection;
  std::optional<double> sensor_reset;
  std::optional<double> gain;
  std::optional<double> tempering;
  std::optional<std::string> templates;
  std::optional<std::string> soft_stretch;
  std::optional<double> soft_tophat_deg;
  bool no_degrade = false;
};

// The shipped station, found through the source tree the binary was built from (compile
// definition SEMLOC_SOURCE_DIR; an installed binary would need an install-time data path).
fs::path DefaultScene() { return fs::path(SEMLOC_SOURCE_DIR) / "scenes" / "station.yaml"; }

int RunLoop(const RunFlags& flags, std::ostream& out, std::ostream& err) {
  harness::ClosedLoopOptions options;
  options.detectors = {harness::ParseDetectorKind(flags.detector)};
  options.localizer = harness::ParseLocalizerKind(flags.localizer);
  if (flags.particles <= 0) {
    throw InputError(Problem{.key = "--particles",
                             .value = std::to_string(flags.particles),
                             .expected = "expected a whole number of particles > 0 (seed 000: "
                                         "10000)"});
  }
  if (flags.steps <= 0) {
    throw InputError(Problem{.key = "--steps",
                             .value = std::to_string(flags.steps),
                             .expected = "expected a whole number of steps > 0"});
  }
  if (flags.sigma_deg && !(*flags.sigma_deg > 0.0 && std::isfinite(*flags.sigma_deg))) {
    throw InputError(Problem{.key = "--sigma",
                             .value = std::to_string(*flags.sigma_deg),
                             .expected = "expected the expected-heatmap bump width in degrees, "
                                         "> 0 (default 3)"});
  }
  if (flags.injection && !(*flags.injection >= 0.0 && *flags.injection < 1.0)) {
    throw InputError(Problem{.key = "--injection",
                             .value = std::to_string(*flags.injection),
                             .expected = "expected a fraction of particles in [0, 1)"});
  }
  if (flags.sensor_reset && !(*flags.sensor_reset >= 0.0 && *flags.sensor_reset <= 1.0)) {
    throw InputError(Problem{.key = "--sensor-reset",
                             .value = std::to_string(*flags.sensor_reset),
                             .expected = "expected the share of injected particles drawn from "
                                         "the observation, in [0, 1] (default 0.8)"});
  }
  if (flags.dataset && flags.scene) {
    throw InputError(Problem{.key = "--dataset",
                             .value = *flags.dataset,
                             .expected = "expected either SCENE or --dataset DIR, not both (a "
                                         "dataset carries its scene.yaml)"});
  }
  options.particle_filter.num_particles = flags.particles;
  if (flags.sigma_deg) options.particle_filter.likelihood.sigma = DegToRad(*flags.sigma_deg);
  if (flags.injection) {
    // 0 switches injection off entirely (seed 000's filter); otherwise the loop's augmented MCL
    // (harness::DefaultLoopFilterOptions) with this floor.
    const bool off = *flags.injection == 0.0;
    options.particle_filter.injection.fraction = *flags.injection;
    options.particle_filter.injection.alpha_slow = off ? 0.0 : 0.05;
    options.particle_filter.injection.alpha_fast = off ? 0.0 : 0.5;
  }
  if (flags.sensor_reset) options.particle_filter.sensor_reset.share = *flags.sensor_reset;
  if (flags.gain) {
    if (!(*flags.gain > 0.0 && std::isfinite(*flags.gain))) {
      throw InputError(Problem{.key = "--gain",
                               .value = std::to_string(*flags.gain),
                               .expected = "expected a likelihood gain > 0"});
    }
    options.particle_filter.likelihood.gain = *flags.gain;
    options.image_likelihood_gain = *flags.gain;  // --gain sets the image detectors' too.
  }
  if (flags.tempering) options.particle_filter.likelihood.tempering_exponent = *flags.tempering;
  if (flags.soft_tophat_deg) {
    if (!(*flags.soft_tophat_deg >= 0.0 && *flags.soft_tophat_deg < 180.0)) {
      throw InputError(Problem{.key = "--soft-tophat",
                               .value = std::to_string(*flags.soft_tophat_deg),
                               .expected = "expected a width in degrees in [0, 180) (0: off)"});
    }
    options.soft_tophat_width = DegToRad(*flags.soft_tophat_deg);
  }
  if (flags.soft_stretch) {
    if (*flags.soft_stretch != "max" && *flags.soft_stretch != "threshold" &&
        *flags.soft_stretch != "none") {
      throw InputError(Problem{.key = "--soft-stretch",
                               .value = *flags.soft_stretch,
                               .expected = "expected max, threshold or none"});
    }
    options.soft_contrast_stretch = *flags.soft_stretch != "none";
    options.soft_stretch_to_threshold = *flags.soft_stretch == "threshold";
  }
  options.num_steps = flags.steps;
  options.seed = flags.seed;
  options.first_frame = flags.first_frame;
  options.width = flags.width;
  options.height = flags.height;
  options.kidnap_step = flags.kidnap_step;
  options.degrade = !flags.no_degrade;
  options.snapshot_steps = {1, 10, 20, 40};
  if (flags.steps < 40) options.snapshot_steps.back() = flags.steps;
  const bool live = ::isatty(STDERR_FILENO) == 1;
  if (live) {
    options.progress = [&err, &options](const harness::StepProgress& p) {
      err << "\rstep " << p.step << "/" << p.num_steps << ": " << ToString(options.detectors[0])
          << " error " << std::fixed << std::setprecision(2) << p.errors[0].position_m << " m, "
          << std::setprecision(1) << RadToDeg(p.errors[0].heading) << " deg   "
          << (p.step == p.num_steps ? "\n" : "") << std::flush;
    };
  }

  std::optional<DatasetReader> dataset;
  if (flags.dataset) dataset.emplace(*flags.dataset);
  const fs::path scene_path =
      dataset ? dataset->scene_file() : (flags.scene ? fs::path(*flags.scene) : DefaultScene());
  const scenes::SceneDescription scene = scenes::LoadScene(scene_path);
  if (options.detectors[0] != harness::DetectorKind::kOracle) {
    PanoramaCamera camera = dataset ? dataset->meta().camera : scene.sensors.panorama;
    if (!dataset && flags.width) camera.width = *flags.width;
    if (!dataset && flags.height) camera.height = *flags.height;
    std::vector<std::string> names;
    for (const auto& c : scene.classes) names.push_back(c.name);
    options.templates = flags.templates ? detection::ReadTemplates(*flags.templates, names)
                                        : harness::CutTemplates(scene, camera);
  }
  const harness::ClosedLoopResult result =
      dataset ? harness::RunClosedLoopOnDataset(*dataset, scene, options)
              : harness::RunClosedLoop(scene, options);
  out << harness::MetricsJson(result, 0);
  if (flags.out) {
    harness::WriteClosedLoopOutputs(result, 0, *flags.out);
    out << "wrote " << (fs::path(*flags.out) / "metrics.json").string()
        << ", errors.csv, trajectory_gt.txt, trajectory_est.txt, report/\n";
  }
  // A run that never localized is a result, not a failure: the exit status stays 0 and
  // metrics.json says so.
  return kExitOk;
}

}  // namespace

int Run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"semloc: simulation-backed tests for object-based robot localization"};
  app.set_version_flag("--version", std::string("semloc ") + SEMLOC_VERSION);
  app.require_subcommand(1);

  std::string validate_scene;
  CLI::App* validate = app.add_subcommand(
      "validate", "Check a scene file, its includes and meshes; print a summary");
  validate->add_option("SCENE", validate_scene, "semloc-scene/1 YAML file")->required();

  RenderFlags render_flags;
  CLI::App* render = app.add_subcommand(
      "render", "Render a 360-degree panorama (rgb, range, class, instance) and its ground truth");
  render->add_option("SCENE", render_flags.scene, "semloc-scene/1 YAML file")->required();
  render->add_option("--pose", render_flags.pose,
                     "X,Y,YAW_DEG robot pose in the world (metres, degrees); default: the "
                     "scene's start pose");
  render->add_option("--width", render_flags.width, "panorama width in pixels (default: scene)")
      ->check(CLI::PositiveNumber);
  render->add_option("--height", render_flags.height, "panorama height in pixels (default: scene)")
      ->check(CLI::PositiveNumber);
  render->add_option("--model", render_flags.model,
                     "cylindrical | equirectangular (default: scene, else cylindrical)");
  render->add_option("--out", render_flags.out, "output folder (created if missing)")->required();
  render->add_option("--set", render_flags.overrides,
                     "KEY=VALUE: override a scene key for this run (repeatable), e.g. "
                     "lighting.ambient=0.3");

  DatasetFlags dataset_flags;
  CLI::App* dataset = app.add_subcommand(
      "dataset",
      "Record a semloc-dataset/1 dataset along the scene's trajectory: panoramas, laser scans, "
      "odometry, ground truth. Written into DIR.partial-PID and renamed to DIR when complete. "
      "Shards write frames with index % N == I plus identical per-dataset files into their own "
      "DIR; copying the shard folders into one (cp -r A/. B/. DIR/) gives the unsharded dataset "
      "byte for byte");
  dataset->add_option("SCENE", dataset_flags.scene, "semloc-scene/1 YAML file")->required();
  dataset
      ->add_option("--out", dataset_flags.out,
                   "output folder; must be missing or empty unless --force")
      ->required();
  dataset
      ->add_option("--frames", dataset_flags.frames,
                   "first N frames of the trajectory (default: all)")
      ->check(CLI::PositiveNumber);
  dataset
      ->add_option("--seed", dataset_flags.seed,
                   "seeds every random draw (odometry, laser noise, settling, degradations)")
      ->capture_default_str();
  dataset->add_option("--shard", dataset_flags.shard,
                      "I/N: write only frames with index % N == I (0 <= I < N)");
  dataset->add_option("--width", dataset_flags.width, "panorama width in pixels (default: scene)")
      ->check(CLI::PositiveNumber);
  dataset
      ->add_option("--height", dataset_flags.height, "panorama height in pixels (default: scene)")
      ->check(CLI::PositiveNumber);
  dataset->add_flag("--force", dataset_flags.force, "replace a non-empty output folder");
  dataset->add_flag("--no-degrade", dataset_flags.no_degrade,
                    "skip the scene's image degradations (rgb/ as rendered)");
  dataset->add_option("--set", dataset_flags.overrides,
                      "KEY=VALUE: override a scene key for this run (repeatable), e.g. "
                      "sensors.laser_2d.noise.range_sigma=0.02");

  TemplatesFlags templates_flags;
  CLI::App* templates = app.add_subcommand(
      "templates", "Cut one exemplar per landmark class from rendered views (seed 000 V-A)");
  templates->add_option("SCENE", templates_flags.scene, "semloc-scene/1 YAML file")->required();
  templates->add_option("--out", templates_flags.out, "output folder for <class>.png")->required();
  templates->add_option("--distance", templates_flags.distance_m,
                        "metres in front of the instance the view is rendered from");

  DetectEvalFlags detect_eval_flags;
  CLI::App* detect_eval = app.add_subcommand(
      "detect-eval",
      "Render the scene's trajectory, run the soft/hard detector and score its bearing heatmaps");
  detect_eval->add_option("SCENE", detect_eval_flags.scene, "semloc-scene/1 YAML file")->required();
  detect_eval->add_option("--out", detect_eval_flags.out,
                          "folder for detect_eval.csv, templates/ and pictures/");
  detect_eval->add_option("--detector", detect_eval_flags.detector, "soft | hard | both");
  detect_eval->add_option("--templates", detect_eval_flags.templates,
                          "folder of <class>.png templates (default: cut from the scene)");
  detect_eval->add_option("--frames", detect_eval_flags.frames, "at most N frames (0 = all)")
      ->check(CLI::NonNegativeNumber);
  detect_eval->add_option("--stride", detect_eval_flags.stride, "every S-th trajectory frame")
      ->check(CLI::PositiveNumber);
  detect_eval->add_option("--seed", detect_eval_flags.seed, "seed of the image degradations");
  detect_eval->add_flag("--no-degrade", detect_eval_flags.no_degrade,
                        "skip the scene's image degradations");
  detect_eval->add_option("--threshold", detect_eval_flags.threshold,
                          "hard detector threshold for every class (default: per class)");
  detect_eval->add_option("--block", detect_eval_flags.block_px, "HOGE/HQC block side, pixels")
      ->check(CLI::PositiveNumber);
  detect_eval->add_option("--scales", detect_eval_flags.scales, "pyramid scales, e.g. 1,0.75,0.5")
      ->delimiter(',');
  detect_eval
      ->add_option(
          "--band", detect_eval_flags.band_deg,
          "MIN_DEG,MAX_DEG elevation band of every class's 1D heatmap (instead of per-class bands)")
      ->delimiter(',');
  detect_eval->add_option("--template-distance", detect_eval_flags.template_distance_m,
                          "metres from the instance the templates are cut at");
  detect_eval
      ->add_option("--first-frame", detect_eval_flags.first_frame,
                   "first trajectory frame (with --stride 2: 0 = even, 1 = odd frames)")
      ->check(CLI::NonNegativeNumber);
  detect_eval->add_flag("--no-class-bands", detect_eval_flags.no_class_bands,
                        "one elevation band for every class (--band) instead of per-class bands "
                        "from the class heights");
  detect_eval->add_flag("--select-thresholds", detect_eval_flags.select_thresholds,
                        "choose per-class hard thresholds (F1) on these frames; print them and "
                        "write hard_thresholds.csv to --out");
  detect_eval->add_option("--hard-thresholds", detect_eval_flags.hard_thresholds,
                          "CSV class,threshold (from --select-thresholds) for the hard detector");

  RunFlags run_flags;
  CLI::App* run = app.add_subcommand(
      "run",
      "Closed loop: drive the scene's trajectory (or replay --dataset), detect, localize; "
      "print metrics.json and with --out write it with errors.csv, TUM trajectories and report/");
  run->add_option("SCENE", run_flags.scene,
                  "semloc-scene/1 YAML file (default: the shipped scenes/station.yaml)");
  run->add_option("--detector", run_flags.detector, "soft | hard | oracle (features: later)")
      ->capture_default_str();
  run->add_option("--localizer", run_flags.localizer, "pf | grid")->capture_default_str();
  run->add_option("--particles", run_flags.particles, "particle filter size")
      ->capture_default_str();
  run->add_option("--steps", run_flags.steps, "perception updates (one per frame)")
      ->capture_default_str();
  run->add_option("--seed", run_flags.seed, "seeds every random draw")->capture_default_str();
  run->add_option("--dataset", run_flags.dataset, "replay a semloc-dataset/1 folder instead");
  run->add_option("--out", run_flags.out, "output folder (created)");
  run->add_option("--width", run_flags.width, "panorama width in pixels (default: scene)")
      ->check(CLI::PositiveNumber);
  run->add_option("--height", run_flags.height, "panorama height in pixels (default: scene)")
      ->check(CLI::PositiveNumber);
  run->add_option("--sigma", run_flags.sigma_deg,
                  "expected-heatmap bump width, degrees (eq. 7; default 3)");
  run->add_option("--first-frame", run_flags.first_frame,
                  "trajectory frame of step 1 (closed trajectories wrap around)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--kidnap-step", run_flags.kidnap_step,
                  "teleport the robot half the trajectory ahead at this step");
  run->add_option(
      "--injection", run_flags.injection,
      "random-particle injection floor per resampling, with augmented MCL and "
      "sensor resetting (kidnapping recovery; default 0.02; 0: off, seed 000's filter)");
  run->add_option("--sensor-reset", run_flags.sensor_reset,
                  "share of injected particles drawn around the grid localizer's modes for the "
                  "current panorama (default 0.8; 0: uniform)");
  run->add_option(
      "--gain", run_flags.gain,
      "particle filter likelihood gain (default 1 for the oracle, 0.5 for soft and hard)");
  run->add_option("--tempering", run_flags.tempering,
                  "tempering exponent on the expected object count (default 0.5)");
  run->add_option("--templates", run_flags.templates,
                  "folder of <class>.png templates (default: cut from the scene)");
  run->add_option("--soft-stretch", run_flags.soft_stretch,
                  "soft heatmaps into the filter: none | max (median..maximum -> 0..1) | "
                  "threshold (median..the class's hard threshold -> 0..1)");
  run->add_option("--soft-tophat", run_flags.soft_tophat_deg,
                  "soft heatmaps into the filter: white top-hat of this width, degrees (keeps "
                  "peaks narrower than it; default 15; 0: off)");
  run->add_flag("--no-degrade", run_flags.no_degrade, "skip the scene's image degradations");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    app.exit(e, out, err);
    return kExitBadInput;
  }

  try {
    if (*validate) return Validate(validate_scene, out);
    if (*render) return Render(render_flags, out);
    if (*dataset) return Dataset(dataset_flags, out, err);
    if (*templates) return Templates(templates_flags, out);
    if (*detect_eval) return DetectEval(detect_eval_flags, out, err);
    if (*run) return RunLoop(run_flags, out, err);
  } catch (const InputError& e) {
    err << "semloc: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "semloc: error: " << e.what() << "\n";
    return kExitFailure;
  }
  return kExitBadInput;
}

}  // namespace semloc::cli
