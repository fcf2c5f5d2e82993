// SceneToYaml (declared in scenes/scene.h): the resolved scene written back as
// `semloc-scene/1`, every key explicit, so a dataset's scene.yaml re-simulates exactly.
#include <yaml-cpp/yaml.h>

#include "core/angles.h"
#include "scenes/field_reader.h"
#include "scenes/scene.h"
#include "scenes/yaml_tree.h"

namespace semloc::scenes {
namespace {

// Numbers go out as the shortest text that reads back exactly; yaml-cpp's own formatting
// either loses digits or prints 17 of them.
void Number(YAML::Emitter& out, double value) { out << FormatNumber(value); }

void Degrees(YAML::Emitter& out, double radians) { Number(out, RadToDeg(radians)); }

template <typename Vector>
void Numbers(YAML::Emitter& out, const Vector& values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < values.size(); ++i) Number(out, values[i]);
  out << YAML::EndSeq;
}

const char* UpText(UpAxis up) { return up == UpAxis::kY ? "y" : "z"; }

void EmitVariation(YAML::Emitter& out, const Variation& variation) {
  out << YAML::Key << "variation" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "color_jitter" << YAML::Value;
  Number(out, variation.color_jitter);
  out << YAML::Key << "texture_variant" << YAML::Value << variation.texture_variant;
  out << YAML::Key << "seed" << YAML::Value << variation.seed;
  out << YAML::EndMap;
}

void EmitPlacement(YAML::Emitter& out, const Placement& placement, bool with_scale) {
  out << YAML::Key << "xyz" << YAML::Value;
  Numbers(out, placement.xyz);
  out << YAML::Key << "yaw_deg" << YAML::Value;
  Degrees(out, placement.yaw);
  // Only tilted things (settled clutter) have roll or pitch; upright scenes stay as they were.
  if (placement.roll != 0.0) {
    out << YAML::Key << "roll_deg" << YAML::Value;
    Degrees(out, placement.roll);
  }
  if (placement.pitch != 0.0) {
    out << YAML::Key << "pitch_deg" << YAML::Value;
    Degrees(out, placement.pitch);
  }
  if (with_scale) {
    out << YAML::Key << "scale" << YAML::Value;
    Number(out, placement.scale);
  }
}

void EmitStructure(YAML::Emitter& out, const StructureElement& element) {
  out << YAML::BeginMap;
  if (element.box_size) {
    out << YAML::Key << "box" << YAML::Value;
    Numbers(out, *element.box_size);
    EmitPlacement(out, element.placement, /*with_scale=*/false);
    out << YAML::Key << "material" << YAML::Value << element.material;
  } else if (element.mesh) {
    out << YAML::Key << "mesh" << YAML::Value << element.mesh->path.string();
    EmitPlacement(out, element.placement, /*with_scale=*/true);
    out << YAML::Key << "up" << YAML::Value << UpText(element.mesh->up);
  }
  EmitVariation(out, element.variation);
  out << YAML::EndMap;
}

void Key(YAML::Emitter& out, const char* key) { out << YAML::Key << key << YAML::Value; }

void EmitLaserRangeAndNoise(YAML::Emitter& out, const LaserRangeLimits& range,
                            const LaserNoise& noise) {
  Key(out, "min_range");
  Number(out, range.min_range_m);
  Key(out, "max_range");
  Number(out, range.max_range_m);
  Key(out, "noise");
  out << YAML::Flow << YAML::BeginMap;
  Key(out, "range_sigma");
  Number(out, noise.range_sigma_m);
  Key(out, "dropout_probability");
  Number(out, noise.dropout_probability);
  Key(out, "max_range_probability");
  Number(out, noise.max_range_probability);
  Key(out, "angular_jitter_deg");
  Degrees(out, noise.angular_jitter_sigma);
  Key(out, "no_return_as_max_range");
  out << (noise.no_return_as_max_range ? "true" : "false");
  out << YAML::EndMap;
}

void EmitLasers(YAML::Emitter& out, const SensorsSpec& sensors) {
  if (const auto& laser = sensors.laser_2d) {
    Key(out, "laser_2d");
    out << YAML::BeginMap;
    Key(out, "fov_deg");
    Degrees(out, laser->fov);
    Key(out, "resolution_deg");
    Degrees(out, laser->angular_resolution);
    Key(out, "mount_height");
    Number(out, laser->mount_height_m);
    Key(out, "scan_rate_hz");
    Number(out, laser->scan_rate_hz);
    EmitLaserRangeAndNoise(out, laser->range, laser->noise);
    out << YAML::EndMap;
  }
  if (const auto& laser = sensors.laser_3d) {
    Key(out, "laser_3d");
    out << YAML::BeginMap;
    Key(out, "beams");
    out << laser->beams;
    Key(out, "columns");
    out << laser->columns;
    Key(out, "min_elevation_deg");
    Degrees(out, laser->min_elevation);
    Key(out, "max_elevation_deg");
    Degrees(out, laser->max_elevation);
    Key(out, "mount_height");
    Number(out, laser->mount_height_m);
    Key(out, "rotation_rate_hz");
    Number(out, laser->rotation_rate_hz);
    EmitLaserRangeAndNoise(out, laser->range, laser->noise);
    out << YAML::EndMap;
  }
  if (const auto& laser = sensors.tilting_laser) {
    Key(out, "tilting_laser");
    out << YAML::BeginMap;
    Key(out, "resolution_deg");
    Degrees(out, laser->vertical_resolution);
    Key(out, "line_rate_hz");
    Number(out, laser->line_rate_hz);
    Key(out, "pan_rate_deg_s");
    Degrees(out, laser->pan_rate);
    Key(out, "pan_min_deg");
    Degrees(out, laser->pan_min);
    Key(out, "pan_max_deg");
    Degrees(out, laser->pan_max);
    Key(out, "min_elevation_deg");
    Degrees(out, laser->min_elevation);
    Key(out, "max_elevation_deg");
    Degrees(out, laser->max_elevation);
    Key(out, "mount_height");
    Number(out, laser->mount_height_m);
    EmitLaserRangeAndNoise(out, laser->range, laser->noise);
    out << YAML::EndMap;
  }
}

void EmitSensors(YAML::Emitter& out, const SensorsSpec& sensors) {
  const PanoramaCamera& panorama = sensors.panorama;
  out << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "panorama" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "width" << YAML::Value << panorama.width;
  out << YAML::Key << "height" << YAML::Value << panorama.height;
  out << YAML::Key << "model" << YAML::Value << ToString(panorama.model);
  out << YAML::Key << "min_elevation_deg" << YAML::Value;
  Degrees(out, panorama.min_elevation);
  out << YAML::Key << "max_elevation_deg" << YAML::Value;
  Degrees(out, panorama.max_elevation);
  out << YAML::EndMap;
  EmitLasers(out, sensors);
  if (const auto& sensor = sensors.camera) {
    const PinholeCamera& camera = sensor->intrinsics;
    Key(out, "camera");
    out << YAML::BeginMap;
    Key(out, "width");
    out << camera.width;
    Key(out, "height");
    out << camera.height;
    const std::pair<const char*, double> intrinsics[] = {
        {"fx", camera.fx}, {"fy", camera.fy}, {"cx", camera.cx}, {"cy", camera.cy}};
    for (const auto& [key, value] : intrinsics) {
      Key(out, key);
      Number(out, value);
    }
    Key(out, "mount");
    out << YAML::Flow << YAML::BeginMap;
    Key(out, "xyz");
    Numbers(out, sensor->mount_xyz_m);
    Key(out, "yaw_deg");
    Degrees(out, sensor->mount_yaw);
    Key(out, "pitch_deg");
    Degrees(out, sensor->mount_pitch);
    Key(out, "roll_deg");
    Degrees(out, sensor->mount_roll);
    out << YAML::EndMap;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

void EmitClutter(YAML::Emitter& out, const ClutterItem& item) {
  out << YAML::BeginMap;
  if (item.mesh) {
    out << YAML::Key << "mesh" << YAML::Value << item.mesh->path.string();
    out << YAML::Key << "up" << YAML::Value << UpText(item.mesh->up);
  } else {
    out << YAML::Key << "class" << YAML::Value << item.class_name;
  }
  out << YAML::Key << "scale" << YAML::Value;
  Number(out, item.scale);
  out << YAML::Key << "count" << YAML::Value << item.count;
  out << YAML::Key << "region" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "min" << YAML::Value;
  Numbers(out, item.region_min);
  out << YAML::Key << "max" << YAML::Value;
  Numbers(out, item.region_max);
  out << YAML::EndMap;
  out << YAML::Key << "drop_z" << YAML::Value;
  Number(out, item.drop_z_m);
  out << YAML::Key << "orientation" << YAML::Value << (item.upright ? "upright" : "random");
  EmitVariation(out, item.variation);
  out << YAML::EndMap;
}

void EmitGeometry(YAML::Emitter& out, const SceneDescription& scene) {
  out << YAML::Key << "floor" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "min" << YAML::Value;
  Numbers(out, scene.floor_min);
  out << YAML::Key << "max" << YAML::Value;
  Numbers(out, scene.floor_max);
  out << YAML::EndMap;
  out << YAML::Key << "ceiling_height" << YAML::Value;
  Number(out, scene.ceiling_height_m);
  EmitVariation(out, scene.variation);

  out << YAML::Key << "structure" << YAML::Value << YAML::BeginSeq;
  for (const StructureElement& element : scene.structure) EmitStructure(out, element);
  out << YAML::EndSeq;

  out << YAML::Key << "classes" << YAML::Value << YAML::BeginMap;
  for (const LandmarkClass& landmark_class : scene.classes) {
    out << YAML::Key << landmark_class.name << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "mesh" << YAML::Value << landmark_class.mesh.path.string();
    out << YAML::Key << "scale" << YAML::Value;
    Number(out, landmark_class.mesh.scale);
    out << YAML::Key << "up" << YAML::Value << UpText(landmark_class.mesh.up);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;

  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const ObjectInstance& object : scene.objects) {
    out << YAML::BeginMap;
    out << YAML::Key << "class" << YAML::Value << object.class_name;
    EmitPlacement(out, object.placement, /*with_scale=*/true);
    EmitVariation(out, object.variation);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;

  out << YAML::Key << "distractors" << YAML::Value << YAML::BeginSeq;
  for (const Distractor& distractor : scene.distractors) {
    out << YAML::BeginMap;
    out << YAML::Key << "mesh" << YAML::Value << distractor.mesh.path.string();
    EmitPlacement(out, distractor.placement, /*with_scale=*/true);
    out << YAML::Key << "up" << YAML::Value << UpText(distractor.mesh.up);
    EmitVariation(out, distractor.variation);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void EmitRobot(YAML::Emitter& out, const RobotModel& robot, const Pose2& start) {
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "camera_height" << YAML::Value;
  Number(out, robot.camera_height_m);
  out << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "xy" << YAML::Value;
  Numbers(out, Eigen::Vector2d(start.x, start.y));
  out << YAML::Key << "yaw_deg" << YAML::Value;
  Degrees(out, start.yaw);
  out << YAML::EndMap;
  out << YAML::Key << "footprint_radius" << YAML::Value;
  Number(out, robot.footprint_radius_m);
  out << YAML::Key << "wheel_base" << YAML::Value;
  Number(out, robot.wheel_base_m);
  out << YAML::Key << "odometry" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "rate_hz" << YAML::Value;
  Number(out, robot.odometry.rate_hz);
  out << YAML::Key << "sigma_v" << YAML::Value;
  Number(out, robot.odometry.sigma_v_mps);
  out << YAML::Key << "sigma_w_deg" << YAML::Value;
  Degrees(out, robot.odometry.sigma_w_radps);
  // Faults only when set, so scenes without them write back as they always did.
  if (robot.odometry.slip != 0.0) {
    out << YAML::Key << "slip" << YAML::Value;
    Number(out, robot.odometry.slip);
  }
  if (robot.odometry.bias_w_radps != 0.0) {
    out << YAML::Key << "bias_w_deg" << YAML::Value;
    Degrees(out, robot.odometry.bias_w_radps);
  }
  if (robot.odometry.dropout != 0.0) {
    out << YAML::Key << "dropout" << YAML::Value;
    Number(out, robot.odometry.dropout);
  }
  out << YAML::EndMap << YAML::EndMap;
}

void EmitTrajectory(YAML::Emitter& out, const TrajectorySpec& trajectory) {
  out << YAML::Key << "trajectory" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "waypoints" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const Eigen::Vector2d& waypoint : trajectory.waypoints) Numbers(out, waypoint);
  out << YAML::EndSeq;
  out << YAML::Key << "speed" << YAML::Value;
  Number(out, trajectory.speed_mps);
  out << YAML::Key << "frame_spacing" << YAML::Value;
  Number(out, trajectory.frame_spacing_m);
  out << YAML::EndMap;
}

void EmitLighting(YAML::Emitter& out, const LightingSpec& lighting) {
  out << YAML::Key << "lighting" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "sun_direction" << YAML::Value;
  Numbers(out, lighting.sun_direction);
  out << YAML::Key << "sun_intensity" << YAML::Value;
  Number(out, lighting.sun_intensity);
  out << YAML::Key << "ambient" << YAML::Value;
  Number(out, lighting.ambient);
  out << YAML::EndMap;
}

void EmitDegradations(YAML::Emitter& out, const DegradationModel& degradations) {
  out << YAML::Key << "degradations" << YAML::Value << YAML::BeginMap;
  const auto degradation = [&](const char* key, double value) {
    out << YAML::Key << key << YAML::Value;
    Number(out, value);
  };
  degradation("exposure_time_s", degradations.exposure_time_s);
  degradation("max_motion_blur_px", degradations.max_motion_blur_px);
  degradation("gaussian_sigma", degradations.gaussian_sigma);
  degradation("shot_noise_scale", degradations.shot_noise_scale);
  degradation("exposure_gain", degradations.exposure_gain);
  degradation("exposure_ev", degradations.exposure_ev);
  degradation("gamma", degradations.gamma);
  degradation("downsample_factor", degradations.downsample_factor);
  degradation("lighting_variation", degradations.lighting_variation);
  out << YAML::Key << "lighting_cycles" << YAML::Value << degradations.lighting_cycles;
  out << YAML::EndMap;
}

}  // namespace

std::string SceneToYaml(const SceneDescription& scene) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kSceneFormat;
  out << YAML::Key << "name" << YAML::Value << scene.name;
  EmitGeometry(out, scene);
  EmitRobot(out, scene.robot, scene.robot_start);
  if (scene.trajectory) EmitTrajectory(out, *scene.trajectory);
  if (!scene.clutter.empty()) {
    out << YAML::Key << "clutter" << YAML::Value << YAML::BeginSeq;
    for (const ClutterItem& item : scene.clutter) EmitClutter(out, item);
    out << YAML::EndSeq;
  }
  EmitSensors(out, scene.sensors);
  EmitLighting(out, scene.lighting);
  EmitDegradations(out, scene.degradations);
  // Optional: a scene without it stays without it.
  if (scene.detector_settings) {
    out << YAML::Key << "detector_settings" << YAML::Value << scene.detector_settings->string();
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace semloc::scenes
