#include "apps/cli.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/angles.h"
#include "core/annotations.h"
#include "core/error.h"
#include "core/image_io.h"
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
};

int Render(const RenderFlags& flags, std::ostream& out) {
  const scenes::SceneDescription scene = scenes::LoadScene(flags.scene);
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
