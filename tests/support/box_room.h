#pragma once

// A closed box room built in C++ with an analytic ray cast, for exact laser checks.

#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "core/laser_scan.h"
#include "scenes/scene.h"

namespace semloc::sim::testing {

// Interior of the room: [0, 6] x [0, 4] x [0, 3] metres, walls, floor and ceiling 0.2 m thick,
// plus a 0.5 x 0.5 m pillar from floor to ceiling centred at (4.5, 3.0).
inline constexpr double kRoomX = 6.0;
inline constexpr double kRoomY = 4.0;
inline constexpr double kRoomZ = 3.0;
inline const Eigen::Vector3d kPillarMin(4.25, 2.75, 0.0);
inline const Eigen::Vector3d kPillarMax(4.75, 3.25, 3.0);

scenes::SceneDescription BoxRoomScene();

// Exact distance from `origin` (inside the room, outside the pillar) along unit `direction` to
// the first surface of the room or pillar.
double AnalyticRange(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);

// Distance from a world point to the nearest room or pillar surface.
double DistanceToSurfaces(const Eigen::Vector3d& point);

// A fresh empty folder under the system temp folder, unique per test.
std::filesystem::path TempDir(const std::string& name);

// True if the two floats have the same bits (so NaN equals NaN, and -0 differs from 0).
bool SameBits(float a, float b);

// Number of points of `a` and `b` (same size) that differ in any field, bit for bit.
int CountDifferingPoints(const LaserScan& a, const LaserScan& b);

}  // namespace semloc::sim::testing
