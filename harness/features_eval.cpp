#include "harness/features_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"
#include "core/random.h"
#include "harness/floor_plan_builder.h"
#include "harness/internal/locate_picture.h"
#include "harness/internal/timing.h"
#include "harness/scene_file.h"
#include "localization/metrics.h"
#include "recognition/recognizer.h"
#include "sim/degradation.h"
#include "sim/simulator.h"

namespace semloc::harness {
namespace {

using internal::Clock;
using internal::MsSince;

namespace fs = std::filesystem;

struct FrameScore {
  int appearances = 0;
  int correct = 0;
  int wrong = 0;
  std::string rows;  // recognitions.csv's lines of this frame.
};

// Greedy matching, most confident first: a recognition is correct when an unmatched appearance
// of its class lies within max_error of its bearing.
FrameScore ScoreFrame(int frame, const std::vector<recognition::Recognition>& found,
                      const FrameAnnotations& annotations, const ObjectMap& map,
                      const std::vector<bool>& trained, const FeaturesEvalOptions& options,
                      std::vector<ClassScore>& classes) {
  FrameScore score;
  std::vector<const LandmarkAnnotation*> appearances;
  for (const LandmarkAnnotation& l : annotations.landmarks) {
    const auto id = map.ClassId(l.class_name);
    if (!id || !trained[*id] || l.visible_pixels < options.min_visible_pixels) continue;
    appearances.push_back(&l);
    ++classes[*id - 1].appearances;
  }
  score.appearances = static_cast<int>(appearances.size());
  std::vector<bool> taken(appearances.size(), false);
  std::vector<recognition::Recognition> ordered = found;
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const auto& a, const auto& b) { return a.confidence > b.confidence; });
  for (const recognition::Recognition& r : ordered) {
    int best = -1;
    double best_gap = options.max_bearing_error;
    for (size_t a = 0; a < appearances.size(); ++a) {
      if (taken[a] || map.ClassId(appearances[a]->class_name) != r.class_id) continue;
      const double gap = std::abs(WrapAngle(appearances[a]->bearing - r.bearing));
      if (gap <= best_gap) best = static_cast<int>(a), best_gap = gap;
    }
    std::ostringstream row;
    row << std::fixed << std::setprecision(3) << frame << "," << map.class_names[r.class_id - 1]
        << "," << RadToDeg(r.bearing) << "," << r.centre_y << "," << r.num_inliers << "," << r.scale
        << "," << RadToDeg(r.tilt) << "," << r.horizon_error_px << "," << r.range_m << ",";
    // The nearest instance of its class in view, however little of it shows, and whether it
    // was taken already: tells duplicates and small appearances from hallucinations.
    const LandmarkAnnotation* nearest = nullptr;
    for (const LandmarkAnnotation& l : annotations.landmarks) {
      if (map.ClassId(l.class_name) != r.class_id) continue;
      if (nearest == nullptr || std::abs(WrapAngle(l.bearing - r.bearing)) <
                                    std::abs(WrapAngle(nearest->bearing - r.bearing))) {
        nearest = &l;
      }
    }
    if (nearest != nullptr) {
      row << nearest->instance_id << "," << nearest->visible_pixels << ","
          << nearest->range_m * std::cos(nearest->elevation) << "," << RadToDeg(nearest->bearing)
          << "," << RadToDeg(WrapAngle(r.bearing - nearest->bearing)) << ",";
    } else {
      row << ",,,,,";
    }
    if (best >= 0) {
      taken[best] = true;
      ++score.correct;
      ++classes[r.class_id - 1].true_positives;
    } else {
      ++score.wrong;
      ++classes[r.class_id - 1].false_positives;
    }
    row << (best >= 0 ? 1 : 0) << "\n";
    score.rows += row.str();
  }
  return score;
}

// objects.csv's text: per class, appearances, correct and false reports, recall, precision.
std::string ObjectsCsv(const std::vector<ClassScore>& classes) {
  std::ostringstream csv;
  csv << "class,appearances,true_positives,false_positives,recall,precision\n";
  for (const ClassScore& c : classes) {
    const int reported = c.true_positives + c.false_positives;
    csv << c.class_name << "," << c.appearances << "," << c.true_positives << ","
        << c.false_positives << "," << std::fixed << std::setprecision(3)
        << (c.appearances > 0 ? static_cast<double>(c.true_positives) / c.appearances : 0) << ","
        << (reported > 0 ? static_cast<double>(c.true_positives) / reported : 0) << "\n";
  }
  return csv.str();
}

LocateSummary PictureSummary(const std::vector<recognition::Recognition>& found,
                             const localization::GridLocalizerResult& result, const ObjectMap& map,
                             const Pose2& truth) {
  LocateSummary s;
  s.truth = truth;
  s.estimate = result.best.pose;
  for (size_t i = 0; i < found.size(); ++i) {
    LocatedObject o;
    o.class_name = map.class_names[found[i].class_id - 1];
    o.bearing = found[i].bearing;
    o.box = found[i].box;
    if (i < result.best.association.size()) o.landmark = result.best.association[i];
    s.objects.push_back(o);
  }
  return s;
}

}  // namespace

std::vector<Pose2> ReadPosesCsv(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(Problem{.file = path.string(), .expected = "a readable pose CSV"});
  std::string line;
  std::getline(in, line);
  if (line != "x,y,yaw_deg") {
    throw InputError(Problem{
        .file = path.string(), .line = 1, .value = line, .expected = "the header x,y,yaw_deg"});
  }
  std::vector<Pose2> poses;
  std::vector<Problem> problems;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    double x = 0.0, y = 0.0, yaw_deg = 0.0;
    char c1 = 0, c2 = 0;
    if (!(fields >> x >> c1 >> y >> c2 >> yaw_deg) || c1 != ',' || c2 != ',' || !std::isfinite(x) ||
        !std::isfinite(y) || !std::isfinite(yaw_deg)) {
      problems.push_back({.file = path.string(),
                          .line = number,
                          .value = line,
                          .expected = "three finite numbers x,y,yaw_deg (metres, degrees)"});
      continue;
    }
    poses.push_back(Pose2{x, y, WrapAngle(DegToRad(yaw_deg))});
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  if (poses.empty()) {
    throw InputError(Problem{.file = path.string(), .expected = "at least one pose"});
  }
  return poses;
}

fs::path DefaultTestPath(const fs::path& scene_file) {
  return scene_file.parent_path() / (scene_file.stem().string() + "_test_path.csv");
}

std::string FeaturesEvalOptions::Validate() const {
  std::string v;
  if (min_visible_pixels < 1) {
    v += "FeaturesEvalOptions.min_visible_pixels = " + std::to_string(min_visible_pixels) +
         ": must be >= 1\n";
  }
  if (!(max_bearing_error > 0.0 && std::isfinite(max_bearing_error))) {
    v += "FeaturesEvalOptions.max_bearing_error: must be > 0 (radians)\n";
  }
  if (min_objects_per_frame < 1) {
    v += "FeaturesEvalOptions.min_objects_per_frame: must be >= 1\n";
  }
  if (out.empty()) v += "FeaturesEvalOptions.out: empty: must name an output folder\n";
  return v + recognizer.Validate() + grid.Validate();
}

FeaturesEvalSummary RunFeaturesEval(const FeaturesEvalOptions& options) {
  ThrowIfInvalid(options.Validate());
  const SceneFile file = LoadSceneFile(options.scene, options.overrides);
  const scenes::SceneDescription& scene = file.scene;
  const std::vector<Pose2> poses =
      ReadPosesCsv(options.test_path.empty() ? DefaultTestPath(options.scene) : options.test_path);
  const PanoramaCamera camera = scene.sensors.panorama;
  recognition::ObjectDatabase db = LoadOrTrainFeatureDatabase(scene, camera, options.database);
  const ObjectMap map = scene.MakeObjectMap();
  std::vector<bool> trained(map.class_names.size() + 1, false);
  for (const recognition::Cfcm& c : db.cfcms) trained[c.class_id] = true;
  const recognition::ExtractorKind kind = db.extractor;
  const recognition::Recognizer recognizer(std::move(db), recognition::MakeExtractor(kind),
                                           options.recognizer);
  sim::SimulatorOptions sim_options;
  sim_options.compute_visible_fraction = false;
  sim::Simulator simulator(scene, sim_options);
  const localization::GridLocalizer localizer(options.grid, map, scene.floor_min, scene.floor_max,
                                              BuildFloorPlan(scene, {}));
  fs::create_directories(options.out);

  FeaturesEvalSummary summary;
  summary.scene_name = scene.name;
  summary.extractor = recognition::ToString(kind);
  std::vector<ClassScore> classes(map.class_names.size());
  for (size_t c = 0; c < classes.size(); ++c) classes[c].class_name = map.class_names[c];
  std::ostringstream frames_csv;
  frames_csv << "frame,x,y,yaw_deg,est_x,est_y,est_yaw_deg,dx_m,dy_m,heading_error_deg,"
                "recognized,correct,appearances,frame_recognized,recognize_ms,localize_ms\n";
  std::ostringstream recognitions_csv;
  recognitions_csv
      << "frame,class,bearing_deg,centre_y,inliers,scale,tilt_deg,horizon_error_px,range_m,"
         "nearest_instance_id,nearest_visible_pixels,nearest_range_m,"
         "nearest_bearing_deg,"
         "bearing_error_deg,correct\n";
  std::vector<double> position_errors;
  for (int k = 0; k < static_cast<int>(poses.size()); ++k) {
    sim::RenderedFrame frame = simulator.Render(poses[k], camera);
    if (options.degrade) {
      std::mt19937_64 rng(DeriveSeed(options.seed, streams::kFrame, k));
      sim::ApplyDegradations(scene.degradations, sim::CameraMotion{}, rng, frame.panorama);
    }
    auto start = Clock::now();
    const auto found = recognizer.Recognize(frame.panorama.rgb, camera);
    const double recognize_ms = MsSince(start);
    LabelledBearings bearings;
    for (const auto& r : found)
      bearings.push_back({r.class_id, r.bearing, r.confidence, r.range_m});
    start = Clock::now();
    const localization::GridLocalizerResult result = localizer.Locate(bearings);
    const double localize_ms = MsSince(start);
    const FrameScore score =
        ScoreFrame(k, found, frame.annotations, map, trained, options, classes);
    recognitions_csv << score.rows;
    const bool recognized =
        score.appearances > 0 &&
        score.correct >= std::min(options.min_objects_per_frame, score.appearances);
    const Pose2& e = result.best.pose;
    const double dx = e.x - poses[k].x, dy = e.y - poses[k].y;
    const double heading = RadToDeg(std::abs(WrapAngle(e.yaw - poses[k].yaw)));
    summary.frames += 1;
    summary.recognized_frames += recognized ? 1 : 0;
    summary.mean_abs_dx_m += std::abs(dx);
    summary.mean_abs_dy_m += std::abs(dy);
    summary.mean_heading_error_deg += heading;
    summary.mean_recognize_ms += recognize_ms;
    summary.mean_localize_ms += localize_ms;
    position_errors.push_back(std::hypot(dx, dy));
    frames_csv << std::fixed << std::setprecision(4) << k << "," << poses[k].x << "," << poses[k].y
               << "," << RadToDeg(poses[k].yaw) << "," << e.x << "," << e.y << ","
               << RadToDeg(e.yaw) << "," << dx << "," << dy << "," << heading << "," << found.size()
               << "," << score.correct << "," << score.appearances << "," << (recognized ? 1 : 0)
               << "," << std::setprecision(1) << recognize_ms << "," << localize_ms << "\n";
    if (k % 21 == 0) {
      internal::WriteLocatePicture(options.out / ("picture_" + std::to_string(k) + ".png"),
                                   frame.panorama, PictureSummary(found, result, map, poses[k]),
                                   map, scene);
    }
    if (options.progress) options.progress(k + 1, static_cast<int>(poses.size()));
  }
  const double n = summary.frames;
  summary.mean_abs_dx_m /= n;
  summary.mean_abs_dy_m /= n;
  summary.mean_heading_error_deg /= n;
  summary.mean_recognize_ms /= n;
  summary.mean_localize_ms /= n;
  summary.mean_ms = summary.mean_recognize_ms + summary.mean_localize_ms;
  std::sort(position_errors.begin(), position_errors.end());
  summary.median_position_error_m = position_errors[position_errors.size() / 2];
  for (const ClassScore& c : classes) {
    if (c.appearances > 0 || c.false_positives > 0) summary.classes.push_back(c);
  }
  std::ofstream(options.out / "frames.csv") << frames_csv.str();
  std::ofstream(options.out / "objects.csv") << ObjectsCsv(summary.classes);
  std::ofstream(options.out / "recognitions.csv") << recognitions_csv.str();
  std::ofstream(options.out / "summary.json") << FeaturesEvalJson(summary);
  return summary;
}

std::string FeaturesEvalJson(const FeaturesEvalSummary& s) {
  nlohmann::ordered_json classes = nlohmann::ordered_json::array();
  for (const ClassScore& c : s.classes) {
    classes.push_back({{"class", c.class_name},
                       {"appearances", c.appearances},
                       {"true_positives", c.true_positives},
                       {"false_positives", c.false_positives}});
  }
  nlohmann::ordered_json j;
  j["scene"] = s.scene_name;
  j["extractor"] = s.extractor;
  j["frames"] = s.frames;
  j["recognized_frames"] = s.recognized_frames;
  j["frame_rate"] = s.frames > 0 ? static_cast<double>(s.recognized_frames) / s.frames : 0.0;
  j["mean_abs_dx_m"] = s.mean_abs_dx_m;
  j["mean_abs_dy_m"] = s.mean_abs_dy_m;
  j["mean_heading_error_deg"] = s.mean_heading_error_deg;
  j["median_position_error_m"] = s.median_position_error_m;
  j["mean_ms"] = s.mean_ms;
  j["mean_recognize_ms"] = s.mean_recognize_ms;
  j["mean_localize_ms"] = s.mean_localize_ms;
  j["classes"] = std::move(classes);
  return j.dump(2) + "\n";
}

}  // namespace semloc::harness
