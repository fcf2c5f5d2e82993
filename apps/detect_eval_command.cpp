#include <fstream>
#include <iomanip>

#include "apps/cli.h"
#include "apps/command.h"
#include "apps/flags.h"
#include "core/angles.h"
#include "harness/detect_eval.h"
#include "harness/scene_file.h"

namespace semloc::cli {
namespace {

namespace fs = std::filesystem;

class DetectEvalCommand : public Command {
 public:
  FlagSet* Register(Subcommands& app) override {
    FlagSet* sub = app.add_subcommand(
        "detect-eval",
        "Render the scene's trajectory, run the soft/hard detector and score its bearing "
        "heatmaps");
    sub->add_option("SCENE", scene_, "semloc-scene/1 YAML file")->required();
    sub->add_option("--out", out_, "folder for detect_eval.csv, templates/ and pictures/");
    sub->add_option("--detector", detector_, "soft | hard | both");
    sub->add_option("--templates", templates_,
                    "folder of <class>.png templates (default: cut from the scene)");
    sub->add_option("--frames", options_.max_frames, "at most N frames (0 = all)")
        ->check_non_negative();
    sub->add_option("--stride", options_.frame_stride, "every S-th trajectory frame")
        ->check_positive();
    sub->add_option("--seed", options_.seed, "seed of the frames (image degradations)");
    sub->add_flag("--no-degrade", no_degrade_, "skip the scene's image degradations");
    sub->add_option("--threshold", threshold_,
                    "hard detector threshold for every class (default: per class)");
    sub->add_option("--block", block_px_, "HOGE/HQC block side, pixels")->check_positive();
    sub->add_option("--scales", scales_, "pyramid scales, e.g. 1,0.75,0.5")->delimiter(',');
    sub->add_option("--band", band_deg_,
                    "MIN_DEG,MAX_DEG elevation band of every class's 1D heatmap (instead of "
                    "per-class bands)")
        ->delimiter(',');
    sub->add_option("--template-distance", template_distance_m_,
                    "metres from the instance the templates are cut at");
    sub->add_option("--first-frame", options_.first_frame,
                    "first trajectory frame (with --stride 2: 0 = even, 1 = odd frames)")
        ->check_non_negative();
    sub->add_flag("--no-class-bands", no_class_bands_,
                  "one elevation band for every class (--band) instead of per-class bands from "
                  "the class heights");
    sub->add_flag("--select-thresholds", select_thresholds_,
                  "choose per-class hard thresholds (F1) on these frames; print them and write "
                  "hard_thresholds.csv to --out");
    sub->add_option("--hard-thresholds", hard_thresholds_,
                    "CSV class,threshold (from --select-thresholds) for the hard detector");
    return sub;
  }

  int Execute(std::ostream& out, std::ostream& err) override {
    const harness::SceneFile file = harness::LoadSceneFile(scene_);
    options_.settings = file.detector_settings;
    ThrowIfAny(ApplyFlags());
    options_.progress = ProgressBar(err, "frames");
    std::optional<fs::path> dir;
    if (out_) dir = fs::path(*out_);
    const harness::DetectEvalReport report = harness::RunDetectEval(file.scene, options_, dir);
    out << harness::DetectEvalCsv(report) << report.frames << " frames of " << file.scene.name
        << (report.degraded ? " (degraded)" : " (not degraded)") << "; " << std::fixed
        << std::setprecision(0) << report.ms_render_per_frame << " ms render, "
        << report.ms_detect_per_frame << " ms soft detection per frame\n";
    if (dir) out << "wrote " << (*dir / "detect_eval.csv").string() << ", templates/, pictures/\n";
    if (select_thresholds_) WriteThresholds(report, dir, out);
    return kExitOk;
  }

 private:
  // Flags over the scene's settings; every bad flag at once.
  std::vector<Problem> ApplyFlags() {
    std::vector<Problem> problems;
    if (detector_ != "soft" && detector_ != "hard" && detector_ != "both") {
      problems.push_back(
          {.key = "--detector", .value = detector_, .expected = "expected soft, hard or both"});
    }
    options_.soft = detector_ != "hard";
    options_.hard = detector_ != "soft";
    options_.degrade = !no_degrade_;
    options_.keep_heatmaps = select_thresholds_;
    harness::DetectorSettings& settings = options_.settings;
    settings.class_bands.enabled = !no_class_bands_ && !band_deg_;
    if (templates_) options_.templates_dir = *templates_;
    if (block_px_) settings.soft.block_px = *block_px_;
    if (scales_) settings.soft.scales = *scales_;
    if (template_distance_m_) settings.cut.distance_m = *template_distance_m_;
    if (band_deg_) {
      if (band_deg_->size() != 2 || !((*band_deg_)[0] < (*band_deg_)[1])) {
        problems.push_back({.key = "--band",
                            .value = std::to_string(band_deg_->size()) + " values",
                            .expected = "expected MIN_DEG,MAX_DEG with MIN_DEG < MAX_DEG"});
      } else {
        settings.soft.band_min_elevation = DegToRad((*band_deg_)[0]);
        settings.soft.band_max_elevation = DegToRad((*band_deg_)[1]);
      }
    }
    if (hard_thresholds_) settings.hard.thresholds = harness::ReadHardThresholds(*hard_thresholds_);
    if (threshold_) {
      settings.hard.default_threshold = *threshold_;
      settings.hard.thresholds.clear();
    }
    for (Problem& p : ProblemsNamingFlags(
             options_.Validate(), {{"HardDetectorOptions.default_threshold", "--threshold"},
                                   {"SoftDetectorOptions.block_px", "--block"},
                                   {"SoftDetectorOptions.scales", "--scales"},
                                   {"TemplateCutOptions.distance_m", "--template-distance"}})) {
      problems.push_back(std::move(p));
    }
    return problems;
  }

  void WriteThresholds(const harness::DetectEvalReport& report, const std::optional<fs::path>& dir,
                       std::ostream& out) const {
    const std::string csv =
        harness::HardThresholdsCsv(harness::SelectHardThresholds(report, options_));
    out << "hard thresholds (F1-optimal on these frames):\n" << csv;
    if (!dir) return;
    const fs::path path = *dir / "hard_thresholds.csv";
    std::ofstream file(path, std::ios::binary);
    file << csv;
    if (!file) throw std::runtime_error("cannot write " + path.string());
    out << "wrote " << path.string() << " (load it with --hard-thresholds)\n";
  }

  std::string scene_;
  std::optional<std::string> out_;
  std::string detector_ = "both";
  std::optional<std::string> templates_;
  bool no_degrade_ = false;
  std::optional<double> threshold_;
  std::optional<int> block_px_;
  std::optional<std::vector<double>> scales_;
  std::optional<double> template_distance_m_;
  std::optional<std::vector<double>> band_deg_;
  bool no_class_bands_ = false;
  bool select_thresholds_ = false;
  std::optional<std::string> hard_thresholds_;
  harness::DetectEvalOptions options_;
};

}  // namespace

std::unique_ptr<Command> MakeDetectEvalCommand() { return std::make_unique<DetectEvalCommand>(); }

}  // namespace semloc::cli
