#pragma once

// Small scenes built directly in C++ for the sim tests (no scene parser involved).

#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "core/panorama.h"
#include "scenes/scene.h"

namespace semloc::sim::testing {

// A fresh empty folder under the system temp folder, unique per test.
std::filesystem::path TempDir(const std::string& name);

// Writes an axis-aligned box of `size` metres centred at the origin as a Wavefront OBJ
// (closed, counter-clockwise seen from outside) and returns its path.
std::filesystem::path WriteBoxObj(const std::filesystem::path& folder, const std::string& name,
                                  const Eigen::Vector3d& size);

// An empty 40 x 40 m scene, camera 1.6 m above the floor, default lighting.
scenes::SceneDescription EmptyScene();

// Adds a class (if new) and one landmark of it; returns its instance id.
int AddLandmark(scenes::SceneDescription& scene, const std::string& class_name,
                const scenes::MeshRef& mesh, const Eigen::Vector3d& xyz, double yaw = 0.0);

// Adds a structure box of `size` metres centred at `xyz`.
void AddBox(scenes::SceneDescription& scene, const Eigen::Vector3d& size,
            const Eigen::Vector3d& xyz, const std::string& material = "");

// Writes the panorama's channels as PNGs to /tmp/semloc_sim_<name>_*.png when the environment
// variable SEMLOC_SIM_DUMP is set (for looking at renders while developing).
void MaybeDump(const Panorama& panorama, const std::string& name);

}  // namespace semloc::sim::testing
