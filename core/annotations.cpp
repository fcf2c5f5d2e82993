#include "core/annotations.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/angles.h"
#include "core/error.h"
#include "core/internal/json_numbers.h"

namespace semloc {

using internal::Round6;

std::string AnnotationsToJson(const FrameAnnotations& a) {
  nlohmann::ordered_json j;
  j["pose"] = {
      {"x", Round6(a.pose.x)}, {"y", Round6(a.pose.y)}, {"yaw_deg", Round6(RadToDeg(a.pose.yaw))}};
  j["camera_height"] = Round6(a.camera_height);
  j["width"] = a.camera.width;
  j["height"] = a.camera.height;
  j["model"] = ToString(a.camera.model);
  j["min_elevation_deg"] = Round6(RadToDeg(a.camera.min_elevation));
  j["max_elevation_deg"] = Round6(RadToDeg(a.camera.max_elevation));
  nlohmann::ordered_json landmarks = nlohmann::ordered_json::array();
  for (const LandmarkAnnotation& l : a.landmarks) {
    nlohmann::ordered_json e;
    e["instance"] = l.instance_id;
    e["class"] = l.class_name;
    e["bearing_deg"] = Round6(RadToDeg(l.bearing));
    e["elevation_deg"] = Round6(RadToDeg(l.elevation));
    e["range_m"] = Round6(l.range_m);
    e["box"] = l.box;
    e["visible_fraction"] = Round6(l.visible_fraction);
    e["visible_pixels"] = l.visible_pixels;
    landmarks.push_back(std::move(e));
  }
  j["landmarks"] = std::move(landmarks);
  return j.dump(1) + "\n";
}

FrameAnnotations AnnotationsFromJson(const std::string& json_text, const std::string& source) {
  FrameAnnotations a;
  try {
    const nlohmann::json j = nlohmann::json::parse(json_text);
    a.pose.x = j.at("pose").at("x").get<double>();
    a.pose.y = j.at("pose").at("y").get<double>();
    a.pose.yaw = WrapAngle(DegToRad(j.at("pose").at("yaw_deg").get<double>()));
    a.camera_height = j.at("camera_height").get<double>();
    a.camera.width = j.at("width").get<int>();
    a.camera.height = j.at("height").get<int>();
    a.camera.model = ParsePanoramaModel(j.at("model").get<std::string>(), "model");
    if (j.contains("min_elevation_deg")) {
      a.camera.min_elevation = DegToRad(j["min_elevation_deg"].get<double>());
      a.camera.max_elevation = DegToRad(j.at("max_elevation_deg").get<double>());
    }
    for (const nlohmann::json& e : j.at("landmarks")) {
      LandmarkAnnotation l;
      l.instance_id = e.at("instance").get<int>();
      l.class_name = e.at("class").get<std::string>();
      l.bearing = DegToRad(e.at("bearing_deg").get<double>());
      l.elevation = DegToRad(e.at("elevation_deg").get<double>());
      l.range_m = e.at("range_m").get<double>();
      l.box = e.at("box").get<std::array<int, 4>>();
      l.visible_fraction = e.at("visible_fraction").get<double>();
      l.visible_pixels = e.value("visible_pixels", 0);
      a.landmarks.push_back(std::move(l));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(
        Problem{.file = source, .expected = std::string("malformed annotations: ") + e.what()});
  }
  return a;
}

std::optional<std::pair<int, int>> CircularColumnSpan(const std::vector<bool>& occupied) {
  const int n = static_cast<int>(occupied.size());
  int first = -1;
  for (int u = 0; u < n; ++u) {
    if (occupied[u]) {
      first = u;
      break;
    }
  }
  if (first < 0) return std::nullopt;
  // The complement of the longest circular run of empty columns. Walk once around the circle
  // starting just after an occupied column so every empty run is seen whole.
  int best_gap = 0, best_gap_start = -1;
  int gap = 0, gap_start = -1;
  for (int step = 1; step <= n; ++step) {
    const int u = (first + step) % n;
    if (!occupied[u]) {
      if (gap == 0) gap_start = u;
      ++gap;
    } else {
      if (gap > best_gap) {
        best_gap = gap;
        best_gap_start = gap_start;
      }
      gap = 0;
    }
  }
  if (best_gap == 0) return std::make_pair(0, n - 1);
  const int u0 = (best_gap_start + best_gap) % n;
  const int u1 = (best_gap_start + n - 1) % n;
  return std::make_pair(u0, u1);
}

}  // namespace semloc
