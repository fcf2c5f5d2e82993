// SceneParser: the perspective camera (`sensors.camera`).
#include <cmath>

#include "core/angles.h"
#include "scenes/internal/scene_parser.h"

namespace semloc::scenes::internal {
namespace {

const std::vector<std::string> kCameraKeys = {"width", "height", "hfov_deg", "fx",
                                              "fy",    "cx",     "cy",       "mount"};
const std::vector<std::string> kMountKeys = {"xyz", "yaw_deg", "pitch_deg", "roll_deg"};

}  // namespace

void SceneParser::ParseCamera(const TreeNode& node) {
  const std::string path = "sensors.camera";
  if (!read_.CheckMap(node, "a map of perspective camera settings", path, kCameraKeys)) return;
  CameraSensor sensor;
  PinholeCamera& camera = sensor.intrinsics;
  if (const TreeNode* width = node.Find("width")) {
    if (auto value = read_.Integer(*width, 1)) camera.width = static_cast<int>(*value);
  }
  if (const TreeNode* height = node.Find("height")) {
    if (auto value = read_.Integer(*height, 1)) camera.height = static_cast<int>(*value);
  }
  // The focal length is given either as a field of view or in pixels, never both; without
  // either the camera sees 60 degrees across its width.
  double hfov = DegToRad(60.0);
  const TreeNode* hfov_node = node.Find("hfov_deg");
  const TreeNode* fx_node = node.Find("fx");
  const TreeNode* fy_node = node.Find("fy");
  if (hfov_node != nullptr) {
    if (auto value = read_.Number(*hfov_node, Bound::kPositive, "degrees")) {
      if (*value >= 180.0) {
        read_.Report(*hfov_node, "a number in (0, 180) (degrees)");
      } else {
        hfov = DegToRad(*value);
      }
    }
    if (fx_node != nullptr) read_.Report(*fx_node, "either hfov_deg or fx, not both");
    if (fy_node != nullptr)
      read_.Report(*fy_node, "fy only with fx (hfov_deg gives square pixels)");
  }
  camera.fx = camera.fy = 0.5 * camera.width / std::tan(0.5 * hfov);
  if (hfov_node == nullptr) {
    ReadNumber(node, "fx", Bound::kPositive, "pixels", camera.fx);
    camera.fy = camera.fx;
    ReadNumber(node, "fy", Bound::kPositive, "pixels", camera.fy);
  }
  camera.cx = 0.5 * camera.width;
  camera.cy = 0.5 * camera.height;
  ReadNumber(node, "cx", Bound::kAny, "pixels", camera.cx);
  ReadNumber(node, "cy", Bound::kAny, "pixels", camera.cy);
  if (const TreeNode* mount = node.Find("mount")) {
    if (read_.CheckMap(*mount, "a map {xyz, yaw_deg, pitch_deg, roll_deg}", path + ".mount",
                       kMountKeys)) {
      if (const TreeNode* xyz = mount->Find("xyz")) {
        if (auto value = read_.Numbers(*xyz, 3, Bound::kAny, "metres")) {
          sensor.mount_xyz_m = *value;
        }
      }
      ReadYaw(*mount, "yaw_deg", sensor.mount_yaw);
      ReadElevation(*mount, "pitch_deg", sensor.mount_pitch);
      ReadYaw(*mount, "roll_deg", sensor.mount_roll);
    }
  }
  scene_.sensors.camera = sensor;
}

}  // namespace semloc::scenes::internal
