#pragma once

// The JSON and text helpers shared by the dataset writer (core/dataset.cpp) and reader
// (core/dataset_reader.cpp).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/dataset.h"

namespace semloc::internal {

using Json = nlohmann::ordered_json;

// Fixed-decimal text of `value`: identical values always give identical bytes, whatever the
// global locale.
std::string Fixed(double value, int decimals);
// Degrees in user-facing files keep 6 decimals, as annotations.json does: a typed value such as
// -30 then reads back as the same double, and files carry no float noise.
double Deg6(double radians);

// Sensor models as JSON: the scene's keys (scenes/README.md), degrees where a person reads.
Json ModelToJson(const PlanarLaserModel& m);
Json ModelToJson(const SpinningLaserModel& m);
Json ModelToJson(const TiltingLaserModel& m);
// Throws std::invalid_argument for an unknown kind, nlohmann::json::exception for missing keys.
LaserModel ModelFromJson(const std::string& kind, const nlohmann::json& j);

}  // namespace semloc::internal
