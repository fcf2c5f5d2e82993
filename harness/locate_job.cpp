#include "harness/locate_job.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"
#include "core/random.h"
#include "detection/oracle_detector.h"
#include "harness/floor_plan_builder.h"
#include "harness/internal/locate_picture.h"
#include "harness/internal/timing.h"
#include "harness/scene_file.h"
#include "localization/metrics.h"
#include "recognition/feature_detector.h"
#include "sim/degradation.h"
#include "sim/simulator.h"

namespace semloc::harness {
namespace {

using internal::Clock;
using internal::MsSince;

namespace fs = std::filesystem;

void CheckOnFloor(const scenes::SceneDescription& scene, const Pose2& pose) {
  if (pose.x < scene.floor_min.x() || pose.x > scene.floor_max.x() ||
      pose.y < scene.floor_min.y() || pose.y > scene.floor_max.y()) {
    std::ostringstream value, expected;
    value << pose.x << "," << pose.y;
    expected << "a position on the floor of " << scene.name << ": x in [" << scene.floor_min.x()
             << ", " << scene.floor_max.x() << "], y in [" << scene.floor_min.y() << ", "
             << scene.floor_max.y() << "]";
    throw InputError(Problem{.key = "--pose", .value = value.str(), .expected = expected.str()});
  }
}

std::unique_ptr<detection::Detector> MakeDetector(const LocateJobOptions& options,
                                                  const scenes::SceneDescription& scene,
                                                  const PanoramaCamera& camera) {
  if (options.detector == "oracle") {
    std::vector<std::string> classes;
    for (const scenes::LandmarkClass& c : scene.classes) classes.push_back(c.name);
    return std::make_unique<detection::OracleDetector>(
        detection::OracleDetectorOptions{}, classes,
        std::mt19937_64(DeriveSeed(options.seed, streams::kDetector, 0)));
  }
  recognition::ObjectDatabase db =
      LoadOrTrainFeatureDatabase(scene, camera, options.database, std::nullopt);
  const recognition::ExtractorKind kind = db.extractor;
  return std::make_unique<recognition::FeatureDetector>(
      recognition::Recognizer(std::move(db), recognition::MakeExtractor(kind)));
}

// What each used measurement was associated with, and that landmark's bearing at the truth.
std::vector<LocatedObject> Associate(const detection::Observation& observation,
                                     const localization::GridLocalizerResult& result,
                                     const ObjectMap& map, const Pose2& truth) {
  std::vector<LocatedObject> objects;
  for (size_t i = 0; i < result.used.size(); ++i) {
    const LabelledBearing& b = result.used[i];
    LocatedObject o;
    o.class_name = map.class_names[b.class_id - 1];
    o.bearing = b.bearing;
    o.confidence = b.confidence;
    o.landmark = i < result.best.association.size() ? result.best.association[i] : 0;
    for (const Landmark& l : map.landmarks) {
      if (l.instance_id != o.landmark) continue;
      o.true_bearing =
          WrapAngle(std::atan2(l.xyz_world.y() - truth.y, l.xyz_world.x() - truth.x) - truth.yaw);
    }
    for (const detection::BoxDetection& box : observation.boxes) {
      if (box.class_id == b.class_id && box.bearing == b.bearing) o.box = box.box;
    }
    objects.push_back(std::move(o));
  }
  return objects;
}

}  // namespace

std::string LocateJobOptions::Validate() const {
  std::string v;
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) {
    v += "LocateJobOptions.pose: must be three finite numbers (metres, metres, degrees)\n";
  }
  if (detector != "features" && detector != "oracle") {
    v += "LocateJobOptions.detector = " + detector + ": must be features or oracle\n";
  }
  if (detector != "features" && database.file) {
    v += "LocateJobOptions.database.file: only the features detector reads a database\n";
  }
  v += grid.Validate();
  return v;
}

LocateSummary RunLocateJob(const LocateJobOptions& options) {
  ThrowIfInvalid(options.Validate());
  const SceneFile file = LoadSceneFile(options.scene, options.overrides);
  const scenes::SceneDescription& scene = file.scene;
  CheckOnFloor(scene, options.pose);
  const PanoramaCamera camera = scene.sensors.panorama;
  std::unique_ptr<detection::Detector> detector = MakeDetector(options, scene, camera);

  sim::SimulatorOptions sim_options;
  sim_options.compute_visible_fraction = detector->needs().visible_fraction;
  sim::Simulator simulator(scene, sim_options);
  sim::RenderedFrame rendered = simulator.Render(options.pose, camera);
  if (options.degrade) {
    std::mt19937_64 rng(DeriveSeed(options.seed, streams::kFrame, 0));
    sim::ApplyDegradations(scene.degradations, sim::CameraMotion{}, rng, rendered.panorama);
  }
  Frame frame;
  frame.T_world_robot = options.pose;
  frame.panorama = std::move(rendered.panorama);
  frame.annotations = std::move(rendered.annotations);

  LocateSummary summary;
  summary.scene_name = scene.name;
  summary.detector = detector->name();
  summary.truth = options.pose;
  auto start = Clock::now();
  const detection::Observation observation = detector->Detect(frame);
  summary.detect_ms = MsSince(start);
  const ObjectMap map = scene.MakeObjectMap();
  const localization::GridLocalizer localizer(options.grid, map, scene.floor_min, scene.floor_max,
                                              BuildFloorPlan(scene, {}));
  start = Clock::now();
  const localization::GridLocalizerResult result = localizer.Locate(observation.bearings);
  summary.localize_ms = MsSince(start);
  summary.ms = summary.detect_ms + summary.localize_ms;
  summary.estimate = result.best.pose;
  summary.cost = result.best.cost;
  const localization::PoseError error =
      localization::ComputePoseError(summary.estimate, summary.truth);
  summary.position_error_m = error.position_m;
  summary.heading_error_deg = RadToDeg(error.heading);
  summary.objects = Associate(observation, result, map, summary.truth);

  if (options.out) {
    fs::create_directories(*options.out);
    std::ofstream(*options.out / "estimate.json") << EstimateJson(summary);
    internal::WriteLocatePicture(*options.out / "locate.png", frame.panorama, summary, map, scene);
  }
  return summary;
}

std::string EstimateJson(const LocateSummary& s) {
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const LocatedObject& o : s.objects) {
    nlohmann::ordered_json j;
    j["class"] = o.class_name;
    j["bearing_deg"] = RadToDeg(o.bearing);
    j["confidence"] = o.confidence;
    j["landmark"] = o.landmark;
    j["true_bearing_deg"] = o.true_bearing ? nlohmann::ordered_json(RadToDeg(*o.true_bearing))
                                           : nlohmann::ordered_json(nullptr);
    objects.push_back(std::move(j));
  }
  nlohmann::ordered_json j;
  j["scene"] = s.scene_name;
  j["detector"] = s.detector;
  j["x"] = s.estimate.x;
  j["y"] = s.estimate.y;
  j["yaw_deg"] = RadToDeg(s.estimate.yaw);
  j["cost"] = s.cost;
  j["position_error_m"] = s.position_error_m;
  j["heading_error_deg"] = s.heading_error_deg;
  j["ms"] = s.ms;
  j["detect_ms"] = s.detect_ms;
  j["localize_ms"] = s.localize_ms;
  j["truth"] = {{"x", s.truth.x}, {"y", s.truth.y}, {"yaw_deg", RadToDeg(s.truth.yaw)}};
  j["objects"] = std::move(objects);
  return j.dump(2) + "\n";
}

}  // namespace semloc::harness
