#include "harness/detect_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"
#include "detection/templates.h"
#include "harness/internal/detect_eval_picture.h"
#include "harness/internal/timing.h"
#include "sim/degradation.h"
#include "sim/episode.h"

namespace semloc::harness {
namespace {

using internal::Clock;
using internal::MsSince;

namespace fs = std::filesystem;

}  // namespace

std::string DetectEvalOptions::Validate() const {
  std::ostringstream out;
  out << settings.Validate() << eval_options.Validate();
  if (!soft && !hard) out << "DetectEvalOptions: neither soft nor hard: evaluate at least one\n";
  if (!(max_range_m > 0.0))
    out << "DetectEvalOptions.max_range_m = " << max_range_m << ": must be > 0\n";
  if (!(min_visible_fraction >= 0.0 && min_visible_fraction <= 1.0)) {
    out << "DetectEvalOptions.min_visible_fraction = " << min_visible_fraction
        << ": must be in [0, 1]\n";
  }
  if (first_frame < 0)
    out << "DetectEvalOptions.first_frame = " << first_frame << ": must be >= 0\n";
  if (frame_stride < 1) {
    out << "DetectEvalOptions.frame_stride = " << frame_stride << ": must be >= 1\n";
  }
  if (max_frames < 0) out << "DetectEvalOptions.max_frames = " << max_frames << ": must be >= 0\n";
  if (picture_stride < 0) {
    out << "DetectEvalOptions.picture_stride = " << picture_stride << ": must be >= 0\n";
  }
  return out.str();
}

namespace {

// The evaluated frames: first_frame, first_frame + stride, ... below `available`.
std::vector<int> EvaluatedFrames(const DetectEvalOptions& options, int available) {
  std::vector<int> frames;
  for (int f = options.first_frame; f < available; f += options.frame_stride) {
    if (options.max_frames > 0 && static_cast<int>(frames.size()) == options.max_frames) break;
    frames.push_back(f);
  }
  if (frames.empty()) {
    throw InputError(Problem{
        .key = "first_frame",
        .value = std::to_string(options.first_frame),
        .expected = "expected a frame below the trajectory's " + std::to_string(available)});
  }
  return frames;
}

// Per template class, the frame's landmarks of that class with any visible pixel, eligible when
// within range and visible enough.
std::vector<std::vector<detection::LandmarkTruth>> Truths(const FrameAnnotations& annotations,
                                                          const DetectEvalReport& report,
                                                          const DetectEvalOptions& options) {
  std::vector<std::vector<detection::LandmarkTruth>> truths(report.templates.size());
  for (const LandmarkAnnotation& l : annotations.landmarks) {
    if (l.visible_fraction <= 0.0) continue;
    for (size_t k = 0; k < report.templates.size(); ++k) {
      if (report.templates[k].class_name != l.class_name) continue;
      truths[k].push_back({l.bearing, l.range_m <= options.max_range_m &&
                                          l.visible_fraction >= options.min_visible_fraction});
    }
  }
  return truths;
}

// Templates (read or cut) with their class bands.
void PrepareTemplates(const scenes::SceneDescription& scene, const DetectEvalOptions& options,
                      DetectEvalReport& report) {
  const DetectorSettings& settings = options.settings;
  const PanoramaCamera& camera = scene.sensors.panorama;
  std::vector<std::string> names;
  for (const auto& c : scene.classes) names.push_back(c.name);
  report.templates = options.templates_dir ? detection::ReadTemplates(*options.templates_dir, names)
                                           : CutTemplates(scene, camera, settings.cut);
  report.bands = detection::SetClassBands(report.templates, settings.class_bands,
                                          settings.class_bands.enabled
                                              ? scene.MakeObjectMap().ClassHeights()
                                              : std::map<std::string, ClassHeightRange>{},
                                          camera, scene.robot.camera_height_m, settings.soft,
                                          settings.cut.distance_m, options.max_range_m);
}

}  // namespace

DetectEvalReport RunDetectEval(const scenes::SceneDescription& scene,
                               const DetectEvalOptions& options,
                               const std::optional<fs::path>& out) {
  ThrowIfInvalid(options.Validate());
  if (!scene.trajectory) {
    throw InputError(Problem{.file = scene.source_file.string(),
                             .key = "trajectory",
                             .expected = "detect-eval renders the scene's trajectory: give one"});
  }
  sim::Episode episode(
      scene,
      sim::EpisodeOptions{.seed = options.seed, .degrade = options.degrade, .cast_lasers = false});
  const std::vector<int> frames = EvaluatedFrames(options, episode.trajectory_frames());
  DetectEvalReport report;
  PrepareTemplates(scene, options, report);
  const detection::SoftDetector detector(options.settings.soft, report.templates, episode.camera());
  report.degraded = options.degrade && !scene.degradations.IsIdentity();
  if (out) {
    fs::create_directories(*out / "pictures");
    WriteTemplates(report.templates, *out / "templates");
  }

  const size_t num_classes = report.templates.size();
  std::vector<std::string> names;
  for (const detection::SoftTemplate& t : report.templates) names.push_back(t.class_name);
  std::vector<detection::ClassEvaluator> soft_eval(num_classes,
                                                   detection::ClassEvaluator(options.eval_options));
  std::vector<detection::ClassEvaluator> hard_eval = soft_eval;
  double render_ms = 0.0, detect_ms = 0.0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const int f = frames[i];
    auto start = Clock::now();
    const Frame frame = episode.FrameAt(f + 1);
    render_ms += MsSince(start);
    start = Clock::now();
    const detection::SoftDetection detection = detector.Detect(frame.panorama);
    detect_ms += MsSince(start);

    std::vector<BearingHeatmap> soft_maps;
    for (const detection::ClassHeatmaps& c : detection.classes) soft_maps.push_back(c.bearing);
    const detection::HardResult hard =
        detection::DetectHard(soft_maps, names, options.settings.hard);
    const auto truths = Truths(frame.annotations, report, options);
    for (size_t k = 0; k < num_classes; ++k) {
      soft_eval[k].AddPanorama(soft_maps[k], truths[k]);
      hard_eval[k].AddPanorama(hard.heatmaps[k], truths[k]);
    }
    if (options.keep_heatmaps) {
      report.soft_heatmaps.resize(num_classes);
      report.truths.resize(num_classes);
      for (size_t k = 0; k < num_classes; ++k) {
        report.soft_heatmaps[k].push_back(soft_maps[k]);
        report.truths[k].push_back(truths[k]);
      }
    }
    if (out && options.picture_stride > 0 && i % options.picture_stride == 0) {
      std::ostringstream name;
      name << "frame_" << std::setw(4) << std::setfill('0') << f << ".png";
      internal::WriteDetectEvalPicture(*out / "pictures" / name.str(), frame.panorama, detection,
                                       truths, soft_maps, report.bands,
                                       options.hard ? &hard.heatmaps : nullptr);
    }
    if (options.progress)
      options.progress(static_cast<int>(i) + 1, static_cast<int>(frames.size()));
  }
  report.frames = static_cast<int>(frames.size());
  report.ms_render_per_frame = render_ms / frames.size();
  report.ms_detect_per_frame = detect_ms / frames.size();
  for (size_t k = 0; options.soft && k < num_classes; ++k) {
    report.rows.push_back({"soft", report.templates[k].class_name, soft_eval[k].Result()});
  }
  for (size_t k = 0; options.hard && k < num_classes; ++k) {
    report.rows.push_back({"hard", report.templates[k].class_name, hard_eval[k].Result()});
  }
  if (out) {
    std::ofstream csv(*out / "detect_eval.csv", std::ios::binary);
    csv << DetectEvalCsv(report);
    if (!csv) throw std::runtime_error("cannot write " + (*out / "detect_eval.csv").string());
  }
  return report;
}

std::map<std::string, detection::ThresholdChoice> SelectHardThresholds(
    const DetectEvalReport& report, const DetectEvalOptions& options) {
  if (report.soft_heatmaps.size() != report.templates.size()) {
    throw InputError(
        Problem{.key = "keep_heatmaps", .expected = "expected a report run with keep_heatmaps"});
  }
  std::map<std::string, detection::ThresholdChoice> choices;
  for (size_t k = 0; k < report.templates.size(); ++k) {
    choices[report.templates[k].class_name] = detection::ChooseHardThreshold(
        report.soft_heatmaps[k], report.truths[k], options.settings.hard, options.eval_options);
  }
  return choices;
}

std::string HardThresholdsCsv(const std::map<std::string, detection::ThresholdChoice>& choices) {
  std::ostringstream csv;
  csv << "class,threshold,f1,true_positives,false_negatives,false_positives\n" << std::fixed;
  for (const auto& [name, c] : choices) {
    csv << name << "," << std::setprecision(2) << c.threshold << "," << std::setprecision(4) << c.f1
        << "," << c.true_positives << "," << c.false_negatives << "," << c.false_positives << "\n";
  }
  return csv.str();
}

std::map<std::string, double> ReadHardThresholds(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(Problem{.file = path.string(), .expected = "cannot open the file"});
  std::string line;
  std::getline(in, line);
  if (line.rfind("class,threshold", 0) != 0) {
    throw InputError(Problem{.file = path.string(),
                             .key = "line 1",
                             .value = line,
                             .expected = "expected the header class,threshold[,...]"});
  }
  std::map<std::string, double> thresholds;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    std::string name, value;
    std::getline(fields, name, ',');
    std::getline(fields, value, ',');
    char* end = nullptr;
    const double threshold = std::strtod(value.c_str(), &end);
    if (name.empty() || value.empty() || *end != '\0' || !(threshold >= 0.0 && threshold <= 1.0)) {
      throw InputError(Problem{.file = path.string(),
                               .key = "line " + std::to_string(number),
                               .value = line,
                               .expected = "expected CLASS,THRESHOLD with a threshold in [0, 1]"});
    }
    thresholds[name] = threshold;
  }
  return thresholds;
}

std::string DetectEvalCsv(const DetectEvalReport& report) {
  std::ostringstream csv;
  csv << "detector,class,n_landmarks,recall,auc,false_peaks_per_panorama\n" << std::fixed;
  for (const DetectEvalRow& row : report.rows) {
    csv << row.detector << "," << row.class_name << "," << row.result.n_landmarks << ","
        << std::setprecision(4) << row.result.recall << "," << row.result.auc << ","
        << std::setprecision(3) << row.result.false_peaks_per_panorama << "\n";
  }
  return csv.str();
}

}  // namespace semloc::harness
