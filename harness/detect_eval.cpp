#include "harness/detect_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"
#include "core/internal/opencv.h"
#include "detection/templates.h"
#include "harness/floor_plan_builder.h"
#include "sim/degradation.h"
#include "sim/simulator.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Seed 000 Fig. 3-4 style picture of one frame: per class, the panorama with its 2D heatmap
// overlaid (half size), and below it the 1D heatmap with the true bearings marked (green:
// counted landmarks, grey: visible but too far or too occluded to count).
void WritePicture(const fs::path& path, const Panorama& panorama,
                  const detection::SoftDetection& detection,
                  const std::vector<std::vector<detection::LandmarkTruth>>& truths,
                  const std::vector<BearingHeatmap>& soft,
                  const std::vector<detection::ElevationBand>& bands,
                  const std::vector<BearingHeatmap>* hard) {
  const int w = panorama.camera.width / 2, h = panorama.camera.height / 2, plot_h = 90;
  cv::Mat rgb = semloc::internal::AsMat(panorama.rgb), bgr, small;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::resize(bgr, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  cv::Mat canvas(static_cast<int>(detection.classes.size()) * (h + plot_h), w, CV_8UC3,
                 cv::Scalar(255, 255, 255));
  for (size_t k = 0; k < detection.classes.size(); ++k) {
    const auto& maps = detection.classes[k];
    const int top = static_cast<int>(k) * (h + plot_h);
    cv::Mat heat8, heat_big, coloured, blended;
    semloc::internal::AsMat(maps.heatmap).convertTo(heat8, CV_8U, 255.0);
    cv::resize(heat8, heat_big, cv::Size(w, h), 0, 0, cv::INTER_NEAREST);
    cv::applyColorMap(heat_big, coloured, cv::COLORMAP_JET);
    cv::addWeighted(small, 0.5, coloured, 0.5, 0.0, blended);
    // The rows the 1D heatmap takes its maxima from, between the two white lines.
    for (double elevation : {bands[k].min_elevation, bands[k].max_elevation}) {
      const double y = panorama.camera.YOfElevation(
          std::clamp(elevation, panorama.camera.min_elevation, panorama.camera.max_elevation));
      const int row = std::clamp(static_cast<int>(y / 2.0), 0, h - 1);
      cv::line(blended, cv::Point(0, row), cv::Point(w - 1, row), cv::Scalar(255, 255, 255), 1);
    }
    blended.copyTo(canvas(cv::Rect(0, top, w, h)));
    cv::putText(canvas, maps.class_name, cv::Point(6, top + 18), cv::FONT_HERSHEY_SIMPLEX, 0.55,
                cv::Scalar(255, 255, 255), 2);
    const int base = top + h + plot_h - 6, span = plot_h - 14;
    auto x_of = [&](double bearing) {
      return static_cast<int>(panorama.camera.XOfBearing(bearing) / 2.0);
    };
    for (const auto& t : truths[k]) {
      cv::line(canvas, cv::Point(x_of(t.bearing), base), cv::Point(x_of(t.bearing), base - span),
               t.eligible ? cv::Scalar(0, 170, 0) : cv::Scalar(170, 170, 170), 2);
    }
    auto draw = [&](const BearingHeatmap& map, cv::Scalar colour) {
      std::vector<std::pair<int, int>> points;
      for (int bin = 0; bin < map.num_bins(); ++bin) {
        points.push_back({x_of(map.BearingOfBin(bin)),
                          base - static_cast<int>(std::lround(map.values[bin] * span))});
      }
      std::sort(points.begin(), points.end());
      for (size_t i = 1; i < points.size(); ++i) {
        cv::line(canvas, cv::Point(points[i - 1].first, points[i - 1].second),
                 cv::Point(points[i].first, points[i].second), colour, 1);
      }
    };
    if (hard) draw((*hard)[k], cv::Scalar(0, 0, 220));
    draw(soft[k], cv::Scalar(0, 0, 0));
    cv::line(canvas, cv::Point(0, base), cv::Point(w - 1, base), cv::Scalar(120, 120, 120), 1);
  }
  if (!cv::imwrite(path.string(), canvas))
    throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

detection::SoftDetectorOptions TunedSoftDetectorOptions() {
  return {.sigma_px = 1.5,
          .min_mask_coverage = 0.75,
          .band_min_elevation = DegToRad(-8.0),
          .band_max_elevation = DegToRad(20.0)};
}

detection::HardDetectorOptions TunedHardDetectorOptions() {
  return {.thresholds = {
              {"clock", 0.64}, {"trashcan", 0.76}, {"payphone", 0.51}, {"ticket_machine", 0.55}}};
}

std::string ClassBandOptions::Validate() const {
  std::ostringstream out;
  if (!(margin_blocks >= 0.0 && std::isfinite(margin_blocks))) {
    out << "ClassBandOptions.margin_blocks = " << margin_blocks << ": must be >= 0\n";
  }
  for (const auto& [name, h] : heights) {
    if (!(h.min_centre_m <= h.max_centre_m && std::isfinite(h.min_centre_m) &&
          std::isfinite(h.max_centre_m))) {
      out << "ClassBandOptions.heights[" << name << "] = " << h.min_centre_m << ".."
          << h.max_centre_m << ": must be finite with min <= max\n";
    }
  }
  return out.str();
}

std::vector<detection::ElevationBand> SetClassBands(
    std::vector<detection::SoftTemplate>& templates, const ClassBandOptions& options,
    std::map<std::string, ClassHeightRange> heights, const PanoramaCamera& camera,
    double camera_height_m, const detection::SoftDetectorOptions& soft, double template_distance_m,
    double max_range_m) {
  ThrowIfInvalid(options.Validate() + soft.Validate());
  std::vector<detection::ElevationBand> bands;
  if (!options.enabled) {
    for (const detection::SoftTemplate& t : templates) {
      bands.push_back(t.band.value_or(
          detection::ElevationBand{soft.band_min_elevation, soft.band_max_elevation}));
    }
    return bands;
  }
  if (!(template_distance_m > 0.0 && max_range_m > 0.0)) {
    throw InputError(
        Problem{.key = "template distance, visibility range",
                .value = std::to_string(template_distance_m) + ", " + std::to_string(max_range_m),
                .expected = "expected distances > 0 (metres)"});
  }
  for (const auto& [name, h] : options.heights) heights[name] = h;
  const double smallest_scale = *std::min_element(soft.scales.begin(), soft.scales.end());
  const double near_m = std::min(template_distance_m * smallest_scale, max_range_m);
  // margin_blocks block rows in elevation at the horizon (where the landmarks are).
  const double y0 = camera.YOfElevation(0.0);
  const double margin = std::abs(camera.ElevationOfY(y0) -
                                 camera.ElevationOfY(y0 + options.margin_blocks * soft.block_px));
  for (detection::SoftTemplate& t : templates) {
    if (t.band) {
      bands.push_back(*t.band);
      continue;
    }
    const auto it = heights.find(t.class_name);
    if (it == heights.end()) {
      throw InputError(Problem{.key = "class heights",
                               .value = t.class_name,
                               .expected = "expected a height range for every class"});
    }
    t.band =
        detection::ElevationBandOfHeights(it->second, camera_height_m, near_m, max_range_m, margin);
    bands.push_back(*t.band);
  }
  return bands;
}

std::string DetectEvalOptions::Validate() const {
  std::ostringstream out;
  out << soft_options.Validate() << hard_options.Validate() << eval_options.Validate()
      << cut_options.Validate() << class_bands.Validate();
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

DetectEvalReport RunDetectEval(const scenes::SceneDescription& scene,
                               const DetectEvalOptions& options,
                               const std::optional<fs::path>& out) {
  ThrowIfInvalid(options.Validate());
  const std::vector<Pose2> poses = scene.TrajectoryFramePoses();
  if (poses.empty()) {
    throw InputError(Problem{.file = scene.source_file.string(),
                             .key = "trajectory",
                             .expected = "detect-eval renders the scene's trajectory: give one"});
  }
  std::vector<int> frames;
  for (int f = options.first_frame; f < static_cast<int>(poses.size()); f += options.frame_stride) {
    if (options.max_frames > 0 && static_cast<int>(frames.size()) == options.max_frames) break;
    frames.push_back(f);
  }
  if (frames.empty()) {
    throw InputError(Problem{
        .key = "first_frame",
        .value = std::to_string(options.first_frame),
        .expected = "expected a frame below the trajectory's " + std::to_string(poses.size())});
  }

  const PanoramaCamera camera = scene.sensors.panorama;
  DetectEvalReport report;
  std::vector<std::string> names;
  for (const auto& c : scene.classes) names.push_back(c.name);
  report.templates = options.templates_dir ? detection::ReadTemplates(*options.templates_dir, names)
                                           : CutTemplates(scene, camera, options.cut_options);
  report.bands =
      SetClassBands(report.templates, options.class_bands,
                    options.class_bands.enabled ? scene.MakeObjectMap().ClassHeights()
                                                : std::map<std::string, ClassHeightRange>{},
                    camera, scene.robot.camera_height_m, options.soft_options,
                    options.cut_options.distance_m, options.max_range_m);
  const detection::SoftDetector detector(options.soft_options, report.templates, camera);
  const DegradationModel degradation = scene.degradations;
  report.degraded = options.degrade && !degradation.IsIdentity();
  const double speed = scene.trajectory ? scene.trajectory->speed_mps : 0.0;

  if (out) {
    fs::create_directories(*out / "pictures");
    WriteTemplates(report.templates, *out / "templates");
  }

  const size_t num_classes = report.templates.size();
  std::vector<detection::ClassEvaluator> soft_eval(num_classes,
                                                   detection::ClassEvaluator(options.eval_options));
  std::vector<detection::ClassEvaluator> hard_eval = soft_eval;
  sim::Simulator simulator(scene);
  double render_ms = 0.0, detect_ms = 0.0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const int f = frames[i];
    auto start = Clock::now();
    sim::RenderedFrame frame = simulator.Render(poses[f], camera);
    if (report.degraded) {
      std::mt19937_64 rng(options.seed * 1000003ULL + static_cast<std::uint64_t>(f));
      sim::ApplyDegradations(degradation, sim::CameraMotion{.linear_speed = speed}, rng,
                             frame.panorama);
    }
    render_ms += MsSince(start);
    start = Clock::now();
    const detection::SoftDetection detection = detector.Detect(frame.panorama);
    detect_ms += MsSince(start);

    std::vector<BearingHeatmap> soft_maps;
    for (const detection::ClassHeatmaps& c : detection.classes) soft_maps.push_back(c.bearing);
    const detection::HardResult hard =
        detection::DetectHard(soft_maps, names, options.hard_options);
    std::vector<std::vector<detection::LandmarkTruth>> truths(num_classes);
    for (const LandmarkAnnotation& l : frame.annotations.landmarks) {
      if (l.visible_fraction <= 0.0) continue;
      for (size_t k = 0; k < num_classes; ++k) {
        if (report.templates[k].class_name != l.class_name) continue;
        truths[k].push_back({l.bearing, l.range_m <= options.max_range_m &&
                                            l.visible_fraction >= options.min_visible_fraction});
      }
    }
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
      WritePicture(*out / "pictures" / name.str(), frame.panorama, detection, truths, soft_maps,
                   report.bands, options.hard ? &hard.heatmaps : nullptr);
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
        report.soft_heatmaps[k], report.truths[k], options.hard_options, options.eval_options);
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
