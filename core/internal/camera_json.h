#pragma once

// For core/*.cpp only: a CameraSensor as JSON, shared by the camera annotations and meta.json.

#include <nlohmann/json.hpp>

#include "core/camera_image.h"

namespace semloc::internal {

// {"width", "height", "fx", "fy", "cx", "cy", "mount": {"xyz", "yaw_deg", "pitch_deg",
// "roll_deg"}}, numbers with 6 decimals.
nlohmann::ordered_json CameraSensorToJson(const CameraSensor& sensor);
// Throws nlohmann::json::exception for a missing or mistyped key.
CameraSensor CameraSensorFromJson(const nlohmann::json& j);

}  // namespace semloc::internal
