#include "harness/templates.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"
#include "detection/templates.h"
#include "sim/simulator.h"

namespace semloc::harness {

std::string TemplateCutOptions::Validate() const {
  std::ostringstream out;
  if (!(distance_m > 0.0 && std::isfinite(distance_m))) {
    out << "TemplateCutOptions.distance_m = " << distance_m << ": must be > 0 metres\n";
  }
  if (margin_px < 0) out << "TemplateCutOptions.margin_px = " << margin_px << ": must be >= 0\n";
  return out.str();
}

namespace {

// The pixels of instance `id` in a panorama rendered looking straight at it (no seam wrap), with
// a margin, and its mask (255 on the instance), or empty images when it has no pixel or touches
// the top or bottom.
std::pair<ImageRgb8, ImageRgb8> CutInstance(const Panorama& panorama, int id, int margin) {
  int u0 = panorama.rgb.width, v0 = panorama.rgb.height, u1 = -1, v1 = -1;
  for (int v = 0; v < panorama.instance_id.height; ++v) {
    for (int u = 0; u < panorama.instance_id.width; ++u) {
      if (panorama.instance_id.at(u, v) != id) continue;
      u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    }
  }
  if (u1 < 0 || v0 == 0 || v1 == panorama.rgb.height - 1) return {};
  u0 = std::max(0, u0 - margin), v0 = std::max(0, v0 - margin);
  u1 = std::min(panorama.rgb.width - 1, u1 + margin);
  v1 = std::min(panorama.rgb.height - 1, v1 + margin);
  ImageRgb8 out(u1 - u0 + 1, v1 - v0 + 1, 3), mask(u1 - u0 + 1, v1 - v0 + 1, 1);
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      for (int c = 0; c < 3; ++c) out.at(u - u0, v - v0, c) = panorama.rgb.at(u, v, c);
      mask.at(u - u0, v - v0) = panorama.instance_id.at(u, v) == id ? 255 : 0;
    }
  }
  return {std::move(out), std::move(mask)};
}

}  // namespace

std::vector<detection::SoftTemplate> CutTemplates(const scenes::SceneDescription& scene,
                                                  const PanoramaCamera& camera,
                                                  const TemplateCutOptions& options) {
  ThrowIfInvalid(options.Validate());
  ThrowIfInvalid(camera.Validate(), "camera");
  sim::SimulatorOptions sim_options;
  sim_options.compute_visible_fraction = true;
  sim::Simulator simulator(scene, sim_options);
  std::vector<detection::SoftTemplate> templates;
  std::vector<Problem> problems;
  for (const scenes::LandmarkClass& c : scene.classes) {
    ImageRgb8 best, best_mask;
    int best_pixels = 0;
    for (const scenes::ObjectInstance& o : scene.objects) {
      if (o.class_id != c.class_id) continue;
      // Meshes face +x of their own frame, but some show their face sideways (the station's
      // bracket clock has its dials along the wall): try the front, the diagonals and the sides
      // and keep the view in which the whole instance covers the most pixels.
      for (int k = -2; k <= 2; ++k) {
        const double direction = o.placement.yaw + k * kPi / 4.0;
        const double x = std::clamp(o.placement.xyz.x() + options.distance_m * std::cos(direction),
                                    scene.floor_min.x() + 0.5, scene.floor_max.x() - 0.5);
        const double y = std::clamp(o.placement.xyz.y() + options.distance_m * std::sin(direction),
                                    scene.floor_min.y() + 0.5, scene.floor_max.y() - 0.5);
        const double heading = std::atan2(o.placement.xyz.y() - y, o.placement.xyz.x() - x);
        const sim::RenderedFrame frame = simulator.Render(Pose2{x, y, WrapAngle(heading)}, camera);
        const auto it = std::find_if(
            frame.annotations.landmarks.begin(), frame.annotations.landmarks.end(),
            [&](const LandmarkAnnotation& l) { return l.instance_id == o.instance_id; });
        if (it == frame.annotations.landmarks.end() || it->visible_fraction < 0.95 ||
            it->visible_pixels <= best_pixels) {
          continue;
        }
        auto [cut, mask] = CutInstance(frame.panorama, o.instance_id, options.margin_px);
        if (cut.empty()) continue;
        best = std::move(cut);
        best_mask = options.mask ? std::move(mask) : ImageRgb8{};
        best_pixels = it->visible_pixels;
      }
      if (!best.empty()) break;  // the first instance seen whole is the exemplar.
    }
    if (best.empty()) {
      problems.push_back({.file = scene.source_file.string(),
                          .key = "classes." + c.name,
                          .expected = "no instance is seen whole from " +
                                      std::to_string(options.distance_m) +
                                      " m in front of it: cannot cut a template"});
      continue;
    }
    templates.push_back({c.name, c.class_id, std::move(best), std::move(best_mask)});
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  return templates;
}

void WriteTemplates(const std::vector<detection::SoftTemplate>& templates,
                    const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  for (const auto& t : templates) detection::WriteTemplateImage(dir / (t.class_name + ".png"), t);
}

}  // namespace semloc::harness
