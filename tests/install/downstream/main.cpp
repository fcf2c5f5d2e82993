// Runs a short closed loop on the installed station through the installed library and prints
// what the install test checks: where the shipped data was found and the loop's final error.
#include <exception>
#include <iostream>

#include "harness/closed_loop.h"
#include "harness/scene_file.h"
#include "harness/shipped_data.h"

int main() {
  try {
    const std::filesystem::path data = semloc::harness::ShippedDataDir();
    std::cout << "data " << data.string() << "\n";
    const semloc::harness::SceneFile file =
        semloc::harness::LoadSceneFile(data / "scenes" / "station.yaml");
    semloc::harness::ClosedLoopOptions options;
    options.detectors = {semloc::harness::DetectorKind::kOracle};
    options.num_steps = 3;
    options.width = 256;
    options.height = 64;
    options.particle_filter.num_particles = 500;
    options.snapshot_steps = {1};
    const semloc::harness::ClosedLoopResult result =
        semloc::harness::RunClosedLoop(file.scene, options);
    std::cout << "scene " << result.scene_name << "\n"
              << "steps " << result.runs.front().steps.size() << "\n"
              << "error_m " << result.runs.front().final_error().position_m << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "downstream: " << e.what() << "\n";
    return 1;
  }
}
