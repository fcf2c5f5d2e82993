#include <unistd.h>

#include <cmath>
#include <cstring>
#include <iomanip>

#include "apps/cli.h"
#include "apps/command.h"
#include "apps/flags.h"
#include "core/angles.h"
#include "core/dataset.h"
#include "harness/closed_loop.h"
#include "harness/loop_outputs.h"
#include "harness/scene_file.h"

namespace semloc::cli {
namespace {

namespace fs = std::filesystem;

// Why `out` cannot become an output folder (a file, or under a folder this process cannot write
// into: read-only, no permission), or nullopt.
std::optional<std::string> UnwritableFolder(const fs::path& out) {
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    return "a folder to write into (this is a file)";
  }
  fs::path existing = fs::absolute(out, ec);
  while (!fs::exists(existing, ec) && existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  // The folder itself when it exists (its files are replaced), else the one it is made in.
  if (::access(existing.c_str(), W_OK) != 0) {
    return "a folder that can be written: " + existing.string() + " is not (" +
           std::strerror(errno) + ")";
  }
  return std::nullopt;
}

// The options the flags set, by the names their Validate() uses.
const std::map<std::string, std::string> kRunFlags = {
    {"ParticleFilterOptions.num_particles", "--particles"},
    {"ParticleFilterOptions.initial_particles", "--initial-particles"},
    {"ClosedLoopOptions.num_steps", "--steps"},
    {"EpisodeOptions.num_steps", "--steps"},
    {"ClosedLoopOptions.first_frame", "--first-frame"},
    {"ClosedLoopOptions.kidnap_step", "--kidnap-step"},
    {"EpisodeOptions.kidnap_step", "--kidnap-step"},
    {"ClosedLoopOptions.width", "--width"},
    {"ClosedLoopOptions.height", "--height"},
    {"ClosedLoopOptions.image_likelihood_gain", "--gain"},
    {"ParticleFilterOptions.likelihood.gain", "--gain"},
    {"ParticleFilterOptions.likelihood.tempering_exponent", "--tempering"},
    {"ParticleFilterOptions.injection.fraction", "--injection"},
    {"ParticleFilterOptions.sensor_reset.share", "--sensor-reset"},
    {"ParticleFilterOptions.sensor_reset.initial_share", "--initial-reset"},
    {"OracleDetectorOptions.miss_base", "--oracle-miss"},
    {"OracleDetectorOptions.hallucinations_per_frame", "--oracle-hallucinations"},
    {"OracleDetectorOptions.confusion_probability", "--oracle-confusion"},
    {"frames", "--steps"},
    {"first frame", "--first-frame"},
};

class RunCommand : public Command {
 public:
  FlagSet* Register(Subcommands& app) override {
    FlagSet* sub = app.add_subcommand(
        "run",
        "Closed loop: drive the scene's trajectory (or replay --dataset), detect, localize; "
        "print metrics.json and with --out write it with errors.csv, TUM trajectories and "
        "report/ and report.html");
    sub->add_option("SCENE", scene_,
                    "semloc-scene/1 YAML file (default: the shipped scenes/station.yaml)");
    sub->add_option("--detector", detector_, "soft | hard | oracle | features")
        ->capture_default_str();
    sub->add_option("--db", db_,
                    "features: object database (semloc features train); default: trained for "
                    "the scene and cached under $SEMLOC_CACHE_DIR or ~/.cache/semloc");
    sub->add_option("--extractor", extractor_, "features: grif | sift, when training");
    sub->add_option("--localizer", localizer_, "pf | grid")->capture_default_str();
    sub->add_option("--particles", options_.particle_filter.num_particles, "particle filter size")
        ->capture_default_str();
    sub->add_option("--initial-modes", initial_modes_,
                    "with --initial-reset: grid (seed 001's grid localizer on the heatmaps' "
                    "peaks) | likelihood (the filter's own weights on the same grid)");
    sub->add_option("--initial-particles", options_.particle_filter.initial_particles,
                    "global localization's first cloud, resampled to --particles at the first "
                    "update (0: --particles)")
        ->capture_default_str();
    sub->add_option("--steps", options_.num_steps, "perception updates (one per frame)")
        ->capture_default_str();
    sub->add_option("--seed", options_.seed, "seeds every random draw")->capture_default_str();
    sub->add_option("--dataset", dataset_, "replay a semloc-dataset/1 folder instead");
    sub->add_option("--out", out_,
                    "output folder (created; its files replaced whole, metrics.json last)");
    sub->add_option("--width", options_.width, "panorama width in pixels (default: scene)")
        ->check_positive();
    sub->add_option("--height", options_.height, "panorama height in pixels (default: scene)")
        ->check_positive();
    sub->add_option("--sigma", sigma_deg_,
                    "expected-heatmap bump width, degrees (eq. 7; default 3)");
    sub->add_option("--first-frame", options_.first_frame,
                    "trajectory frame of step 1 (closed trajectories wrap around)")
        ->check_non_negative();
    sub->add_option("--kidnap-step", options_.kidnap_step,
                    "teleport the robot half the trajectory ahead at this step");
    sub->add_option("--kidnap-jump", options_.kidnap_jump_frames,
                    "with --kidnap-step: frames to jump ahead instead (0: half the trajectory)")
        ->check_non_negative();
    sub->add_option("--injection", injection_,
                    "random-particle injection floor per resampling, with augmented MCL and "
                    "sensor resetting (kidnapping recovery; default 0.02; 0: off, seed 000's "
                    "filter)");
    sub->add_option("--sensor-reset", sensor_reset_,
                    "share of injected particles drawn around the grid localizer's modes for the "
                    "current panorama (default 0.8; 0: uniform)");
    sub->add_option("--initial-reset", options_.particle_filter.sensor_reset.initial_share,
                    "share of the first cloud drawn around the first panorama's grid modes "
                    "(global localization from the observation; 0: uniform)")
        ->capture_default_str();
    sub->add_option("--gain", gain_,
                    "particle filter likelihood gain (default 1 for the oracle, 0.5 for soft and "
                    "hard)");
    sub->add_option("--tempering", tempering_,
                    "tempering exponent on the expected object count (default 0.5)");
    sub->add_option("--templates", templates_,
                    "folder of <class>.png templates (default: cut from the scene)");
    sub->add_option("--soft-stretch", soft_stretch_,
                    "soft heatmaps into the filter: none | max (median..maximum -> 0..1) | "
                    "threshold (median..the class's hard threshold -> 0..1)");
    sub->add_option("--soft-tophat", soft_tophat_deg_,
                    "soft heatmaps into the filter: white top-hat of this width, degrees (keeps "
                    "peaks narrower than it; default 15; 0: off)");
    sub->add_flag("--no-degrade", no_degrade_, "skip the scene's image degradations");
    sub->add_flag("--no-prefetch", no_prefetch_,
                  "make each frame after the previous one is localized (one thread for the "
                  "loop; the results are the same)");
    sub->add_option("--map-scene", map_scene_,
                    "localize in this scene's map and floor plan while the frames come from "
                    "SCENE (a world that differs from the robot's map)");
    sub->add_option("--oracle-miss", options_.oracle.miss_base,
                    "oracle: base miss probability of a visible landmark, [0, 1]")
        ->capture_default_str();
    sub->add_option("--oracle-hallucinations", options_.oracle.hallucinations_per_frame,
                    "oracle: mean number of false detections per frame (uniform class, bearing)")
        ->capture_default_str();
    sub->add_option("--oracle-confusion", options_.oracle.confusion_probability,
                    "oracle: probability that a detection reports another class, [0, 1]")
        ->capture_default_str();
    return sub;
  }

  int Execute(std::ostream& out, std::ostream& err) override {
    std::optional<DatasetReader> dataset;
    std::vector<Problem> problems = ApplyFlags();
    if (dataset_ && scene_) {
      problems.push_back({.key = "--dataset",
                          .value = *dataset_,
                          .expected = "expected either SCENE or --dataset DIR, not both (a "
                                      "dataset carries its scene.yaml)"});
    }
    if (dataset_ && (options_.width || options_.height)) {
      problems.push_back(
          {.key = options_.width ? "--width" : "--height",
           .value = std::to_string(options_.width ? *options_.width : *options_.height),
           .expected = "a replay's panoramas have the size the dataset recorded; "
                       "expected no --width or --height with --dataset"});
    }
    if (dataset_ && map_scene_) {
      problems.push_back({.key = "--map-scene",
                          .value = *map_scene_,
                          .expected = "a replay localizes in its dataset's map; expected no "
                                      "--map-scene with --dataset"});
    }
    ThrowIfAny(std::move(problems));
    if (dataset_) dataset.emplace(*dataset_);
    const harness::SceneFile file = harness::LoadSceneFile(
        dataset ? dataset->scene_file() : (scene_ ? fs::path(*scene_) : DefaultScene()));
    options_.detector_settings = file.detector_settings;
    if (soft_stretch_) {
      options_.detector_settings.conditioning.stretch =
          detection::ParseContrastStretch(*soft_stretch_, "--soft-stretch");
    }
    if (soft_tophat_deg_) {
      options_.detector_settings.conditioning.tophat_width = DegToRad(*soft_tophat_deg_);
    }
    if (StderrIsTerminal()) {
      options_.progress = [&err, this](const harness::StepProgress& p) {
        err << "\rstep " << p.step << "/" << p.num_steps << ": " << detector_ << " error "
            << std::fixed << std::setprecision(2) << p.errors[0].position_m << " m, "
            << std::setprecision(1) << RadToDeg(p.errors[0].heading) << " deg   "
            << (p.step == p.num_steps ? "\n" : "") << std::flush;
      };
    }
    options_.features.progress = ProgressBar(err, "training views");
    harness::ClosedLoopResult result;
    try {
      if (dataset) {
        result = harness::RunClosedLoopOnDataset(*dataset, file.scene, options_);
      } else if (map_scene_) {
        const harness::SceneFile map_file = harness::LoadSceneFile(*map_scene_);
        result = harness::RunClosedLoopWithMap(file.scene, map_file.scene, options_);
      } else {
        result = harness::RunClosedLoop(file.scene, options_);
      }
    } catch (const InputError& e) {
      RethrowNamingFlags(e, kRunFlags);
    }
    out << harness::MetricsJson(result, 0);
    if (out_) {
      harness::WriteClosedLoopOutputs(result, 0, *out_);
      out << "wrote " << (fs::path(*out_) / "metrics.json").string()
          << ", errors.csv, trajectory_gt.txt, trajectory_est.txt, report/, report.html\n";
    }
    // A run that never localized is a result, not a failure: the exit status stays 0 and
    // metrics.json says so.
    return kExitOk;
  }

 private:
  // Flags into options_; every bad flag at once (the degree flags checked here, the rest by the
  // options' Validate() and named by their flags).
  std::vector<Problem> ApplyFlags() {
    std::vector<Problem> problems;
    auto parse = [&](auto parser, const std::string& text, const std::string& flag, auto& into) {
      try {
        into = parser(text, flag);
      } catch (const InputError& e) {
        problems.insert(problems.end(), e.problems().begin(), e.problems().end());
      }
    };
    parse(harness::ParseDetectorKind, detector_, "--detector", detector_kind_);
    parse(harness::ParseLocalizerKind, localizer_, "--localizer", options_.localizer);
    // Before the run, not after it: an --out that cannot be a folder, or lies where nothing can
    // be written, is a bad flag.
    if (out_) {
      if (std::optional<std::string> why = UnwritableFolder(*out_)) {
        problems.push_back(Problem{.key = "--out", .value = *out_, .expected = *why});
      }
    }
    options_.detectors = {detector_kind_};
    if (soft_stretch_) {
      detection::ContrastStretch stretch;
      parse(detection::ParseContrastStretch, *soft_stretch_, "--soft-stretch", stretch);
    }
    if (initial_modes_) {
      parse(localization::ParseResetModes, *initial_modes_, "--initial-modes",
            options_.particle_filter.sensor_reset.initial_modes);
    }
    if (sigma_deg_) {
      if (!(*sigma_deg_ > 0.0 && std::isfinite(*sigma_deg_))) {
        problems.push_back({.key = "--sigma",
                            .value = std::to_string(*sigma_deg_),
                            .expected = "expected the expected-heatmap bump width in degrees, > 0 "
                                        "(default 3)"});
      } else {
        options_.particle_filter.likelihood.sigma = DegToRad(*sigma_deg_);
      }
    }
    if (soft_tophat_deg_ && !(*soft_tophat_deg_ >= 0.0 && *soft_tophat_deg_ < 180.0)) {
      problems.push_back({.key = "--soft-tophat",
                          .value = std::to_string(*soft_tophat_deg_),
                          .expected = "expected a width in degrees in [0, 180) (0: off)"});
    }
    if (injection_) harness::SetInjection(options_.particle_filter, *injection_);
    if (sensor_reset_) options_.particle_filter.sensor_reset.share = *sensor_reset_;
    if (gain_) {
      options_.particle_filter.likelihood.gain = *gain_;
      options_.image_likelihood_gain = *gain_;  // --gain sets the image detectors' too.
    }
    if (tempering_) options_.particle_filter.likelihood.tempering_exponent = *tempering_;
    if (templates_) options_.templates_dir = *templates_;
    if (db_) options_.features.file = *db_;
    if (extractor_) {
      parse(recognition::ParseExtractorKind, *extractor_, "--extractor",
            options_.features.extractor);
    }
    options_.features.cache_dir = harness::DefaultFeatureCacheDir();
    options_.degrade = !no_degrade_;
    options_.prefetch_frames = !no_prefetch_;
    options_.snapshot_steps = {1, 10, 20, 40};
    if (options_.num_steps < 40) options_.snapshot_steps.back() = options_.num_steps;
    for (Problem& p : ProblemsNamingFlags(options_.Validate(), kRunFlags)) {
      problems.push_back(std::move(p));
    }
    return problems;
  }

  std::optional<std::string> scene_;
  std::string detector_ = "soft";
  harness::DetectorKind detector_kind_ = harness::DetectorKind::kSoft;
  std::string localizer_ = "pf";
  std::optional<std::string> dataset_;
  std::optional<std::string> map_scene_;
  std::optional<std::string> db_;
  std::optional<std::string> extractor_;
  std::optional<std::string> out_;
  std::optional<double> sigma_deg_;
  std::optional<double> injection_;
  std::optional<double> sensor_reset_;
  std::optional<double> gain_;
  std::optional<double> tempering_;
  std::optional<std::string> templates_;
  std::optional<std::string> soft_stretch_;
  std::optional<std::string> initial_modes_;
  std::optional<double> soft_tophat_deg_;
  bool no_degrade_ = false;
  bool no_prefetch_ = false;
  harness::ClosedLoopOptions options_;
};

}  // namespace

std::unique_ptr<Command> MakeRunCommand() { return std::make_unique<RunCommand>(); }

}  // namespace semloc::cli
