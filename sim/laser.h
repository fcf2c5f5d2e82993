#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/laser_model.h"
#include "core/laser_scan.h"
#include "core/pose2.h"
#include "sim/ray_caster.h"
#include "sim/world.h"

namespace semloc::sim {

// Knobs of LaserScanner that do not change its output.
struct LaserScannerOptions {
  // Threads casting one scan (the calling thread is one of them). The scan is identical for
  // every value: noise is drawn per beam from a counter-based stream, not in casting order.
  int num_threads = 2;

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// Simulates the laser scanners of core/laser_model.h against a World: casts every beam with
// the Embree RayCaster, applies the model's noise, and labels each point with the landmark it
// hit. Beams fired while the robot moves are cast from the pose of their own firing time,
// interpolated linearly (x, y, shortest-way yaw) between the pose at the scan's start and the
// pose at its end (ScanDuration() seconds later); the result is expressed in the robot frame
// at the start (core/laser_scan.h). Every laser sits on the robot's vertical axis at its
// model's mount height.
//
// Randomness: each Scan() call takes exactly one draw from `rng`, which seeds a SplitMix64
// stream; beam k uses its outputs 5k .. 5k+4 (azimuth and elevation jitter, range noise,
// dropout / max-range). So the same generator state gives the same scan, whatever the number
// of threads, and noise-free models still advance `rng` by one draw.
//
// Scan() is const and may run on several threads at once.
class LaserScanner {
 public:
  // Builds its own RayCaster from `world`. Throws InputError if `options` is invalid.
  explicit LaserScanner(const World& world, const LaserScannerOptions& options = {});
  // Shares `caster`, which must have been built from `world`.
  LaserScanner(std::shared_ptr<const RayCaster> caster, const World& world,
               const LaserScannerOptions& options = {});

  // A planar scan: 1 x NumBeams() points. Throws InputError if `model` is invalid.
  LaserScan Scan(const PlanarLaserModel& model, const Pose2& T_world_robot_start,
                 const Pose2& T_world_robot_end, std::mt19937_64& rng) const;
  // A spinning scan: beams x columns points (row 0 = highest elevation).
  LaserScan Scan(const SpinningLaserModel& model, const Pose2& T_world_robot_start,
                 const Pose2& T_world_robot_end, std::mt19937_64& rng) const;
  // A seed-002 tilting sweep: BeamsPerLine() x NumLines() points (one column per scanline).
  LaserScan Scan(const TiltingLaserModel& model, const Pose2& T_world_robot_start,
                 const Pose2& T_world_robot_end, std::mt19937_64& rng) const;

  // The same with the robot standing still at T_world_robot.
  template <typename Model>
  LaserScan Scan(const Model& model, const Pose2& T_world_robot, std::mt19937_64& rng) const {
    return Scan(model, T_world_robot, T_world_robot, rng);
  }

  const RayCaster& caster() const { return *caster_; }

 private:
  struct Pattern;
  LaserScan CastPattern(const Pattern& pattern, const Pose2& T_world_robot_start,
                        const Pose2& T_world_robot_end, std::uint64_t seed) const;

  std::shared_ptr<const RayCaster> caster_;
  LaserScannerOptions options_;
  // Per World instance: the landmark's instance and class ids (0, 0 for the rest).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ids_;
};

// The pose at fraction `s` in [0, 1] of the way from `start` to `end`: x and y linear, yaw
// along the shorter way round.
Pose2 InterpolatePose(const Pose2& start, const Pose2& end, double s);

}  // namespace semloc::sim
